#include <throwkit/planners/profile.hpp>

#include <throwkit/robots/errors.hpp>

#include <algorithm>
#include <cmath>

namespace throwkit::planners
{

JerkProfile::JerkProfile(std::vector<JerkPiece> pieces) : pieces_(std::move(pieces))
{
    MotionState s;
    double t = 0;
    for (const auto& p : pieces_)
    {
        startStates_.push_back(s);
        startTimes_.push_back(t);
        const double d = p.duration, j = p.jerk;
        s.position += s.velocity * d + s.acceleration * d * d / 2 + j * d * d * d / 6;
        s.velocity += s.acceleration * d + j * d * d / 2;
        s.acceleration += j * d;
        t += d;
    }
    duration_ = t;
}

MotionState JerkProfile::at(double t) const
{
    if (pieces_.empty())
        return {};
    t = std::clamp(t, 0.0, duration_);
    size_t k = static_cast<size_t>(std::upper_bound(startTimes_.begin(), startTimes_.end(), t) - startTimes_.begin());
    k = k == 0 ? 0 : k - 1;
    const MotionState& s0 = startStates_[k];
    const double d = t - startTimes_[k], j = pieces_[k].jerk;
    MotionState s;
    s.jerk = j;
    s.position = s0.position + s0.velocity * d + s0.acceleration * d * d / 2 + j * d * d * d / 6;
    s.velocity = s0.velocity + s0.acceleration * d + j * d * d / 2;
    s.acceleration = s0.acceleration + j * d;
    return s;
}

std::vector<JerkPiece> JerkProfile::ramp(double speed, double maxAcceleration, double maxJerk)
{
    if (!(maxAcceleration > 0) || !(maxJerk > 0) || !std::isfinite(speed))
        throw InputError("ramp: acceleration and jerk limits must be positive and the speed finite");
    const double sign = speed < 0 ? -1.0 : 1.0;
    const double v = std::fabs(speed);
    if (v == 0)
        return {};
    const double A = maxAcceleration, J = maxJerk;
    if (v >= A * A / J)
    {
        // jerk up to A, hold A, jerk down: v = A^2/J + A * tc.
        const double t1 = A / J, tc = v / A - A / J;
        return {{t1, sign * J}, {tc, 0.0}, {t1, -sign * J}};
    }
    const double t1 = std::sqrt(v / J);  // peak acceleration sqrt(v J) < A
    return {{t1, sign * J}, {t1, -sign * J}};
}

std::vector<JerkPiece> JerkProfile::restToRest(double distance, double maxVelocity, double maxAcceleration,
                                               double maxJerk)
{
    if (!(distance >= 0) || !(maxVelocity > 0) || !(maxAcceleration > 0) || !(maxJerk > 0))
        throw InputError("restToRest: distance must be >= 0 and the limits positive");
    if (distance == 0)
        return {};
    // Distance covered by a symmetric ramp 0 -> v: v * (ramp time) / 2 (the speed curve is point-symmetric).
    auto rampDistance = [&](double v) {
        double t = 0;
        for (const auto& p : ramp(v, maxAcceleration, maxJerk))
            t += p.duration;
        return v * t / 2;
    };
    double peak = maxVelocity;
    if (2 * rampDistance(peak) > distance)
    {
        double lo = 0, hi = peak;
        for (int it = 0; it < 200 && hi - lo > 1e-15 * maxVelocity; ++it)
        {
            const double mid = 0.5 * (lo + hi);
            (2 * rampDistance(mid) > distance ? hi : lo) = mid;
        }
        peak = lo;
    }
    std::vector<JerkPiece> pieces = ramp(peak, maxAcceleration, maxJerk);
    const double cruise = (distance - 2 * rampDistance(peak)) / peak;
    if (cruise > 0)
        pieces.push_back({cruise, 0.0});
    for (const auto& p : ramp(-peak, maxAcceleration, maxJerk))
        pieces.push_back(p);
    return pieces;
}

ReleaseProfile::ReleaseProfile(double releaseSpeed, const ReleaseProfileOptions& o) : speed_(releaseSpeed)
{
    if (!(releaseSpeed > 0) || !std::isfinite(releaseSpeed))
        throw InputError("--speed: the release speed must be a positive number of m/s");
    if (!(o.hold >= 0) || !std::isfinite(o.hold))
        throw InputError("--hold: must be a non-negative number of seconds");
    if (!(o.controlPeriod > 0))
        throw InputError("--period: must be positive");
    std::vector<JerkPiece> pieces = JerkProfile::ramp(releaseSpeed, o.maxAcceleration, o.maxJerk);
    double up = 0;
    for (const auto& p : pieces)
        up += p.duration;
    pieces.push_back({o.hold, 0.0});
    for (const auto& p : JerkProfile::ramp(-releaseSpeed, o.maxAcceleration, o.maxJerk))
        pieces.push_back(p);
    motion_ = JerkProfile(std::move(pieces));
    holdStart_ = up;
    holdEnd_ = up + o.hold;
    releaseTime_ = up + o.hold / 2;
    releaseOffset_ = motion_.at(releaseTime_).position;
    period_ = o.controlPeriod;
}

MotionState ReleaseProfile::at(double t) const
{
    MotionState s = motion_.at(t);
    s.position -= releaseOffset_;
    return s;
}

double ReleaseProfile::length() const
{
    return motion_.at(motion_.duration()).position;
}

std::vector<double> ReleaseProfile::sampleTimes() const
{
    std::vector<double> t;
    const double T = duration();
    const long n = static_cast<long>(std::floor(T / period_ + 1e-9));
    for (long i = 0; i <= n; ++i)
        t.push_back(static_cast<double>(i) * period_);
    if (T - t.back() > 1e-12)
        t.push_back(T);
    return t;
}

}  // namespace throwkit::planners
