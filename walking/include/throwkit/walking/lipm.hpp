// throwkit::walking -- the (3D) linear inverted pendulum: closed-form propagation, orbital energy, the eq. 41
// transfer matrix, the capture point (DCM) and the steady periodic gait.
#pragma once

#include <Eigen/Core>

namespace throwkit::walking
{

/// Gravity used by every default in this module [m/s^2] (docs/walking-math.md §2.1 computes with g = 9.81).
inline constexpr double kDefaultGravity = 9.81;

/// Position and velocity along one horizontal axis.
struct AxisState
{
    double position = 0.0;  ///< [m]
    double velocity = 0.0;  ///< [m/s]
};

/// The Linear Inverted Pendulum Mode on a horizontal constraint plane: x'' = (g/z_c)(x - p) on each horizontal
/// axis independently, with p the ZMP.
///
/// @par External documentation
/// S. Kajita, F. Kanehiro, K. Kaneko, K. Yokoi, H. Hirukawa, "The 3D Linear Inverted Pendulum Mode: A simple
/// modeling for a biped walking pattern generation", IROS 2001 (seed 001): eqs. 16-17 (dynamics), 20-21 (free
/// motion), 28-29 (orbital energy), 30-32 (rotated energies), 33-38 (axis of symmetry), 40 (orbit), 41 (transfer
/// matrix). T_c = sqrt(z_c/g) is used but never defined in the paper (docs/walking-math.md §2.7 item 5).
/// Erbatur & Kurt (seed 000) eqs. 3-4 give the same model as p = c - (z_c/g) c''.
class Lipm
{
public:
    /// \param[in] comHeight z_c, height of the constraint plane above the ground [m], > 0.
    /// \param[in] gravity g [m/s^2], > 0.
    /// \throws WalkingInputError naming `comHeight` or `gravity` when either is not a positive finite number.
    explicit Lipm(double comHeight, double gravity = kDefaultGravity);

    double comHeight() const { return comHeight_; }
    double gravity() const { return gravity_; }
    /// T_c = sqrt(z_c/g) [s] (docs/walking-math.md §2.7 item 5).
    double timeConstant() const { return timeConstant_; }
    /// omega = 1/T_c = sqrt(g/z_c) [1/s] (Erbatur & Kurt's "omega_n", corrected in docs/walking-math.md §2.7).
    double omega() const { return omega_; }

    /// Horizontal CoM acceleration x'' = (g/z_c)(x - p) [m/s^2] (Kajita eqs. 16-17 with u = -m g p).
    /// \param[in] position CoM coordinate x [m]. \param[in] zmp ZMP coordinate p [m].
    double acceleration(double position, double zmp) const { return omega_ * omega_ * (position - zmp); }

    /// Closed-form motion with the ZMP held at a point: x(t) - p = (x0 - p) cosh(t/T_c) + T_c v0 sinh(t/T_c),
    /// v(t) = ((x0 - p)/T_c) sinh(t/T_c) + v0 cosh(t/T_c) (Kajita eqs. 20-21 solved, docs/walking-math.md §2.1).
    /// \param[in] state CoM state at t = 0. \param[in] zmp ZMP coordinate p [m]. \param[in] t elapsed time [s].
    AxisState propagate(const AxisState& state, double zmp, double t) const;

    /// Closed-form motion with a ZMP moving linearly, p(t) = p0 + pRate t: e = x - p obeys e'' = e/T_c^2, so
    /// x(t) = p(t) + e0 cosh(t/T_c) + T_c (v0 - pRate) sinh(t/T_c) (the §2.1 solution applied to e).
    /// \param[in] state CoM state at t = 0. \param[in] zmp0 p(0) [m]. \param[in] zmpRate dp/dt [m/s].
    /// \param[in] t elapsed time [s].
    AxisState propagateLinearZmp(const AxisState& state, double zmp0, double zmpRate, double t) const;

    /// Orbital energy E = v^2/2 - (g/(2 z_c)) (x - p)^2 [m^2/s^2] (Kajita eqs. 28-29), conserved while the
    /// ZMP stays at p. \param[in] state CoM state. \param[in] zmp ZMP coordinate p [m].
    double orbitalEnergy(const AxisState& state, double zmp = 0.0) const;

