// throwkit::walking -- Kajita 2001 eq. 42/43 foot placement, corrected as in docs/walking-math.md §2.3.
#include <throwkit/walking/foot_placement.hpp>

#include "checks.hpp"

#include <cmath>

namespace throwkit::walking
{

FootPlacementLaw::FootPlacementLaw(const Lipm& lipm, double singleSupport, double positionWeight,
                                   double speedWeight)
    : lipm_(lipm), singleSupport_(singleSupport), a_(positionWeight), b_(speedWeight)
{
    detail::requirePositive("singleSupport", singleSupport);
    detail::requireNonNegative("positionWeight", positionWeight);
    detail::requireNonNegative("speedWeight", speedWeight);
    if (positionWeight + speedWeight <= 0.0)
    {
        throw WalkingInputError("positionWeight + speedWeight must be > 0 (both weights are 0)");
    }
    tc_ = lipm.timeConstant();
    c_ = std::cosh(singleSupport / tc_);  // C_T, Kajita eq. 41
    s_ = std::sinh(singleSupport / tc_);  // S_T
    dT_ = a_ * c_ * c_ + b_ * (s_ / tc_) * (s_ / tc_);  // D_T, Kajita eq. 42
}

double FootPlacementLaw::initialPosition(double targetPosition, double targetSpeed, double carriedSpeed) const
{
    // Corrected eq. 42 (docs/walking-math.md §2.3): v_f^(1) in the first bracket.
    return (a_ * c_ * (targetPosition - s_ * tc_ * carriedSpeed) +
            b_ * (s_ / tc_) * (targetSpeed - c_ * carriedSpeed)) /
           dT_;
}

double FootPlacementLaw::initialPositionAsPrinted(double targetPosition, double targetSpeed,
                                                  double carriedSpeed) const
{
    // Kajita eq. 42 as printed in seed 001: (x_d - S_T T_c v_d) in the first term.
    return (a_ * c_ * (targetPosition - s_ * tc_ * targetSpeed) +
            b_ * (s_ / tc_) * (targetSpeed - c_ * carriedSpeed)) /
           dT_;
}

AxisState FootPlacementLaw::finalState(double initialPosition, double carriedSpeed) const
{
    // Eq. 41: (x_f, v_f) = [[C, T_c S], [S/T_c, C]] (x_i, v_i).
    return {c_ * initialPosition + tc_ * s_ * carriedSpeed, s_ / tc_ * initialPosition + c_ * carriedSpeed};
}

double FootPlacementLaw::cost(double targetPosition, double targetSpeed, double initialPosition,
                              double carriedSpeed) const
{
    // N = a (x_d - x_f^(2))^2 + b (v_d - v_f^(2))^2 (definition corrected in docs/walking-math.md §2.7 item 6).
    const AxisState f = finalState(initialPosition, carriedSpeed);
    const double ex = targetPosition - f.position;
    const double ev = targetSpeed - f.velocity;
    return a_ * ex * ex + b_ * ev * ev;
}

double FootPlacementLaw::contraction() const
{
    // lambda = a C / D_T (docs/walking-math.md §2.3).
    return a_ * c_ / dT_;
}

double FootPlacementLaw::worldFoothold(double targetPosition, double targetSpeed, const AxisState& initial) const
{
    // Book form (docs/walking-math.md §2.3, PythonRobotics Bipedal/bipedal_planner/bipedal_planner.py).
    const double d = a_ * (c_ - 1.0) * (c_ - 1.0) + b_ * (s_ / tc_) * (s_ / tc_);
    const double ex = targetPosition - c_ * initial.position - tc_ * s_ * initial.velocity;
    const double ev = targetSpeed - s_ * initial.position / tc_ - c_ * initial.velocity;
    return -a_ * (c_ - 1.0) / d * ex - b_ * s_ / (tc_ * d) * ev;
}

}  // namespace throwkit::walking
