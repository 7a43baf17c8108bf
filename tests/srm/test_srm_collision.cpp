// No stored pose collides: every pose of a map is rechecked with the collision module (a planar arm with
// geometry that can hit itself, and the Hubo KHR-4 right_arm_waist group with its `ball` end effector).
#include "test_models.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/map.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace throwkit;

namespace
{

/// Recheck every stored pose: full FK from the fixed joints + stored joints, then the checker; and FK of the
/// ee reproduces the stored position. Returns the number of poses checked.
std::uint32_t recheck(const robots::Model& m, const srm::SparseReachableMap& map, const srm::BuildOptions& o,
                      const std::vector<int>& groupQ)
{
    const collision::CollisionModel cm(m, o.collision);
    collision::CollisionData cd(cm);
    robots::Data data(m);
    Eigen::VectorXd q = o.fixedJoints.size() > 0 ? o.fixedJoints : m.homeConfiguration();
    const int ee = m.linkIndex(o.ee);
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
    {
        const float* j = map.jointValues(i);
        for (std::size_t k = 0; k < groupQ.size(); ++k)
            q[groupQ[k]] = j[k];
        robots::forwardKinematics(m, data, q);
        EXPECT_EQ(collision::check(cm, cd, data), collision::Verdict::Free) << "stored pose " << i << " collides";
        EXPECT_LT((data.linkPose[static_cast<std::size_t>(ee)].translation - map.position(i)).norm(), 2e-6) << i;
        if (::testing::Test::HasFailure())
            return i;
    }
    return map.numPoses();
}

}  // namespace

TEST(SrmCollision, PlanarArmKeepsOnlyFreePoses)
{
    const robots::Model m = test::planarArmWithGeometry();
    srm::BuildOptions o;
    o.group = "arm";
    o.ee = "hand";
    o.samples = 20000;
    o.perCell = 4;
    o.threads = 2;
    o.collision.ground = false;
    o.checkEverySample = true;  // exact rejection counts
    srm::SrmBuilder builder(m, o);
    srm::BuildStats stats;
    const auto map = srm::SparseReachableMap::fromBytes(builder.buildBytes(&stats));
    // The hand hits the shoulder box when the elbow folds back: about 15% of the samples.
    EXPECT_GT(stats.selfCollision, o.samples / 20);
    EXPECT_LT(stats.selfCollision, o.samples / 3);
    EXPECT_EQ(stats.checked, o.samples);
    EXPECT_EQ(stats.free + stats.selfCollision + stats.groundCollision + stats.worldCollision, stats.checked);
    EXPECT_EQ(recheck(m, map, o, builder.groupJoints()), map.numPoses());
    // Folded-back poses (|elbow| near pi, hand inside the 0.44 m box) are absent.
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
        ASSERT_LT(std::abs(map.jointValues(i)[1]), 3.14159 - 0.3) << i;
    // The default build (skipping full cells) keeps the same map.
    o.checkEverySample = false;
    EXPECT_TRUE(srm::SrmBuilder(m, o).buildBytes() == srm::SrmBuilder(m, o).buildBytes());
    srm::BuildOptions exact = o;
    exact.checkEverySample = true;
    EXPECT_TRUE(srm::SrmBuilder(m, o).buildBytes() == srm::SrmBuilder(m, exact).buildBytes());
}

TEST(SrmCollision, HuboRightArmWaistMapIsCollisionFree)
{
    const std::string urdf = robots::defaultRobotPath();
    if (!std::filesystem::exists(urdf))
        GTEST_SKIP() << "the shipped Hubo model is not in this checkout yet: " << urdf;
    const robots::Model m = robots::loadModel(urdf);
    srm::BuildOptions o;
    o.group = "right_arm_waist";
    o.ee = "ball";
    o.samples = 30000;
    o.threads = 2;
    srm::SrmBuilder builder(m, o);
    srm::BuildStats stats;
    const auto map = srm::SparseReachableMap::fromBytes(builder.buildBytes(&stats));
    EXPECT_GT(map.numPoses(), 1000u);
    EXPECT_EQ(map.info().robotHash, m.contentHash);
    EXPECT_EQ(recheck(m, map, o, builder.groupJoints()), map.numPoses());
    // Thread count does not change the map.
    o.threads = 1;
    EXPECT_TRUE(srm::SrmBuilder(m, o).buildBytes() == builder.buildBytes());
}
