// Walking patterns: invariants at every sample (LIPM consistency, ZMP in the support polygon, continuity, rest at
// both ends), swing feet (walking-math §2.8 item 7), contact phases, the throwing step, and bad input.
#include <throwkit/walking/walking.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace tw = throwkit::walking;

namespace
{

constexpr double kPi = 3.14159265358979323846;

struct NamedPattern
{
    std::string name;
    tw::WalkingPattern pattern;
    bool continuousZmp;  ///< Kajita's constant-speed double support makes the ZMP jump; the others do not
    bool restAtEnds;     ///< the Fourier walk is the periodic gait (in motion at both ends)
};

std::vector<NamedPattern> allPatterns()
{
    std::vector<NamedPattern> out;
    tw::LipmWalkOptions law;
    tw::LipmWalkOptions plan;
    plan.footholds = tw::FootholdMode::Plan;
    tw::LipmWalkOptions heelToe = plan;
    heelToe.zmpTravel = 0.03;
    const tw::FootstepPlan straight = tw::makeStraightPlan(8, 0.15, 0.12);
    const tw::FootstepPlan circle = tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0);
    const tw::FootstepPlan right = tw::makeTurningPlan(6, 0.12, 0.12, -0.3, tw::Side::Right);
    const tw::FootstepPlan toss = tw::makeThrowingStepPlan(0.12);
    out.push_back({"law straight", tw::LipmWalkGenerator(law).generate(straight), false, true});
    out.push_back({"law circle", tw::LipmWalkGenerator(law).generate(circle), false, true});
    out.push_back({"law right turn", tw::LipmWalkGenerator(law).generate(right), false, true});
    out.push_back({"law throw step", tw::LipmWalkGenerator(law).generate(toss), false, true});
    out.push_back({"plan straight", tw::LipmWalkGenerator(plan).generate(straight), true, true});
    out.push_back({"plan circle", tw::LipmWalkGenerator(plan).generate(circle), true, true});
    out.push_back({"plan throw step", tw::LipmWalkGenerator(plan).generate(toss), true, true});
    out.push_back({"plan heel-to-toe", tw::LipmWalkGenerator(heelToe).generate(circle), true, true});
    tw::FourierWalkOptions fourier;
    fourier.steps = 6;
    out.push_back({"fourier series", tw::generateFourierWalk(fourier), true, false});
    fourier.exact = true;
    out.push_back({"fourier exact", tw::generateFourierWalk(fourier), true, false});
    return out;
}

}  // namespace

TEST(WalkingPattern, ZmpIsTheLipmZmpOfTheCoMAtEverySample)
{
    // p = c - (z_c/g) c'' (Erbatur & Kurt eqs. 3-4) at every sample, and xi = c + T_c c'.
    for (const NamedPattern& p : allPatterns())
    {
        const tw::WalkingReference ref = p.pattern.sample(200.0);
        const double w2 = p.pattern.omega() * p.pattern.omega();
        for (const tw::WalkingSample& s : ref.samples)
        {
            const Eigen::Vector2d lipmZmp = s.com.head<2>() - s.comAcceleration.head<2>() / w2;
            ASSERT_LT((s.zmp - lipmZmp).cwiseAbs().maxCoeff(), 1e-9) << p.name << " t=" << s.t;
            ASSERT_LT((s.dcm - (s.com.head<2>() + s.comVelocity.head<2>() / p.pattern.omega())).norm(), 1e-12);
            ASSERT_DOUBLE_EQ(s.com.z(), p.pattern.comHeight());
        }
    }
}

TEST(WalkingPattern, ZmpStaysInsideTheSupportPolygon)
{
    // hrpsys-style per-tick check: the ZMP reference inside the sole (single support) or the hull of both soles.
    for (const NamedPattern& p : allPatterns())
    {
        for (double rate : {200.0, 1000.0})
        {
            const tw::WalkingReference ref = p.pattern.sample(rate);
            double where = 0.0;
            const double margin = tw::WalkingPattern::minimumZmpMargin(p.pattern, ref, &where);
            EXPECT_GT(margin, 0.01) << p.name << " at t=" << where;
        }
    }
}

