// Whole-body throws end to end on the Hubo: the release velocity recomputed here from the exported samples with
// their base poses matches the request, the feet stay where the stance puts them, the legs drive the pelvis, and
// the max-speed search brackets a known threshold.
#include "hubo_world.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/max_speed.hpp>
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/cache.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit;

namespace
{
constexpr double kDeg = M_PI / 180;

using World = test::HuboWorld;
const World& world() { return test::huboWorld(); }

planners::ThrowRequest request(double speed)
{
    planners::ThrowRequest r;
    r.speed = speed;
    r.elevation = 45 * kDeg;
    r.azimuth = 0;
    r.seed = 1;
    return r;
}

/// Ball velocity at sample i from FK of samples i-1 and i+1, each with its own base pose (no planner code).
Eigen::Vector3d velocityFromSamples(const robots::Model& m, const planners::ThrowPlan& p, int ee, size_t i)
{
    robots::Data d(m);
    robots::forwardKinematics(m, d, p.q[i - 1], p.bases[i - 1]);
    const Eigen::Vector3d a = d.linkPose[static_cast<size_t>(ee)].translation;
    robots::forwardKinematics(m, d, p.q[i + 1], p.bases[i + 1]);
    const Eigen::Vector3d b = d.linkPose[static_cast<size_t>(ee)].translation;
    return (b - a) / (p.times[i + 1] - p.times[i - 1]);
}
}  // namespace

TEST(WholeBodyThrow, ReleaseFromTheExportedSamplesWithBasePosesMatchesThePlan)
{
    const World& w = world();
    const planners::WholeBodyPlan wp =
        planners::planWholeBodyThrow(w.model, w.cm, w.map, request(3.0), planners::WholeBodyOptions{});
    const planners::ThrowPlan& p = wp.plan;
    ASSERT_TRUE(p.checks.allPassed());
    ASSERT_EQ(p.bases.size(), p.q.size());
    const int ee = w.model.linkIndex("ball");
    const size_t r = static_cast<size_t>(p.release.sample);
    const Eigen::Vector3d v = velocityFromSamples(w.model, p, ee, r);
    EXPECT_LT((v - p.release.velocity).norm(), 1e-12);
    const Eigen::Vector3d want = 3.0 * Eigen::Vector3d(std::cos(45 * kDeg), 0, std::sin(45 * kDeg));
    EXPECT_LT(std::fabs(v.norm() - 3.0) / 3.0, 0.01);
    EXPECT_LT(std::acos(v.normalized().dot(want.normalized())), 0.5 * kDeg);
    // The legs drive the pelvis up through the release (1.875 x 0.08 m / 0.35 s = 0.43 m/s): the base adds that.
    EXPECT_NEAR(wp.baseContribution.z(), 1.875 * 0.08 / 0.35, 0.02);
    // Without the base poses the same samples give a slower ball: the base motion counts.
    robots::Data d(w.model);
    robots::forwardKinematics(w.model, d, p.q[r - 1], p.bases[r]);
    const Eigen::Vector3d a = d.linkPose[static_cast<size_t>(ee)].translation;
    robots::forwardKinematics(w.model, d, p.q[r + 1], p.bases[r]);
    const Eigen::Vector3d b = d.linkPose[static_cast<size_t>(ee)].translation;
    EXPECT_GT(((b - a) / (p.times[r + 1] - p.times[r - 1]) - v).norm(), 0.3);
    // Feet: both soles stay where the standing stance put them (<= 1e-9 m; the issue asks <= 0.1 mm).
    const planners::StandingStance st = planners::standingStance(w.model, w.model.homeConfiguration());
    double worst = 0;
    for (size_t i = 0; i < p.q.size(); ++i)
    {
        robots::forwardKinematics(w.model, d, p.q[i], p.bases[i]);
        worst = std::max({worst,
                          (d.linkPose[static_cast<size_t>(w.model.linkIndex("left_sole"))].translation -
                           st.leftSole.translation).norm(),
                          (d.linkPose[static_cast<size_t>(w.model.linkIndex("right_sole"))].translation -
                           st.rightSole.translation).norm()});
    }
    EXPECT_LE(worst, 1e-9);
    // The leg joints are in the torque check.
    EXPECT_NE(std::find(p.checks.torqueJoints.begin(), p.checks.torqueJoints.end(), "RKN"), p.checks.torqueJoints.end());
    EXPECT_GT(wp.maxLegTorqueRatio, 0.1);
}

TEST(WholeBodyThrow, SteppingThrowKeepsTheStanceFootAndLandsTheStep)
{
    const World& w = world();
    planners::WholeBodyOptions o;
    o.step = true;
    const planners::WholeBodyPlan wp = planners::planWholeBodyThrow(w.model, w.cm, w.map, request(3.0), o);
    const planners::ThrowPlan& p = wp.plan;
    ASSERT_TRUE(p.checks.allPassed());
    const planners::StandingStance st = planners::standingStance(w.model, w.model.homeConfiguration());
    robots::Data d(w.model);
    const size_t ls = static_cast<size_t>(w.model.linkIndex("left_sole"));
    const size_t rs = static_cast<size_t>(w.model.linkIndex("right_sole"));
    double rightMove = 0;
    int single = 0;
    for (size_t i = 0; i < p.q.size(); ++i)
    {
        robots::forwardKinematics(w.model, d, p.q[i], p.bases[i]);
        rightMove = std::max(rightMove, (d.linkPose[rs].translation - st.rightSole.translation).norm());
        single += wp.contacts[i].left ? 0 : 1;
    }
    EXPECT_LE(rightMove, 1e-9);
    EXPECT_GT(single, 50);
    robots::forwardKinematics(w.model, d, p.q.back(), p.bases.back());
    EXPECT_LT((d.linkPose[ls].translation - st.leftSole.translation - Eigen::Vector3d(0.10, 0, 0)).norm(), 1e-9);
    const Eigen::Vector3d v = velocityFromSamples(w.model, p, w.model.linkIndex("ball"), static_cast<size_t>(p.release.sample));
    EXPECT_LT(std::fabs(v.norm() - 3.0) / 3.0, 0.01);
    // The step moves the pelvis forward at the release.
    EXPECT_GT(wp.baseContribution.x(), 0.05);
}

