#include <throwkit/ik/capacity.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/Cholesky>

#include <algorithm>

#include <cmath>
#include <limits>

namespace throwkit::ik
{
namespace
{

// Dual value at lambda, scaled so that u . lambda = 1; +inf when lambda is orthogonal to u.
template <class A>
double dualValue(const A& a, int n, const Eigen::Vector3d& u, const Eigen::Vector3d& lambda)
{
    const double ul = u.dot(lambda);
    if (std::fabs(ul) < 1e-12 * lambda.norm())
        return std::numeric_limits<double>::infinity();
    double s = 0;
    for (int k = 0; k < n; ++k)
        s += std::fabs(a(k).dot(lambda));
    return s / std::fabs(ul);
}

}  // namespace

namespace
{

// The capacity, a primal optimum qdot (when qdot.size() == n) and the dual optimum lambda (u . lambda = 1; zero
// when the point cannot move along u or every pair of columns is parallel).
double solveCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                     Eigen::Ref<Eigen::VectorXd> qdot, Eigen::Vector3d& lambdaOut)
{
    lambdaOut.setZero();
    const int n = static_cast<int>(J.cols());
    auto a = [&](int k) -> Eigen::Vector3d { return vmax[k] * J.col(k); };
    double best = std::numeric_limits<double>::infinity();
    int bi = -1, bj = -1;
    Eigen::Vector3d bestLambda = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
        {
            const Eigen::Vector3d l = a(i).cross(a(j));
            if (l.squaredNorm() < 1e-24)
                continue;
            const double v = dualValue(a, n, u, l);
            if (v < best)
            {
                best = v;
                bi = i;
                bj = j;
                bestLambda = l / u.dot(l);
            }
        }
    if (bi < 0)
    {
        // Every pair parallel (rank <= 1): the point moves along one line at most.
        Eigen::Vector3d dir = Eigen::Vector3d::Zero();
        for (int k = 0; k < n; ++k)
            if (a(k).squaredNorm() > dir.squaredNorm())
                dir = a(k);
        best = dir.squaredNorm() > 0 ? dualValue(a, n, u, dir) : 0.0;
        if (std::isinf(best) || (dir.normalized().cross(u)).norm() > 1e-9)
            best = 0.0;
        if (qdot.size() == n)
        {
            qdot.setZero();
            if (best > 0)
                for (int k = 0; k < n; ++k)
                    qdot[k] = vmax[k] * (a(k).dot(u) >= 0 ? 1.0 : -1.0);
        }
        return best;
    }
    if (!std::isfinite(best))
        best = 0.0;
    if (best > 0)
        lambdaOut = bestLambda;
    if (qdot.size() == n)
    {
        // Primal solution by complementary slackness: every joint off the two kinks runs at its limit with the
        // sign of a_k . lambda; the two kink joints take what remains of c u (a 3 x 2 least-squares solve, exact
        // at the optimum).
        Eigen::Vector3d rest = best * u;
        for (int k = 0; k < n; ++k)
        {
            if (k == bi || k == bj)
                continue;
            const double s = a(k).dot(bestLambda);
            qdot[k] = std::fabs(s) < 1e-12 ? 0.0 : (s > 0 ? vmax[k] : -vmax[k]);
            rest -= J.col(k) * qdot[k];
        }
        Eigen::Matrix<double, 3, 2> B;
        B.col(0) = J.col(bi);
        B.col(1) = J.col(bj);
        const Eigen::Matrix2d BtB = B.transpose() * B;  // invertible: a_i x a_j != 0
        const Eigen::Vector2d x = BtB.inverse() * (B.transpose() * rest);
        qdot[bi] = x[0];
        qdot[bj] = x[1];
    }
    return best;
}

}  // namespace

double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                     Eigen::Ref<Eigen::VectorXd> qdot)
{
    Eigen::Vector3d lambda;
    return solveCapacity(J, vmax, u, qdot, lambda);
}

double speedCapacityGradient(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                             const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                             const std::vector<int>& rootFirst, Eigen::Ref<Eigen::VectorXd> qdot,
                             Eigen::Ref<Eigen::VectorXd> gradient)
{
    Eigen::Vector3d lambda;
    const double c = solveCapacity(J.topRows<3>(), vmax, u, qdot, lambda);
    gradient.setZero();
    if (!(c > 0) || lambda.isZero(0.0))
        return c;
    // Envelope theorem on the LP: dc = lambda^T (dJ) qdot* at the optimum. For a serial chain the derivative of
    // the linear column of joint k by joint i is w_i x v_k when i is k or nearer the root, and w_k x v_i when i
    // is nearer the tip (w = angular column, v = linear column; a prismatic joint has w = 0). So
    //   dc/dq_i = lambda . (w_i x sum_{k at or after i} qdot_k v_k + (sum_{k before i} qdot_k w_k) x v_i).
    Eigen::Vector3d after = Eigen::Vector3d::Zero(), before = Eigen::Vector3d::Zero();
    for (int k : rootFirst)
        after += qdot[k] * J.block<3, 1>(0, k);
    for (int i : rootFirst)
    {
        const Eigen::Vector3d w = J.block<3, 1>(3, i), v = J.block<3, 1>(0, i);
        gradient[i] = lambda.dot(w.cross(after) + before.cross(v));
        after -= qdot[i] * v;
        before += qdot[i] * w;
    }
    return c;
}