TEST(WalkingPattern, SupportPolygonDetectsAZmpOutside)
{
    // The check itself can fail: move one sample's ZMP 0.2 m sideways.
    const tw::WalkingPattern pattern = tw::LipmWalkGenerator(tw::LipmWalkOptions{}).generate(tw::makeStraightPlan(4, 0.15, 0.12));
    tw::WalkingReference ref = pattern.sample(200.0);
    ref.samples[ref.samples.size() / 2].zmp.y() += 0.2;
    EXPECT_LT(tw::WalkingPattern::minimumZmpMargin(pattern, ref), 0.0);
    // Geometry: a 0.21 x 0.1 sole at the origin, point at its centre and 1 cm outside.
    const tw::SupportPolygon sole = tw::footPolygon({0.0, 0.0}, 0.0, tw::FootGeometry{});
    EXPECT_NEAR(tw::signedDistance(sole, {0.0, 0.0}), 0.05, 1e-15);
    EXPECT_NEAR(tw::signedDistance(sole, {0.0, 0.06}), -0.01, 1e-15);
    const tw::SupportPolygon hull =
        tw::convexHull(sole, tw::footPolygon({0.15, 0.12}, 0.3, tw::FootGeometry{}));
    EXPECT_GT(tw::signedDistance(hull, {0.075, 0.06}), 0.0);
}

TEST(SupportPolygon, SoleOverlap)
{
    const tw::FootGeometry foot;  // 0.21 x 0.10
    const tw::SupportPolygon a = tw::footPolygon({0.0, 0.0}, 0.0, foot);
    EXPECT_TRUE(tw::polygonsIntersect(a, tw::footPolygon({0.0, 0.09}, 0.0, foot)));
    EXPECT_FALSE(tw::polygonsIntersect(a, tw::footPolygon({0.0, 0.11}, 0.0, foot)));
    EXPECT_FALSE(tw::polygonsIntersect(a, tw::footPolygon({0.22, 0.0}, 0.0, foot)));
    EXPECT_TRUE(tw::polygonsIntersect(a, tw::footPolygon({0.15, 0.09}, 0.5, foot)));  // rotated heel reaches in
    // Straight walk with 0.12 m spacing: no collision; Kajita's circle (18 deg per step): every inner landing's
    // heel reaches the outer sole (0.105 sin 18 deg = 3.2 cm > the 2 cm gap).
    EXPECT_TRUE(tw::overlappingLandings(tw::makeStraightPlan(6, 0.15, 0.12), foot).empty());
    const std::vector<int> hits = tw::overlappingLandings(tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0), foot);
    EXPECT_EQ(hits.size(), 10u);
    for (int k : hits)
    {
        EXPECT_EQ(k % 2, 0);  // the left (inner) landings
    }
    EXPECT_TRUE(tw::overlappingLandings(tw::makeTurningPlan(20, 0.15, 0.18, kPi / 10.0), foot).empty());
}

