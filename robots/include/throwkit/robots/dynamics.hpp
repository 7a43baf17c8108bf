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

}  // namespace throwkit::robots
