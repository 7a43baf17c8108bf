// throwkit::walking -- LIPM closed forms (Kajita et al. 2001, seed 001; docs/walking-math.md §2.1-2.2).
#include <throwkit/walking/lipm.hpp>

#include "checks.hpp"

#include <cmath>

namespace throwkit::walking
{

Lipm::Lipm(double comHeight, double gravity) : comHeight_(comHeight), gravity_(gravity)
{
    detail::requirePositive("comHeight", comHeight);
    detail::requirePositive("gravity", gravity);
    // T_c = sqrt(z_c/g): docs/walking-math.md §2.7 item 5 (used but not defined in Kajita 2001).
    timeConstant_ = std::sqrt(comHeight / gravity);
    omega_ = 1.0 / timeConstant_;
}

AxisState Lipm::propagate(const AxisState& state, double zmp, double t) const
{
    // Kajita eqs. 20-21 with the ZMP at p: x - p = (x0 - p) cosh(t/T_c) + T_c v0 sinh(t/T_c) (walking-math §2.1).
    const double ch = std::cosh(t * omega_);
    const double sh = std::sinh(t * omega_);
    const double e0 = state.position - zmp;
    return {zmp + e0 * ch + timeConstant_ * state.velocity * sh, e0 * omega_ * sh + state.velocity * ch};
}

AxisState Lipm::propagateLinearZmp(const AxisState& state, double zmp0, double zmpRate, double t) const
{
    // e = x - p(t) with p linear: e'' = x'' = e/T_c^2, so the point-ZMP solution applies to e (walking-math §2.1).
    const double ch = std::cosh(t * omega_);
    const double sh = std::sinh(t * omega_);
    const double e0 = state.position - zmp0;
    const double de0 = state.velocity - zmpRate;
    return {zmp0 + zmpRate * t + e0 * ch + timeConstant_ * de0 * sh, zmpRate + e0 * omega_ * sh + de0 * ch};
}

double Lipm::orbitalEnergy(const AxisState& state, double zmp) const
{
    // Kajita eqs. 28-29: E = v^2/2 - (g/(2 z_c)) x^2, x measured from the ZMP.
    const double e = state.position - zmp;
    return 0.5 * state.velocity * state.velocity - 0.5 * omega_ * omega_ * e * e;
}

Eigen::Matrix2d Lipm::transferMatrix(double duration) const
{
    // Kajita eq. 41: C_T = cosh(T_s/T_c), S_T = sinh(T_s/T_c).
    const double c = std::cosh(duration * omega_);
    const double s = std::sinh(duration * omega_);
    Eigen::Matrix2d m;
    m << c, timeConstant_ * s, s * omega_, c;
    return m;
}

Eigen::Vector2d Lipm::rotatedEnergies(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                                      double theta) const
{
    // Kajita eqs. 30-31 with c = cos(theta), s = sin(theta).
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const double k = 0.5 * omega_ * omega_;
    const double xr = c * position.x() + s * position.y();
    const double yr = -s * position.x() + c * position.y();
    const double vxr = c * velocity.x() + s * velocity.y();
    const double vyr = -s * velocity.x() + c * velocity.y();
    return {-k * xr * xr + 0.5 * vxr * vxr, -k * yr * yr + 0.5 * vyr * vyr};
}

double Lipm::symmetryAxis(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) const
{
    const double w2 = omega_ * omega_;
    // Eq. 34: A = (g/z_c) x y - x' y'; eq. 35: B = (g/z_c)(x^2 - y^2) - (x'^2 - y'^2).
    const double a = w2 * position.x() * position.y() - velocity.x() * velocity.y();
    // (x - y)(x + y) rather than x^2 - y^2: exactly 0 when |x| = |y| even with fused multiply-adds.
    const double b = w2 * (position.x() - position.y()) * (position.x() + position.y()) -
                     (velocity.x() - velocity.y()) * (velocity.x() + velocity.y());
    if (b != 0.0)
    {
        return 0.5 * std::atan(2.0 * a / b);  // eq. 36
    }
    if (a != 0.0)
    {
        return detail::kPi / 4.0;  // eq. 37
    }
    return std::atan2(position.y(), position.x());  // eq. 38
}

double Lipm::hyperbolaResidual(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) const
{
    // Eq. 40: g x^2 / (2 z_c E_x) + g y^2 / (2 z_c E_y) + 1 = 0 in the symmetric frame.
    const double ex = orbitalEnergy({position.x(), velocity.x()});
    const double ey = orbitalEnergy({position.y(), velocity.y()});
    const double k = 0.5 * omega_ * omega_;
    return k * position.x() * position.x() / ex + k * position.y() * position.y() / ey + 1.0;
}

SteadyGait steadyGait(const Lipm& lipm, double stepLength, double footSeparation, double singleSupport,
                      double doubleSupport)
{
    detail::requireNonNegative("stepLength", stepLength);
    detail::requireNonNegative("footSeparation", footSeparation);
    detail::requirePositive("singleSupport", singleSupport);
    detail::requireNonNegative("doubleSupport", doubleSupport);
    const double tc = lipm.timeConstant();
    const double half = 0.5 * singleSupport / tc;  // T_s / (2 T_c)
    const double coth = std::cosh(half) / std::sinh(half);
    SteadyGait gait;
    // walking-math §2.2: V = (X/T_c) coth(T_s/2T_c) and s = 2X + V T_dbl, so X = s / (2 + coth T_dbl / T_c).
    gait.halfStride = stepLength / (2.0 + coth * doubleSupport / tc);
    gait.speed = gait.halfStride / tc * coth;
    // E_x = X^2 / (2 T_c^2 sinh^2(T_s/2T_c)) = v_min^2 / 2.
    gait.minimumSpeed = gait.halfStride / (tc * std::sinh(half));
    gait.energy = 0.5 * gait.minimumSpeed * gait.minimumSpeed;
    gait.meanSpeed = stepLength / (singleSupport + doubleSupport);
    // Lateral: y(t) = Y_m cosh((t - T_s/2)/T_c), Y_m = w / (2 cosh(T_s/2T_c) + sinh(T_s/2T_c) T_dbl/T_c).
    gait.lateralApex = footSeparation / (2.0 * std::cosh(half) + std::sinh(half) * doubleSupport / tc);
    gait.lateralEnd = gait.lateralApex * std::cosh(half);
    gait.lateralEndSpeed = gait.lateralApex * std::sinh(half) / tc;
    return gait;
}

}  // namespace throwkit::walking