TEST(WalkingPattern, CoMIsContinuousAndStartsAndEndsAtRest)
{
    for (const NamedPattern& p : allPatterns())
    {
        const tw::WalkingReference ref = p.pattern.sample(1000.0);
        double maxSpeed = 0.0;
        double maxAccel = 0.0;
        for (const tw::WalkingSample& s : ref.samples)
        {
            maxSpeed = std::max(maxSpeed, s.comVelocity.norm());
            maxAccel = std::max(maxAccel, s.comAcceleration.norm());
        }
        const double dt = 1.0 / ref.rate;
        // |c(t+dt) - c(t)| <= max|c'| dt (mean value bound); 1% slack because the maximum between samples can
        // exceed the sampled one.
        for (std::size_t i = 1; i < ref.samples.size(); ++i)
        {
            const tw::WalkingSample& a = ref.samples[i - 1];
            const tw::WalkingSample& b = ref.samples[i];
            ASSERT_LE((b.com - a.com).norm(), 1.01 * maxSpeed * dt + 1e-12) << p.name << " t=" << b.t;
            ASSERT_LE((b.comVelocity - a.comVelocity).norm(), 1.01 * maxAccel * dt + 1e-12)
                << p.name << " t=" << b.t;
            if (p.continuousZmp)
            {
                // Per-tick ZMP jump bound (hrpsys check_zmp_diff uses 10 mm at its tick).
                ASSERT_LT((b.zmp - a.zmp).norm(), 2e-3) << p.name << " t=" << b.t;
            }
        }
        if (p.restAtEnds)
        {
            const tw::WalkingSample& first = ref.samples.front();
            const tw::WalkingSample& last = p.pattern.evaluate(p.pattern.duration());
            const tw::FootstepPlan& f = p.pattern.footholds();
            EXPECT_LT(first.comVelocity.norm(), 1e-15) << p.name;
            EXPECT_LT(first.comAcceleration.norm(), 1e-12) << p.name;
            EXPECT_LT((first.com.head<2>() - 0.5 * (f.stanceLeft.position() + f.stanceRight.position())).norm(), 1e-15);
            EXPECT_LT(last.comVelocity.norm(), 1e-12) << p.name;
            EXPECT_LT(last.comAcceleration.norm(), 1e-10) << p.name;
            const Eigen::Vector2d finalMid =
                0.5 * (f.steps.back().position() + f.support(f.steps.size() - 1).position());
            EXPECT_LT((last.com.head<2>() - finalMid).norm(), 1e-12) << p.name;
        }
    }
}

TEST(WalkingPattern, SegmentsJoinWithContinuousPositionAndVelocity)
{
    // C^1 at every segment boundary (and C^2 where the ZMP is continuous).
    for (const NamedPattern& p : allPatterns())
    {
        const auto* segmented = dynamic_cast<const tw::SegmentedComTrajectory*>(&p.pattern.com());
        if (segmented == nullptr)
        {
            continue;
        }
        for (std::size_t i = 1; i < segmented->segments().size(); ++i)
        {
            const tw::ComSegment& prev = segmented->segments()[i - 1];
            const tw::ComSegment& next = segmented->segments()[i];
            EXPECT_NEAR(prev.begin + prev.duration, next.begin, 1e-12);
            tw::ComState a;
            tw::ComState b;
            segmented->evaluateSegment(prev, prev.duration, a);
            segmented->evaluateSegment(next, 0.0, b);
            EXPECT_LT((a.position - b.position).norm(), 1e-12) << p.name << " segment " << i;
            EXPECT_LT((a.velocity - b.velocity).norm(), 1e-11) << p.name << " segment " << i;
            if (p.continuousZmp)
            {
                EXPECT_LT((a.zmp - b.zmp).norm(), 1e-11) << p.name << " segment " << i;
            }
        }
    }
}

