// The real models: the shipped Hubo KHR-4 (primitive shells + its SRDF) and the UR5 with STL meshes from
// ../shared/models (skipped when the folder is absent). The fast path must equal plain FCL exactly.
#include "collision_models.hpp"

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

namespace
{

const std::string kHubo = std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf";
const std::string kUr5Dir = std::string(THROWKIT_SHARED_DIR) + "/models/example-robot-data/robots/ur_description";
const std::string kUr5 = kUr5Dir + "/urdf/ur5_robot.urdf";
const std::string kUr5Srdf = kUr5Dir + "/srdf/ur5.srdf";

struct Agreement
{
    int poses = 0, colliding = 0, self = 0, ground = 0;
    long fastCalls = 0, plainCalls = 0;
};

/// Random whole-body poses: verdict and pair set of the fast path == plain FCL over every enabled pair.
Agreement agree(const CollisionModel& cm, int n, unsigned seed)
{
    const robots::Model& model = cm.model();
    CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(seed);
    std::vector<BodyPair> fast, plain;
    Agreement a;
    for (int i = 0; i < n; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        collision::collidingPairs(cm, cd, kin, fast);
        a.fastCalls += cd.narrowPhaseCalls();
        collision::collidingPairsPlain(cm, cd, kin, plain);
        a.plainCalls += cd.narrowPhaseCalls();
        const auto v = collision::check(cm, cd, kin);
        const auto vp = collision::checkPlain(cm, cd, kin);
        EXPECT_EQ(fast, plain) << "pose " << i;
        EXPECT_EQ(v, vp) << "pose " << i;
        if (fast != plain || v != vp)
            break;
        ++a.poses;
        a.colliding += plain.empty() ? 0 : 1;
        a.self += v == collision::Verdict::SelfCollision ? 1 : 0;
        a.ground += v == collision::Verdict::GroundCollision ? 1 : 0;
    }
    return a;
}

/// Minimum distance of the fast path == FCL distance() over every enabled pair.
int agreeDistance(const CollisionModel& cm, int n, unsigned seed)
{
    const robots::Model& model = cm.model();
    CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(seed);
    int ok = 0;
    for (int i = 0; i < n; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        const auto fast = collision::minimumDistance(cm, cd, kin);
        const auto plain = collision::minimumDistancePlain(cm, cd, kin);
        EXPECT_EQ(fast.distance, plain.distance) << "pose " << i;
        EXPECT_EQ(fast.pair, plain.pair) << "pose " << i;
        if (fast.distance != plain.distance || fast.pair != plain.pair)
            break;
        ++ok;
    }
    return ok;
}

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
