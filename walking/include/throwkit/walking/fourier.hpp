// throwkit::walking -- Erbatur & Kurt natural-ZMP references: Fourier-series CoM with Lanczos sigma smoothing,
// and the exact periodic closed forms.
#pragma once

#include <throwkit/walking/lipm.hpp>
#include <throwkit/walking/lipm_walk.hpp>
#include <throwkit/walking/pattern.hpp>
#include <throwkit/walking/support_polygon.hpp>

#include <vector>

namespace throwkit::walking
{

/// How the Fourier coefficients are weighted.
enum class SigmaMode : unsigned char
{
    None,     ///< plain truncated series (Gibbs overshoot about 8.95% of each jump)
    Lanczos,  ///< classic Lanczos sigma_n = sinc(n pi/(N+1)) (overshoot about 1.19%)
    Fixed,    ///< sigma_n = sinc(n pi/d) with a fixed d: double support of 2 T0/d (Erbatur & Kurt eqs. 7-8)
};

/// Parameters of the natural-ZMP reference (symbols of Erbatur & Kurt Fig. 3 and docs/walking-math.md §2.5).
/// Defaults: the §2.5 reading of Table II (T0 = 1.5 s, B = 0.105 m for the reported 7 cm/s, A = 0.05 m) with the
/// §2.5 assumptions z_c = 0.7 m and b = 0.03 m, and d = 10 (double support 0.3 s, §2.6).
struct NaturalZmpParameters
{
    double stepTime = 1.5;     ///< T0, one step = half the walk cycle [s]
    double stepLength = 0.105; ///< B [m]
    double zmpTravel = 0.03;   ///< b, half the ZMP travel under the sole [m] (heel to toe = 2b)
    double zmpLateral = 0.05;  ///< A, half the lateral ZMP distance [m]
    double comHeight = 0.7;    ///< z_c [m]
    double gravity = kDefaultGravity;
    int terms = 101;           ///< N: harmonics n = 1 .. N
    SigmaMode sigma = SigmaMode::Fixed;
    double sigmaD = 10.0;      ///< d of sinc(n pi/d) (SigmaMode::Fixed only), > 0
};

/// Natural ZMP references under the LIPM. Foot k is centred at x = k B and supports on (k T0, (k+1) T0); the
/// ZMP runs heel to toe, p_x = k B - b + 2 b (t - k T0)/T0, and laterally p_y = (-1)^k A (k even: left foot).
///
///     p_x(t) = (B/T0)(t - T0/2) + sum_n (B-2b)(1+cos n pi)/(n pi) sigma_n sin(n pi t/T0)
///     p_y(t) = sum_n 2A(1-cos n pi)/(n pi) sigma_n sin(n pi t/T0)
///     c_n    = p_n omega^2 / (omega^2 + (n pi/T0)^2)        (each harmonic through p = c - c''/omega^2)
///
/// @par External documentation
/// K. Erbatur, O. Kurt, "Humanoid Walking Robot Control with Natural ZMP References" (seed 000): eqs. 5-6 (CoM
/// series) and 7-8 (sigma-smoothed), corrected as in docs/walking-math.md §2.7 (omega = sqrt(g/z_c) does not depend
/// on n; eq. 7 has a spurious factor B; sinc is the unnormalised sin(x)/x). The exact periodic solutions
/// c_y = (-1)^k A [1 - cosh(omega(tau - T0/2))/cosh(omega T0/2)] and
/// c_x = kB + (2b/T0)(tau - T0/2) + (B-2b) sinh(omega(tau - T0/2))/(2 sinh(omega T0/2)) are walking-math §2.5;
/// with sigma they are box-filtered over +-T0/d (§2.6: the sigma-weighted sum is exactly that moving average).
class NaturalZmpFourier
{
public:
    /// \throws WalkingInputError naming `stepTime`, `comHeight`, `terms`, `sigmaD`, ... when out of range.
    explicit NaturalZmpFourier(const NaturalZmpParameters& parameters);

    /// Truncated series (with sigma) at time t [s]: CoM, its derivatives (analytic) and the ZMP.
    void evaluate(double t, ComState& out) const;
    /// The same quantities from the exact periodic closed forms (box-filtered over +-halfWindow()).
    void evaluateExact(double t, ComState& out) const;

    /// sigma_n for n >= 1 (1 for SigmaMode::None).
    double sigma(int n) const;
    /// Half width of the moving-average window equivalent to sigma: T0/d, T0/(N+1) or 0 [s].
    double halfWindow() const { return halfWindow_; }
    /// Double support created by the smoothing, 2 T0/d (walking-math §2.6) [s].
    double doubleSupportDuration() const { return 2.0 * halfWindow_; }
    /// Unnormalised sinc(x) = sin(x)/x, sinc(0) = 1 (walking-math §2.6: not numpy's sin(pi x)/(pi x)).
    static double sinc(double x);

    const NaturalZmpParameters& parameters() const { return p_; }
    double omega() const { return omega_; }

private:
    NaturalZmpParameters p_;
    double omega_;
    double halfWindow_;
    std::vector<double> zmpX_;  ///< sigma_n times the p_x coefficient (0 for odd n)
    std::vector<double> zmpY_;  ///< sigma_n times the p_y coefficient (0 for even n)
    std::vector<double> gain_;  ///< omega^2 / (omega^2 + Omega_n^2)
};

/// CoM trajectory from NaturalZmpFourier on [0, duration].
class FourierComTrajectory : public ComTrajectory
{
public:
    FourierComTrajectory(const NaturalZmpFourier& fourier, double duration, bool exact)
        : fourier_(fourier), duration_(duration), exact_(exact)
    {
    }
    void evaluate(double t, ComState& out) const override;
    double duration() const override { return duration_; }
    const NaturalZmpFourier& fourier() const { return fourier_; }

private:
    NaturalZmpFourier fourier_;
    double duration_;
    bool exact_;
};

/// Options of the Fourier walk.
struct FourierWalkOptions
{
    NaturalZmpParameters zmp;
    int steps = 10;                ///< steps of T0 each, >= 1
    double footSeparation = 0.08;  ///< lateral distance of the foot centres [m] (Erbatur & Kurt Table II)
    double stepHeight = 0.02;      ///< swing apex [m] (Erbatur & Kurt Table II)
    FootGeometry foot{0.25, 0.12}; ///< sole [m] (Erbatur & Kurt Table I, foot 0.25 x 0.12 x 0.1)
    bool exact = false;            ///< use the closed forms instead of the series
    /// Leg reach check (LegGeometry semantics); off by default because seed 000 gives no leg lengths.
    LegGeometry leg{0.0, 0.0, 0.0};
};

/// A straight periodic walk from the natural-ZMP references on [0, steps T0]. The walk is the steady periodic
/// gait of the paper (it starts and ends in motion: the series has no start or stop). Foot k (k = -1 .. steps)
/// sits at (k B, +-w/2); single support on foot k lasts [k T0 + h, (k+1) T0 - h] with h = halfWindow(), during
/// which foot k+1 swings from foot k-1; double supports are the smoothing windows around k T0.
/// \throws WalkingInputError naming the parameter.
WalkingPattern generateFourierWalk(const FourierWalkOptions& options);

}  // namespace throwkit::walking
