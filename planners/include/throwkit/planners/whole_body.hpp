// throwkit::planners -- whole-body throws: the arm-and-waist throw of planThrow() carried by a moving pelvis
// (torso lean by hip pitch, optionally the walking module's forward step), the legs solved by the stance, and every
// check recomputed on the floating base (multibody ZMP, leg torques under the documented contact split).
#pragma once

#include <throwkit/planners/stance.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/balance.hpp>
#include <throwkit/srm/builder.hpp>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace throwkit::planners
{

/// How the pelvis moves during a whole-body throw.
struct WholeBodyOptions
{
    /// Torso lean: the pelvis pitches forward about the line through the hip points (the legs follow by hip pitch)
    /// by a quintic (rest-to-rest, minimum jerk) from -leanBack to +leanForward over leanDuration, centred on the
    /// release, so the pitch rate peaks at release at 1.875 (leanForward + leanBack) / leanDuration.
    /// Default 0: at 45 degrees the Hubo's release points lie ~0.4 m ahead of and only ~0.2 m above the hips, so a
    /// pitch rate moves the ball mostly across the throw direction (measured; see planners/README.md).
    double leanForward = 0.0;    ///< [rad]
    double leanBack = 0.0;       ///< [rad] wind-up, reached during the setup phase
    double leanDuration = 0.35;  ///< [s]
    double windUpDuration = 0.8; ///< [s] upright -> wind-up before the lean (shortened to the setup phase)
    /// Leg drive: the pelvis crouches by `rise` during the wind-up and rises back over the lean (same quintic), so
    /// the legs add an upward velocity of 1.875 rise / leanDuration at the release.
    double rise = 0.08;          ///< [m]
    double returnDuration = 1.0; ///< [s] back to upright after the throw (appended when the plan ends earlier)
    /// Fraction of the horizontal CoM shift the pelvis translation cancels (0: pure rotation about the hips; 1: the
    /// CoM stays over its standing position, the hip strategy).
    double comHold = 0.6;
    bool step = false;           ///< forward step from the walking module (StepOptions), release at its landing
    StepOptions stepOptions;
    /// Release time relative to the step's landing [s]; NaN (default): the instant of the step whose pelvis velocity
    /// has the largest component along the requested release direction (the best moment of the step).
    double stepReleaseOffset = std::numeric_limits<double>::quiet_NaN();
    /// With the offset NaN: search the release instant within the step instead. The first arm plan is composed with
    /// the step released at each candidate instant (the largest pelvis velocity along the release, and the landing
    /// -0.15 .. +0.10 s in 0.05 s steps); the instant whose whole-body checks leave the largest balance margin (min
    /// of ZMP and CoM margins; instants exceeding a velocity, torque or collision check rank below) is kept and the
    /// arm's share replanned for it. false: the largest pelvis velocity along the release, no search.
    bool stepReleaseSearch = true;
    /// whole_body_stance plans (planStanceThrow): largest torso-lean acceleration along the release line
    /// [rad/s^2]. The torso is most of the Hubo's mass, so its angular acceleration moves the ZMP.
    double stanceLeanAcceleration = 10.0;
    int replans = 2;             ///< further attempts with seeds seed+1, seed+2, ... when a plan fails
    bool requireChecks = true;   ///< false: return the plan even when a check fails (diagnostics, figures)
    int velocityIterations = 4;  ///< fixed-point iterations of the arm's share of the release velocity
    double speedTolerance = 0.01;  ///< relative release speed error accepted [-]
    double directionTolerance = 0.5 * 3.14159265358979323846 / 180;  ///< release direction error accepted [rad]
};

/// A whole-body throw: the plan (q with the legs, one root pose per sample in plan.bases, checks on the floating
/// base) and how the release velocity splits between the pelvis motion and the arm.
struct WholeBodyPlan
{
    ThrowPlan plan;
    std::vector<robots::Contacts> contacts;  ///< feet on the ground per sample
    Eigen::Vector3d armRequest = Eigen::Vector3d::Zero();      ///< velocity asked of the arm, root frame at release
    Eigen::Vector3d baseContribution = Eigen::Vector3d::Zero(); ///< world release velocity minus the arm's share
    int velocityIterations = 0;
    double maxLegTorqueRatio = 0.0;  ///< peak |tau| / effort over the leg joints
    double stepReleaseOffset = 0.0;  ///< step throws: release time minus the step's landing [s]
    /// Step release search: (offset from the landing [s], score = min balance margin [m], -1e3 when a velocity,
    /// torque or collision check failed) per candidate instant.
    std::vector<std::pair<double, double>> releaseSearch;
    std::string maxLegTorqueJoint;
};

/// Plan a whole-body throw (speed mode: req.speed, elevation, azimuth). The arm part is planThrow() with the release
/// velocity the arm must add to the pelvis motion's contribution at the ball, iterated until the release velocity
/// recomputed from the exported samples (with the base poses) matches the request. A failed attempt is replanned
/// with the next seeds (options.replans); plan.seed says which seed succeeded.
/// Target mode (request.hasTarget): detail::planWithReplansAndTarget.
/// \throws InputError for a bad request;
///         InfeasibleError naming the binding limit when the arm plan or a whole-body check fails.
WholeBodyPlan planWholeBodyThrow(const robots::Model& model, const collision::CollisionModel& cm,
                                 const srm::SparseReachableMap& map, const ThrowRequest& request,
                                 const WholeBodyOptions& options);

/// The columns of a whole_body_stance map (srm::kStanceGroup) resolved on the model.
struct StanceMapLayout
{
    std::vector<int> arm;   ///< configuration indices of the sampled joints (the first columns)
    std::vector<int> legs;  ///< configuration indices of the leg columns (left hip..ankle, then right)
    int pitchColumn = -1, zColumn = -1;  ///< columns of base_pitch [rad] and base_z [m]
    double pitchLower = 0.0, pitchUpper = 0.0;  ///< the lean range the map was sampled in [rad]
    srm::StanceFrame frame;  ///< standing pelvis, soles, hip pivot
};

/// 	hrows InputError naming the map when it is not a stance map of this model (group, ee when given, robot hash,
///         frame "world", column names and leg order).
StanceMapLayout stanceMapLayout(const robots::Model& model, const srm::SparseReachableMap& map,
                                const std::string& ee = "");

/// Stored pose `pose` of a stance map: its arm and leg joints written into q (other entries kept) and the root's
/// world pose.
void stancePose(const srm::SparseReachableMap& map, const StanceMapLayout& layout, std::uint32_t pose,
                Eigen::VectorXd& q, robots::Transform& base);

/// A whole-body throw from a whole_body_stance map: the release pose drawn from the map (eq. 4, release-anchored:
/// the pose's speed capacity with the lean must reach the speed), the release line within d of the map's world
/// points (eq. 6), tracked by weighted damped least squares over the arm group's joints and the torso lean (pelvis
/// pitch about the hip line = both hip pitch joints, within the map's lean range and the hip pitch speed limit),
/// the pelvis height held at the drawn pose's, the legs solved at every sample (feet on their standing poses),
/// the whole body checked for collision per sample; lines whose velocity, torque or balance exceed the limits are
/// redrawn. Setup and return: OMPL for the arm with the lean and crouch blended in (minimum jerk). Every check
/// from the exported samples (computeWholeBodyChecks). Target mode as the arm planner: each drawn release point
/// gets its own exact velocity from the release solver. Replans as planWholeBodyThrow. Of the
/// options only stanceLeanAcceleration, replans and requireChecks apply.
WholeBodyPlan planStanceThrow(const robots::Model& model, const collision::CollisionModel& cm,
                              const srm::SparseReachableMap& map, const ThrowRequest& request,
                              const WholeBodyOptions& options);

namespace detail
{
/// once(request) with seeds seed, seed+1, ... (options.replans more) until one succeeds; plan.seed says which.
/// \throws InfeasibleError with the first attempt's reason when all fail.
WholeBodyPlan planWithReplans(const ThrowRequest& request, const WholeBodyOptions& options,
                              const std::function<WholeBodyPlan(const ThrowRequest&)>& once);
/// Replans with seeds seed+1, ... (options.replans) and target mode: the release solver gives the speed,
/// elevation (request.minimumSpeedElevation: the least-speed one) and azimuth from the current release point to
/// the target, the planner plans that release velocity, and the release point it found replaces the guess until
/// it moves less than 1 cm (at most 4 plans). 	hrows InfeasibleError with the speed the target needs and why.
WholeBodyPlan planWithReplansAndTarget(const robots::Model& model, const ThrowRequest& request,
                                       const WholeBodyOptions& options,
                                       const std::function<WholeBodyPlan(const ThrowRequest&)>& once);
}  // namespace detail

/// Every check of plan.json on a floating-base trajectory: self-collision and ground (FK with the base poses),
/// position limits, velocity ratios over all joints (legs included), torque ratios over all joints with an effort
/// limit (ContactDynamics: floating-base RNEA, the double-support split, the ball carried until carryUntil), the
/// multibody ZMP and CoM margins to the support polygon of the feet in contact.
/// \param[out] legTorqueRatio, legTorqueJoint optional: the peak over the leg joints alone.
/// \param[out] samples optional: what was found at every sample (velocities, torques, CoM, ZMP, margins, polygon).
PlanChecks computeWholeBodyChecks(const robots::Model& model, const collision::CollisionModel& cm,
                                  const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                                  const std::vector<robots::Transform>& bases,
                                  const std::vector<robots::Contacts>& contacts, int eeLink, double ballMass,
                                  int carryUntil, double* legTorqueRatio = nullptr,
                                  std::string* legTorqueJoint = nullptr,
                                  std::vector<SampleDynamics>* samples = nullptr);

/// The first failing check of plan.json, in words naming the limit ("velocity of RSP (1.20 x its limit)",
/// "balance (ZMP 12 mm outside the support polygon)", ...); empty when all pass.
std::string describeFailedCheck(const PlanChecks& checks);

}  // namespace throwkit::planners
