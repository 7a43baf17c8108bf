// The UR5 with STL meshes from ../shared/models (skipped when the folder is absent): fast path == plain FCL.
#include "agreement.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

using namespace throwkit;
using collision::BodyPair;
using collision::CheckerOptions;
using collision::CollisionData;
using collision::CollisionModel;
using test::agree;
using test::agreeDistance;
using test::Agreement;

namespace
{
const std::string kUr5Dir = std::string(THROWKIT_SHARED_DIR) + "/models/example-robot-data/robots/ur_description";
const std::string kUr5 = kUr5Dir + "/urdf/ur5_robot.urdf";
const std::string kUr5Srdf = kUr5Dir + "/srdf/ur5.srdf";
}  // namespace

TEST(CollisionUr5, StlMeshesFastEqualsPlainFcl)
{
    if (!std::filesystem::exists(kUr5))
        GTEST_SKIP() << "no " << kUr5;
    const robots::Model model = robots::loadModel(kUr5, kUr5Srdf);
    ASSERT_EQ(model.disabledCollisions.size(), 10u);
    const CollisionModel cm(model);
    // The SRDF's pairs are off; forearm-wrist_1 and upper_arm-base are among them.
    EXPECT_FALSE(cm.isEnabled(model.linkIndex("forearm_link"), model.linkIndex("wrist_3_link")));
    EXPECT_FALSE(cm.isEnabled(model.linkIndex("base_link"), model.linkIndex("upper_arm_link")));
    EXPECT_TRUE(cm.isEnabled(model.linkIndex("base_link"), model.linkIndex("wrist_2_link")));
    EXPECT_TRUE(cm.isEnabled(model.linkIndex("upper_arm_link"), model.linkIndex("wrist_1_link")));
    // The base stands on the ground.
    const auto& contact = cm.groundContactLinks();
    EXPECT_NE(std::find(contact.begin(), contact.end(), model.linkIndex("base_link")), contact.end());
    const Agreement a = agree(cm, 10000, 5);
    EXPECT_EQ(a.poses, 10000);
    std::printf("UR5 (STL meshes): %d/10000 random poses agree (%d colliding: %d self, %d ground); narrow-phase "
                "calls fast %ld vs plain %ld\n",
                a.poses, a.colliding, a.self, a.ground, a.fastCalls, a.plainCalls);
    EXPECT_GT(a.self, 0);
    EXPECT_GT(a.ground, 0);
    EXPECT_EQ(agreeDistance(cm, 300, 6), 300);
}
