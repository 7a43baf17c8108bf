// LIPM core: closed form vs numerical integration, orbital energy, eq. 41, capture point, eqs. 30-40, and the
// steady gait of docs/walking-math.md §2.1-2.2 (tolerances of §2.8 items 1-2).
#include <throwkit/walking/errors.hpp>
#include <throwkit/walking/lipm.hpp>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace tw = throwkit::walking;

namespace
{

constexpr double kPaperComHeight = 0.542;  // Kajita §5
constexpr double kTs = 0.4;                // Kajita Fig. 5
constexpr double kTdbl = 0.1;

/// Classic RK4 on x'' = (g/z_c)(x - p), independent of the closed form.
tw::AxisState integrateRk4(const tw::Lipm& lipm, tw::AxisState s, double zmp, double duration, double dt)
{
    const double w2 = lipm.gravity() / lipm.comHeight();
    const int n = static_cast<int>(std::lround(duration / dt));
    auto f = [&](double x, double v) { return std::pair<double, double>{v, w2 * (x - zmp)}; };
    for (int i = 0; i < n; ++i)
    {
        const auto k1 = f(s.position, s.velocity);
        const auto k2 = f(s.position + 0.5 * dt * k1.first, s.velocity + 0.5 * dt * k1.second);
        const auto k3 = f(s.position + 0.5 * dt * k2.first, s.velocity + 0.5 * dt * k2.second);
        const auto k4 = f(s.position + dt * k3.first, s.velocity + dt * k3.second);
        s.position += dt / 6.0 * (k1.first + 2.0 * k2.first + 2.0 * k3.first + k4.first);
        s.velocity += dt / 6.0 * (k1.second + 2.0 * k2.second + 2.0 * k3.second + k4.second);
    }
    return s;
}

}  // namespace

TEST(Lipm, PaperConstants)
{
    // walking-math §2.1: z_c = 0.542 m, g = 9.81 -> T_c = 0.235053 s, C_T = 2.832940, S_T = 2.650575.
    const tw::Lipm lipm(kPaperComHeight);
    EXPECT_NEAR(lipm.timeConstant(), 0.235053, 5e-7);
    EXPECT_NEAR(lipm.omega() * lipm.timeConstant(), 1.0, 1e-15);
    const Eigen::Matrix2d m = lipm.transferMatrix(kTs);
    EXPECT_NEAR(m(0, 0), 2.832940, 5e-7);
    EXPECT_NEAR(m(1, 1), 2.832940, 5e-7);
    EXPECT_NEAR(m(0, 1), lipm.timeConstant() * 2.650575, 5e-7);
    EXPECT_NEAR(m(1, 0), 2.650575 / lipm.timeConstant(), 5e-6);
}

TEST(Lipm, ClosedFormMatchesRk4)
{
    // walking-math §2.1: RK4 (dt = 1e-4) matches the closed form to 7e-16 after T_s.
    const tw::Lipm lipm(kPaperComHeight);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> pos(-0.1, 0.1);
    std::uniform_real_distribution<double> vel(-0.5, 0.5);
    for (int trial = 0; trial < 20; ++trial)
    {
        const tw::AxisState s0{pos(rng), vel(rng)};
        const double zmp = pos(rng);
        const tw::AxisState exact = lipm.propagate(s0, zmp, kTs);
        const tw::AxisState numeric = integrateRk4(lipm, s0, zmp, kTs, 1e-4);
        EXPECT_NEAR(exact.position, numeric.position, 1e-12);
        EXPECT_NEAR(exact.velocity, numeric.velocity, 1e-12);
    }
}

