// throwkit::robots -- balance of a floating-base model on flat ground: multibody ZMP, CoM projection, the
// support polygon of the feet in contact, the double-support contact-force split and the leg torques under it.
#pragma once

#include <throwkit/robots/dynamics.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace throwkit::robots
{

using Wrench = Eigen::Matrix<double, 6, 1>;  ///< force [N] (first 3), moment [N m] (last 3), world frame

/// Zero-moment point on the horizontal plane z = groundHeight from the total contact wrench (force f, moment n_O
/// about the world origin): the point p of the plane where the horizontal moment n_O - p x f vanishes,
/// p_x = (h f_x - n_y) / f_z, p_y = (n_x + h f_y) / f_z (Sardain & Bessonnet, "Forces acting on a biped robot.
/// Center of pressure -- zero moment point", IEEE T-SMC-A 34(5), 2004: the ZMP from the resultant of the
/// inertial and gravity wrenches; Kajita et al., Introduction to Humanoid Robotics, 2014, ch. 3, for h = 0).
/// \return NaN coordinates when f_z <= 0 (no unilateral contact can supply the wrench: the robot is in flight).
Eigen::Vector2d zeroMomentPoint(const Wrench& contactWrench, double groundHeight = 0.0);

/// Centre of mass of the model plus carried point masses, world frame [m] (run forwardKinematics first).
Eigen::Vector3d centerOfMass(const Model& model, Data& data, const std::vector<PointMass>& carried);

/// Convex hull of points in the plane, counter-clockwise (Andrew's monotone chain, Andrew 1979), in place.
void convexHull(std::vector<Eigen::Vector2d>& points);

/// Signed distance of p to a convex polygon (counter-clockwise): > 0 inside (distance to the nearest edge),
/// < 0 outside; -inf for fewer than 3 vertices.
double signedDistance(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// Which feet are on the ground.
struct Contacts
{
    bool left = true;
    bool right = true;
    bool any() const { return left || right; }
    bool both() const { return left && right; }
};

/// The two feet of a biped: sole frames (fixed children of the foot links) and the corners of the foot
/// collision boxes that lie on the sole plane (the bottom faces of the boxes whose bottom is within 2 mm of the
/// sole frame's x-y plane), kept in the sole frame. Index 0 = left, 1 = right.
class Feet
{
public:
    Feet() = default;
    /// \throws InputError naming the link when a sole frame is missing or has no box on its sole plane.
    explicit Feet(const Model& model, const std::string& leftSole = "left_sole",
                  const std::string& rightSole = "right_sole");
    int soleLink(int side) const { return sole_[static_cast<size_t>(side)]; }
    int footLink(int side) const { return foot_[static_cast<size_t>(side)]; }
    /// Sole-plane corners of foot `side` in its sole frame [m].
    const std::vector<Eigen::Vector3d>& corners(int side) const { return corners_[static_cast<size_t>(side)]; }
    /// Support polygon (world x-y, counter-clockwise) of the feet in contact, from data.linkPose (run FK first).
    /// \param[out] polygon reused buffer (no allocation once it has grown).
    void supportPolygon(const Data& data, const Contacts& contacts, std::vector<Eigen::Vector2d>& polygon) const;
    /// Polygon of one foot alone.
    void solePolygon(const Data& data, int side, std::vector<Eigen::Vector2d>& polygon) const;

private:
    std::array<int, 2> sole_{{-1, -1}}, foot_{{-1, -1}};
    std::array<std::vector<Eigen::Vector3d>, 2> corners_;
};

/// The ground reaction of each foot under the documented double-support split.
struct FootWrenches
{
    std::array<Wrench, 2> wrench{{Wrench::Zero(), Wrench::Zero()}};  ///< about each sole-frame origin, world
    std::array<Eigen::Vector2d, 2> cop{{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}};  ///< centre of pressure
    double leftShare = 0.5;  ///< fraction of the total force on the left foot
};

/// Split the total contact wrench between the feet (docs/design.md asks for a documented rule; the rule is
/// robots/README.md "Contact-force split"):
/// - single support: the foot in contact takes everything, its centre of pressure is the ZMP;
/// - double support: with a_L, a_R the sole centres projected on the ground and p the ZMP, the left share is
///   alpha = clamp(((p - a_R).(a_L - a_R)) / |a_L - a_R|^2, 0, 1), the ZMP's position along the line joining
///   the soles (the "ZMP distributor" ratio of Kajita et al., "Biped walking stabilization based on linear
///   inverted pendulum tracking", IROS 2010, in its simplest, linear form); each foot carries its
///   share of the force f and of the vertical moment about the ZMP, and its centre of pressure is its sole centre
///   shifted by the ZMP's offset from that line, c_i = a_i + (p - p'), p' = alpha a_L + (1 - alpha) a_R.
/// Then alpha c_L + (1 - alpha) c_R = p and the two foot wrenches add up exactly to the total wrench.
/// \param[in] contactWrench total wrench (about the world origin). \param[in] leftSole, rightSole world positions
/// of the sole frames. \param[in] groundHeight z of the ground plane. \throws InputError when no foot is in
/// contact or f_z <= 0.
FootWrenches splitContactWrench(const Wrench& contactWrench, const Eigen::Vector3d& leftSole,
                                const Eigen::Vector3d& rightSole, const Contacts& contacts, double groundHeight = 0.0);

/// Everything the balance and torque checks need at one sample of a floating-base motion.
struct BalanceState
{
    Wrench contactWrench = Wrench::Zero();  ///< about the world origin
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< with the carried masses
    FootWrenches feet;
    double zmpMargin = 0.0;  ///< signed distance of the ZMP to the support polygon edge [m], > 0 inside
    double comMargin = 0.0;  ///< same for the CoM ground projection
    std::vector<Eigen::Vector2d> polygon;  ///< support polygon of the feet in contact
};

/// Whole-body inverse dynamics with foot contacts: floating-base RNEA (rneaFloating), the ZMP on the ground,
/// the split above, and the joint torques tau = tau_RNEA - sum_i J_i^T w_i (J_i the 6 x nq geometric Jacobian
/// of sole i's origin with the root held, w_i its wrench about that origin: the joint rows of the floating-base
/// equation M qdd + h = S^T tau + sum_i J_i^T w_i; Featherstone 2008 sect. 9.3). Buffers are sized once.
class ContactDynamics
{
public:
    ContactDynamics(const Model& model, Feet feet);
    const Feet& feet() const { return feet_; }
    /// \param[in,out] data run forwardKinematics(model, data, q, base) first. \param[in] base root motion.
    /// \param[in] v, a joint velocities, accelerations (dim nq). \param[in] contacts feet on the ground (their
    /// soles on the plane z = groundHeight). \param[out] tau all joint torques (dim nq). \param[out] state
    /// \throws InputError when no foot is in contact.
    void compute(Data& data, const BaseMotion& base, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a, const Contacts& contacts, Eigen::Ref<Eigen::VectorXd> tau,
                 BalanceState& state, const std::vector<PointMass>& carried = {}, double groundHeight = 0.0,
                 const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));

private:
    const Model* model_ = nullptr;
    Feet feet_;
    JointSubset all_;
    Eigen::MatrixXd J_;
};

}  // namespace throwkit::robots
