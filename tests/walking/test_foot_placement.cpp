// Kajita eq. 42/43 foot placement, corrected: limit cases, steady state, contraction ratio, and the printed
// typo (docs/walking-math.md §2.3, §2.8 item 3).
#include <throwkit/walking/errors.hpp>
#include <throwkit/walking/foot_placement.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tw = throwkit::walking;

namespace
{

constexpr double kTs = 0.4;
constexpr double kTdbl = 0.1;

tw::Lipm paperLipm() { return tw::Lipm(0.542); }

tw::SteadyGait paperGait() { return tw::steadyGait(paperLipm(), 0.15, 0.12, kTs, kTdbl); }

}  // namespace

TEST(FootPlacement, PositionOnlyHitsTheTargetPosition)
{
    // b = 0: x_f^(2) = x_d exactly, whatever the incoming speed.
    const tw::FootPlacementLaw law(paperLipm(), kTs, 1.0, 0.0);
    for (double vf : {-0.2, 0.0, 0.3, 0.45, 0.8})
    {
        for (double xd : {-0.05, 0.0, 0.057, 0.1})
        {
            const double xi = law.initialPosition(xd, 0.3, vf);
            EXPECT_NEAR(law.finalState(xi, vf).position, xd, 1e-15);
        }
    }
}

TEST(FootPlacement, SpeedOnlyIsDeadbeatOnSpeed)
{
    // a = 0: v_f^(2) = v_d exactly; b/a = 1e6: |v_f - v_d| < 1e-8; x_i -> T_c (v_d - C v_f)/S.
    const tw::Lipm lipm = paperLipm();
    const double tc = lipm.timeConstant();
    const double c = std::cosh(kTs / tc);
    const double s = std::sinh(kTs / tc);
    const tw::FootPlacementLaw deadbeat(lipm, kTs, 0.0, 1.0);
    const tw::FootPlacementLaw nearly(lipm, kTs, 1.0, 1e6);
    for (double vf : {0.0, 0.2, 0.45})
    {
        for (double vd : {-0.1, 0.2, 0.35})
        {
            const double xi = deadbeat.initialPosition(0.05, vd, vf);
            EXPECT_NEAR(deadbeat.finalState(xi, vf).velocity, vd, 1e-14);
            EXPECT_NEAR(xi, tc * (vd - c * vf) / s, 1e-15);
        }
    }
    // b/a = 1e6 with the steady-gait targets (X, V) of walking-math §2.3: |v_f - v_d| < 1e-8.
    const tw::SteadyGait g = paperGait();
    for (double vf : {0.0, 0.2, 0.45})
    {
        const double xi = nearly.initialPosition(g.halfStride, g.speed, vf);
        EXPECT_LT(std::abs(nearly.finalState(xi, vf).velocity - g.speed), 1e-8) << vf;
    }
    EXPECT_NEAR(deadbeat.contraction(), 0.0, 1e-15);
}

TEST(FootPlacement, EqualWeightsMinimiseTheCost)
{
    // a = b: neither target is met, but N is at its minimum (a +-1e-4 perturbation of x_i increases it).
    const tw::FootPlacementLaw law(paperLipm(), kTs, 1.0, 1.0);
    const double xd = 0.057;
    const double vd = 0.35;
    const double vf = 0.45;
    const double xi = law.initialPosition(xd, vd, vf);
    const tw::AxisState f = law.finalState(xi, vf);
    EXPECT_GT(std::abs(f.position - xd), 1e-3);
    EXPECT_GT(std::abs(f.velocity - vd), 1e-4);
    const double n0 = law.cost(xd, vd, xi, vf);
    EXPECT_GT(law.cost(xd, vd, xi + 1e-4, vf), n0);
    EXPECT_GT(law.cost(xd, vd, xi - 1e-4, vf), n0);
    // dN/dx_i = 0 at the minimum (central difference).
    const double h = 1e-6;
    EXPECT_NEAR((law.cost(xd, vd, xi + h, vf) - law.cost(xd, vd, xi - h, vf)) / (2.0 * h), 0.0, 1e-9);
}

