// throwkit::walking -- continuous-time walking patterns and their sampling.
#include <throwkit/walking/pattern.hpp>

#include "checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace throwkit::walking
{

SegmentedComTrajectory::SegmentedComTrajectory(double omega, std::vector<ComSegment> segments)
    : omega_(omega), duration_(0.0), segments_(std::move(segments))
{
    if (!segments_.empty())
    {
        duration_ = segments_.back().begin + segments_.back().duration;
    }
}

void SegmentedComTrajectory::evaluateSegment(const ComSegment& segment, double tau, ComState& out) const
{
    const auto& k = segment.coefficients;
    if (segment.kind == ComSegment::Kind::Lipm)
    {
        // c = p0 + r tau + e0 cosh(w tau) + (e0'/w) sinh(w tau): walking-math §2.1 applied to e = c - p.
        const double ch = std::cosh(omega_ * tau);
        const double sh = std::sinh(omega_ * tau);
        const Eigen::Vector2d e = k[2] * ch + k[3] * (sh / omega_);
        out.zmp = k[0] + k[1] * tau;
        out.position = out.zmp + e;
        out.velocity = k[1] + k[2] * (omega_ * sh) + k[3] * ch;
        out.acceleration = (omega_ * omega_) * e;  // c'' = (g/z_c)(c - p), Kajita eqs. 16-17
        return;
    }
    // Quintic: Horner for c, c', c''; the ZMP from p = c - c''/omega^2 (Erbatur & Kurt eqs. 3-4).
    out.position = ((((k[5] * tau + k[4]) * tau + k[3]) * tau + k[2]) * tau + k[1]) * tau + k[0];
    out.velocity = (((5.0 * k[5] * tau + 4.0 * k[4]) * tau + 3.0 * k[3]) * tau + 2.0 * k[2]) * tau + k[1];
    out.acceleration = ((20.0 * k[5] * tau + 12.0 * k[4]) * tau + 6.0 * k[3]) * tau + 2.0 * k[2];
    out.zmp = out.position - out.acceleration / (omega_ * omega_);
}

void SegmentedComTrajectory::evaluate(double t, ComState& out) const
{
    if (segments_.empty())
    {
        out = ComState{};
        return;
    }
    t = std::clamp(t, 0.0, duration_);
    auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                               [](double value, const ComSegment& s) { return value < s.begin; });
    const ComSegment& segment = it == segments_.begin() ? segments_.front() : *(it - 1);
    evaluateSegment(segment, std::min(t - segment.begin, segment.duration), out);
}

ComSegment SegmentedComTrajectory::lipmSegment(double begin, double duration, const Eigen::Vector2d& position,
                                               const Eigen::Vector2d& velocity, const Eigen::Vector2d& zmp0,
                                               const Eigen::Vector2d& zmpRate)
{
    ComSegment s;
    s.kind = ComSegment::Kind::Lipm;
    s.begin = begin;
    s.duration = duration;
    s.coefficients[0] = zmp0;
    s.coefficients[1] = zmpRate;
    s.coefficients[2] = position - zmp0;
    s.coefficients[3] = velocity - zmpRate;
    return s;
}

ComSegment SegmentedComTrajectory::quinticSegment(double begin, double duration, const ComState& from,
                                                  const ComState& to)
{
    ComSegment s;
    s.kind = ComSegment::Kind::Quintic;
    s.begin = begin;
    s.duration = duration;
    const double t = duration;
    // Quintic through (x0, v0, a0) -> (x1, v1, a1): the classic closed-form boundary solution.
    const Eigen::Vector2d dx = to.position - from.position - from.velocity * t - 0.5 * from.acceleration * t * t;
    const Eigen::Vector2d dv = to.velocity - from.velocity - from.acceleration * t;
    const Eigen::Vector2d da = to.acceleration - from.acceleration;
    s.coefficients[0] = from.position;
    s.coefficients[1] = from.velocity;
    s.coefficients[2] = 0.5 * from.acceleration;
    s.coefficients[3] = (20.0 * dx - 8.0 * t * dv + t * t * da) / (2.0 * t * t * t);
    s.coefficients[4] = (-30.0 * dx + 14.0 * t * dv - 2.0 * t * t * da) / (2.0 * t * t * t * t);
    s.coefficients[5] = (12.0 * dx - 6.0 * t * dv + t * t * da) / (2.0 * t * t * t * t * t);
    return s;
}

Eigen::Vector3d minimumJerkBlend(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    const double u2 = u * u;
    const double u3 = u2 * u;
    return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - 2.0 * u + u2), 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2)};
}

namespace
{

double wrapAngle(double a)
{
    a = std::fmod(a + detail::kPi, 2.0 * detail::kPi);
    if (a < 0.0)
    {
        a += 2.0 * detail::kPi;
    }
    return a - detail::kPi;
}

FootState standing(const Footstep& foot)
{
    FootState s;
    s.x = foot.x;
    s.y = foot.y;
    s.yaw = foot.yaw;
    s.inContact = true;
    return s;
}

}  // namespace

