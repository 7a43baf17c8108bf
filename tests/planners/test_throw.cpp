// The throw planner end to end on the Hubo KHR-4: every check recomputed here from the exported samples,
// independently of the planner's own bookkeeping.
#include "hubo_world.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/setup.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/cache.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit;

namespace
{
constexpr double kDeg = M_PI / 180;

using World = test::HuboWorld;
const World& world() { return test::huboWorld(); }

planners::ThrowRequest request(double speed, std::uint64_t seed)
{
    planners::ThrowRequest r;
    r.speed = speed;
    r.elevation = 45 * kDeg;
    r.azimuth = 0;
    r.seed = seed;
    return r;
}
}  // namespace

TEST(ThrowPlan, ExportedSamplesPassEveryCheckRecomputedIndependently)
{
    const World& w = world();
    const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, request(3.0, 1));
    ASSERT_EQ(p.q.size(), p.times.size());
    robots::Data kin(w.model);
    collision::CollisionData cd(w.cm);
    const int ee = w.model.linkIndex("ball");
    double maxRatio = 0;
    for (size_t i = 0; i < p.q.size(); ++i)
    {
        const Eigen::VectorXd& q = p.q[i];
        // Uniform 200 Hz time line.
        EXPECT_NEAR(p.times[i], 0.005 * static_cast<double>(i), 1e-9);
        for (int k = 0; k < w.model.nq; ++k)
        {
            EXPECT_GE(q[k], w.model.lowerLimits[k] - 1e-12) << w.model.qName(k);
            EXPECT_LE(q[k], w.model.upperLimits[k] + 1e-12) << w.model.qName(k);
        }
        robots::forwardKinematics(w.model, kin, q);
        std::vector<collision::BodyPair> pairs;
        EXPECT_EQ(collision::collidingPairsPlain(w.cm, cd, kin, pairs), 0) << "sample " << i;
        if (i > 0)
            for (int k = 0; k < w.model.nq; ++k)
                maxRatio = std::max(maxRatio, std::fabs(q[k] - p.q[i - 1][k]) / 0.005 / w.model.velocityLimits[k]);
    }
    EXPECT_LE(maxRatio, 1.0);
    EXPECT_TRUE(p.checks.allPassed());
    EXPECT_LE(p.checks.maxTorqueRatio, 1.0);
    EXPECT_GE(p.checks.zmpMinMargin, 0.0);
    // The trajectory starts and ends at the SRDF home pose, at rest.
    EXPECT_LT((p.q.front() - w.model.homeConfiguration()).norm(), 1e-9);
    EXPECT_LT((p.q.back() - w.model.homeConfiguration()).norm(), 1e-9);
    EXPECT_LT((p.q[1] - p.q[0]).cwiseAbs().maxCoeff(), 1e-3);

    // During the hold the ball velocity by finite differences of FK matches the request: 2% and 1 degree.
    const Eigen::Vector3d want = 3.0 * planners::releaseDirection(45 * kDeg, 0);
    for (int i = p.holdStart + 1; i < p.holdEnd; ++i)
    {
        robots::forwardKinematics(w.model, kin, p.q[static_cast<size_t>(i - 1)], p.base);
        const Eigen::Vector3d a = kin.linkPose[static_cast<size_t>(ee)].translation;
        robots::forwardKinematics(w.model, kin, p.q[static_cast<size_t>(i + 1)], p.base);
        const Eigen::Vector3d b = kin.linkPose[static_cast<size_t>(ee)].translation;
        const Eigen::Vector3d v = (b - a) / 0.01;
        EXPECT_NEAR(v.norm(), want.norm(), 0.02 * want.norm()) << "sample " << i;
        EXPECT_LT(std::acos(std::min(1.0, v.normalized().dot(want.normalized()))), 1 * kDeg) << "sample " << i;
    }
    // The release height is that of a standing Hubo's hand (world origin on the ground between the feet).
    EXPECT_GT(p.release.position.z(), 0.5);
    EXPECT_LT(p.release.position.z(), 1.6);
    // The reported release equals what the samples give.
    EXPECT_LT((p.release.velocity - planners::ballVelocity(w.model, p.times, p.q, p.base, ee, p.release.sample)).norm(),
              1e-12);
}

TEST(ThrowPlan, SetupAndReturnAreCollisionFreeAtAFinerResolution)
{
    const World& w = world();
    const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, request(3.0, 3));
    std::vector<int> group;
    for (const auto& n : p.groupJoints)
        group.push_back(w.model.qIndex(n));
    const Eigen::VectorXd home = w.model.homeConfiguration();
    auto groupOf = [&](const Eigen::VectorXd& q) {
        Eigen::VectorXd g(static_cast<Eigen::Index>(group.size()));
        for (size_t k = 0; k < group.size(); ++k)
            g[static_cast<Eigen::Index>(k)] = q[group[k]];
        return g;
    };
    // The planner checks motions every 0.01 rad; recheck every 0.002 rad between consecutive samples.
    for (int i = 1; i < static_cast<int>(p.q.size()); ++i)
    {
        if (i <= p.throwStart || i > p.throwEnd)
        {
            EXPECT_TRUE(planners::motionValid(w.model, w.cm, group, home, groupOf(p.q[static_cast<size_t>(i - 1)]),
                                              groupOf(p.q[static_cast<size_t>(i)]), 0.002))
                << "sample " << i;
        }
    }
}

