// The shipped Hubo KHR-4 (primitive shells + its SRDF): the fast path equals plain FCL exactly on random poses.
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
const std::string kHubo = std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf";
}  // namespace

TEST(CollisionHubo, RandomPosesFastEqualsPlainFcl)
{
    const robots::Model model = robots::loadModel(kHubo);
    const CollisionModel cm(model);
    const Agreement a = agree(cm, 10000, 2012);
    EXPECT_EQ(a.poses, 10000);
    std::printf("Hubo: %d/10000 random poses agree (%d colliding: %d self, %d ground); narrow-phase calls fast %ld "
                "vs plain %ld; %zu enabled pairs\n",
                a.poses, a.colliding, a.self, a.ground, a.fastCalls, a.plainCalls, cm.enabledPairs().size());
    EXPECT_GT(a.colliding, 0);
    EXPECT_LT(a.colliding, 10000);
    // With 5% padding (the SRM paper) as well.
    CheckerOptions co;
    co.scale = 1.05;
    const CollisionModel padded(model, co);
    EXPECT_EQ(agree(padded, 2000, 7).poses, 2000);
}

TEST(CollisionHubo, RandomPosesMinimumDistanceEqualsFcl)
{
    const robots::Model model = robots::loadModel(kHubo);
    const CollisionModel cm(model);
    const int ok = agreeDistance(cm, 10000, 2013);
    EXPECT_EQ(ok, 10000);
    std::printf("Hubo: %d/10000 random poses give FCL's minimum distance exactly\n", ok);
}

TEST(CollisionHubo, HomeAndZeroAreFreeAndTheSolesDefineTheGround)
{
    const robots::Model model = robots::loadModel(kHubo);
    const CollisionModel cm(model);
    CollisionData cd(cm);
    robots::Data kin(model);
    std::vector<std::string> contact;
    for (int l : cm.groundContactLinks())
        contact.push_back(model.links[static_cast<size_t>(l)].name);
    std::sort(contact.begin(), contact.end());
    EXPECT_EQ(contact, (std::vector<std::string>{"Body_LAR", "Body_RAR", "left_sole", "right_sole"}));
    for (const auto& q : {model.homeConfiguration(), Eigen::VectorXd(Eigen::VectorXd::Zero(model.nq))})
    {
        robots::forwardKinematics(model, kin, q);
        std::vector<BodyPair> pairs;
        collision::collidingPairs(cm, cd, kin, pairs);
        EXPECT_TRUE(pairs.empty());
        // The soles (bottom face of the FootBase box) are the ground.
        const auto& sole = kin.linkPose[static_cast<size_t>(model.linkIndex("right_sole"))];
        EXPECT_NEAR(cm.groundHeightAt(kin), sole.translation.z(), 1e-9);
    }
}