    /// Eq. 41 transfer matrix [[C, T_c S], [S/T_c, C]], C = cosh(T/T_c), S = sinh(T/T_c): (x_f, v_f) =
    /// M (x_i, v_i) with the ZMP at the origin. det M = C^2 - S^2 = 1 (docs/walking-math.md §2.1).
    /// \param[in] duration T [s] (the single support time T_s in the paper).
    Eigen::Matrix2d transferMatrix(double duration) const;

    /// Capture point, the divergent component of motion xi = x + T_c v [m]: holding the ZMP at xi brings the
    /// CoM to rest there, and xi' = (xi - p)/T_c (the unstable half of the §2.1 solution).
    /// \param[in] state CoM state.
    double capturePoint(const AxisState& state) const { return state.position + timeConstant_ * state.velocity; }

    /// Orbital energies in a frame rotated by theta: returns (E'_x, E'_y) of Kajita eqs. 30-31; their sum equals
    /// E_x + E_y for every theta (eq. 32). ZMP at the origin.
    /// \param[in] position CoM (x, y) [m]. \param[in] velocity CoM (x', y') [m/s]. \param[in] theta [rad].
    Eigen::Vector2d rotatedEnergies(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                                    double theta) const;

    /// Angle of the orbit's axis of symmetry, Kajita eqs. 33-38: theta = atan(2A/B)/2 with
    /// A = (g/z_c) x y - x' y' (eq. 34) and B = (g/z_c)(x^2 - y^2) - (x'^2 - y'^2) (eq. 35); pi/4 when B = 0 and
    /// A != 0 (eq. 37); atan2(y, x) when both vanish (eq. 38). ZMP at the origin. [rad]
    double symmetryAxis(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) const;

    /// Residual of the eq. 40 hyperbola g x^2/(2 z_c E_x) + g y^2/(2 z_c E_y) + 1 for a state expressed in its own
    /// symmetric frame (zero when the state lies on its orbit; E_x and E_y computed from the state).
    double hyperbolaResidual(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) const;

private:
    double comHeight_;
    double gravity_;
    double timeConstant_;
    double omega_;
};

/// The symmetric periodic gait a correct generator must reproduce (docs/walking-math.md §2.2): the CoM runs from
/// -X to +X over the support foot in T_s, then moves at constant speed V through the double support T_dbl.
struct SteadyGait
{
    double halfStride = 0.0;       ///< X [m]: CoM from -X to +X over the support foot, X (1 + C) = T_c S V.
    double speed = 0.0;            ///< V [m/s] at the support exchange, V = (X/T_c) coth(T_s/(2 T_c)).
    double energy = 0.0;           ///< E_x = X^2 / (2 T_c^2 sinh^2(T_s/(2 T_c))) [m^2/s^2].
    double minimumSpeed = 0.0;     ///< v_min = sqrt(2 E_x), speed at mid-stance [m/s].
    double meanSpeed = 0.0;        ///< s / (T_s + T_dbl) [m/s].
    double lateralApex = 0.0;      ///< Y_m = w / (2 cosh(T_s/(2T_c)) + sinh(T_s/(2T_c)) T_dbl/T_c) [m].
    double lateralEnd = 0.0;       ///< y_d = Y_m cosh(T_s/(2 T_c)) [m], |y| of the CoM from the support foot at
                                   ///< both ends of the single support.
    double lateralEndSpeed = 0.0;  ///< v_yd = Y_m sinh(T_s/(2 T_c)) / T_c [m/s].
};

/// Steady gait for a step of length s and foot-centre separation w (docs/walking-math.md §2.2; derived from
/// Kajita eq. 41 with the paper's constant-speed double support).
/// \param[in] lipm the pendulum. \param[in] stepLength s [m], >= 0. \param[in] footSeparation w [m], >= 0.
/// \param[in] singleSupport T_s [s], > 0. \param[in] doubleSupport T_dbl [s], >= 0.
/// \throws WalkingInputError naming the parameter that is out of range.
SteadyGait steadyGait(const Lipm& lipm, double stepLength, double footSeparation, double singleSupport,
                      double doubleSupport);

}  // namespace throwkit::walking