TEST(ThrowPlan, SameSeedSamePlanOtherSeedOtherPlan)
{
    const World& w = world();
    const planners::ThrowPlan a = planners::planThrow(w.model, w.cm, w.map, request(3.0, 5));
    const planners::ThrowPlan b = planners::planThrow(w.model, w.cm, w.map, request(3.0, 5));
    ASSERT_EQ(a.q.size(), b.q.size());
    for (size_t i = 0; i < a.q.size(); ++i)
        ASSERT_EQ(a.q[i], b.q[i]) << "sample " << i;
    EXPECT_EQ(a.startPose, b.startPose);
    const planners::ThrowPlan c = planners::planThrow(w.model, w.cm, w.map, request(3.0, 6));
    EXPECT_NE(a.startPose, c.startPose);
}

TEST(ThrowPlan, SuccessRateOverSeeds)
{
    // 3 m/s at 45 degrees with right_arm_waist: the speed this model reaches reliably within its published
    // velocity limits while the ZMP stays inside the feet (4.9 m/s, the paper's, does not fit: see README).
    const World& w = world();
    int ok = 0;
    const int n = 10;
    for (int s = 100; s < 100 + n; ++s)
        try
        {
            const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, request(3.0, s));
            ok += p.checks.allPassed() ? 1 : 0;
        }
        catch (const InfeasibleError&)
        {
        }
    EXPECT_GE(ok, 8) << ok << " of " << n;
}

TEST(ThrowPlan, PaperOrderStartAnchorAlsoPlans)
{
    // L_d(0) drawn from the map and the line tracked forwards only (Lofaro et al. 2012 as published).
    const World& w = world();
    int ok = 0;
    for (int s = 1; s <= 4; ++s)
    {
        planners::ThrowRequest r = request(3.0, s);
        r.anchor = planners::LineAnchor::Start;
        try
        {
            const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, r);
            ok += p.checks.allPassed() ? 1 : 0;
            EXPECT_NEAR(p.release.speed, 3.0, 0.02 * 3.0);
        }
        catch (const InfeasibleError&)
        {
        }
    }
    EXPECT_GE(ok, 2);
}

// The number printed right after `key` in an error message (NaN when the key is missing).
static double numberAfter(const std::string& what, const std::string& key, size_t from = 0)
{
    const auto at = what.find(key, from);
    return at == std::string::npos ? std::nan("") : std::stod(what.substr(at + key.size()));
}

// The reason planThrow gives for refusing `r` (empty, and a test failure, when it plans).
static std::string refusal(const World& w, const planners::ThrowRequest& r, const std::string& why)
{
    try
    {
        planners::planThrow(w.model, w.cm, w.map, r);
        ADD_FAILURE() << why;
        return "";
    }
    catch (const InfeasibleError& e)
    {
        return e.what();
    }
}

TEST(ThrowPlan, InfeasibleAndBadRequests)
{
    const World& w = world();
    planners::ThrowRequest fast = request(12.0, 1);
    fast.maxDraws = 300;
    {
        const std::string what = refusal(w, fast, "12 m/s should be beyond the arm");
        EXPECT_NE(what.find("no throw found"), std::string::npos) << what;
        // The best found: the map's fastest pose along the direction, below the request.
        const double top = numberAfter(what, "the fastest map pose moves the ball at ");
        EXPECT_GT(top, 3.0) << what;
        EXPECT_LT(top, 12.0) << what;
        // A 12 m/s line is longer than the map's bounding box is wide, so no drawn release can fit it.
        const planners::ReleaseProfile profile(12.0, fast.profile);
        ASSERT_GT(profile.length(), w.map.bounds().diagonal().norm());
        EXPECT_NE(what.find("no drawn release pose has its whole line within the map"), std::string::npos) << what;
    }
    // At 4 m/s some lines fit the map and their release postures are fast enough, but the speed cannot be kept
    // along the line: the reason names the fastest posture among the fitting lines, which the ascent only raises
    // and which cannot beat the map-wide figure.
    planners::ThrowRequest four = request(4.0, 1);
    four.maxDraws = 300;
    {
        const std::string what = refusal(w, four, "4 m/s at 45 deg should not fit the arm and waist within their limits");
        const std::string key = "drawn release poses whose line stays in the map, the fastest moves the ball at ";
        const double stored = numberAfter(what, key);
        const double raised = numberAfter(what, " m/s at that margin, ", what.find(key));
        const double top = numberAfter(what, "with every joint at its speed limit (");
        ASSERT_TRUE(std::isfinite(stored) && std::isfinite(raised) && std::isfinite(top)) << what;
        EXPECT_GT(stored, 0.0) << what;
        EXPECT_GE(raised, stored - 1e-9) << what;
        EXPECT_LE(stored, top + 1e-9) << what;
    }
    planners::ThrowRequest behind = request(3.0, 1);
    behind.hasTarget = true;
    behind.target = Eigen::Vector3d(-5, 0, 0.8);
    EXPECT_THROW(planners::planThrow(w.model, w.cm, w.map, behind), InfeasibleError);
    planners::ThrowRequest nan = request(std::nan(""), 1);
    EXPECT_THROW(planners::planThrow(w.model, w.cm, w.map, nan), InputError);
    planners::ThrowRequest wrongGroup = request(3.0, 1);
    wrongGroup.group = "left_arm";
    EXPECT_THROW(planners::planThrow(w.model, w.cm, w.map, wrongGroup), InputError);
}

TEST(ThrowPlan, TargetModeFliesToTheTarget)
{
    // A target 1.5 m ahead at ground level (about 3 m/s from the hand): the speed follows from the flight, and the ball flown from the
    // exported release state lands there.
    const World& w = world();
    planners::ThrowRequest r;
    r.hasTarget = true;
    r.target = Eigen::Vector3d(1.5, -0.2, 0.0);
    r.elevation = 45 * kDeg;
    r.seed = 3;
    const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, r);
    EXPECT_TRUE(p.flight.reached);
    EXPECT_LT((p.flight.landing.head<2>() - r.target.head<2>()).norm(), 0.05);
}
