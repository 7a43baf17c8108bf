// throwkit::robots -- inverse dynamics of the fixed-base tree (recursive Newton-Euler).
#pragma once

#include <throwkit/robots/model.hpp>

#include <vector>

namespace throwkit::robots
{

/// A point mass carried by a link (e.g. the ball in the hand until release).
struct PointMass
{
    int link = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< in the link frame [m]
    double mass = 0.0;                                ///< [kg]
};

/// Joint torques tau (dim nq) of the fixed-base model for configuration q, velocity v and acceleration a (dim nq),
/// with gravity `gravity` (world frame, default -9.81 z) and optional carried point masses.
/// Recursive Newton-Euler (Luh, Walker and Paul 1980; Featherstone, Rigid Body Dynamics Algorithms 2008, sect.
/// 5.3) in world coordinates: forward pass for link velocities and accelerations (the base accelerating
/// upward by -gravity stands for gravity), backward pass for the wrench each joint transmits; tau_k is the
/// transmitted moment (revolute) or force (prismatic) along the joint axis; a mimic joint adds multiplier times
/// its torque to the joint it follows. Requires forwardKinematics(model, data, q, base) first; the base pose's
/// rotation matters for the direction of gravity. Does not allocate.
/// \param[out] tau joint torques [N m or N], dim nq
/// \param[out] baseWrench optional: force (first 3) and moment about the root origin (last 3) that the base
///             support must supply [N, N m], world frame
void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Ref<Eigen::VectorXd> tau,
          const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81),
          const std::vector<PointMass>& carried = {}, Eigen::Matrix<double, 6, 1>* baseWrench = nullptr);

/// Motion of a free-floating root link, world frame, classical (not spatial) quantities: the velocity and
/// acceleration of the root frame's origin and the root's angular velocity and acceleration.
/// Featherstone's spatial acceleration (RBDA 2008 sect. 2.11) of the root, (dw, a_sp) with a_sp = a - w x v,
/// converts by fromSpatial().
struct BaseMotion
{
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();      ///< v of the root origin [m/s]
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();     ///< w [rad/s]
    Eigen::Vector3d linearAcceleration = Eigen::Vector3d::Zero();  ///< dv/dt of the root origin [m/s^2]
    Eigen::Vector3d angularAcceleration = Eigen::Vector3d::Zero(); ///< dw/dt [rad/s^2]

    /// From a twist (v, w) of the root origin and the spatial acceleration (dw, a_sp) expressed at the root
    /// origin in world axes: classical a = a_sp + w x v (Featherstone 2008, eq. 2.37).
    static BaseMotion fromSpatial(const Eigen::Vector3d& v, const Eigen::Vector3d& w, const Eigen::Vector3d& aSpatial,
                                  const Eigen::Vector3d& dw)
    {
        return BaseMotion{v, w, aSpatial + w.cross(v), dw};
    }
};

/// Floating-base inverse dynamics: the same recursive Newton-Euler passes as rnea() (Featherstone 2008 sect.
/// 5.3; the floating base as in sect. 9.3: the root is a free 6-DOF body whose motion is given, so its
/// velocity and acceleration seed the forward pass), returning
/// - tau: the joint torques when the whole external wrench acts on the root (the "root-held" torques; torques
///   of joints outside every root-to-contact path are the physical ones whatever the contacts are; for the
///   others subtract J_c^T w_c, see balance.hpp), and
/// - contactWrench: the total external wrench the environment must supply so that the given motion happens
///   under gravity, i.e. the rate of change of the momentum minus the weight (Newton-Euler for the whole
///   system: f = dP/dt - M g, n_O = dL_O/dt - c x M g), including the carried point masses. Its force is
///   the first 3 entries [N], its moment about the world origin the last 3 [N m], world frame.
/// The velocity of the root origin does not enter (classical accelerations carry it). Requires
/// forwardKinematics(model, data, q, base) first with base = the root's world pose. Does not allocate.
/// \param[in] base root motion (world frame). \param[in] v, a joint velocities and accelerations (dim nq).
/// \param[out] tau joint torques [N m or N], dim nq. \param[out] contactWrench optional, see above.
void rneaFloating(const Model& model, Data& data, const BaseMotion& base, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::Ref<Eigen::VectorXd> tau,
                  const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81),
                  const std::vector<PointMass>& carried = {}, Eigen::Matrix<double, 6, 1>* contactWrench = nullptr);

}  // namespace throwkit::robots
