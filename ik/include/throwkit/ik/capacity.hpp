// throwkit::ik -- how fast a point can move in a given direction within the joints' speed limits.
#pragma once

#include <Eigen/Core>

#include <vector>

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

/// speedCapacity() and its gradient with respect to the joint positions, in closed form: by the envelope
/// theorem on the LP, dc = lambda*^T dJ qdot* (lambda* the dual optimum with u . lambda* = 1, qdot* the primal
/// one), and the derivative of a serial chain's Jacobian columns by its joints follows from the columns
/// themselves. Exact wherever the dual optimum is unique (almost everywhere); one LP instead of n + 1 for a
/// forward-difference gradient.
/// \param[in] J 6 x n geometric Jacobian of the point (linear rows first, world frame) of a serial chain of
///              revolute or prismatic joints without mimic joints; columns of joints off the chain are zero
/// \param[in] rootFirst the column indices ordered from the root towards the point (any order among columns
///              off the chain)
/// \param[out] qdot a primal optimum (dim n); \param[out] gradient dc/dq (dim n) [m/s per rad or m]
double speedCapacityGradient(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& J,
                             const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                             const std::vector<int>& rootFirst, Eigen::Ref<Eigen::VectorXd> qdot,
                             Eigen::Ref<Eigen::VectorXd> gradient);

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
    /// Use speedCapacityGradient()'s closed form (one LP per step); false = forward differences (n + 1 LPs),
    /// which subsets with mimic joints always use.
    bool closedFormGradient = true;
    double gradientStep = 1e-5;  ///< forward-difference step [rad]
    int corrections = 3;      ///< damped least-squares corrections of the point after each step
};

/// Self-motion towards a faster posture: gradient ascent of speedCapacity() along u in the null space of the
/// point's Jacobian, the point held in place by damped least-squares corrections after each step (the
/// redundancy-resolution scheme of Liegeois 1977, "Automatic supervisory control of the configuration and
/// behavior of multibody mechanisms", with the capacity as the objective). Joint limits are respected. The
/// gradient is speedCapacityGradient()'s closed form. Buffers are sized once: ascend() does not allocate.
class CapacityAscent
{
public:
    /// \param[in] subset the joints that move; \param[in] link the link the point is the origin of
    CapacityAscent(const robots::Model& model, const robots::JointSubset& subset, int link);
    /// \param[in,out] q full configuration (dim model.nq); only `subset` joints move
    /// \return the capacity reached [m/s] (data holds FK of q on return)
    double ascend(robots::Data& data, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                  const CapacityAscentOptions& options = {});

private:
    double evaluate(robots::Data& data, const Eigen::Vector3d& u, const Eigen::VectorXd& q, bool withGradient);
    const robots::Model& model_;
    robots::JointSubset subset_;
    int link_;
    robots::Chain chain_;
    std::vector<int> rootFirst_;
    bool analytic_ = true;
    Eigen::VectorXd vmax_, grad_, step_, qdot_, bestQ_;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J3_;
};

/// CapacityAscent::ascend() with buffers of its own (allocates; for one-off calls).
double ascendSpeedCapacity(const robots::Model& model, robots::Data& data, const robots::JointSubset& subset,
                           int link, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                           const CapacityAscentOptions& options = {});

}  // namespace throwkit::ik
