#include <throwkit/planners/stance.hpp>

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/walking/errors.hpp>
#include <throwkit/walking/lipm_walk.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace throwkit::planners
{
namespace
{
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R)
{
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

robots::Transform solePose(const walking::FootState& f)
{
    robots::Transform T;
    T.translation = Eigen::Vector3d(f.x, f.y, f.z);
    T.rotation = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
}
}  // namespace

StandingStance standingStance(const robots::Model& model, const Eigen::VectorXd& q)
{
    const robots::Feet feet(model);
    robots::Data d(model);
    robots::forwardKinematics(model, d, q);
    const robots::Transform& L0 = d.linkPose[static_cast<size_t>(feet.soleLink(0))];
    const robots::Transform& R0 = d.linkPose[static_cast<size_t>(feet.soleLink(1))];
    StandingStance s;
    s.pelvis.translation = -0.5 * (L0.translation + R0.translation);
    robots::forwardKinematics(model, d, q, s.pelvis);
    s.leftSole = d.linkPose[static_cast<size_t>(feet.soleLink(0))];
    s.rightSole = d.linkPose[static_cast<size_t>(feet.soleLink(1))];
    s.com = robots::centerOfMass(model, d);
    s.footSeparation = (s.leftSole.translation - s.rightSole.translation).norm();
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const Eigen::Vector3d& c : feet.corners(0))
    {
        minX = std::min(minX, c.x());
        maxX = std::max(maxX, c.x());
        minY = std::min(minY, c.y());
        maxY = std::max(maxY, c.y());
    }
    s.soleLength = maxX - minX;
    s.soleWidth = maxY - minY;
    return s;
}

SteppingStance planSteppingStance(const robots::Model& model, const robots::WholeBodyIk& ik, const Eigen::VectorXd& q,
                                  const StepOptions& o)
{
    if (!(o.length >= 0.0 && o.length <= 0.5))
        throw InputError("--step-length: " + std::to_string(o.length) + " m, must be in [0, 0.5]");
    if (!(o.rateHz > 0.0))
        throw InputError("step rate: must be > 0 Hz");
    SteppingStance out;
    out.standing = standingStance(model, q);
    const StandingStance& st = out.standing;
    out.comHeight = st.com.z();

    walking::LipmWalkOptions w;
    w.comHeight = st.com.z();
    w.singleSupport = o.singleSupport;
    w.doubleSupport = o.doubleSupport;
    w.startDuration = o.startDuration;
    w.stopDuration = o.stopDuration;
    w.settleDuration = o.settleDuration;
    w.stepHeight = o.stepHeight;
    w.foot = walking::FootGeometry{st.soleLength, st.soleWidth};
    // The walking module's reach test puts the hip at z_c (Kajita's robot); here the pelvis height follows from
    // the CoM instead and the leg IK checks reach on the real legs, so that test is off.
    w.leg.length = 0.0;
    try
    {
        out.pattern = walking::generateThrowingStep(w, st.footSeparation, o.length, o.side);
    }
    catch (const walking::WalkingInputError& e)
    {
        throw InputError(std::string("stepping stance: ") + e.what());
    }
    const walking::WalkingReference ref = out.pattern.sample(o.rateHz);
    for (const auto& ph : ref.phases)
        if (ph.phase != walking::ContactPhase::Double)
        {
            out.singleSupportBegin = ph.begin;
            out.singleSupportEnd = ph.end;
        }

    robots::Data d(model);
    Eigen::VectorXd qi = q;
    // Pelvis minus CoM in the standing pose: the first guess, refined per sample by the fixed point
    // pelvis <- pelvis + (c_ref - c(q(pelvis))) (the CoM moves with the pelvis at a rate near 1: the legs
    // carry ~1/3 of the mass but the feet are fixed, so the map contracts).
    Eigen::Vector3d offset = st.pelvis.translation - st.com;
    out.samples.reserve(ref.samples.size());
    out.q.reserve(ref.samples.size());
    for (const walking::WalkingSample& ws : ref.samples)
    {
        StanceSample s;
        s.t = ws.t;
        s.contacts.left = ws.left.inContact;
        s.contacts.right = ws.right.inContact;
        // The walking module's feet are the sole centres with the stance at (0, +-w/2); keep the model's own
        // standing sole positions and add the walking module's displacement.
        const walking::Footstep& l0 = out.pattern.footholds().stanceLeft;
        const walking::Footstep& r0 = out.pattern.footholds().stanceRight;
        s.leftSole = solePose(ws.left);
        s.leftSole.translation += st.leftSole.translation - Eigen::Vector3d(l0.x, l0.y, 0);
        s.rightSole = solePose(ws.right);
        s.rightSole.translation += st.rightSole.translation - Eigen::Vector3d(r0.x, r0.y, 0);
        s.comReference = Eigen::Vector3d(ws.com.x(), ws.com.y(), out.comHeight);
        s.comAcceleration = ws.comAcceleration;
        s.zmpReference = ws.zmp;
        s.pelvis = st.pelvis;
        s.pelvis.translation = s.comReference + offset;
        for (int it = 0; it < o.comIterations; ++it)
        {
            ik.solve(s.pelvis, s.leftSole, s.rightSole, qi, d);
            robots::forwardKinematics(model, d, qi, s.pelvis);
            const Eigen::Vector3d err = s.comReference - robots::centerOfMass(model, d);
            s.pelvis.translation += err;
            if (err.norm() < 1e-12)
                break;
        }
        ik.solve(s.pelvis, s.leftSole, s.rightSole, qi, d);
        offset = s.pelvis.translation - s.comReference;
        out.samples.push_back(s);
        out.q.push_back(qi);
    }
    return out;
}

std::vector<robots::BaseMotion> baseMotionFromSamples(const std::vector<double>& t,
                                                      const std::vector<robots::Transform>& T)
{
    const size_t n = T.size();
    std::vector<robots::BaseMotion> out(n);
    if (n < 2)
        return out;
    for (size_t i = 0; i < n; ++i)
    {
        const size_t a = i == 0 ? 0 : i - 1, b = std::min(n - 1, i + 1);
        const double dt = t[b] - t[a];
        out[i].linearVelocity = (T[b].translation - T[a].translation) / dt;
        out[i].angularVelocity = logRotation(T[b].rotation * T[a].rotation.transpose()) / dt;
        if (i > 0 && i + 1 < n)
        {
            const double hf = t[i + 1] - t[i], hb = t[i] - t[i - 1];
            const Eigen::Vector3d vf = (T[i + 1].translation - T[i].translation) / hf;
            const Eigen::Vector3d vb = (T[i].translation - T[i - 1].translation) / hb;
            const Eigen::Vector3d wf = logRotation(T[i + 1].rotation * T[i].rotation.transpose()) / hf;
            const Eigen::Vector3d wb = logRotation(T[i].rotation * T[i - 1].rotation.transpose()) / hb;
            out[i].linearAcceleration = 2.0 * (vf - vb) / (hf + hb);
            out[i].angularAcceleration = 2.0 * (wf - wb) / (hf + hb);
        }
    }
    return out;
}

}  // namespace throwkit::planners
