// Long seed sweeps of the throw planner (ctest label `long`: ./test.sh --long).
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/cache.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace throwkit;

namespace
{
constexpr double kDeg = M_PI / 180;

struct World
{
    robots::Model model = robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    collision::CollisionModel cm{model};
    srm::SparseReachableMap map;
    World()
    {
        srm::BuildOptions o;
        o.group = "right_arm_waist";
        o.ee = "ball";
        o.samples = 1000000;
        map = srm::findOrBuild(model, o, std::string(THROWKIT_BINARY_DIR) + "/test-srm-cache");
    }
};

planners::ThrowRequest request(double speed, std::uint64_t seed)
{
    planners::ThrowRequest r;
    r.speed = speed;
    r.elevation = 45 * kDeg;
    r.seed = seed;
    return r;
}
}  // namespace

TEST(ThrowPlanLong, HundredSeedsAtThreeMetresPerSecond)
{
    // The paper's protocol (0.1 s hold, right_arm_waist, 45 degrees) at the speed this model reaches with every
    // check true; the joint-velocity and torque peaks of every plan are printed.
    static const World w;
    int ok = 0;
    std::vector<double> vel, tau;
    for (int s = 1; s <= 100; ++s)
        try
        {
            const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, request(3.0, s));
            if (p.checks.allPassed())
                ++ok;
            vel.push_back(p.checks.maxVelocityRatio);
            tau.push_back(p.checks.maxTorqueRatio);
            EXPECT_NEAR(p.release.speed, 3.0, 0.02 * 3.0) << "seed " << s;
        }
        catch (const InfeasibleError&)
        {
        }
    std::sort(vel.begin(), vel.end());
    std::sort(tau.begin(), tau.end());
    if (!vel.empty())
        std::printf("plans %zu, every check true %d; velocity ratio median %.3f max %.3f; torque ratio median %.3f "
                    "max %.3f\n",
                    vel.size(), ok, vel[vel.size() / 2], vel.back(), tau[tau.size() / 2], tau.back());
    EXPECT_GE(ok, 90);
}

TEST(ThrowPlanLong, PaperSpeedIsRefusedWithTheReason)
{
    // 4.9 m/s at 45 degrees with a 0.1 s straight hold does not fit this model's joint speed limits and fixed
    // stance (README, "what the planner reaches"): exit 1 with the counts and the best found, never a bad plan.
    static const World w;
    for (int s = 1; s <= 3; ++s)
    {
        try
        {
            const planners::ThrowPlan p = planners::planThrow(w.model, w.cm, w.map, request(4.9, s));
            // Should a plan appear, it must be a true one.
            EXPECT_TRUE(p.checks.allPassed()) << "seed " << s;
            EXPECT_NEAR(p.release.speed, 4.9, 0.02 * 4.9);
        }
        catch (const InfeasibleError& e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find("no throw found"), std::string::npos) << what;
            EXPECT_NE(what.find("joint speed limits"), std::string::npos) << what;
        }
    }
}
