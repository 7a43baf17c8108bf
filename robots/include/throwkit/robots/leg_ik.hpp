// throwkit::robots -- inverse kinematics of 6-DOF legs (closed form + Newton polish) and whole-body configurations
// from a stance: the soles where the stance puts them, the pelvis (root) where its reference puts it.
#pragma once

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Core>

#include <array>
#include <string>

namespace throwkit::robots
{

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct LegIkOptions
{
    double tolerance = 1e-12;   ///< position [m] and orientation [rad] residual to stop Newton at
    double acceptance = 1e-9;   ///< residual above which the solve fails [m or rad]
    int maxIterations = 50;
    double maxStep = 0.3;       ///< largest joint change per Newton step [rad] (keeps far seeds stable)
    double limitSlack = 1e-9;   ///< joint values this far outside the URDF limits are clamped, further fails
};

/// What a leg solve did.
struct LegIkResult
{
    int iterations = 0;          ///< Newton iterations after the seed
    double positionError = 0.0;  ///< [m]
    double rotationError = 0.0;  ///< [rad]
    bool analyticSeed = false;   ///< the closed form gave the seed
};

/// A leg: the chain of six revolute joints from the root link to a sole frame.
///
/// Closed form (Kajita et al., Introduction to Humanoid Robotics, Springer 2014, sect. 2.5, "analytical solution
/// of inverse kinematics" for a hip yaw-roll-pitch / knee pitch / ankle pitch-roll leg), written in
/// product-of-exponentials form on the model's own axes at q = 0 (Murray, Li and Sastry 1994, ch. 3): with the
/// hip point H (roll and pitch axes meet), the ankle point A (ankle pitch and roll axes meet), thigh
/// t = K - H and shank s = A - K in the sagittal plane (lengths a, b, inclinations gamma_t, gamma_s from -z),
/// r = F^T (p_H - p_A) in the foot frame gives the knee from cos = (|r|^2 - a^2 - b^2) / (2ab), the ankle roll
/// atan2(r_y, r_z), the ankle pitch from the triangle, and the hip yaw/roll/pitch from
/// R = R_pelvis^T F Rx(-ankle roll) Ry(-(knee + ankle pitch)) = Rz Rx Ry. Exact when the hip yaw axis passes
/// through H and the thigh and shank have no sideways offset; otherwise (the Hubo: ankle roll axis 0.1 mm below
/// the pitch axis and 0.7 mm inward, knee 1.7 mm back) it is the seed of Newton's method on the exact forward
/// kinematics (6 x 6 geometric Jacobian of the sole frame, Levenberg-Marquardt damped), which converges in a
/// few iterations. Chains whose axes at q = 0 are not z, x, y, y, y, x (up to sign) in the root frame use Newton
/// alone from the given seed.
class LegIk
{
public:
    LegIk() = default;
    /// \param[in] soleLink the sole frame (a link below the six joints, e.g. "left_sole").
    /// \throws InputError when the link is missing or its path from the root does not have exactly six moving
    ///         joints, all revolute and not mimic.
    LegIk(const robots::Model& model, const std::string& soleLink);

    bool hasClosedForm() const { return closedForm_; }
    int soleLink() const { return sole_; }
    /// Configuration indices of the six joints, hip to ankle.
    const std::array<int, 6>& qIndices() const { return qIndex_; }
    double thigh() const { return a_; }  ///< [m]
    double shank() const { return b_; }  ///< [m]
    /// Hip point H (where the hip roll and pitch axes meet) in the root frame [m] (closed-form chains only).
    const Eigen::Vector3d& hipPoint() const { return hip_; }

    /// The closed form alone (no limits, no Newton): the six joint values, hip to ankle.
    /// \param[in] pelvis world pose of the root. \param[in] sole world pose of the sole frame.
    /// \throws InfeasibleError when the sole is out of the leg's reach (hip-ankle distance not in [|a-b|, a+b]);
    ///         InputError when the chain has no closed form.
    Vector6d closedForm(const robots::Transform& pelvis, const robots::Transform& sole) const;

    /// Solve the leg so the sole frame lands on `sole` with the root at `pelvis`: closed-form seed (when the
    /// chain has one; else the leg values already in q) and Newton. Writes the six leg entries of q and leaves
    /// the others. data.linkPose of the leg chain holds the result's FK afterwards.
    /// \throws InfeasibleError naming the sole and the reason (beyond reach, no convergence, or a joint outside its
    ///         limits, naming the joint) -- q keeps its input values then.
    LegIkResult solve(const robots::Transform& pelvis, const robots::Transform& sole, Eigen::VectorXd& q,
                      robots::Data& data, const LegIkOptions& options = {}) const;

    /// Newton alone from the leg values in q (any 6-DOF chain). Same contract as solve().
    LegIkResult solveNumeric(const robots::Transform& pelvis, const robots::Transform& sole, Eigen::VectorXd& q,
                             robots::Data& data, const LegIkOptions& options = {}) const;

private:
    LegIkResult newton(const robots::Transform& pelvis, const robots::Transform& sole, Eigen::VectorXd& q,
                       robots::Data& data, const LegIkOptions& options, bool analyticSeed) const;

    const robots::Model* model_ = nullptr;
    std::string soleName_;
    int sole_ = -1;
    robots::Chain chain_;
    robots::JointSubset subset_;
    std::array<int, 6> qIndex_{};
    std::array<double, 6> sign_{};  ///< joint axis = sign * (z, x, y, y, y, x)
    bool closedForm_ = false;
    Eigen::Vector3d hip_ = Eigen::Vector3d::Zero();        ///< H in the root frame
    Eigen::Vector3d ankleToSole_ = Eigen::Vector3d::Zero();  ///< S0 - A0 in the root frame at q = 0
    Eigen::Matrix3d sole0_ = Eigen::Matrix3d::Identity();  ///< sole rotation in the root frame at q = 0
    double a_ = 0, b_ = 0, gammaT_ = 0, gammaS_ = 0;
};

/// Whole-body configurations of a biped from a stance.
class WholeBodyIk
{
public:
    WholeBodyIk() = default;
    /// \throws InputError as LegIk for either sole.
    WholeBodyIk(const robots::Model& model, const std::string& leftSole = "left_sole",
                const std::string& rightSole = "right_sole");
    const LegIk& leg(int side) const { return legs_[static_cast<size_t>(side)]; }

    /// Full configuration for the root at `pelvis` and the soles at `leftSole` / `rightSole` (world poses; the
    /// feet in contact and, during a step, the swing foot's reference): the upper-body entries of q are kept, both
    /// legs are solved (LegIk::solve).
    /// \throws InfeasibleError when a leg cannot reach (q unchanged then for that leg).
    void solve(const robots::Transform& pelvis, const robots::Transform& leftSole, const robots::Transform& rightSole,
               Eigen::VectorXd& q, robots::Data& data, const LegIkOptions& options = {}) const;

private:
    std::array<LegIk, 2> legs_;
};

}  // namespace throwkit::robots