double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u)
{
    Eigen::VectorXd none;
    return speedCapacity(J, vmax, u, none);
}

}  // namespace throwkit::ik

namespace throwkit::ik
{

CapacityAscent::CapacityAscent(const robots::Model& model, const robots::JointSubset& subset, int link)
    : model_(model), subset_(subset), link_(link), chain_(model, link)
{
    const int n = subset.size();
    const auto& idx = subset.qIndices();
    vmax_.resize(n);
    grad_.resize(n);
    step_.resize(n);
    qdot_.resize(n);
    J_.resize(6, n);
    for (int c = 0; c < n; ++c)
        vmax_[c] = model.velocityLimits[idx[static_cast<size_t>(c)]];
    // Columns root first: the joint arrays are in topological order, so along one chain a lower joint index is
    // nearer the root. A mimic joint driven by a subset entry adds a second axis to one column, which the
    // closed-form gradient does not cover: use forward differences then.
    for (int c = 0; c < n; ++c)
        rootFirst_.push_back(c);
    std::sort(rootFirst_.begin(), rootFirst_.end(), [&](int x, int y) {
        return model.qJoint[static_cast<size_t>(idx[static_cast<size_t>(x)])] <
               model.qJoint[static_cast<size_t>(idx[static_cast<size_t>(y)])];
    });
    for (const auto& j : model.joints)
        if (j.mimic && j.qIndex >= 0 && subset.column(j.qIndex) >= 0)
            analytic_ = false;
}

double CapacityAscent::evaluate(robots::Data& data, const Eigen::Vector3d& u, const Eigen::VectorXd& q,
                                bool withGradient)
{
    robots::forwardKinematics(model_, data, chain_, q);
    robots::computeJacobian(model_, data, link_, subset_, J_);
    if (withGradient)
        return speedCapacityGradient(J_, vmax_, u, rootFirst_, qdot_, grad_);
    return speedCapacity(J_.topRows<3>(), vmax_, u);
}

double CapacityAscent::ascend(robots::Data& data, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                              const CapacityAscentOptions& options)
{
    const int n = subset_.size();
    const auto& idx = subset_.qIndices();
    const size_t link = static_cast<size_t>(link_);
    robots::forwardKinematics(model_, data, chain_, q);
    const Eigen::Vector3d x0 = data.linkPose[link].translation;
    const bool closedForm = analytic_ && options.closedFormGradient;
    double c0 = evaluate(data, u, q, closedForm);  // capacity at q (and its gradient); J_ holds its Jacobian
    double best = c0;
    if (bestQ_.size() != q.size())
        bestQ_.resize(q.size());
    bestQ_ = q;
    for (int it = 0; it < options.iterations; ++it)
    {
        J3_ = J_.topRows<3>();
        if (!closedForm)
        {
            for (int c = 0; c < n; ++c)
            {
                const int k = idx[static_cast<size_t>(c)];
                const double h = q[k] + options.gradientStep > model_.upperLimits[k] ? -options.gradientStep
                                                                                       : options.gradientStep;
                q[k] += h;
                grad_[c] = (evaluate(data, u, q, false) - c0) / h;
                q[k] -= h;
            }
        }
        // Null-space projection N = I - J^+ J of the gradient.
        const Eigen::Matrix3d JJt = J3_ * J3_.transpose() + 1e-10 * Eigen::Matrix3d::Identity();
        step_ = grad_ - J3_.transpose() * JJt.ldlt().solve(J3_ * grad_);
        const double m = step_.cwiseAbs().maxCoeff();
        if (!(m > 1e-12))
            break;
        step_ *= options.step / m;
        for (int c = 0; c < n; ++c)
        {
            const int k = idx[static_cast<size_t>(c)];
            q[k] = std::clamp(q[k] + step_[c], model_.lowerLimits[k], model_.upperLimits[k]);
        }
        for (int r = 0; r < options.corrections; ++r)
        {
            robots::forwardKinematics(model_, data, chain_, q);
            robots::computeJacobian(model_, data, link_, subset_, J_);
            const Eigen::Vector3d e = x0 - data.linkPose[link].translation;
            J3_ = J_.topRows<3>();
            const Eigen::Matrix3d A = J3_ * J3_.transpose() + 1e-8 * Eigen::Matrix3d::Identity();
            step_ = J3_.transpose() * A.ldlt().solve(e);
            for (int c = 0; c < n; ++c)
            {
                const int k = idx[static_cast<size_t>(c)];
                q[k] = std::clamp(q[k] + step_[c], model_.lowerLimits[k], model_.upperLimits[k]);
            }
        }
        c0 = evaluate(data, u, q, closedForm);  // also FK of q, for the drift
        const double drift = (data.linkPose[link].translation - x0).norm();
        if (drift >= 1e-6)
            break;  // the correction could not hold the point (a limit or a singularity): keep the best so far
        if (c0 > best)
        {
            best = c0;
            bestQ_ = q;
        }
    }
    q = bestQ_;
    robots::forwardKinematics(model_, data, chain_, q);
    return best;
}

double ascendSpeedCapacity(const robots::Model& model, robots::Data& data, const robots::JointSubset& subset,
                           int link, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                           const CapacityAscentOptions& options)
{
    CapacityAscent ascent(model, subset, link);
    return ascent.ascend(data, u, q, options);
}

}  // namespace throwkit::ik
