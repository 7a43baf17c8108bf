// throwkit::walking -- Kajita's foot-placement law (eq. 42, corrected) and its world-frame "book form".
#pragma once

#include <throwkit/walking/lipm.hpp>

namespace throwkit::walking
{

/// Foot placement that steers the CoM state at the end of the next single support towards a target (x_d, v_d)
/// along one axis of the local (support-foot) frame.
///
/// The next single support starts at (x_i^(2), v_f^(1)) measured from the new foot, v_f^(1) being the speed
/// carried through the constant-speed double support, and ends at (x_f, v_f)^(2) = M (x_i^(2), v_f^(1)) (eq. 41).
/// Minimising N = a (x_d - x_f^(2))^2 + b (v_d - v_f^(2))^2 over x_i^(2) gives
///
///     x_i^(2) = [ a C (x_d - S T_c v_f^(1)) + b (S/T_c)(v_d - C v_f^(1)) ] / D_T,   D_T = a C^2 + b (S/T_c)^2.
///
/// @par External documentation
/// Kajita et al. 2001 (seed 001), §4.2, eq. 42 and eq. 43, corrected as in docs/walking-math.md §2.3 and §2.7
/// items 6-7: the cost uses x_f^(2) (the paper prints x_i^(2)) and the first bracket uses v_f^(1) (the paper
/// prints v_d). The speed error contracts by lambda = a C / D_T per step.
class FootPlacementLaw
{
public:
    /// \param[in] lipm the pendulum. \param[in] singleSupport T_s [s], > 0.
    /// \param[in] positionWeight a >= 0. \param[in] speedWeight b >= 0; a + b > 0.
    /// \throws WalkingInputError naming `singleSupport`, `positionWeight` or `speedWeight`.
    FootPlacementLaw(const Lipm& lipm, double singleSupport, double positionWeight, double speedWeight);

    /// Corrected eq. 42: CoM position relative to the new foot at the start of its single support [m].
    /// \param[in] targetPosition x_d [m] and \param[in] targetSpeed v_d [m/s], wanted at the end of that support.
    /// \param[in] carriedSpeed v_f^(1) [m/s], speed at the end of the previous support (kept through the double
    /// support).
    double initialPosition(double targetPosition, double targetSpeed, double carriedSpeed) const;

    /// Eq. 42 exactly as printed (v_d in the first bracket); kept only to show the typo in tests
    /// (docs/walking-math.md §2.3: it misses x_d by 6.05 cm in the b = 0 case).
    double initialPositionAsPrinted(double targetPosition, double targetSpeed, double carriedSpeed) const;

    /// State at the end of the single support started at (x_i, v_f^(1)): eq. 41.
    AxisState finalState(double initialPosition, double carriedSpeed) const;

    /// The cost N = a (x_d - x_f)^2 + b (v_d - v_f)^2 for a given x_i (corrected definition, §2.7 item 6).
    double cost(double targetPosition, double targetSpeed, double initialPosition, double carriedSpeed) const;

    /// Speed-error contraction per step, lambda = a C / D_T (docs/walking-math.md §2.3).
    double contraction() const;

    /// Eq. 43: foothold in the old support frame, E = x_f^(1) + v_f^(1) T_dbl - x_i^(2) [m].
    static double foothold(double finalPosition, double carriedSpeed, double doubleSupport, double initialPosition)
    {
        return finalPosition + carriedSpeed * doubleSupport - initialPosition;
    }

    /// World-frame "book form" (as in PythonRobotics bipedal_planner, docs/walking-math.md §2.3): the ZMP p* that
    /// minimises a (x_d - x_f)^2 + b (v_d - v_f)^2 when the support starting at the world state (x_i, v_i) is
    /// taken on p* and the target x_d is a world coordinate:
    /// p* = -a (C-1)/D (x_d - C x_i - T_c S v_i) - b S/(T_c D) (v_d - S x_i/T_c - C v_i), D = a(C-1)^2 + b(S/T_c)^2.
    double worldFoothold(double targetPosition, double targetSpeed, const AxisState& initial) const;

    double positionWeight() const { return a_; }
    double speedWeight() const { return b_; }
    double singleSupport() const { return singleSupport_; }
    const Lipm& lipm() const { return lipm_; }

private:
    Lipm lipm_;
    double singleSupport_;
    double a_;
    double b_;
    double c_;   ///< C_T = cosh(T_s/T_c)
    double s_;   ///< S_T = sinh(T_s/T_c)
    double tc_;  ///< T_c
    double dT_;  ///< D_T = a C^2 + b (S/T_c)^2
};

}  // namespace throwkit::walking