TEST(WholeBodyThrow, StepReleaseInstantIsSearched)
{
    // The release instant within the step is the candidate with the largest balance margin; the plan's release
    // sits at that offset from the landing. Without the search: the step's largest pelvis velocity along the throw.
    const World& w = world();
    planners::WholeBodyOptions o;
    o.step = true;
    const planners::WholeBodyPlan wp = planners::planWholeBodyThrow(w.model, w.cm, w.map, request(3.0), o);
    ASSERT_GE(wp.releaseSearch.size(), 5u);
    double bestScore = -1e9, bestOffset = 0;
    for (const auto& [offset, score] : wp.releaseSearch)
        if (score > bestScore)
        {
            bestScore = score;
            bestOffset = offset;
        }
    EXPECT_NEAR(wp.stepReleaseOffset, bestOffset, 1e-9);
    EXPECT_GT(bestScore, 0.0);  // some instant keeps the ZMP and CoM inside with the first arm plan
    EXPECT_TRUE(wp.plan.checks.allPassed());
    o.stepReleaseSearch = false;
    const planners::WholeBodyPlan fixed = planners::planWholeBodyThrow(w.model, w.cm, w.map, request(3.0), o);
    EXPECT_TRUE(fixed.releaseSearch.empty());
    // A given offset is used as given.
    o.stepReleaseOffset = -0.05;
    const planners::WholeBodyPlan given = planners::planWholeBodyThrow(w.model, w.cm, w.map, request(3.0), o);
    EXPECT_NEAR(given.stepReleaseOffset, -0.05, 1e-9);
}

TEST(WholeBodyThrow, TargetModeLandsOnTheTarget)
{
    // The release solver and the planner iterate on the release point; the plan kept lands within
    // max(3 cm, 1% of the distance) of the target from its own exported release state.
    const World& w = world();
    planners::ThrowRequest r = request(3.0);
    r.hasTarget = true;
    r.target = Eigen::Vector3d(1.8, 0.0, 0.0);
    const planners::WholeBodyPlan wp = planners::planWholeBodyThrow(w.model, w.cm, w.map, r, {});
    const planners::ThrowPlan& p = wp.plan;
    EXPECT_TRUE(p.checks.allPassed());
    ASSERT_TRUE(p.flight.reached);
    EXPECT_LT((p.flight.landing.head<2>() - r.target.head<2>()).norm(), 0.03);
    // The flight is recomputed here from the release recomputed from the samples.
    const Eigen::Vector3d v = velocityFromSamples(w.model, p, w.model.linkIndex("ball"), static_cast<size_t>(p.release.sample));
    const planners::Flight f = planners::fly(p.release.position, v, r.target.z(), r.ball);
    EXPECT_LT((f.landing.head<2>() - r.target.head<2>()).norm(), 0.03);
    // A target behind the robot is refused as infeasible; a non-finite one is bad input.
    r.target = Eigen::Vector3d(-2, 0, 0);
    EXPECT_THROW(planners::planWholeBodyThrow(w.model, w.cm, w.map, r, {}), InfeasibleError);
    r.target = Eigen::Vector3d(NAN, 0, 0);
    EXPECT_THROW(planners::planWholeBodyThrow(w.model, w.cm, w.map, r, {}), InputError);
}

TEST(MaxSpeed, SearchBracketsAKnownThreshold)
{
    // Feasible up to 4.37 m/s; above, a named limit binds.
    int calls = 0;
    auto plan = [&](double s) {
        ++calls;
        if (s > 4.37)
            throw InfeasibleError("no throw found in 10 draws: ...; best found: peak velocity of RSP at 1.20 x its "
                                  "limit, so about 3.6 m/s would fit");
    };
    planners::MaxSpeedOptions o;
    const planners::MaxSpeedResult r = planners::searchMaxSpeed(plan, o);
    EXPECT_LE(r.speed, 4.37);
    EXPECT_GT(r.speed, 4.37 - o.resolution);
    EXPECT_GT(r.failedSpeed, 4.37);
    EXPECT_LT(r.failedSpeed - r.speed, o.resolution + 1e-12);
    EXPECT_EQ(r.bindingLimit, "velocity of RSP (1.20 x its limit at the best line found)");
    EXPECT_EQ(static_cast<size_t>(calls), r.tried.size());
    // Nothing feasible: speed 0, the reason kept.
    const planners::MaxSpeedResult none =
        planners::searchMaxSpeed([](double) { throw InfeasibleError("whole-body throw at 1.00 m/s: balance"); }, o);
    EXPECT_EQ(none.speed, 0.0);
    EXPECT_EQ(none.bindingLimit, "balance");
    // Feasible up to the ceiling: no binding limit.
    const planners::MaxSpeedResult all = planners::searchMaxSpeed([](double) {}, o);
    EXPECT_EQ(all.speed, o.ceiling);
    EXPECT_EQ(all.failedSpeed, 0.0);
}