TEST(SwingFoot, LandsOnItsFootholdWithZeroVelocity)
{
    // walking-math §2.8 item 7: z(0) = z(T) = 0, max z = h at mid-swing, zero velocity at lift-off and touchdown,
    // lands on the planned foothold; the feet in contact do not move.
    for (const NamedPattern& p : allPatterns())
    {
        for (tw::Side side : {tw::Side::Left, tw::Side::Right})
        {
            for (const tw::FootInterval& f : p.pattern.footTimeline(side))
            {
                if (!f.swing)
                {
                    const tw::WalkingSample mid = p.pattern.evaluate(0.5 * (f.begin + f.end));
                    const tw::FootState& s = mid.foot(side);
                    EXPECT_TRUE(s.inContact);
                    EXPECT_EQ(s.z, 0.0);
                    EXPECT_EQ(s.x, f.to.x);
                    EXPECT_EQ(s.y, f.to.y);
                    continue;
                }
                const double length = f.end - f.begin;
                const tw::FootState lift = tw::swingFoot(f.from, f.to, f.height, 0.0, length);
                const tw::FootState land = tw::swingFoot(f.from, f.to, f.height, 1.0, length);
                const tw::FootState apex = tw::swingFoot(f.from, f.to, f.height, 0.5, length);
                EXPECT_NEAR(land.x, f.to.x, 1e-15);
                EXPECT_NEAR(land.y, f.to.y, 1e-15);
                EXPECT_NEAR(land.yaw, f.to.yaw, 1e-12);
                EXPECT_EQ(land.z, 0.0);
                EXPECT_EQ(lift.z, 0.0);
                EXPECT_NEAR(lift.x, f.from.x, 1e-15);
                for (const tw::FootState& s : {lift, land})
                {
                    EXPECT_EQ(s.vx, 0.0);
                    EXPECT_EQ(s.vy, 0.0);
                    EXPECT_EQ(s.vz, 0.0);
                    EXPECT_EQ(s.yawRate, 0.0);
                }
                EXPECT_NEAR(apex.z, f.height, 1e-15);
                EXPECT_NEAR(apex.vz, 0.0, 1e-15);
                double top = 0.0;
                for (int i = 0; i <= 1000; ++i)
                {
                    const tw::FootState s = tw::swingFoot(f.from, f.to, f.height, i / 1000.0, length);
                    EXPECT_GE(s.z, 0.0);
                    top = std::max(top, s.z);
                }
                EXPECT_NEAR(top, f.height, 1e-12);
                // Through the pattern: just after touchdown the foot is on the foothold and in contact.
                const tw::WalkingSample after = p.pattern.evaluate(f.end);
                EXPECT_NEAR(after.foot(side).x, f.to.x, 1e-15) << p.name;
                EXPECT_NEAR(after.foot(side).y, f.to.y, 1e-15) << p.name;
                EXPECT_EQ(after.foot(side).z, 0.0);
                const tw::WalkingSample before = p.pattern.evaluate(f.end - 1e-6);
                EXPECT_LT(std::abs(before.foot(side).vx) + std::abs(before.foot(side).vz), 1e-6) << p.name;
            }
        }
    }
    // The default apex height is 0.02 m (Erbatur & Kurt Table II).
    EXPECT_EQ(tw::LipmWalkOptions{}.stepHeight, 0.02);
    // Swing velocity matches finite differences.
    const tw::Footstep a{0.0, 0.06, 0.0, tw::Side::Left};
    const tw::Footstep b{0.3, 0.1, 0.4, tw::Side::Left};
    const double h = 1e-6;
    for (double u = 0.1; u < 1.0; u += 0.2)
    {
        const tw::FootState s = tw::swingFoot(a, b, 0.02, u, 0.4);
        const tw::FootState p = tw::swingFoot(a, b, 0.02, u + h / 0.4, 0.4);
        const tw::FootState m = tw::swingFoot(a, b, 0.02, u - h / 0.4, 0.4);
        EXPECT_NEAR((p.x - m.x) / (2 * h), s.vx, 1e-7);
        EXPECT_NEAR((p.z - m.z) / (2 * h), s.vz, 1e-7);
        EXPECT_NEAR((p.yaw - m.yaw) / (2 * h), s.yawRate, 1e-7);
    }
}

TEST(ContactPhases, AlternateAndMatchTheFeet)
{
    for (const NamedPattern& p : allPatterns())
    {
        const std::vector<tw::PhaseInterval>& phases = p.pattern.phases();
        ASSERT_FALSE(phases.empty());
        EXPECT_EQ(phases.front().begin, 0.0);
        EXPECT_NEAR(phases.back().end, p.pattern.duration(), 1e-12);
        int singles = 0;
        for (std::size_t i = 0; i < phases.size(); ++i)
        {
            if (i > 0)
            {
                EXPECT_NEAR(phases[i].begin, phases[i - 1].end, 1e-12) << p.name;
            }
            EXPECT_GE(phases[i].end, phases[i].begin);
            if (phases[i].phase == tw::ContactPhase::Double)
            {
                continue;
            }
            ++singles;
            const tw::Footstep& landing = p.pattern.footholds().steps.at(static_cast<std::size_t>(phases[i].step));
            // Single support on the foot that does not swing.
            EXPECT_EQ(phases[i].phase, tw::singleSupportOn(tw::opposite(landing.side))) << p.name;
            const tw::WalkingSample mid = p.pattern.evaluate(0.5 * (phases[i].begin + phases[i].end));
            EXPECT_EQ(mid.phase, phases[i].phase);
            EXPECT_FALSE(mid.foot(landing.side).inContact);
            EXPECT_TRUE(mid.foot(tw::opposite(landing.side)).inContact);
            EXPECT_GT(mid.foot(landing.side).z, 0.0);
        }
        EXPECT_EQ(singles, static_cast<int>(p.pattern.footholds().steps.size())) << p.name;
    }
}