TEST(Lipm, LinearZmpClosedFormSatisfiesTheDynamics)
{
    // With p(t) = p0 + r t the closed form must satisfy x'' = (g/z_c)(x - p) (checked by central differences of
    // the velocity) and start from the given state.
    const tw::Lipm lipm(0.7);
    const tw::AxisState s0{0.03, -0.2};
    const double p0 = -0.02;
    const double rate = 0.15;
    const tw::AxisState at0 = lipm.propagateLinearZmp(s0, p0, rate, 0.0);
    EXPECT_NEAR(at0.position, s0.position, 1e-15);
    EXPECT_NEAR(at0.velocity, s0.velocity, 1e-15);
    const double h = 1e-5;
    for (double t = 0.05; t < 0.5; t += 0.05)
    {
        const tw::AxisState s = lipm.propagateLinearZmp(s0, p0, rate, t);
        const double accel = (lipm.propagateLinearZmp(s0, p0, rate, t + h).velocity -
                              lipm.propagateLinearZmp(s0, p0, rate, t - h).velocity) /
                             (2.0 * h);
        EXPECT_NEAR(accel, lipm.acceleration(s.position, p0 + rate * t), 1e-8);
        const double speed = (lipm.propagateLinearZmp(s0, p0, rate, t + h).position -
                              lipm.propagateLinearZmp(s0, p0, rate, t - h).position) /
                             (2.0 * h);
        EXPECT_NEAR(speed, s.velocity, 1e-9);
    }
    // rate = 0 is the point-ZMP solution.
    const tw::AxisState a = lipm.propagateLinearZmp(s0, p0, 0.0, 0.3);
    const tw::AxisState b = lipm.propagate(s0, p0, 0.3);
    EXPECT_NEAR(a.position, b.position, 1e-15);
    EXPECT_NEAR(a.velocity, b.velocity, 1e-15);
}

TEST(Lipm, OrbitalEnergyIsConserved)
{
    // Kajita eqs. 28-29; walking-math §2.8 item 1: conserved to 1e-12 relative.
    const tw::Lipm lipm(kPaperComHeight);
    const tw::AxisState s0{-0.05, 0.4};
    const double zmp = 0.01;
    const double e0 = lipm.orbitalEnergy(s0, zmp);
    const double scale = 0.5 * s0.velocity * s0.velocity +
                         0.5 * lipm.omega() * lipm.omega() * (s0.position - zmp) * (s0.position - zmp);
    for (double t = 0.0; t <= 1.0; t += 0.01)
    {
        EXPECT_NEAR(lipm.orbitalEnergy(lipm.propagate(s0, zmp, t), zmp), e0, 1e-12 * scale * std::cosh(2.0 * t * lipm.omega()));
    }
}

TEST(Lipm, TransferMatrixPreservesAreaAndEnergy)
{
    const tw::Lipm lipm(kPaperComHeight);
    for (double t : {0.1, 0.4, 1.0, 2.0})
    {
        const Eigen::Matrix2d m = lipm.transferMatrix(t);
        // C^2 - S^2 = 1 (walking-math §2.8 item 1: to 1e-12 at T_s; for longer times the cancellation of C^2
        // costs eps C^2).
        const double roundoff = std::max(1e-12, 8.0 * 2.2e-16 * m(0, 0) * m(0, 0));
        EXPECT_NEAR(m.determinant(), 1.0, roundoff);
        const Eigen::Vector2d s0(0.02, -0.3);
        const Eigen::Vector2d s1 = m * s0;
        EXPECT_NEAR(lipm.orbitalEnergy({s1.x(), s1.y()}), lipm.orbitalEnergy({s0.x(), s0.y()}),
                    roundoff * 0.05);
        const tw::AxisState p = lipm.propagate({s0.x(), s0.y()}, 0.0, t);
        EXPECT_NEAR(p.position, s1.x(), 1e-15);
        EXPECT_NEAR(p.velocity, s1.y(), 1e-14);
    }
}

