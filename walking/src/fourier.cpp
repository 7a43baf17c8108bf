// throwkit::walking -- Erbatur & Kurt natural-ZMP Fourier references (seed 000 eqs. 5-8, corrected as in
// docs/walking-math.md §2.5-2.7) and their exact periodic closed forms.
#include <throwkit/walking/fourier.hpp>

#include "checks.hpp"
#include "timeline.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace throwkit::walking
{

double NaturalZmpFourier::sinc(double x)
{
    // Unnormalised sinc (walking-math §2.6); the series below is accurate to 1e-17 for |x| < 1e-4.
    if (std::abs(x) < 1e-4)
    {
        return 1.0 - x * x / 6.0;
    }
    return std::sin(x) / x;
}

NaturalZmpFourier::NaturalZmpFourier(const NaturalZmpParameters& parameters) : p_(parameters)
{
    detail::requirePositive("stepTime", p_.stepTime);
    detail::requireFinite("stepLength", p_.stepLength);
    detail::requireNonNegative("zmpTravel", p_.zmpTravel);
    detail::requireNonNegative("zmpLateral", p_.zmpLateral);
    detail::requirePositive("comHeight", p_.comHeight);
    detail::requirePositive("gravity", p_.gravity);
    if (p_.terms < 1 || p_.terms > 1000000)
    {
        throw WalkingInputError("terms must be an integer in [1, 1000000] (got " + std::to_string(p_.terms) + ")");
    }
    if (p_.sigma == SigmaMode::Fixed)
    {
        detail::requirePositive("sigmaD", p_.sigmaD);
    }
    omega_ = std::sqrt(p_.gravity / p_.comHeight);  // omega = sqrt(g/z_c), walking-math §2.7 E&K item 4
    switch (p_.sigma)
    {
        case SigmaMode::Fixed:
            halfWindow_ = p_.stepTime / p_.sigmaD;
            break;
        case SigmaMode::Lanczos:
            halfWindow_ = p_.stepTime / (p_.terms + 1);
            break;
        case SigmaMode::None:
        default:
            halfWindow_ = 0.0;
            break;
    }
    const auto n = static_cast<std::size_t>(p_.terms);
    zmpX_.assign(n + 1, 0.0);
    zmpY_.assign(n + 1, 0.0);
    gain_.assign(n + 1, 0.0);
    const double w2 = omega_ * omega_;
    for (int k = 1; k <= p_.terms; ++k)
    {
        const double npi = k * detail::kPi;
        const double cosNPi = (k % 2 == 0) ? 1.0 : -1.0;
        // walking-math §2.5: p_x harmonic (B-2b)(1+cos n pi)/(n pi), p_y harmonic 2A(1-cos n pi)/(n pi).
        zmpX_[k] = sigma(k) * (p_.stepLength - 2.0 * p_.zmpTravel) * (1.0 + cosNPi) / npi;
        zmpY_[k] = sigma(k) * 2.0 * p_.zmpLateral * (1.0 - cosNPi) / npi;
        // c_n = p_n omega^2/(omega^2 + Omega_n^2), Omega_n = n pi/T0 (eqs. 5-6 with T0^2 omega^2/(T0^2 omega^2 +
        // n^2 pi^2) written per harmonic).
        const double big = npi / p_.stepTime;
        gain_[k] = w2 / (w2 + big * big);
    }
}

double NaturalZmpFourier::sigma(int n) const
{
    switch (p_.sigma)
    {
        case SigmaMode::Fixed:
            return sinc(n * detail::kPi / p_.sigmaD);  // Erbatur & Kurt eqs. 7-8: sinc(n pi/d)
        case SigmaMode::Lanczos:
            return sinc(n * detail::kPi / (p_.terms + 1));  // classic Lanczos sigma (walking-math §2.6)
        case SigmaMode::None:
        default:
            return 1.0;
    }
}

void NaturalZmpFourier::evaluate(double t, ComState& out) const
{
    const double t0 = p_.stepTime;
    const double theta = detail::kPi * t / t0;
    const double baseOmega = detail::kPi / t0;
    // Linear part of p_x and c_x: (B/T0)(t - T0/2) (eq. 5), unchanged by the LIPM (zero second derivative).
    double px = p_.stepLength / t0 * (t - 0.5 * t0);
    double cx = px;
    double vx = p_.stepLength / t0;
    double ax = 0.0;
    double py = 0.0;
    double cy = 0.0;
    double vy = 0.0;
    double ay = 0.0;
    // sin(n theta), cos(n theta) by rotation, re-seeded every 32 terms so the error stays ~1e-15.
    const double c1 = std::cos(theta);
    const double s1 = std::sin(theta);
    double cn = 1.0;
    double sn = 0.0;
    for (int n = 1; n <= p_.terms; ++n)
    {
        if ((n & 31) == 0)
        {
            cn = std::cos(n * theta);
            sn = std::sin(n * theta);
        }
        else
        {
            const double c = cn * c1 - sn * s1;
            sn = sn * c1 + cn * s1;
            cn = c;
        }
        const double big = n * baseOmega;
        const double g = gain_[static_cast<std::size_t>(n)];
        const double kx = zmpX_[static_cast<std::size_t>(n)];
        const double ky = zmpY_[static_cast<std::size_t>(n)];
        px += kx * sn;
        py += ky * sn;
        const double gx = g * kx;
        const double gy = g * ky;
        cx += gx * sn;
        cy += gy * sn;
        vx += gx * big * cn;
        vy += gy * big * cn;
        ax -= gx * big * big * sn;
        ay -= gy * big * big * sn;
    }
    out.position << cx, cy;
    out.velocity << vx, vy;
    out.acceleration << ax, ay;
    out.zmp << px, py;
}

namespace
{

/// Exact periodic solution on one step (walking-math §2.5), tau = t - k T0 in [0, T0].
struct ExactStep
{
    double t0, b, bigB, a, omega, coshHalf, sinhHalf;

    double sign(long k) const { return (k % 2 == 0) ? 1.0 : -1.0; }

    // c_y = (-1)^k A [1 - cosh(w(tau - T0/2))/cosh(w T0/2)]
    void com(long k, double tau, ComState& out) const
    {
        const double u = omega * (tau - 0.5 * t0);
        const double ch = std::cosh(u);
        const double sh = std::sinh(u);
        const double sy = sign(k) * a;
        // c_x = kB + (2b/T0)(tau - T0/2) + (B-2b) sinh(w(tau - T0/2)) / (2 sinh(w T0/2))
        const double jump = (bigB - 2.0 * b) / (2.0 * sinhHalf);
        out.position << k * bigB + 2.0 * b / t0 * (tau - 0.5 * t0) + jump * sh, sy * (1.0 - ch / coshHalf);
        out.velocity << 2.0 * b / t0 + jump * omega * ch, -sy * omega * sh / coshHalf;
        out.acceleration << jump * omega * omega * sh, -sy * omega * omega * ch / coshHalf;
        out.zmp << k * bigB - b + 2.0 * b * tau / t0, sy;  // Fig. 3 references
    }

    // Antiderivatives in tau of c and p on step k (for the box filter).
    Eigen::Vector2d comIntegral(long k, double tau) const
    {
        const double u = omega * (tau - 0.5 * t0);
        const double jump = (bigB - 2.0 * b) / (2.0 * sinhHalf);
        const double q = tau - 0.5 * t0;
        return {k * bigB * tau + b / t0 * q * q + jump * std::cosh(u) / omega,
                sign(k) * a * (tau - std::sinh(u) / (omega * coshHalf))};
    }
    Eigen::Vector2d zmpIntegral(long k, double tau) const
    {
        return {(k * bigB - b) * tau + b * tau * tau / t0, sign(k) * a * tau};
    }

    void state(double t, ComState& out) const
    {
        const long k = static_cast<long>(std::floor(t / t0));
        com(k, t - k * t0, out);
    }

    // Integral of c (first) and p (second) over [t1, t2], split at the step boundaries.
    void integrate(double t1, double t2, Eigen::Vector2d& comSum, Eigen::Vector2d& zmpSum) const
    {
        comSum.setZero();
        zmpSum.setZero();
        const long k1 = static_cast<long>(std::floor(t1 / t0));
        const long k2 = static_cast<long>(std::floor(t2 / t0));
        for (long k = k1; k <= k2; ++k)
        {
            const double lo = std::max(t1, k * t0) - k * t0;
            const double hi = std::min(t2, (k + 1) * t0) - k * t0;
            if (hi <= lo)
            {
                continue;
            }
            comSum += comIntegral(k, hi) - comIntegral(k, lo);
            zmpSum += zmpIntegral(k, hi) - zmpIntegral(k, lo);
        }
    }
};

}  // namespace

void NaturalZmpFourier::evaluateExact(double t, ComState& out) const
{
    const ExactStep step{p_.stepTime,
                         p_.zmpTravel,
                         p_.stepLength,
                         p_.zmpLateral,
                         omega_,
                         std::cosh(0.5 * omega_ * p_.stepTime),
                         std::sinh(0.5 * omega_ * p_.stepTime)};
    const double h = halfWindow_;
    if (h <= 0.0)
    {
        step.state(t, out);
        return;
    }
    // walking-math §2.6: sigma_n = sinc(n pi/d) is exactly the moving average over +-T0/d, and the LIPM commutes
    // with it, so the smoothed exact CoM is the box filter of the exact one: value = (1/2h) integral,
    // derivative = (c(t+h) - c(t-h))/(2h), second derivative = (c'(t+h) - c'(t-h))/(2h) (c is C^1).
    Eigen::Vector2d comSum;
    Eigen::Vector2d zmpSum;
    step.integrate(t - h, t + h, comSum, zmpSum);
    ComState ahead;
    ComState behind;
    step.state(t + h, ahead);
    step.state(t - h, behind);
    out.position = comSum / (2.0 * h);
    out.zmp = zmpSum / (2.0 * h);
    out.velocity = (ahead.position - behind.position) / (2.0 * h);
    out.acceleration = (ahead.velocity - behind.velocity) / (2.0 * h);
}

void FourierComTrajectory::evaluate(double t, ComState& out) const
{
    t = std::min(std::max(t, 0.0), duration_);
    if (exact_)
    {
        fourier_.evaluateExact(t, out);
    }
    else
    {
        fourier_.evaluate(t, out);
    }
}

WalkingPattern generateFourierWalk(const FourierWalkOptions& options)
{
    const NaturalZmpFourier fourier(options.zmp);
    if (options.steps < 1)
    {
        throw WalkingInputError("steps must be >= 1 (got " + std::to_string(options.steps) + ")");
    }
    detail::requirePositive("footSeparation", options.footSeparation);
    detail::requireNonNegative("stepHeight", options.stepHeight);
    detail::requirePositive("foot.length", options.foot.length);
    detail::requirePositive("foot.width", options.foot.width);
    const NaturalZmpParameters& p = options.zmp;
    const double h = fourier.halfWindow();
    const double single = p.stepTime - 2.0 * h;
    if (single <= 0.0)
    {
        throw WalkingInputError("sigmaD must be > 2: the double support 2 T0/d = " +
                                detail::formatNumber(2.0 * h) + " s leaves no single support in a step of " +
                                detail::formatNumber(p.stepTime) + " s");
    }
    if (p.zmpTravel > 0.5 * options.foot.length)
    {
        throw WalkingInputError("zmpTravel must be <= foot.length/2 = " +
                                detail::formatNumber(0.5 * options.foot.length) + " m (got " +
                                detail::formatNumber(p.zmpTravel) + ")");
    }
    // Foot k at (k B, +-w/2), left for even k (p_y = +A on (0, T0)).
    auto foot = [&](long k)
    {
        const bool left = (k % 2 == 0);
        return Footstep{k * p.stepLength, (left ? 0.5 : -0.5) * options.footSeparation, 0.0,
                        left ? Side::Left : Side::Right};
    };
    FootstepPlan footholds;
    footholds.stanceLeft = foot(0);
    footholds.stanceRight = foot(-1);
    std::vector<double> swingBegin;
    for (int k = 0; k < options.steps; ++k)
    {
        footholds.steps.push_back(foot(k + 1));
        swingBegin.push_back(k * p.stepTime + h);
    }
    const double duration = options.steps * p.stepTime;
    std::vector<FootInterval> left;
    std::vector<FootInterval> right;
    std::vector<PhaseInterval> phases;
    detail::buildTimelines(footholds, swingBegin, single, duration, options.stepHeight, left, right, phases);
    auto com = std::make_shared<FourierComTrajectory>(fourier, duration, options.exact);
    WalkingPattern pattern(std::move(com), p.comHeight, fourier.omega(), std::move(footholds), std::move(left),
                           std::move(right), std::move(phases), options.foot);
    checkReach(pattern, options.leg, 0.0);
    return pattern;
}

}  // namespace throwkit::walking