TEST(ThrowingStep, LeftFootTenCentimetresForward)
{
    // Seed 002 Fig. 12: "stepped forward 10cm with the left". Fixed footholds keep it exactly; phases are
    // double (weight shift), right single support (left swings), double (settle).
    tw::LipmWalkOptions o;
    o.footholds = tw::FootholdMode::Plan;
    const tw::FootstepPlan plan = tw::makeThrowingStepPlan(0.12);
    ASSERT_EQ(plan.steps.size(), 1u);
    const tw::WalkingPattern p = tw::LipmWalkGenerator(o).generate(plan);
    const tw::Footstep& step = p.footholds().steps[0];
    EXPECT_EQ(step.side, tw::Side::Left);
    EXPECT_NEAR(step.x - plan.stanceLeft.x, 0.10, 1e-15);
    EXPECT_NEAR(step.y, plan.stanceLeft.y, 1e-15);
    ASSERT_EQ(p.phases().size(), 3u);
    EXPECT_EQ(p.phases()[0].phase, tw::ContactPhase::Double);
    EXPECT_EQ(p.phases()[1].phase, tw::ContactPhase::Right);
    EXPECT_EQ(p.phases()[2].phase, tw::ContactPhase::Double);
    EXPECT_NEAR(p.phases()[1].end - p.phases()[1].begin, o.singleSupport, 1e-15);
    const tw::WalkingSample end = p.evaluate(p.duration());
    EXPECT_NEAR(end.com.x(), 0.05, 1e-12);  // rest between the feet
    EXPECT_NEAR(end.com.y(), 0.0, 1e-12);
    // During the single support the ZMP sits on the right sole.
    const tw::WalkingSample mid = p.evaluate(0.5 * (p.phases()[1].begin + p.phases()[1].end));
    EXPECT_NEAR(mid.zmp.x(), plan.stanceRight.x, 1e-12);
    EXPECT_NEAR(mid.zmp.y(), plan.stanceRight.y, 1e-12);
}

TEST(ThrowingStep, GeneratorKeepsTheFootholdWhateverTheMode)
{
    tw::LipmWalkOptions o;  // FootholdMode::Law by default: generateThrowingStep still keeps the foothold
    const tw::WalkingPattern p = tw::generateThrowingStep(o, 0.12);
    EXPECT_NEAR(p.footholds().steps.at(0).x, 0.10, 1e-15);
    EXPECT_NEAR(p.footholds().steps.at(0).y, 0.06, 1e-15);
    const tw::WalkingPattern r = tw::generateThrowingStep(o, 0.177, 0.12, tw::Side::Right);  // Hubo hip spacing
    EXPECT_EQ(r.footholds().steps.at(0).side, tw::Side::Right);
    EXPECT_NEAR(r.footholds().steps.at(0).x, 0.12, 1e-15);
    EXPECT_NEAR(r.footholds().steps.at(0).y, -0.0885, 1e-15);
}