TEST(Lipm, CapturePointBringsTheComToRest)
{
    // Holding the ZMP at xi = x + T_c v: x(t) - xi = (x0 - xi) e^{-t/T_c} and v -> 0.
    const tw::Lipm lipm(kPaperComHeight);
    const tw::AxisState s0{0.01, 0.35};
    const double xi = lipm.capturePoint(s0);
    EXPECT_NEAR(xi, 0.01 + 0.35 * lipm.timeConstant(), 1e-15);
    for (double t = 0.0; t <= 2.0; t += 0.1)
    {
        const tw::AxisState s = lipm.propagate(s0, xi, t);
        EXPECT_NEAR(s.position - xi, (s0.position - xi) * std::exp(-t / lipm.timeConstant()), 1e-13);
        EXPECT_NEAR(lipm.capturePoint(s), xi, 1e-13);
    }
    // Any other ZMP lets xi diverge: xi(t) - p = (xi0 - p) e^{t/T_c}.
    const double p = xi - 0.01;
    const tw::AxisState s = lipm.propagate(s0, p, 0.5);
    EXPECT_NEAR(lipm.capturePoint(s) - p, 0.01 * std::exp(0.5 / lipm.timeConstant()), 1e-13);
}

TEST(Lipm, RotatedEnergiesSumIsInvariant)
{
    // Kajita eq. 32.
    const tw::Lipm lipm(kPaperComHeight);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (int i = 0; i < 50; ++i)
    {
        const Eigen::Vector2d x(u(rng), u(rng));
        const Eigen::Vector2d v(u(rng), u(rng));
        const double total = lipm.orbitalEnergy({x.x(), v.x()}) + lipm.orbitalEnergy({x.y(), v.y()});
        const Eigen::Vector2d e = lipm.rotatedEnergies(x, v, 10.0 * u(rng));
        EXPECT_NEAR(e.sum(), total, 1e-14);
    }
}

TEST(Lipm, SymmetryAxisAndHyperbola)
{
    // walking-math §2.1: a state on x = v0 Tc sinh(tau), y = y0 cosh(tau) rotated by phi = 0.3 gives theta = 0.3
    // from eq. 36; the eq. 40 residual vanishes in the symmetric frame.
    const tw::Lipm lipm(kPaperComHeight);
    const double tc = lipm.timeConstant();
    const double v0 = 0.3;
    const double y0 = 0.04;
    for (double tau : {-0.8, -0.2, 0.3, 0.9})
    {
        const Eigen::Vector2d x(v0 * tc * std::sinh(tau), y0 * std::cosh(tau));
        const Eigen::Vector2d v(v0 * std::cosh(tau), y0 / tc * std::sinh(tau));
        EXPECT_NEAR(lipm.hyperbolaResidual(x, v), 0.0, 1e-12);
        const double phi = 0.3;
        Eigen::Matrix2d r;
        r << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
        EXPECT_NEAR(lipm.symmetryAxis(r * x, r * v), phi, 1e-12);
        EXPECT_NEAR(lipm.symmetryAxis(x, v), 0.0, 1e-12);
    }
    // Eq. 37: B = 0, A != 0 (at rest on the diagonal) gives pi/4; eq. 38: A = B = 0 gives atan2(y, x).
    EXPECT_DOUBLE_EQ(lipm.symmetryAxis({0.1, 0.1}, {0.0, 0.0}), std::atan2(1.0, 1.0));
    EXPECT_DOUBLE_EQ(lipm.symmetryAxis({0.0, 0.0}, {0.0, 0.0}), 0.0);
    // At rest on the x axis: A = 0, B > 0 -> theta = 0.
    EXPECT_DOUBLE_EQ(lipm.symmetryAxis({0.1, 0.0}, {0.0, 0.0}), 0.0);
}

