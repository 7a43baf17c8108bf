#include <throwkit/robots/leg_ik.hpp>

#include <throwkit/robots/errors.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace throwkit::robots
{
namespace
{
using robots::Transform;

std::string mm(double metres)
{
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << metres * 1000 << " mm";
    return s.str();
}

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

/// Midpoint of the closest points of two lines (p + s u, q + t v), for non-parallel unit directions.
Eigen::Vector3d closestMidpoint(const Eigen::Vector3d& p, const Eigen::Vector3d& u, const Eigen::Vector3d& q,
                                const Eigen::Vector3d& v)
{
    const Eigen::Vector3d w = p - q;
    const double b = u.dot(v), d = u.dot(w), e = v.dot(w), den = 1 - b * b;
    const double s = (b * e - d) / den, t = (e - b * d) / den;
    return 0.5 * (p + s * u + q + t * v);
}

/// Rotation vector of R (axis * angle).
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R)
{
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}
}  // namespace

LegIk::LegIk(const robots::Model& model, const std::string& soleLink) : model_(&model), soleName_(soleLink)
{
    sole_ = model.linkIndex(soleLink);
    if (sole_ <= 0)
        throw InputError("leg IK: no link '" + soleLink + "' below the root");
    chain_ = robots::Chain(model, sole_);
    std::vector<int> joints;  // hip to ankle
    for (int l : chain_.links())
    {
        const robots::Joint& j = model.joints[static_cast<size_t>(l)];
        if (!j.moves())
            continue;
        if (j.type == robots::JointType::Prismatic || j.mimic || j.qIndex < 0)
            throw InputError("leg IK: joint '" + j.name + "' on the path to '" + soleLink +
                             "' is not an independent revolute joint");
        joints.push_back(l);
    }
    if (joints.size() != 6)
        throw InputError("leg IK: the path from the root to '" + soleLink + "' has " + std::to_string(joints.size()) +
                         " moving joints, a leg needs 6");
    std::vector<int> qi;
    for (size_t k = 0; k < 6; ++k)
    {
        qIndex_[k] = model.joints[static_cast<size_t>(joints[k])].qIndex;
        qi.push_back(qIndex_[k]);
    }
    subset_ = robots::JointSubset(model, qi);

    // Geometry at q = 0 in the root frame.
    robots::Data d(model);
    robots::forwardKinematics(model, d, Eigen::VectorXd::Zero(model.nq));
    std::array<Eigen::Vector3d, 6> o, ax;
    for (size_t k = 0; k < 6; ++k)
    {
        const robots::Joint& j = model.joints[static_cast<size_t>(joints[k])];
        o[k] = d.linkPose[static_cast<size_t>(joints[k])].translation;
        ax[k] = d.linkPose[static_cast<size_t>(joints[k])].rotation * j.axis;
    }
    static constexpr std::array<int, 6> pattern{{2, 0, 1, 1, 1, 0}};  // z x y y y x
    closedForm_ = true;
    for (size_t k = 0; k < 6; ++k)
    {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(pattern[k]);
        if ((ax[k] - e).norm() < 1e-9)
            sign_[k] = 1.0;
        else if ((ax[k] + e).norm() < 1e-9)
            sign_[k] = -1.0;
        else
            closedForm_ = false;
    }
    if (!closedForm_)
        return;
    hip_ = closestMidpoint(o[1], ax[1], o[2], ax[2]);
    const Eigen::Vector3d ankle = closestMidpoint(o[4], ax[4], o[5], ax[5]);
    const Eigen::Vector3d knee = o[3];
    const Eigen::Vector3d t = knee - hip_, s = ankle - knee;
    a_ = std::hypot(t.x(), t.z());
    b_ = std::hypot(s.x(), s.z());
    gammaT_ = std::atan2(-t.x(), -t.z());
    gammaS_ = std::atan2(-s.x(), -s.z());
    const Transform& S0 = d.linkPose[static_cast<size_t>(sole_)];
    ankleToSole_ = S0.translation - ankle;
    sole0_ = S0.rotation;
}

