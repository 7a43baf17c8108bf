// throwkit::planners -- the end-effector speed profile of the release line.
//
// The published SRM throw commanded a step in velocity at the start of its velocity phase and over-torqued the
// shoulder in about 10% of trials (Lofaro et al. IROS 2012, results; docs/srm-paper-and-peers.md §1). Here the
// speed along the line ramps up with bounded acceleration and jerk (constant-jerk pieces, so position,
// velocity and acceleration are continuous), holds the release speed for `hold` seconds centred on the release
// instant, then ramps down the same way (follow-through).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace throwkit::planners
{

/// One constant-jerk piece of a 1-D motion.
struct JerkPiece
{
    double duration = 0.0;  ///< [s]
    double jerk = 0.0;      ///< [m/s^3]
};

/// State of a 1-D motion at a time.
struct MotionState
{
    double position = 0.0, velocity = 0.0, acceleration = 0.0, jerk = 0.0;
};

/// A 1-D motion made of constant-jerk pieces, starting at rest at position 0.
class JerkProfile
{
public:
    JerkProfile() = default;
    explicit JerkProfile(std::vector<JerkPiece> pieces);
    double duration() const { return duration_; }
    /// Exact state at time t (clamped into [0, duration]).
    MotionState at(double t) const;
    const std::vector<JerkPiece>& pieces() const { return pieces_; }

    /// The jerk-limited ramp 0 -> `speed` (all at rest in acceleration at both ends) with |a| <= maxAcceleration
    /// and |j| <= maxJerk; the time-optimal S-curve (three pieces, or two when the speed is too low to reach
    /// maxAcceleration). Negative `speed` ramps down.
    static std::vector<JerkPiece> ramp(double speed, double maxAcceleration, double maxJerk);

    /// A rest-to-rest move over `distance` (> 0) with |v| <= maxVelocity, |a| <= maxAcceleration,
    /// |j| <= maxJerk: ramp up, cruise, ramp down (the classic 7-piece S-curve; the peak speed is lowered by
    /// bisection when the distance is too short to reach maxVelocity).
    static std::vector<JerkPiece> restToRest(double distance, double maxVelocity, double maxAcceleration,
                                             double maxJerk);

private:
    std::vector<JerkPiece> pieces_;
    std::vector<MotionState> startStates_;
    std::vector<double> startTimes_;
    double duration_ = 0.0;
};

/// Limits and timing of the release line.
struct ReleaseProfileOptions
{
    double hold = 0.1;               ///< [s] at the release speed, centred on the release instant (paper: 0.1 s)
    double maxAcceleration = 60.0;   ///< [m/s^2] of the ball along the line
    double maxJerk = 2000.0;         ///< [m/s^3]
    double controlPeriod = 0.005;    ///< [s] sampling (Hubo-Ach runs at 200 Hz)
};

/// The speed profile of the ball frame along the release line L_d(t) (Lofaro et al. 2012, L_d(n) = n T_r V_d +
/// L_d(0), here with ramps instead of a velocity step). Distances are along the line, 0 at the release point.
class ReleaseProfile
{
public:
    ReleaseProfile(double releaseSpeed, const ReleaseProfileOptions& options);
    double duration() const { return motion_.duration(); }
    double releaseTime() const { return releaseTime_; }    ///< [s] from the start of the line
    double holdStart() const { return holdStart_; }
    double holdEnd() const { return holdEnd_; }
    double speed() const { return speed_; }
    /// State along the line at t; position is relative to the release point (negative before release).
    MotionState at(double t) const;
    /// Line length from the start to the end [m].
    double length() const;
    /// Sample times 0, dt, 2 dt, ... and the last sample exactly at duration().
    std::vector<double> sampleTimes() const;

private:
    JerkProfile motion_;
    double speed_, releaseTime_, holdStart_, holdEnd_, releaseOffset_, period_;
};

}  // namespace throwkit::planners