TEST(SteadyGait, PublishedNumbers)
{
    // walking-math §2.2: s = 0.15 m, w = 0.12 m, T_s/T_dbl = 0.4/0.1, z_c = 0.542 m.
    const tw::Lipm lipm(kPaperComHeight);
    const tw::SteadyGait g = tw::steadyGait(lipm, 0.15, 0.12, kTs, kTdbl);
    EXPECT_NEAR(g.halfStride, 0.057357, 5e-7);
    EXPECT_NEAR(g.speed, 0.352867, 5e-7);
    EXPECT_NEAR(g.energy, 0.032485, 5e-7);
    EXPECT_NEAR(g.minimumSpeed, 0.254894, 5e-7);
    EXPECT_NEAR(g.meanSpeed, 0.30, 1e-15);
    EXPECT_NEAR(g.lateralApex, 0.03778, 5e-6);
    EXPECT_NEAR(g.lateralEnd, 0.05231, 5e-6);
    EXPECT_NEAR(g.lateralEndSpeed, 0.15388, 5e-6);
}

TEST(SteadyGait, IsAFixedPointOfTheStepMap)
{
    // walking-math §2.8 item 2: (x_i, v_i) = (-X, V) -> (x_f, v_f) = (X, V) to 1e-12; the double support then
    // carries the CoM to -X from the next foot; laterally y_d/v_yd repeat with alternating sign.
    const tw::Lipm lipm(kPaperComHeight);
    for (double s : {0.0, 0.1, 0.15, 0.3})
    {
        for (double w : {0.08, 0.12, 0.2})
        {
            const tw::SteadyGait g = tw::steadyGait(lipm, s, w, kTs, kTdbl);
            const tw::AxisState xf = lipm.propagate({-g.halfStride, g.speed}, 0.0, kTs);
            EXPECT_NEAR(xf.position, g.halfStride, 1e-12);
            EXPECT_NEAR(xf.velocity, g.speed, 1e-12);
            EXPECT_NEAR(xf.position + xf.velocity * kTdbl - s, -g.halfStride, 1e-12);
            // Right support, CoM on its left: starts at y_d moving towards the foot, ends at y_d moving away.
            const tw::AxisState yf = lipm.propagate({g.lateralEnd, -g.lateralEndSpeed}, 0.0, kTs);
            EXPECT_NEAR(yf.position, g.lateralEnd, 1e-12);
            EXPECT_NEAR(yf.velocity, g.lateralEndSpeed, 1e-12);
            // Through the double support to the left foot at +w: there it is y_d on the foot's right.
            EXPECT_NEAR(yf.position + yf.velocity * kTdbl - w, -g.lateralEnd, 1e-12);
            // Mid-stance: y = Y_m, x' = v_min.
            const tw::AxisState ym = lipm.propagate({g.lateralEnd, -g.lateralEndSpeed}, 0.0, 0.5 * kTs);
            EXPECT_NEAR(ym.position, g.lateralApex, 1e-12);
            EXPECT_NEAR(ym.velocity, 0.0, 1e-12);
            const tw::AxisState xm = lipm.propagate({-g.halfStride, g.speed}, 0.0, 0.5 * kTs);
            EXPECT_NEAR(xm.position, 0.0, 1e-12);
            EXPECT_NEAR(xm.velocity, g.minimumSpeed, 1e-12);
        }
    }
}

TEST(Lipm, RejectsNonPositiveHeightAndGravity)
{
    EXPECT_THROW(tw::Lipm(0.0), tw::WalkingInputError);
    EXPECT_THROW(tw::Lipm(-0.5), tw::WalkingInputError);
    EXPECT_THROW(tw::Lipm(std::nan("")), tw::WalkingInputError);
    EXPECT_THROW(tw::Lipm(0.5, 0.0), tw::WalkingInputError);
    EXPECT_THROW(tw::steadyGait(tw::Lipm(0.5), 0.1, 0.1, 0.0, 0.1), tw::WalkingInputError);
    EXPECT_THROW(tw::steadyGait(tw::Lipm(0.5), 0.1, 0.1, 0.4, -0.1), tw::WalkingInputError);
    try
    {
        tw::Lipm bad(-1.0);
        FAIL() << "no throw";
    }
    catch (const tw::WalkingInputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("comHeight"), std::string::npos) << e.what();
    }
}