Vector6d LegIk::closedForm(const Transform& pelvis, const Transform& sole) const
{
    if (!closedForm_)
        throw InputError("leg IK: the chain to '" + soleName_ + "' has no closed form (axes not z, x, y, y, y, x)");
    const Eigen::Matrix3d F = sole.rotation * sole0_.transpose();  // rotation of the foot since q = 0
    const Eigen::Vector3d pA = sole.translation - F * ankleToSole_;
    const Eigen::Vector3d pH = pelvis.act(hip_);
    const Eigen::Vector3d r = F.transpose() * (pH - pA);
    const double C = r.norm();
    const double c4 = (C * C - a_ * a_ - b_ * b_) / (2 * a_ * b_);
    if (c4 > 1.0 + 1e-12)
        throw InfeasibleError("leg IK: '" + soleName_ + "' is " + mm(C - (a_ + b_)) +
                              " beyond the leg's reach (hip-ankle " + mm(C) + ", thigh + shank " + mm(a_ + b_) + ")");
    if (c4 < -1.0 - 1e-12)
        throw InfeasibleError("leg IK: '" + soleName_ + "' is too close to the hip (hip-ankle " + mm(C) + ")");
    const double th4 = std::acos(std::clamp(c4, -1.0, 1.0));
    double th6 = std::atan2(r.y(), r.z());
    if (th6 > M_PI / 2)
        th6 -= M_PI;
    else if (th6 < -M_PI / 2)
        th6 += M_PI;
    const double w = r.y() * std::sin(th6) + r.z() * std::cos(th6);
    const double beta = std::atan2(a_ * std::sin(th4), b_ + a_ * std::cos(th4));
    const double th5 = std::atan2(-r.x(), w) - beta;
    const Eigen::Matrix3d R = pelvis.rotation.transpose() * F * rotX(-th6) * rotY(-(th4 + th5));
    const double th1 = std::atan2(-R(0, 1), R(1, 1));
    const double th2 = std::atan2(R(2, 1), -R(0, 1) * std::sin(th1) + R(1, 1) * std::cos(th1));
    const double th3 = std::atan2(-R(2, 0), R(2, 2));
    // Ideal (straight-segment) angles to the model's joints: the thigh and shank lean by gamma_t, gamma_s at q = 0.
    Vector6d q;
    q << th1, th2, th3 - gammaT_, th4 - gammaS_ + gammaT_, th5 + gammaS_, th6;
    for (int k = 0; k < 6; ++k)
        q[k] *= sign_[static_cast<size_t>(k)];
    return q;
}

