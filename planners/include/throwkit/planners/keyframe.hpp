// throwkit::planners -- the key-frame throw (Lofaro et al. 2012, §III-D): key poses and their times, given by
// hand, joined by a fourth-order interpolation that limits the jerk on each joint.
//
// The paper says only "forth order interpolation methods were used to make smooth trajectories between poses
// ... in order to limit the jerk on each of the joints" (seed 002, §III-D). Our reading: every joint follows a piecewise quartic (degree 4, five coefficients per
// segment) through the key poses, with
//   * position equal to the key pose at every key time,
//   * velocity and acceleration continuous at every interior key time (C2),
//   * rest at the first and last key frame (velocity = acceleration = 0), so the motion starts and ends still,
// and, among the quartic splines meeting those 4N+2 linear conditions (N segments, 5N coefficients), the one
// of least integrated squared jerk sum_s int (d3p/dt3)^2 dt (the minimum-jerk criterion of Flash & Hogan
// 1985 restricted to quartic pieces). Its jerk is linear on each segment, hence bounded, with its largest
// magnitude at a segment end (QuarticSpline::maxAbsJerk is exact). N >= 2 (three key frames) is needed: one
// quartic cannot start and end at rest with four conditions plus two positions.
//
// A key frame may also be marked `rest` (an animator's held pose, e.g. the wind-up): every joint's velocity is
// zero there too, one more linear condition per rest frame (at most N - 2 of them). Without it the least-jerk
// spline carries speed through a reversal and overshoots the key pose between the key times.
#pragma once

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/ballistics.hpp>
#include <throwkit/planners/stance.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Core>

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace throwkit::planners
{

/// A C2 piecewise-quartic interpolant through knots (t_i, y_i) of several channels, at rest at both ends,
/// with the least integrated squared jerk (see the file comment).
class QuarticSpline
{
public:
    QuarticSpline() = default;
    /// \param times   N+1 strictly increasing knot times (N >= 2)
    /// \param values  (N+1) x channels, row i = the values at times[i]
    /// \param rest    optional, N+1 flags: zero velocity at that interior knot as well (the ends always rest)
    /// \throws InputError when the times are too few, not finite or not increasing, a value is not finite, or
    ///         more than N - 2 interior knots rest.
    QuarticSpline(const std::vector<double>& times, const Eigen::MatrixXd& values, const std::vector<bool>& rest = {});

    int channels() const { return static_cast<int>(values_.cols()); }
    int segments() const { return static_cast<int>(times_.size()) - 1; }
    double startTime() const { return times_.front(); }
    double endTime() const { return times_.back(); }
    const std::vector<double>& knotTimes() const { return times_; }

    /// The `derivative`-th derivative (0 position .. 4) of every channel at t; t outside the knots is clamped
    /// (the spline is at rest there). At an interior knot the segment starting there is used.
    Eigen::VectorXd evaluate(double t, int derivative = 0) const;
    /// The same on one segment, with its local polynomial evaluated at t (even at the segment's end), to
    /// check the continuity at a knot from both sides.
    Eigen::VectorXd evaluateOnSegment(int segment, double t, int derivative) const;
    /// max over t of |jerk| of a channel (exact: the jerk is linear on each segment).
    double maxAbsJerk(int channel) const;
    /// Coefficients c_0..c_4 of channel `channel` on segment `segment` in the local time tau = t - times[s].
    Eigen::Matrix<double, 5, 1> coefficients(int segment, int channel) const;

private:
    std::vector<double> times_;
    Eigen::MatrixXd values_;
    Eigen::MatrixXd coeffs_;  ///< (5 N) x channels, segment s at rows 5 s .. 5 s + 4
};

/// One key pose: joint values by name (joints not named take the SRDF home pose) at a time.
struct KeyFrame
{
    std::string name;
    double time = 0.0;                     ///< [s]
    std::map<std::string, double> joints;  ///< [rad]
    bool rest = false;                     ///< every joint at rest here (a held pose)
};

struct KeyframeRequest
{
    std::string source = "key-frame file";  ///< named in every error message (the file's path)
    std::vector<KeyFrame> frames;
    /// The release: the key frame of this name, or else the time `releaseTime` [s] (one of the two).
    std::string releaseFrame;
    double releaseTime = std::numeric_limits<double>::quiet_NaN();
    std::string ee = "ball";
    double rateHz = 200.0;            ///< export rate (Hubo-Ach runs at 200 Hz)
    BallModel ball;                   ///< flight after release (drag on by default)
    bool carryBall = true;            ///< the ball's mass loads the hand in the torque check until release
    double wristBoost = 0.0;          ///< [m/s] spring-loaded wrist: added along the release direction
    std::uint64_t seed = 0;           ///< echoed (the key-frame throw has no random choice)
    /// The key-frame throw with a forward step (seed 002 §V: "stepped forward 10cm with the left [foot]", which
    /// raised the key-frame throw from 4.8 to 7.1 m/s). The key-frame joints (upper body) play over the walking
    /// module's stepping stance (planSteppingStance, as `throw plan --step`); per sample the pelvis is shifted
    /// horizontally until the whole-body CoM (with the key-frame upper body) is over the stance's CoM reference,
    /// and the legs are solved by WholeBodyIk. Leg joints must not be named in the key frames then.
    bool step = false;
    StepOptions stepOptions;          ///< length (--step-length), timings; rate is set to rateHz
    /// Release time relative to the step's landing (end of single support) [s]. NaN (default): searched over
    /// keyframeStepOffsets(): among the timings that pass every check, the fastest release (releases within
    /// 0.005 m/s of it count as ties, broken by the larger ZMP margin); when none passes, the timing with the
    /// largest ZMP margin. See robots/hubo_khr4/README.md, "Key-frame throws with the step".
    double stepReleaseOffset = std::numeric_limits<double>::quiet_NaN();
};

/// One timing of the step tried by planKeyframeThrow (--step without a fixed offset).
struct StepTiming
{
    double releaseOffset = 0.0;   ///< release time - landing time [s]
    double speed = 0.0;           ///< release speed, joints and base [m/s]
    double zmpMinMargin = 0.0, comMinMargin = 0.0;  ///< [m]
    bool allPassed = false;
    std::string failed;           ///< describeFailedCheck(), empty when every check passes
};

/// The key-frame throw, sampled at rateHz with the same checks and release evaluation as planThrow().
struct KeyframePlan
{
    ThrowPlan plan;                    ///< throwStart = 0, throwEnd = the last sample, hold = the release sample
    QuarticSpline spline;              ///< every actuated joint (model q order), key-frame clock
    std::vector<int> keySamples;       ///< the sample of each key frame
    std::vector<double> maxAbsJerk;    ///< per actuated joint [rad/s^3], exact
    double timeOffset = 0.0;           ///< trajectory time = key-frame time - timeOffset
    // With the step (request.step): plan.bases, plan.contacts per sample and where the step lies.
    double stepReleaseOffset = std::numeric_limits<double>::quiet_NaN();  ///< release - landing [s]
    double stepStart = 0.0;            ///< trajectory time of the stance's t = 0 (the weight shift begins)
    double liftOff = 0.0, landing = 0.0;  ///< trajectory times of the single support [s]
    std::vector<StepTiming> stepSearch;  ///< the timings tried (empty when the offset was given)
    Eigen::Vector3d baseContribution = Eigen::Vector3d::Zero();  ///< release velocity minus the fixed-base one [m/s]
    double maxLegTorqueRatio = 0.0;
    std::string maxLegTorqueJoint;
};

/// Release offsets (release - landing, seconds) tried when KeyframeRequest::stepReleaseOffset is NaN: from
/// the lift-off of a 0.4 s single support to 0.5 s after the landing, every 0.025 s (5 control periods).
std::vector<double> keyframeStepOffsets(const StepOptions& options);

/// Validate a request against the model (unknown joints, mimic joints, times not increasing or not finite,
/// values outside the joint limits or not finite, an unknown release frame or a release time outside the
/// key frames, a bad rate or ee). \throws InputError whose message names `source` and the field.
void validateKeyframes(const robots::Model& model, const KeyframeRequest& request);

/// Plan the key-frame throw. \throws InputError for a bad request (validateKeyframes).
KeyframePlan planKeyframeThrow(const robots::Model& model, const collision::CollisionModel& cm,
                               const KeyframeRequest& request);

}  // namespace throwkit::planners