TEST(FixedFootholds, SingleSupportFollowsTheLipmOnTheFoot)
{
    // In single support the ZMP is the support sole centre (or heel-to-toe), and the CoM obeys the closed form
    // (walking-math §2.1) from its state at the start of the support.
    tw::LipmWalkOptions o;
    o.footholds = tw::FootholdMode::Plan;
    o.zmpTravel = 0.03;
    const tw::WalkingPattern p = tw::LipmWalkGenerator(o).generate(tw::makeStraightPlan(4, 0.15, 0.12));
    const tw::Lipm lipm(o.comHeight);
    for (const tw::PhaseInterval& ph : p.phases())
    {
        if (ph.phase == tw::ContactPhase::Double)
        {
            continue;
        }
        const tw::Footstep& support = p.footholds().support(static_cast<std::size_t>(ph.step));
        const tw::WalkingSample start = p.evaluate(ph.begin + 1e-12);
        EXPECT_NEAR(start.zmp.x(), support.x - 0.03, 1e-9);
        const double t = 0.5 * (ph.end - ph.begin);
        const tw::WalkingSample s = p.evaluate(ph.begin + t);
        const tw::AxisState x =
            lipm.propagateLinearZmp({start.com.x(), start.comVelocity.x()}, start.zmp.x(), 0.06 / o.singleSupport, t);
        EXPECT_NEAR(s.com.x(), x.position, 1e-9);
        EXPECT_NEAR(s.zmp.x(), support.x, 1e-9);
    }
}

TEST(BadInput, GeneratorsRejectOutOfRangeParameters)
{
    auto rejects = [](const std::function<void()>& f, const std::string& name)
    {
        try
        {
            f();
            ADD_FAILURE() << "no throw for " << name;
        }
        catch (const tw::WalkingInputError& e)
        {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    };
    auto with = [](const std::function<void(tw::LipmWalkOptions&)>& m)
    {
        tw::LipmWalkOptions o;
        m(o);
        return o;
    };
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.comHeight = 0.0; })); }, "comHeight");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.singleSupport = -0.4; })); }, "singleSupport");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.doubleSupport = -0.1; })); }, "doubleSupport");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.startDuration = 0.0; })); }, "startDuration");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.stepHeight = -0.01; })); }, "stepHeight");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.foot.length = 0.0; })); }, "foot.length");
    rejects([&] { tw::LipmWalkGenerator g(with([](auto& o) { o.zmpTravel = 0.2; })); }, "zmpTravel");
    rejects([&] { tw::makeStraightPlan(0, 0.15, 0.12); }, "steps");
    rejects([&] { tw::makeStraightPlan(4, -0.15, 0.12); }, "stepLength");
    rejects([&] { tw::makeTurningPlan(4, 0.15, 0.12, 2.0); }, "turnPerStep");
    // Steps beyond the leg's reach (Kajita Table 1: 0.6 m leg, hip 0.432 m above the ankle -> 0.416 m).
    const tw::LipmWalkGenerator gen{tw::LipmWalkOptions{}};
    rejects([&] { gen.generate(tw::makeStraightPlan(4, 0.9, 0.12)); }, "steps[");
    tw::LipmWalkOptions fixed;
    fixed.footholds = tw::FootholdMode::Plan;
    rejects([&] { tw::LipmWalkGenerator(fixed).generate(tw::makeThrowingStepPlan(0.12, 0.7)); }, "beyond the leg reach");
    // Malformed plans: no steps, same side twice, crossing feet, NaN.
    tw::FootstepPlan plan = tw::makeStraightPlan(3, 0.15, 0.12);
    tw::FootstepPlan empty = plan;
    empty.steps.clear();
    rejects([&] { gen.generate(empty); }, "steps");
    tw::FootstepPlan twice = plan;
    twice.steps[1].side = twice.steps[0].side;
    rejects([&] { gen.generate(twice); }, "steps[1].side");
    tw::FootstepPlan crossing = plan;
    crossing.steps[0].y = -0.2;  // the left foot lands right of the right foot
    rejects([&] { tw::LipmWalkGenerator(fixed).generate(crossing); }, "cross");
    tw::FootstepPlan nan = plan;
    nan.steps[2].x = std::nan("");
    rejects([&] { gen.generate(nan); }, "steps[2].x");
    // Sampling rate.
    const tw::WalkingPattern p = gen.generate(plan);
    rejects([&] { p.sample(0.0); }, "rate");
    rejects([&] { p.sample(-5.0); }, "rate");
}
