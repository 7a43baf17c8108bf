// throwkit::planners -- planning a whole throw: release solver, SRM start, Jacobian-transpose tracking of the
// release line, OMPL setup and return, one limit-respecting time line, and checks computed from the samples.
#pragma once

#include <throwkit/collision/checker.hpp>
#include <throwkit/ik/capacity.hpp>
#include <throwkit/ik/tracker.hpp>
#include <throwkit/planners/ballistics.hpp>
#include <throwkit/planners/profile.hpp>
#include <throwkit/planners/setup.hpp>
#include <throwkit/robots/balance.hpp>
#include <throwkit/robots/model.hpp>
#include <throwkit/srm/map.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace throwkit::planners
{

/// Home plate for the first pitch: half of the 60.5 ft pitching distance ahead (9.22 m), at the height of the
/// middle of a strike zone (about 0.8 m).
constexpr double kPlateDistance = 0.5 * 60.5 * 0.3048;
constexpr double kPlateHalfWidth = 0.5 * 17 * 0.0254;  ///< home plate is 17 in wide (MLB rule 2.02)

/// Which point of the release line is drawn from the map (eq. 4 of Lofaro et al. 2012).
enum class LineAnchor
{
    /// The release point: the drawn pose must be able to move the ball at the release speed (its exact speed
    /// capacity, ik::speedCapacity), and the line is tracked from it backwards to L_d(0) and forwards to the
    /// end. The default: the hold, where the speed peaks, starts from a pose known to be fast enough.
    Release,
    /// L_d(0), as published: the line starts at the drawn pose and is tracked forwards only.
    Start,
};

struct ThrowRequest
{
    /// Either a release velocity (speed, elevation, azimuth) or a target point (world frame).
    double speed = std::numeric_limits<double>::quiet_NaN();  ///< [m/s]
    double elevation = 45.0 * 3.14159265358979323846 / 180;   ///< [rad] above horizontal
    double azimuth = 0.0;                                     ///< [rad] about +z from +x
    bool hasTarget = false;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();         ///< [m], world
    bool minimumSpeedElevation = false;  ///< target mode: pick the elevation needing the least speed

    std::string group = "right_arm_waist";
    std::string ee = "ball";
    ReleaseProfileOptions profile;  ///< hold, ball acceleration and jerk along the line, control period
    ik::TrackerOptions ik;
    std::uint64_t seed = 1;
    int maxDraws = 3000;            ///< map draws before giving up (eq. 4 retries)
    LineAnchor anchor = LineAnchor::Release;
    /// Release anchor: draws whose speed capacity (x velocityMargin) is below capacityFactor x the release speed
    /// are skipped before tracking.
    double capacityFactor = 1.0;
    /// Release anchor: stored poses below capacityPrefilter x the speed are skipped before the posture ascent.
    double capacityPrefilter = 0.6;
    /// Release anchor: the self-motion that raises the drawn pose's speed capacity before tracking.
    ik::CapacityAscentOptions anchorAscent;
    double mapDistance = std::numeric_limits<double>::quiet_NaN();  ///< eq. 6 bound d; NaN = the map's resolution
    /// Keep every joint within velocityMargin x its URDF speed limit while tracking (bounded steps with
    /// saturation in the null space); false = the paper's unbounded Jacobian-transpose steps.
    bool velocityBounded = true;
    double velocityMargin = 0.95;
    double holdTolerance = 1e-3;    ///< tracking error allowed during the hold [m]
    double lineTolerance = 5e-3;    ///< tracking error allowed on the ramps [m]
    /// Setup and return phases: joint limits for the time parameterization.
    double setupVelocityScale = 0.5;      ///< fraction of each joint's URDF velocity limit
    double setupAcceleration = 6.0;       ///< [rad/s^2] per joint
    double setupJerk = 60.0;              ///< [rad/s^3] per joint
    ConnectOptions connect;
    double rateHz = 200.0;          ///< export rate (Hubo-Ach runs at 200 Hz)
    BallModel ball;                 ///< flight after release (drag on by default)
    bool carryBall = true;          ///< the ball's mass loads the hand in the torque check until release
    /// Reject lines whose fixed-stance ZMP leaves the support polygon. planWholeBodyThrow() turns it off for the
    /// arm's share: there balance is checked on the whole floating-base motion instead.
    bool balanceCheck = true;
    double wristBoost = 0.0;        ///< [m/s] spring-loaded wrist adds this along the release direction
};

/// Every check of plan.json, computed from the exported samples.
struct PlanChecks
{
    bool selfCollisionFree = false;
    bool withinPositionLimits = false;
    double maxVelocityRatio = 0.0;   ///< peak |qdot| / URDF velocity limit, all actuated joints
    std::string maxVelocityJoint;
    double maxTorqueRatio = 0.0;     ///< peak |tau| / URDF effort limit over torqueJoints
    std::string maxTorqueJoint;
    /// Joints whose torque is checked: every joint with an effort limit (floating-base inverse dynamics; a biped's
    /// legs under the double-support split of robots/README.md).
    std::vector<std::string> torqueJoints;
    double zmpMinMargin = 0.0;       ///< signed distance of the ZMP to the support polygon edge [m], > 0 inside
    double comMinMargin = 0.0;       ///< same for the CoM ground projection [m]
    int collidingSamples = 0;
    bool allPassed() const
    {
        return selfCollisionFree && withinPositionLimits && maxVelocityRatio <= 1.0 && maxTorqueRatio <= 1.0 &&
               zmpMinMargin >= 0.0 && comMinMargin >= 0.0;
    }
};

/// The release as recomputed from the exported samples (finite differences of FK of the ball frame).
struct ReleaseState
{
    double time = 0.0;                                   ///< [s] in the exported trajectory
    int sample = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< world [m/s], joints only (no wrist boost)
    double speed = 0.0, elevation = 0.0, azimuth = 0.0;  ///< [m/s], [rad], [rad]
};

struct ThrowPlan
{
    // The trajectory: one row per sample at rateHz, every actuated joint (dim nq), world pose of the root.
    std::vector<double> times;
    std::vector<Eigen::VectorXd> q;
    robots::Transform base;          ///< world pose of the root link (fixed stance: constant)
    std::vector<robots::Transform> bases;  ///< per-sample root pose (whole-body plans); empty: `base` throughout
    const robots::Transform& baseAt(size_t i) const { return bases.empty() ? base : bases[i]; }
    std::vector<robots::Contacts> contacts;  ///< per-sample feet on the ground (whole-body plans); empty: both
    std::vector<std::string> groupJoints;
    // Phases [first sample, last sample].
    int throwStart = 0, throwEnd = 0, holdStart = 0, holdEnd = 0;
    // Requested and realized release.
    Eigen::Vector3d requestedVelocity = Eigen::Vector3d::Zero();
    ReleaseState release;
    Eigen::Vector3d boostedVelocity = Eigen::Vector3d::Zero();  ///< with the wrist boost
    Flight flight;
    bool crossesPlate = false;
    double plateDistance = kPlateDistance;
    PlanChecks checks;
    // How the plan was found.
    int draws = 0;                   ///< L_d(0) draws used
    std::uint32_t startPose = 0;     ///< map pose of L_d(0)
    double lineLength = 0.0;         ///< [m]
    double maxHoldTrackingError = 0.0, maxTrackingError = 0.0;  ///< [m]
    int setupWaypoints = 0, returnWaypoints = 0;
    bool setupDirect = false, returnDirect = false;
    std::map<std::string, double> timingMs;
    std::vector<double> ballSpeed;   ///< |v| of the ball frame per sample (finite differences) [m/s]
    std::uint64_t seed = 0;
};

/// Plan a throw (Lofaro et al. IROS 2012 with the changes of docs/design.md: jerk-limited release line, OMPL
/// setup, torque and balance checks). `map` must be built for `request.group` and `request.ee`.
/// \throws InputError for a bad request (unknown group, NaN values, map for another group);
///         InfeasibleError with the reason and the best found when no throw meets the request.
ThrowPlan planThrow(const robots::Model& model, const collision::CollisionModel& cm, const srm::SparseReachableMap& map,
                    const ThrowRequest& request);

/// World pose of the root link in the standing stance: the origin on the ground midway between the soles of
/// the SRDF home pose (identity when the model has no left_sole/right_sole frames).
robots::Transform standingBase(const robots::Model& model);

/// What computeChecks() found at one sample (exported as samples.csv for the figures).
struct SampleDynamics
{
    Eigen::VectorXd velocity, torque;                  ///< per actuated joint [rad/s], [N m] (legs: contact split)
    Eigen::Vector3d com = Eigen::Vector3d::Zero();     ///< world [m]
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();     ///< world ground plane [m]
    double zmpMargin = 0.0, comMargin = 0.0;           ///< signed distance to the support polygon [m]
    std::vector<Eigen::Vector2d> support;              ///< support polygon, counter-clockwise [m]
};

/// Compute the checks of a sampled trajectory independently of how it was planned: computeWholeBodyChecks() with
/// the constant base and, for a biped (left_sole, right_sole), both feet down.
/// \param carryUntil ball (point mass at `ee`) carried until this sample (-1: never).
/// \param samples    when given, receives what was found at every sample.
PlanChecks computeChecks(const robots::Model& model, const collision::CollisionModel& cm,
                         const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                         const robots::Transform& base, int eeLink, double ballMass, int carryUntil,
                         std::vector<SampleDynamics>* samples = nullptr);

/// The release of a sampled plan at `releaseSample`, from FK of the exported samples (each with plan.baseAt(i)):
/// fills plan.release,
/// boostedVelocity (+ wristBoost along the release direction), ballSpeed, flight (down to the target's
/// height, or the ground without a target), plateDistance and crossesPlate. Shared by every planner.
void evaluateRelease(const robots::Model& model, ThrowPlan& plan, int eeLink, int releaseSample,
                     const BallModel& ball, double wristBoost, const Eigen::Vector3d* target = nullptr);

/// Ball-frame velocity at sample i by central differences of FK of the samples (world frame).
Eigen::Vector3d ballVelocity(const robots::Model& model, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& q, const robots::Transform& base, int eeLink, int i);

/// The same with each sample's own root pose (whole-body plans: the base motion adds to the ball's velocity).
Eigen::Vector3d ballVelocity(const robots::Model& model, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& q, const std::vector<robots::Transform>& bases,
                             int eeLink, int i);

}  // namespace throwkit::planners
