// throwkit::ik -- how fast a point can move in a given direction within the joints' speed limits.
#pragma once

#include <Eigen/Core>

namespace throwkit::ik
{

/// The exact directional speed capacity of a point with linear Jacobian J (3 x n) under box joint-speed limits:
///
///     c(u) = max s  subject to  J qdot = s u,  |qdot_k| <= vmax_k,
///
/// a small linear program (the velocity polytope's extent along u; Chiacchio, Bouffard-Vercelli and Pierrot,
/// IJRR 1997, "Force polytope and force ellipsoid for redundant manipulators"). It is solved through its dual,
/// c(u) = min over lambda with u.lambda = 1 of sum_k |a_k . lambda| (a_k = vmax_k J_k): a convex piecewise-linear
/// function on a plane whose minimum lies where two of its kinks a_i . lambda = 0, a_j . lambda = 0 cross, i.e.
/// at lambda parallel to a_i x a_j. Enumerating the n(n-1)/2 pairs gives the optimum exactly, without an LP
/// solver and without allocation.
///
/// \param[in] J     3 x n linear Jacobian of the point (world frame) [m/rad or m/m]
/// \param[in] vmax  n joint speed limits (> 0) [rad/s or m/s]
/// \param[in] u     unit direction (world frame)
/// \param[out] qdot when non-null, a joint velocity (dim n) reaching the capacity: J qdot = c u, |qdot| <= vmax
/// \return c(u) [m/s]; 0 when no joint moves the point along u
double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                     Eigen::Ref<Eigen::VectorXd> qdot);

/// speedCapacity() without the optimal joint velocity.
double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u);

}  // namespace throwkit::ik

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

namespace throwkit::ik
{

/// Options of ascendSpeedCapacity().
struct CapacityAscentOptions
{
    int iterations = 60;      ///< gradient steps
    double step = 0.02;       ///< largest joint change per step [rad]
    double gradientStep = 1e-5;  ///< forward-difference step [rad]
    int corrections = 3;      ///< damped least-squares corrections of the point after each step
};

/// Self-motion towards a faster posture: gradient ascent of speedCapacity() along u in the null space of the
/// point's Jacobian, the point held in place by damped least-squares corrections after each step (the
/// redundancy-resolution scheme of Liegeois 1977, "Automatic supervisory control of the configuration and
/// behavior of multibody mechanisms", with the capacity as the objective). Joint limits are respected.
/// \param[in,out] q full configuration (dim model.nq); only `subset` joints move
/// \return the capacity reached [m/s] (data holds FK of q on return)
double ascendSpeedCapacity(const robots::Model& model, robots::Data& data, const robots::JointSubset& subset,
                           int link, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                           const CapacityAscentOptions& options = {});

}  // namespace throwkit::ik
