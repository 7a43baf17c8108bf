// Walking direction by rotating the frame step to step (Kajita §4.3): the circle with pi/10 per step
// (docs/walking-math.md §2.4, §2.8 item 4).
#include <throwkit/walking/walking.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tw = throwkit::walking;

namespace
{

constexpr double kPi = 3.14159265358979323846;

tw::LipmWalkOptions withWeights(double a, double b)
{
    tw::LipmWalkOptions o;  // Kajita robot: z_c 0.542, T_s 0.4, T_dbl 0.1
    o.positionWeight = a;
    o.speedWeight = b;
    return o;
}

}  // namespace

TEST(Circle, NominalPlanClosesExactly)
{
    // sum_{k<20} rho^k Delta_{k mod 2} = 0 with rho = e^{i pi/10}: the 20th landing is the initial support foot.
    const tw::FootstepPlan plan = tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0);
    const tw::Footstep& last = plan.steps.back();
    EXPECT_EQ(last.side, tw::Side::Right);
    EXPECT_NEAR(last.x, plan.stanceRight.x, 1e-14);
    EXPECT_NEAR(last.y, plan.stanceRight.y, 1e-14);
    EXPECT_NEAR(last.yaw, 2.0 * kPi, 1e-14);
    // Nominal polygon radius s / (2 sin(pi/20)) = 0.479 m: distance between consecutive same-frame points.
    EXPECT_NEAR(0.15 / (2.0 * std::sin(kPi / 20.0)), 0.479, 5e-4);
}

TEST(Circle, FootholdsRepeatAfterTwentySteps)
{
    // walking-math §2.4: on the periodic orbit |F_{k+20} - F_k| ~ 2e-14 m for (1, 1e6), (1, 1), (10, 1); the
    // orbit attracts, so after 20 warm-up steps the generator (started from rest) is on it to < 1e-9.
    for (auto [a, b] : {std::pair{1.0, 1e6}, {1.0, 1.0}, {10.0, 1.0}})
    {
        const tw::LipmWalkGenerator gen(withWeights(a, b));
        const tw::WalkingPattern pattern = gen.generate(tw::makeTurningPlan(60, 0.15, 0.12, kPi / 10.0));
        const std::vector<tw::Footstep>& f = pattern.footholds().steps;
        ASSERT_EQ(f.size(), 60u);
        for (std::size_t k = 20; k + 20 < f.size(); ++k)
        {
            EXPECT_LT((f[k + 20].position() - f[k].position()).norm(), 1e-9) << "a=" << a << " b=" << b << " k=" << k;
            EXPECT_NEAR(f[k + 20].yaw - f[k].yaw, 2.0 * kPi, 1e-12);
        }
        // Heading after 20 steps = 2 pi.
        EXPECT_NEAR(f[19].yaw, 2.0 * kPi, 1e-12);
    }
}

TEST(Circle, InnerAndOuterRadii)
{
    // walking-math §2.4: 0.429 / 0.549 m (deadbeat), 0.425 / 0.545 m (a = 10, b = 1); left turn: left = inner.
    struct Case
    {
        double a, b, inner, outer;
    };
    for (const Case& c : {Case{1.0, 1e6, 0.429, 0.549}, Case{10.0, 1.0, 0.425, 0.545}})
    {
        const tw::LipmWalkGenerator gen(withWeights(c.a, c.b));
        const tw::WalkingPattern pattern = gen.generate(tw::makeTurningPlan(60, 0.15, 0.12, kPi / 10.0));
        const std::vector<tw::Footstep>& f = pattern.footholds().steps;
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        for (std::size_t k = 20; k < 40; ++k)
        {
            centre += f[k].position() / 20.0;
        }
        double inner = -1.0;
        double outer = -1.0;
        for (std::size_t k = 20; k < 40; ++k)
        {
            const double r = (f[k].position() - centre).norm();
            double& ref = f[k].side == tw::Side::Left ? inner : outer;
            if (ref < 0.0)
            {
                ref = r;
            }
            EXPECT_NEAR(r, ref, 1e-9);  // every left (right) foothold on one circle
        }
        EXPECT_NEAR(inner, c.inner, 5e-4) << "a=" << c.a;
        EXPECT_NEAR(outer, c.outer, 5e-4) << "a=" << c.a;
    }
}

