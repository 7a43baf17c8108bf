// throwkit::ik -- following an end-effector point along a path with Jacobian-transpose IK.
#pragma once

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace throwkit::ik
{

enum class Method
{
    /// dq = k J^T e (Lofaro et al. IROS 2012 eq. 5, after Vande Weghe et al. Humanoids 2007, JT-RRT; convergence
    /// without obstacles: Wolovich and Elliott, CDC 1984). With gain <= 0 the step uses Buss's optimal gain
    /// k = <e, J J^T e> / |J J^T e|^2 (Buss 2004, "Introduction to inverse kinematics with Jacobian transpose,
    /// pseudoinverse and damped least squares methods", eq. 7), which makes the step a line-search minimum.
    JacobianTranspose,
    /// dq = J^T (J J^T + lambda^2 I)^-1 e (Buss 2004 eq. 10; Wampler 1986, Nakamura and Hanafusa 1986).
    DampedLeastSquares,
};

struct TrackerOptions
{
    Method method = Method::JacobianTranspose;
    double gain = 0.0;              ///< JT gain k [1/(m^2)]; <= 0 = Buss's adaptive optimal gain
    double damping = 0.02;          ///< DLS lambda [m]
    int maxIterations = 300;        ///< per target point
    double tolerance = 1e-5;        ///< position error to stop at [m]
    double maxStep = 0.2;           ///< largest joint change per iteration [rad or m]
    /// Weight of a soft orientation term [m/rad]: the error also includes w * (rotation error of the frame from
    /// its orientation at the first target), 0 = position only.
    double orientationWeight = 0.0;
    bool enforceLimits = true;      ///< clamp every iterate into the joint limits
    /// Per-joint weights w_k (dim = group size; empty = all 1): the step becomes W J^T e (JT) or
    /// W J^T (J W J^T + lambda^2 I)^-1 e (DLS), the minimum of sum dq_k^2 / w_k. With w_k = vmax_k^2 the
    /// tracker spreads the motion over the joints in proportion to their velocity limits (weighted
    /// pseudo-inverse; Whitney 1969), which is what a fast throw needs.
    Eigen::VectorXd jointWeights;
};

/// Result of solving for one target.
struct TrackResult
{
    double error = 0.0;   ///< final position error [m]
    int iterations = 0;
    bool converged = false;
};

/// Moves the joints of a group so that a point fixed to a link follows target positions. All buffers are sized
/// in the constructor: solve() does not allocate.
class PositionTracker
{
public:
    /// \param[in] group configuration indices the tracker may move (e.g. the SRDF right_arm_waist group)
    /// \param[in] link  the link the tracked point is fixed to (e.g. `ball`)
    /// \param[in] pointInLink the tracked point in that link's frame [m]
    PositionTracker(const robots::Model& model, const std::vector<int>& group, int link,
                    const Eigen::Vector3d& pointInLink = Eigen::Vector3d::Zero(), const TrackerOptions& options = {});

    /// Iterate from q (full configuration, dim nq; updated in place) towards `target` (world) [m].
    /// `data` holds FK of q on return.
    TrackResult solve(robots::Data& data, Eigen::VectorXd& q, const Eigen::Vector3d& target);

    /// Like solve(), with every group joint also kept inside [lower_k, upper_k] (dim = group size, group order;
    /// intersected with the joint limits). Each iteration solves the weighted least-squares step with the
    /// saturation-in-the-null-space rule (Flacco, De Luca and Khatib, ICRA 2012, "Motion control of redundant
    /// robots under joint constraints: saturation in the null space"): the joint that would leave its bounds
    /// the most is held at its bound and the step is solved again with the others, until none leaves its
    /// bounds. With bounds q_prev +- vmax dt this tracks a path while every joint stays within its speed limit.
    TrackResult solveBounded(robots::Data& data, Eigen::VectorXd& q, const Eigen::Vector3d& target,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

    /// Set the reference orientation of the soft orientation term (world rotation of the link).
    void setReferenceOrientation(const Eigen::Matrix3d& R) { referenceRotation_ = R; hasReference_ = true; }
    const TrackerOptions& options() const { return options_; }
    const robots::JointSubset& subset() const { return subset_; }

private:
    const robots::Model& model_;
    robots::JointSubset subset_;
    robots::Chain chain_;
    int link_;
    Eigen::Vector3d point_;
    TrackerOptions options_;
    Eigen::MatrixXd J_;       // 6 x n
    Eigen::MatrixXd Jw_;      // rows used: 3 (position) or 6 (with orientation)
    Eigen::VectorXd e_, dq_, JJte_;
    Eigen::MatrixXd JJt_, WJt_;
    Eigen::VectorXd lo_, hi_, step_, rhs_;
    std::vector<char> saturated_;
    Eigen::LLT<Eigen::MatrixXd> llt_;
    Eigen::Matrix3d referenceRotation_ = Eigen::Matrix3d::Identity();
    bool hasReference_ = false;
};

}  // namespace throwkit::ik