TEST(FootPlacement, SteadyStateReturnsMinusX)
{
    // v_f^(1) = V with targets (X, V): x_i = -X for any (a, b) (walking-math §2.3: error <= 1.4e-17).
    const tw::SteadyGait g = paperGait();
    for (auto [a, b] : {std::pair{1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {10.0, 1.0}, {1.0, 1e6}, {0.3, 7.0}})
    {
        const tw::FootPlacementLaw law(paperLipm(), kTs, a, b);
        EXPECT_NEAR(law.initialPosition(g.halfStride, g.speed, g.speed), -g.halfStride, 1e-16) << a << "," << b;
        // Eq. 43: the foothold is s ahead of the previous one.
        EXPECT_NEAR(tw::FootPlacementLaw::foothold(g.halfStride, g.speed, kTdbl, -g.halfStride), 0.15, 1e-15);
    }
}

TEST(FootPlacement, ContractionRatio)
{
    // lambda = a C / D_T: 1/C = 0.35299 (b = 0), 0.02096 (a = b = 1), 0.13658 (a = 10, b = 1), 0 (b >> a).
    struct Case
    {
        double a, b, lambda;
    };
    const Case cases[] = {{1.0, 0.0, 0.35299}, {1.0, 1.0, 0.02096}, {10.0, 1.0, 0.13658}, {1.0, 1e6, 0.0}};
    const tw::SteadyGait g = paperGait();
    for (const Case& c : cases)
    {
        const tw::FootPlacementLaw law(paperLipm(), kTs, c.a, c.b);
        EXPECT_NEAR(law.contraction(), c.lambda, 5e-6);
        // Closed loop, step to step: the speed error shrinks by exactly lambda (the map is affine).
        double vf = g.speed + 0.1;
        for (int step = 0; step < 4; ++step)
        {
            const double xi = law.initialPosition(g.halfStride, g.speed, vf);
            const double next = law.finalState(xi, vf).velocity;
            if (c.lambda > 0.0)
            {
                EXPECT_NEAR((next - g.speed) / (vf - g.speed), law.contraction(), 1e-9);
            }
            else
            {
                EXPECT_NEAR(next - g.speed, 0.0, 1e-6);
            }
            vf = next;
            if (std::abs(vf - g.speed) < 1e-9)
            {
                break;
            }
        }
    }
}

TEST(FootPlacement, PrintedEquationMissesTheTarget)
{
    // walking-math §2.3: with b = 0, v_f^(1) = 0.45 m/s and the (X, V) targets, the printed eq. 42 misses x_d
    // by 6.05 cm; the corrected one hits it.
    const tw::SteadyGait g = paperGait();
    const tw::FootPlacementLaw law(paperLipm(), kTs, 1.0, 0.0);
    const double printed = law.initialPositionAsPrinted(g.halfStride, g.speed, 0.45);
    EXPECT_NEAR(std::abs(law.finalState(printed, 0.45).position - g.halfStride), 0.0605, 5e-5);
    const double corrected = law.initialPosition(g.halfStride, g.speed, 0.45);
    EXPECT_NEAR(law.finalState(corrected, 0.45).position, g.halfStride, 1e-15);
}

TEST(FootPlacement, WorldFormLimitCases)
{
    // Book form (PythonRobotics): with the support taken on p*, b = 0 hits the world x_d, a = 0 hits v_d, and a
    // steady state placed for the nominal foothold returns that foothold.
    const tw::Lipm lipm = paperLipm();
    const tw::SteadyGait g = paperGait();
    const tw::AxisState start{0.15 - g.halfStride + 0.01, g.speed + 0.05};  // world CoM at the support start
    const double xd = 0.15 + g.halfStride;                                  // world target
    {
        const tw::FootPlacementLaw law(lipm, kTs, 1.0, 0.0);
        const double p = law.worldFoothold(xd, g.speed, start);
        const tw::AxisState end = lipm.propagate(start, p, kTs);
        EXPECT_NEAR(end.position, xd, 1e-14);
    }
    {
        const tw::FootPlacementLaw law(lipm, kTs, 0.0, 1.0);
        const double p = law.worldFoothold(xd, g.speed, start);
        EXPECT_NEAR(lipm.propagate(start, p, kTs).velocity, g.speed, 1e-14);
    }
    {
        const tw::FootPlacementLaw law(lipm, kTs, 10.0, 1.0);
        EXPECT_NEAR(law.worldFoothold(xd, g.speed, {0.15 - g.halfStride, g.speed}), 0.15, 1e-15);
    }
}

TEST(FootPlacement, RejectsBadWeightsAndTimes)
{
    EXPECT_THROW(tw::FootPlacementLaw(paperLipm(), 0.0, 1.0, 1.0), tw::WalkingInputError);
    EXPECT_THROW(tw::FootPlacementLaw(paperLipm(), -0.4, 1.0, 1.0), tw::WalkingInputError);
    EXPECT_THROW(tw::FootPlacementLaw(paperLipm(), kTs, 0.0, 0.0), tw::WalkingInputError);
    EXPECT_THROW(tw::FootPlacementLaw(paperLipm(), kTs, -1.0, 1.0), tw::WalkingInputError);
}