TEST(Circle, TwentyStepCircleFromRestCloses)
{
    // `throwkit walk --steps 20 --turn-deg 18`: the defaults (a = 10, b = 1) started from rest. The transient
    // leaves about 3.6 mm (walking-math §2.4 gives 1.3 mm from the straight-walk state, "allow roughly 2 cm").
    const tw::LipmWalkGenerator gen{tw::LipmWalkOptions{}};
    const tw::FootstepPlan plan = tw::makeTurningPlan(20, 0.15, 0.12, 18.0 * kPi / 180.0);
    const tw::WalkingPattern pattern = gen.generate(plan);
    const tw::Footstep& last = pattern.footholds().steps.back();
    const tw::Footstep& start = pattern.footholds().stanceRight;
    EXPECT_EQ(last.side, tw::Side::Right);
    const double error = (last.position() - start.position()).norm();
    EXPECT_LT(error, 0.005);
    EXPECT_GT(error, 1e-4);  // it is a transient, not an exact closure: the law really runs
    EXPECT_NEAR(last.yaw - start.yaw, 2.0 * kPi, 1e-12);
    // Fixed footholds close exactly.
    tw::LipmWalkOptions fixed;
    fixed.footholds = tw::FootholdMode::Plan;
    const tw::WalkingPattern exact = tw::LipmWalkGenerator(fixed).generate(plan);
    EXPECT_LT((exact.footholds().steps.back().position() - start.position()).norm(), 1e-12);
}

TEST(Circle, StepMapIsRotationEquivariant)
{
    // Rotating the whole plan rotates every landing of the law (the LIPM and eq. 42 are rotation invariant).
    const tw::LipmWalkGenerator gen{tw::LipmWalkOptions{}};
    const tw::FootstepPlan plan = tw::makeTurningPlan(12, 0.15, 0.12, 0.2);
    const double phi = 0.7;
    Eigen::Matrix2d r;
    r << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    tw::FootstepPlan rotated = plan;
    auto rotate = [&](tw::Footstep& f)
    {
        const Eigen::Vector2d p = r * f.position();
        f.x = p.x();
        f.y = p.y();
        f.yaw += phi;
    };
    rotate(rotated.stanceLeft);
    rotate(rotated.stanceRight);
    for (tw::Footstep& f : rotated.steps)
    {
        rotate(f);
    }
    const tw::WalkingPattern a = gen.generate(plan);
    const tw::WalkingPattern b = gen.generate(rotated);
    for (std::size_t k = 0; k < plan.steps.size(); ++k)
    {
        const Eigen::Vector2d expected = r * a.footholds().steps[k].position();
        EXPECT_LT((b.footholds().steps[k].position() - expected).norm(), 1e-12);
    }
}

TEST(StraightWalk, DeadbeatReproducesTheStepVectors)
{
    // walking-math §2.2: the straight walk with the deadbeat law reproduces the step vectors (0.15, +-0.12)
    // exactly once it is on the steady gait; with a = 10, b = 1 it converges there geometrically.
    for (auto [a, b, from] : {std::tuple{0.0, 1.0, 3}, std::tuple{10.0, 1.0, 14}})
    {
        const tw::LipmWalkGenerator gen(withWeights(a, b));
        const tw::WalkingPattern pattern = gen.generate(tw::makeStraightPlan(24, 0.15, 0.12));
        const tw::FootstepPlan& f = pattern.footholds();
        for (std::size_t k = static_cast<std::size_t>(from); k < f.steps.size(); ++k)
        {
            const Eigen::Vector2d d = f.steps[k].position() - f.support(k).position();
            EXPECT_NEAR(d.x(), 0.15, 1e-9) << "a=" << a << " k=" << k;
            EXPECT_NEAR(std::abs(d.y()), 0.12, 1e-9) << "a=" << a << " k=" << k;
        }
    }
}