FootState swingFoot(const Footstep& from, const Footstep& to, double height, double u, double duration)
{
    u = std::clamp(u, 0.0, 1.0);
    const Eigen::Vector3d s = minimumJerkBlend(u);
    const double dyaw = wrapAngle(to.yaw - from.yaw);
    FootState out;
    out.x = from.x + (to.x - from.x) * s[0];
    out.y = from.y + (to.y - from.y) * s[0];
    out.yaw = from.yaw + dyaw * s[0];
    out.vx = (to.x - from.x) * s[1] / duration;
    out.vy = (to.y - from.y) * s[1] / duration;
    out.yawRate = dyaw * s[1] / duration;
    // z = 64 h u^3 (1-u)^3: z(0) = z(1) = 0, z(1/2) = h, dz/du = 192 h u^2 (1-u)^2 (1 - 2u).
    const double v = 1.0 - u;
    out.z = 64.0 * height * u * u * u * v * v * v;
    out.vz = 192.0 * height * u * u * v * v * (1.0 - 2.0 * u) / duration;
    out.inContact = false;
    return out;
}

WalkingPattern::WalkingPattern(std::shared_ptr<const ComTrajectory> com, double comHeight, double omega,
                               FootstepPlan footholds, std::vector<FootInterval> left,
                               std::vector<FootInterval> right, std::vector<PhaseInterval> phases,
                               FootGeometry foot)
    : com_(std::move(com)),
      comHeight_(comHeight),
      omega_(omega),
      footholds_(std::move(footholds)),
      left_(std::move(left)),
      right_(std::move(right)),
      phases_(std::move(phases)),
      foot_(foot)
{
}

FootState WalkingPattern::footAt(const std::vector<FootInterval>& timeline, double t)
{
    if (timeline.empty())
    {
        return FootState{};
    }
    auto it = std::upper_bound(timeline.begin(), timeline.end(), t,
                               [](double value, const FootInterval& f) { return value < f.begin; });
    const FootInterval& f = it == timeline.begin() ? timeline.front() : *(it - 1);
    if (!f.swing)
    {
        return standing(f.to);
    }
    const double length = f.end - f.begin;
    if (t >= f.end)
    {
        // The touchdown instant belongs to the next interval; past the last one the foot has landed.
        return standing(f.to);
    }
    return swingFoot(f.from, f.to, f.height, (t - f.begin) / length, length);
}

ContactPhase WalkingPattern::phaseAt(double t) const
{
    if (phases_.empty())
    {
        return ContactPhase::Double;
    }
    auto it = std::upper_bound(phases_.begin(), phases_.end(), t,
                               [](double value, const PhaseInterval& p) { return value < p.begin; });
    return it == phases_.begin() ? phases_.front().phase : (it - 1)->phase;
}

WalkingSample WalkingPattern::evaluate(double t) const
{
    WalkingSample out;
    if (!com_)
    {
        return out;  // an empty pattern
    }
    const double duration = this->duration();
    t = std::clamp(t, 0.0, duration);
    out.t = t;
    ComState c;
    com_->evaluate(t, c);
    out.com << c.position, comHeight_;
    out.comVelocity << c.velocity, 0.0;
    out.comAcceleration << c.acceleration, 0.0;
    out.zmp = c.zmp;
    out.dcm = c.position + c.velocity / omega_;  // xi = c + T_c c'
    out.left = footAt(left_, t);
    out.right = footAt(right_, t);
    out.phase = phaseAt(t);
    return out;
}

WalkingReference WalkingPattern::sample(double rate) const
{
    detail::requirePositive("rate", rate);
    WalkingReference ref;
    ref.rate = rate;
    ref.duration = duration();
    ref.comHeight = comHeight_;
    ref.footholds = footholds_;
    ref.phases = phases_;
    const double count = std::floor(ref.duration * rate + 1e-9) + 1.0;
    if (count > 1e8)
    {
        throw WalkingInputError("rate: " + detail::formatNumber(rate) + " Hz over " +
                                detail::formatNumber(ref.duration) + " s gives more than 1e8 samples");
    }
    const auto n = static_cast<std::size_t>(count);
    ref.samples.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        ref.samples.push_back(evaluate(static_cast<double>(i) / rate));
    }
    return ref;
}

SupportPolygon WalkingPattern::supportPolygon(const WalkingSample& sample) const
{
    const SupportPolygon left = footPolygon({sample.left.x, sample.left.y}, sample.left.yaw, foot_);
    const SupportPolygon right = footPolygon({sample.right.x, sample.right.y}, sample.right.yaw, foot_);
    switch (sample.phase)
    {
        case ContactPhase::Left:
            return left;
        case ContactPhase::Right:
            return right;
        case ContactPhase::Double:
        default:
            return convexHull(left, right);
    }
}

double WalkingPattern::minimumZmpMargin(const WalkingPattern& pattern, const WalkingReference& reference,
                                        double* where)
{
    double margin = std::numeric_limits<double>::infinity();
    for (const WalkingSample& s : reference.samples)
    {
        const double d = signedDistance(pattern.supportPolygon(s), s.zmp);
        if (d < margin)
        {
            margin = d;
            if (where != nullptr)
            {
                *where = s.t;
            }
        }
    }
    return margin;
}

}  // namespace throwkit::walking