LegIkResult LegIk::newton(const Transform& pelvis, const Transform& sole, Eigen::VectorXd& q, robots::Data& data,
                          const LegIkOptions& opt, bool analyticSeed) const
{
    const robots::Model& model = *model_;
    LegIkResult res;
    res.analyticSeed = analyticSeed;
    Eigen::Matrix<double, 6, 6> J;  // fixed size: nothing allocates per solve
    Vector6d e, q0;
    for (int k = 0; k < 6; ++k)
        q0[k] = q[qIndex_[static_cast<size_t>(k)]];
    auto restore = [&]() {
        for (int k = 0; k < 6; ++k)
            q[qIndex_[static_cast<size_t>(k)]] = q0[k];
    };
    auto error = [&]() {
        const Transform& T = robots::forwardKinematics(model, data, chain_, q, pelvis);
        e.head<3>() = sole.translation - T.translation;
        e.tail<3>() = logRotation(sole.rotation * T.rotation.transpose());
        res.positionError = e.head<3>().norm();
        res.rotationError = e.tail<3>().norm();
    };
    error();
    for (; res.iterations < opt.maxIterations; ++res.iterations)
    {
        if (res.positionError <= opt.tolerance && res.rotationError <= opt.tolerance)
            break;
        robots::computeJacobian(model, data, sole_, subset_, J);
        // Levenberg-Marquardt step with lambda^2 = |e|^2 (Yamashita & Fukushima 2001: quadratic convergence near
        // the solution, even where J is singular, e.g. a straight knee), dq = J^T (J J^T + lambda^2 I)^-1 e.
        const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
        Vector6d dq = J.transpose() * (JJt + e.squaredNorm() * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
        const double big = dq.cwiseAbs().maxCoeff();
        if (big > opt.maxStep)
            dq *= opt.maxStep / big;
        for (int k = 0; k < 6; ++k)
            q[qIndex_[static_cast<size_t>(k)]] += dq[k];
        error();
    }
    if (!(res.positionError <= opt.acceptance && res.rotationError <= opt.acceptance))
    {
        const double pe = res.positionError, re = res.rotationError;
        restore();
        throw InfeasibleError("leg IK: '" + soleName_ + "' not reached (residual " + mm(pe) + ", " +
                              std::to_string(re) + " rad after " + std::to_string(opt.maxIterations) +
                              " Newton steps): out of reach or singular");
    }
    for (int k = 0; k < 6; ++k)
    {
        const int i = qIndex_[static_cast<size_t>(k)];
        // Angles are 2 pi periodic: bring each into the joint's range when a turn does it.
        if (q[i] > model.upperLimits[i] + opt.limitSlack && q[i] - 2 * M_PI >= model.lowerLimits[i] - opt.limitSlack)
            q[i] -= 2 * M_PI;
        if (q[i] < model.lowerLimits[i] - opt.limitSlack && q[i] + 2 * M_PI <= model.upperLimits[i] + opt.limitSlack)
            q[i] += 2 * M_PI;
        if (q[i] < model.lowerLimits[i] - opt.limitSlack || q[i] > model.upperLimits[i] + opt.limitSlack)
        {
            std::ostringstream s;
            s << "leg IK: '" << soleName_ << "' needs " << model.qName(i) << " = " << q[i] << " rad, outside its limits ["
              << model.lowerLimits[i] << ", " << model.upperLimits[i] << "]";
            restore();
            throw InfeasibleError(s.str());
        }
        q[i] = std::clamp(q[i], model.lowerLimits[i], model.upperLimits[i]);
    }
    robots::forwardKinematics(model, data, chain_, q, pelvis);
    return res;
}

LegIkResult LegIk::solve(const Transform& pelvis, const Transform& sole, Eigen::VectorXd& q, robots::Data& data,
                         const LegIkOptions& options) const
{
    if (!closedForm_)
        return newton(pelvis, sole, q, data, options, false);
    const Vector6d seed = closedForm(pelvis, sole);
    Vector6d q0;
    for (int k = 0; k < 6; ++k)
    {
        q0[k] = q[qIndex_[static_cast<size_t>(k)]];
        q[qIndex_[static_cast<size_t>(k)]] = seed[k];
    }
    try
    {
        return newton(pelvis, sole, q, data, options, true);
    }
    catch (const InfeasibleError&)
    {
        for (int k = 0; k < 6; ++k)
            q[qIndex_[static_cast<size_t>(k)]] = q0[k];
        throw;
    }
}

LegIkResult LegIk::solveNumeric(const Transform& pelvis, const Transform& sole, Eigen::VectorXd& q,
                                robots::Data& data, const LegIkOptions& options) const
{
    return newton(pelvis, sole, q, data, options, false);
}

WholeBodyIk::WholeBodyIk(const robots::Model& model, const std::string& leftSole, const std::string& rightSole)
    : legs_{{LegIk(model, leftSole), LegIk(model, rightSole)}}
{
}

void WholeBodyIk::solve(const Transform& pelvis, const Transform& leftSole, const Transform& rightSole,
                        Eigen::VectorXd& q, robots::Data& data, const LegIkOptions& options) const
{
    legs_[0].solve(pelvis, leftSole, q, data, options);
    legs_[1].solve(pelvis, rightSole, q, data, options);
}

}  // namespace throwkit::robots
