#include <throwkit/robots/dynamics.hpp>

namespace throwkit::robots
{

namespace
{

/// Both passes with the root moving as given (zero for the fixed base). Leaves in data.force[0] / moment[0]
/// the wrench (about the root origin) that the root needs from outside.
void newtonEuler(const Model& model, Data& data, const BaseMotion& base, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Ref<Eigen::VectorXd> tau,
                 const Eigen::Vector3d& gravity, const std::vector<PointMass>& carried)
{
    const size_t n = model.links.size();
    // Forward pass. Gravity enters as an upward acceleration of everything (Featherstone 2008 sect. 5.3).
    data.omega[0] = base.angularVelocity;
    data.alpha[0] = base.angularAcceleration;
    data.accel[0] = base.linearAcceleration - gravity;
    for (size_t i = 1; i < n; ++i)
    {
        const Joint& j = model.joints[i];
        const size_t p = static_cast<size_t>(j.parentLink);
        const Transform& T = data.linkPose[i];
        const Eigen::Vector3d r = T.translation - data.linkPose[p].translation;
        const Eigen::Vector3d& wp = data.omega[p];
        const Eigen::Vector3d& ap = data.alpha[p];
        data.accel[i] = data.accel[p] + ap.cross(r) + wp.cross(wp.cross(r));
        data.omega[i] = wp;
        data.alpha[i] = ap;
        if (j.qIndex >= 0)
        {
            const double m = j.mimic ? j.multiplier : 1.0;
            const double qd = m * v[j.qIndex], qdd = m * a[j.qIndex];
            const Eigen::Vector3d z = T.rotation * j.axis;
            if (j.type == JointType::Prismatic)
                data.accel[i] += 2.0 * wp.cross(z * qd) + z * qdd;
            else
            {
                data.omega[i] += z * qd;
                data.alpha[i] += z * qdd + wp.cross(z * qd);
            }
        }
    }
    // Inertial wrench of each link (about its origin), then the backward accumulation.
    for (size_t i = 0; i < n; ++i)
    {
        const Link& l = model.links[i];
        const Transform& T = data.linkPose[i];
        const Eigen::Vector3d& w = data.omega[i];
        const Eigen::Vector3d c = T.rotation * l.com;
        const Eigen::Vector3d ac = data.accel[i] + data.alpha[i].cross(c) + w.cross(w.cross(c));
        const Eigen::Matrix3d I = T.rotation * l.inertia * T.rotation.transpose();
        data.force[i] = l.mass * ac;
        data.moment[i] = I * data.alpha[i] + w.cross(I * w) + c.cross(data.force[i]);
    }
    for (const PointMass& pm : carried)
    {
        const size_t i = static_cast<size_t>(pm.link);
        const Transform& T = data.linkPose[i];
        const Eigen::Vector3d& w = data.omega[i];
        const Eigen::Vector3d c = T.rotation * pm.point;
        const Eigen::Vector3d f = pm.mass * (data.accel[i] + data.alpha[i].cross(c) + w.cross(w.cross(c)));
        data.force[i] += f;
        data.moment[i] += c.cross(f);
    }
    tau.setZero();
    for (size_t i = n - 1; i > 0; --i)
    {
        const Joint& j = model.joints[i];
        const size_t p = static_cast<size_t>(j.parentLink);
        if (j.qIndex >= 0)
        {
            const double m = j.mimic ? j.multiplier : 1.0;
            const Eigen::Vector3d z = data.linkPose[i].rotation * j.axis;
            tau[j.qIndex] += m * (j.type == JointType::Prismatic ? z.dot(data.force[i]) : z.dot(data.moment[i]));
        }
        const Eigen::Vector3d r = data.linkPose[i].translation - data.linkPose[p].translation;
        data.force[p] += data.force[i];
        data.moment[p] += data.moment[i] + r.cross(data.force[i]);
    }
}

}  // namespace

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Ref<Eigen::VectorXd> tau, const Eigen::Vector3d& gravity,
          const std::vector<PointMass>& carried, Eigen::Matrix<double, 6, 1>* baseWrench)
{
    newtonEuler(model, data, BaseMotion{}, v, a, tau, gravity, carried);
    if (baseWrench)
    {
        baseWrench->head<3>() = data.force[0];
        baseWrench->tail<3>() = data.moment[0];
    }
}

void rneaFloating(const Model& model, Data& data, const BaseMotion& base, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Ref<Eigen::VectorXd> tau,
                  const Eigen::Vector3d& gravity, const std::vector<PointMass>& carried,
                  Eigen::Matrix<double, 6, 1>* contactWrench)
{
    newtonEuler(model, data, base, v, a, tau, gravity, carried);
    if (contactWrench)
    {
        // Moment transported from the root origin to the world origin: n_O = n_root + p_root x f.
        contactWrench->head<3>() = data.force[0];
        contactWrench->tail<3>() = data.moment[0] + data.linkPose[0].translation.cross(data.force[0]);
    }
}

}  // namespace throwkit::robots
