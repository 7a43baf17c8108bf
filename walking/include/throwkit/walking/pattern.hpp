// throwkit::walking -- a walking pattern in continuous time (CoM/ZMP model + foot timelines + contact phases),
// evaluable at any instant and sampled at any rate.
#pragma once

#include <throwkit/walking/footstep.hpp>
#include <throwkit/walking/reference.hpp>
#include <throwkit/walking/support_polygon.hpp>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace throwkit::walking
{

/// Horizontal CoM state and the ZMP at one instant.
struct ComState
{
    Eigen::Vector2d position = Eigen::Vector2d::Zero();      ///< [m]
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      ///< [m/s]
    Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  ///< [m/s^2]
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();           ///< [m]
};

/// A horizontal CoM trajectory with its ZMP (the LIPM relation p = c - c''/omega^2 holds at every t).
class ComTrajectory
{
public:
    virtual ~ComTrajectory() = default;
    /// \param[in] t time [s], clamped to [0, duration()]. \param[out] out the state at t.
    virtual void evaluate(double t, ComState& out) const = 0;
    virtual double duration() const = 0;
};

/// One piece of a piecewise CoM trajectory, in local time tau = t - begin.
struct ComSegment
{
    enum class Kind : unsigned char
    {
        /// LIPM with the ZMP moving linearly: coefficients[0] = p0, [1] = p rate, [2] = e0 = c(0) - p0,
        /// [3] = e0' = c'(0) - p rate; c = p0 + rate tau + e0 cosh(omega tau) + (e0'/omega) sinh(omega tau)
        /// (walking-math §2.1 applied to e = c - p). Kajita's single support is rate = 0, his constant-speed
        /// double support is e0 = e0' = 0 (then the ZMP is the CoM).
        Lipm,
        /// CoM quintic polynomial c = sum_k coefficients[k] tau^k; the ZMP follows from p = c - c''/omega^2
        /// (Kajita eqs. 16-17 / Erbatur & Kurt eqs. 3-4).
        Quintic,
    };
    Kind kind = Kind::Lipm;
    double begin = 0.0;     ///< [s]
    double duration = 0.0;  ///< [s]
    std::array<Eigen::Vector2d, 6> coefficients{};
};

/// Piecewise CoM trajectory of LIPM and quintic segments (contiguous, starting at t = 0).
class SegmentedComTrajectory : public ComTrajectory
{
public:
    /// \param[in] omega sqrt(g/z_c) [1/s]. \param[in] segments contiguous pieces in time order.
    SegmentedComTrajectory(double omega, std::vector<ComSegment> segments);

    void evaluate(double t, ComState& out) const override;
    double duration() const override { return duration_; }
    const std::vector<ComSegment>& segments() const { return segments_; }

    /// State at the end of a segment (or any local time) without searching.
    void evaluateSegment(const ComSegment& segment, double tau, ComState& out) const;

    /// LIPM segment with the ZMP moving linearly from zmp0 at rate zmpRate, starting at (position, velocity).
    static ComSegment lipmSegment(double begin, double duration, const Eigen::Vector2d& position,
                                  const Eigen::Vector2d& velocity, const Eigen::Vector2d& zmp0,
                                  const Eigen::Vector2d& zmpRate);
    /// Quintic joining (c0, v0, a0) at tau = 0 to (c1, v1, a1) at tau = duration.
    static ComSegment quinticSegment(double begin, double duration, const ComState& from, const ComState& to);

private:
    double omega_;
    double duration_;
    std::vector<ComSegment> segments_;
};

/// Minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 with its first two derivatives in u (s' = s'' = 0 at 0 and 1).
Eigen::Vector3d minimumJerkBlend(double u);

/// Swing-foot state: horizontal pose blended with s(u) from `from` to `to`, height z = 64 h u^3 (1-u)^3, which is
/// h at mid-swing and has zero velocity and acceleration at lift-off and touchdown (walking-math §2.8 item 7 leaves
/// the shape open; Erbatur & Kurt Table II give h = 0.02 m).
/// \param[in] from lift-off foothold. \param[in] to touchdown foothold. \param[in] height h [m].
/// \param[in] u normalised time in [0, 1]. \param[in] duration swing time [s], > 0.
FootState swingFoot(const Footstep& from, const Footstep& to, double height, double u, double duration);

/// One interval of a foot's timeline: standing on `to` (swing = false), or swinging from `from` to `to`.
struct FootInterval
{
    double begin = 0.0;
    double end = 0.0;
    bool swing = false;
    Footstep from;
    Footstep to;
    double height = 0.0;
    int step = -1;  ///< index of `to` in FootstepPlan::steps, -1 for the stance foot
};

/// A walking pattern: the CoM model plus each foot's timeline and the contact phases.
class WalkingPattern
{
public:
    WalkingPattern() = default;
    /// \param[in] com CoM/ZMP trajectory. \param[in] comHeight z_c [m]. \param[in] omega sqrt(g/z_c) [1/s].
    /// \param[in] footholds stance and landings. \param[in] left, right foot timelines covering [0, duration].
    /// \param[in] phases contact phases covering [0, duration]. \param[in] foot sole size (support polygons).
    WalkingPattern(std::shared_ptr<const ComTrajectory> com, double comHeight, double omega, FootstepPlan footholds,
                   std::vector<FootInterval> left, std::vector<FootInterval> right,
                   std::vector<PhaseInterval> phases, FootGeometry foot);

    double duration() const { return com_ ? com_->duration() : 0.0; }
    double comHeight() const { return comHeight_; }
    double omega() const { return omega_; }
    const FootstepPlan& footholds() const { return footholds_; }
    const std::vector<PhaseInterval>& phases() const { return phases_; }
    const std::vector<FootInterval>& footTimeline(Side side) const { return side == Side::Left ? left_ : right_; }
    const FootGeometry& foot() const { return foot_; }
    const ComTrajectory& com() const { return *com_; }

    /// The reference at time t (clamped to [0, duration]).
    WalkingSample evaluate(double t) const;

    /// Samples at t = i / rate, i = 0 .. floor(duration * rate). \param[in] rate [Hz], > 0.
    /// \throws WalkingInputError naming `rate`.
    WalkingReference sample(double rate) const;

    /// Support polygon of the feet in contact in a sample (one sole, or the hull of both).
    SupportPolygon supportPolygon(const WalkingSample& sample) const;

    /// Smallest signed distance of the ZMP to the support polygon over the samples of a reference [m]
    /// (> 0: inside everywhere), and the time where it occurs.
    static double minimumZmpMargin(const WalkingPattern& pattern, const WalkingReference& reference,
                                   double* where = nullptr);

private:
    static FootState footAt(const std::vector<FootInterval>& timeline, double t);
    ContactPhase phaseAt(double t) const;

    std::shared_ptr<const ComTrajectory> com_;
    double comHeight_ = 0.0;
    double omega_ = 0.0;
    FootstepPlan footholds_;
    std::vector<FootInterval> left_;
    std::vector<FootInterval> right_;
    std::vector<PhaseInterval> phases_;
    FootGeometry foot_;
};

}  // namespace throwkit::walking
