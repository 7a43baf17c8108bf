// throwkit::planners -- the setup and return phases: a collision-free joint-space path with OMPL, and its
// jerk-limited time parameterization.
#pragma once

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/profile.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace throwkit::planners
{

struct ConnectOptions
{
    double timeLimit = 2.0;       ///< OMPL planning time limit [s]
    double resolution = 0.01;     ///< collision-check step along a motion, max-norm in joint space [rad]
    std::uint64_t seed = 1;       ///< seeds the state sampler (the plan is the same for the same seed)
};

/// Result of connect(): waypoints in the group's joint space, and what it took.
struct ConnectResult
{
    std::vector<Eigen::VectorXd> waypoints;  ///< group joint values, first = from, last = to
    bool direct = false;                     ///< the straight line was valid, no planner was needed
    int plannerStates = 0;                   ///< RRTConnect tree size (0 when direct)
    double planningMs = 0.0;
};

/// A collision-free path between two configurations of a group, the other joints held at `fullQ`.
/// The straight line is tried first; otherwise OMPL's RRTConnect (Kuffner and LaValle, ICRA 2000) with a
/// seeded sampler and linear nearest neighbours (both deterministic), then a deterministic greedy shortcut
/// (each vertex connects to the farthest later vertex it sees), validity from the collision module.
/// \throws InfeasibleError when an end is in collision or no path is found within the time limit.
ConnectResult connect(const robots::Model& model, const collision::CollisionModel& cm, const std::vector<int>& group,
                      const Eigen::VectorXd& fullQ, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                      const ConnectOptions& options = {});

/// Whether the straight motion between two group configurations is collision-free, checked every `resolution`.
bool motionValid(const robots::Model& model, const collision::CollisionModel& cm, const std::vector<int>& group,
                 const Eigen::VectorXd& fullQ, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                 double resolution);

/// Per-joint limits for the time parameterization (dim = group size).
struct JointLimits
{
    Eigen::VectorXd velocity, acceleration, jerk;  ///< [rad/s], [rad/s^2], [rad/s^3]
};

/// A time-parameterized piecewise-linear joint path: every segment is a synchronized rest-to-rest S-curve
/// (JerkProfile::restToRest along the segment, scaled so every joint stays within its limits), so velocity and
/// acceleration are continuous and zero at each waypoint. Simple and exactly within the limits; not
/// time-optimal through waypoints.
class PathTiming
{
public:
    PathTiming(const std::vector<Eigen::VectorXd>& waypoints, const JointLimits& limits);
    double duration() const { return total_; }
    /// Group joint values at time t (clamped into [0, duration]).
    Eigen::VectorXd at(double t) const;

private:
    std::vector<Eigen::VectorXd> waypoints_;
    std::vector<JerkProfile> segments_;  // path parameter s in [0, 1] along each segment
    std::vector<double> start_;          // start time of each segment
    double total_ = 0.0;
};

/// OMPL's console verbosity (process-wide; OMPL's default, info, is chatty).
enum class OmplLogLevel
{
    Debug,
    Info,
    Warn,
    Error,
    None,
};
void setOmplLogLevel(OmplLogLevel level);

}  // namespace throwkit::planners
