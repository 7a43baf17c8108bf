// The collision checker against closed forms and against plain FCL over every enabled pair.
#include "collision_models.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

using namespace throwkit;
using collision::BodyPair;
using collision::CheckerOptions;
using collision::CollisionData;
using collision::CollisionModel;
using collision::Verdict;

namespace
{

const std::string kDir = std::string(THROWKIT_BINARY_DIR) + "/collision_test_models";

std::string writeFile(const std::string& name, const std::string& text)
{
    std::filesystem::create_directories(kDir);
    const std::string path = kDir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

robots::Model fromString(const std::string& urdf, const std::string& srdf = "")
{
    return robots::loadModelFromStrings(urdf, srdf, kDir);
}

/// Root far away (so the two sliders are not adjacent through a geometry-less root); sphere A (r 0.1) slides
/// along x from the origin, box B (0.2 cube) slides along x from x = 1, cylinder C (r 0.05, length 0.4, axis z)
/// stands at y = 1.
const char* kSliders = R"(<robot name="sliders">
  <link name="root"><collision><origin xyz="0 0 5"/><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="A"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="B"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="C"><collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision></link>
  <joint name="qa" type="prismatic"><parent link="root"/><child link="A"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="qb" type="prismatic"><parent link="root"/><child link="B"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="qc" type="fixed"><parent link="root"/><child link="C"/><origin xyz="0 1 0"/></joint>
</robot>)";

Verdict expectedVerdict(const CollisionModel& cm, const std::vector<BodyPair>& pairs)
{
    Verdict v = Verdict::Free;
    for (const auto& p : pairs)
    {
        const Verdict pv = p.b < cm.numLinks()          ? Verdict::SelfCollision
                           : p.b == cm.groundBody()     ? Verdict::GroundCollision
                                                        : Verdict::WorldCollision;
        if (v == Verdict::Free || static_cast<int>(pv) < static_cast<int>(v))
            v = pv;
    }
    return v;
}

/// Fast path == plain FCL on n random poses: verdict and pair set; returns the number of colliding poses.
int expectAgreement(const CollisionModel& cm, int n, unsigned seed, long* fastCalls = nullptr, long* plainCalls = nullptr)
{
    const robots::Model& model = cm.model();
    CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(seed);
    int colliding = 0;
    std::vector<BodyPair> fast, plain;
    for (int i = 0; i < n; ++i)
    {
        const Eigen::VectorXd q = test::randomConfiguration(model, rng);
        robots::forwardKinematics(model, kin, q);
        collision::collidingPairs(cm, cd, kin, fast);
        if (fastCalls)
            *fastCalls += cd.narrowPhaseCalls();
        collision::collidingPairsPlain(cm, cd, kin, plain);
        if (plainCalls)
            *plainCalls += cd.narrowPhaseCalls();
        const Verdict v = collision::check(cm, cd, kin);
        const Verdict vp = collision::checkPlain(cm, cd, kin);
        EXPECT_EQ(fast, plain) << "pose " << i;
        EXPECT_EQ(v, vp) << "pose " << i;
        EXPECT_EQ(v, expectedVerdict(cm, plain)) << "pose " << i;
        if (fast != plain || v != vp)
            return -1;
        colliding += plain.empty() ? 0 : 1;
    }
    return colliding;
}

}  // namespace

TEST(CollisionChecker, SlidersClosedForm)
{
    const robots::Model model = fromString(kSliders);
    CheckerOptions co;
    co.ground = false;
    const CollisionModel cm(model, co);
    CollisionData cd(cm);
    robots::Data kin(model);
    const int A = model.linkIndex("A"), B = model.linkIndex("B"), C = model.linkIndex("C");
    EXPECT_TRUE(cm.isEnabled(A, B));
    EXPECT_TRUE(cm.isEnabled(A, C));
    EXPECT_FALSE(cm.isEnabled(model.linkIndex("root"), A));  // parent-child
    for (double qa : {-0.3, 0.0, 0.2, 0.75, 0.79, 0.81, 0.9})
    {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
        q[model.qIndex("qa")] = qa;
        robots::forwardKinematics(model, kin, q);
        // sphere face at qa + 0.1, box face at 0.9: gap 0.8 - qa; cylinder: hypot(qa, 1) - 0.15.
        const double dAB = 0.8 - qa, dAC = std::hypot(qa, 1.0) - 0.15;
        const auto r = collision::minimumDistance(cm, cd, kin);
        EXPECT_NEAR(r.distance, std::min(dAB, dAC), 1e-6) << qa;
        const BodyPair closest = dAB < dAC ? BodyPair{A, B} : BodyPair{A, C};
        EXPECT_EQ(r.pair, closest) << qa;
        EXPECT_EQ(collision::inCollision(cm, cd, kin), dAB < 0) << qa;
        if (dAB > 0)
        {
            EXPECT_NEAR((r.pointB - r.pointA).norm(), std::min(dAB, dAC), 1e-6);
        }
        if (dAB > 0 && dAB < dAC)
        {
            EXPECT_NEAR(r.pointA.x(), qa + 0.1, 1e-6);
        }
    }
}

TEST(CollisionChecker, AdjacencyThroughLinksWithoutGeometry)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    const CollisionModel cm(model);
    auto L = [&](const char* n) { return model.linkIndex(n); };
    EXPECT_TRUE(cm.isAdjacent(L("torso"), L("l_upper_arm")));  // through the geometry-less shoulder link
    EXPECT_FALSE(cm.isEnabled(L("torso"), L("l_upper_arm")));
    EXPECT_TRUE(cm.isAdjacent(L("pelvis"), L("l_thigh")));
    EXPECT_TRUE(cm.isAdjacent(L("l_forearm"), L("l_hand")));
    EXPECT_FALSE(cm.isAdjacent(L("head"), L("l_hand")));
    EXPECT_TRUE(cm.isEnabled(L("head"), L("l_hand")));
    EXPECT_TRUE(cm.isEnabled(L("torso"), L("r_hand")));
    EXPECT_TRUE(cm.isEnabled(L("l_forearm"), L("l_thigh")));
    EXPECT_FALSE(cm.hasGeometry(L("l_shoulder")));
    EXPECT_FALSE(cm.isEnabled(L("l_shoulder"), L("head")));
    // Feet (and their sole frames) touch the ground; nothing else does.
    std::vector<std::string> contact;
    for (int l : cm.groundContactLinks())
        contact.push_back(model.links[static_cast<size_t>(l)].name);
    std::sort(contact.begin(), contact.end());
    EXPECT_EQ(contact, (std::vector<std::string>{"l_foot", "l_sole", "r_foot", "r_sole"}));
    EXPECT_NEAR(cm.groundHeight(), -0.69, 1e-12);
    EXPECT_TRUE(cm.isEnabled(L("l_hand"), cm.groundBody()));
    EXPECT_FALSE(cm.isEnabled(L("l_foot"), cm.groundBody()));
    EXPECT_EQ(cm.bodyName(cm.groundBody()), "ground");
    // The pair list is sorted, unique and matches isEnabled.
    const auto& pairs = cm.enabledPairs();
    EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
    for (const auto& p : pairs)
        EXPECT_TRUE(cm.isEnabled(p.a, p.b) && cm.isEnabled(p.b, p.a));
}

TEST(CollisionChecker, SrdfPairsAndBadNames)
{
    const std::string urdf = test::miniHumanoidUrdf();
    const robots::Model model =
        fromString(urdf, R"(<robot name="mini_humanoid"><disable_collisions link1="head" link2="l_hand" reason="Never"/></robot>)");
    const int head = model.linkIndex("head"), hand = model.linkIndex("l_hand");
    EXPECT_FALSE(CollisionModel(model).isEnabled(head, hand));
    CheckerOptions co;
    co.useSrdf = false;
    EXPECT_TRUE(CollisionModel(model, co).isEnabled(head, hand));

    // The loader refuses an SRDF pair naming an unknown link; so does the checker for a hand-built model.
    EXPECT_THROW(fromString(urdf, R"(<robot name="m"><disable_collisions link1="head" link2="nope"/></robot>)"),
                 InputError);
    robots::Model bad = model;
    bad.disabledCollisions.emplace_back("head", "no_such_link");
    try
    {
        CollisionModel cm(bad);
        FAIL() << "expected InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
    }
    co = {};
    co.groundContactLinks = {"not_a_link"};
    EXPECT_THROW(CollisionModel(model, co), InputError);
    co = {};
    co.padding = -0.01;
    EXPECT_THROW(CollisionModel(model, co), InputError);
}

TEST(CollisionChecker, MissingAndUnreadableMeshesNameTheFile)
{
    auto urdfWithMesh = [](const std::string& file) {
        return "<robot name=\"m\"><link name=\"a\"><collision><geometry><mesh filename=\"" + file +
               "\"/></geometry></collision></link></robot>";
    };
    const robots::Model missing = fromString(urdfWithMesh("does_not_exist_part.stl"));
    try
    {
        CollisionModel cm(missing);
        FAIL() << "expected InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("does_not_exist_part.stl"), std::string::npos) << e.what();
    }
    writeFile("garbage_part.stl", "this is not a mesh\n");
    const robots::Model garbage = fromString(urdfWithMesh("garbage_part.stl"));
    try
    {
        CollisionModel cm(garbage);
        FAIL() << "expected InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("garbage_part.stl"), std::string::npos) << e.what();
    }
}

TEST(CollisionChecker, MeshCubeMatchesBox)
{
    // A 0.2 m cube as an ASCII STL (12 triangles, outward normals) against the same cube as a box primitive.
    const double h = 0.1;
    const Eigen::Vector3d v[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                  {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
    const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    std::ostringstream stl;
    stl << "solid cube\n";
    for (const auto& t : f)
    {
        const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
        stl << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
        for (int k = 0; k < 3; ++k)
            stl << "   vertex " << v[t[k]].x() << " " << v[t[k]].y() << " " << v[t[k]].z() << "\n";
        stl << "  endloop\n endfacet\n";
    }
    stl << "endsolid cube\n";
    writeFile("cube.stl", stl.str());
    std::string meshUrdf = kSliders;
    meshUrdf.replace(meshUrdf.find("<box size=\"0.2 0.2 0.2\"/>"), 25, "<mesh filename=\"cube.stl\"/>");
    const robots::Model boxModel = fromString(kSliders), meshModel = fromString(meshUrdf);
    CheckerOptions co;
    co.ground = false;
    const CollisionModel boxCm(boxModel, co), meshCm(meshModel, co);
    CollisionData boxCd(boxCm), meshCd(meshCm);
    robots::Data kin(boxModel);
    for (double qa : {0.0, 0.5, 0.7, 0.79, 0.81, 0.85})
    {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(boxModel.nq);
        q[boxModel.qIndex("qa")] = qa;
        robots::forwardKinematics(boxModel, kin, q);
        EXPECT_EQ(collision::inCollision(boxCm, boxCd, kin), collision::inCollision(meshCm, meshCd, kin)) << qa;
        const auto rb = collision::minimumDistance(boxCm, boxCd, kin);
        const auto rm = collision::minimumDistance(meshCm, meshCd, kin);
        if (rb.distance > 0)
        {
            EXPECT_NEAR(rb.distance, rm.distance, 1e-6) << qa;
        }
    }
    // Padding a mesh moves its faces out by the margin (the cube's vertex normals point along the diagonals,
    // so the faces move by padding / sqrt(3) at the corners and the face centres follow them).
    co.padding = 0.03;
    const CollisionModel meshPadded(meshModel, co);
    CollisionData padCd(meshPadded);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(boxModel.nq);
    q[boxModel.qIndex("qa")] = 0.78;  // 0.02 apart unpadded
    robots::forwardKinematics(boxModel, kin, q);
    EXPECT_FALSE(collision::inCollision(meshCm, meshCd, kin));
    EXPECT_TRUE(collision::inCollision(meshPadded, padCd, kin));
}

TEST(CollisionChecker, RandomShellTreesFastEqualsPlain)
{
    // 5 random trees x 2000 poses = 10,000 poses, with the ground and a world box.
    long fastCalls = 0, plainCalls = 0;
    int colliding = 0;
    for (unsigned seed = 1; seed <= 5; ++seed)
    {
        const robots::Model model = fromString(test::randomShellUrdf(seed));
        CheckerOptions co;
        co.groundMode = collision::GroundMode::Fixed;
        co.groundHeight = -0.6;
        collision::WorldBox box;
        box.name = "platform";
        box.pose.translation = Eigen::Vector3d(0.3, 0.0, 0.0);
        box.pose.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        box.size = Eigen::Vector3d(0.2, 0.3, 0.1);
        co.worldBoxes.push_back(box);
        const CollisionModel cm(model, co);
        const int c = expectAgreement(cm, 2000, seed, &fastCalls, &plainCalls);
        ASSERT_GE(c, 0) << "seed " << seed;
        colliding += c;
    }
    std::printf("random shell trees: 10000 poses, %d colliding, narrow-phase calls fast %ld vs plain %ld\n",
                colliding, fastCalls, plainCalls);
    EXPECT_GT(colliding, 200);
    EXPECT_LT(colliding, 9900);
    EXPECT_LT(fastCalls * 5, plainCalls);
}

TEST(CollisionChecker, MiniHumanoidFastEqualsPlainAndDistances)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    const CollisionModel cm(model);
    const int colliding = expectAgreement(cm, 10000, 7);
    ASSERT_GE(colliding, 0);
    std::printf("mini humanoid: 10000 poses, %d colliding\n", colliding);

    // Minimum distance: the fast, culled search returns exactly FCL's minimum over every enabled pair.
    CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(11);
    int negative = 0;
    for (int i = 0; i < 2000; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        const auto fast = collision::minimumDistance(cm, cd, kin);
        const int fastCalls = cd.narrowPhaseCalls();
        const auto plain = collision::minimumDistancePlain(cm, cd, kin);
        ASSERT_EQ(fast.distance, plain.distance) << "pose " << i;
        ASSERT_EQ(fast.pair, plain.pair) << "pose " << i;
        EXPECT_LE(fastCalls, cd.narrowPhaseCalls());
        EXPECT_EQ(fast.distance < 0, collision::inCollision(cm, cd, kin)) << "pose " << i << " d " << fast.distance;
        negative += fast.distance < 0 ? 1 : 0;
    }
    EXPECT_GT(negative, 0);
}

TEST(CollisionChecker, PaddingAndScaleGrowTheCollidingSetMonotonically)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    std::vector<std::unique_ptr<CollisionModel>> cms;
    for (double p : {0.0, 0.005, 0.02, 0.05})
    {
        CheckerOptions co;
        co.padding = p;
        cms.push_back(std::make_unique<CollisionModel>(model, co));
    }
    for (double s : {1.05, 1.1})
    {
        CheckerOptions co;
        co.scale = s;
        co.padding = 0.05;  // on top of the largest padding
        cms.push_back(std::make_unique<CollisionModel>(model, co));
    }
    std::vector<CollisionData> cds;
    for (const auto& cm : cms)
        cds.emplace_back(*cm);
    robots::Data kin(model);
    std::mt19937_64 rng(3);
    std::vector<int> counts(cms.size(), 0);
    for (int i = 0; i < 3000; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        std::vector<BodyPair> prev;
        double prevDist = INFINITY;
        for (size_t k = 0; k < cms.size(); ++k)
        {
            std::vector<BodyPair> cur;
            collision::collidingPairs(*cms[k], cds[k], kin, cur);
            for (const auto& p : prev)
                ASSERT_TRUE(std::binary_search(cur.begin(), cur.end(), p)) << "pose " << i << " level " << k;
            const double d = collision::minimumDistance(*cms[k], cds[k], kin).distance;
            if (prevDist > 0)
            {
                EXPECT_LE(d, prevDist + 1e-9) << "pose " << i << " level " << k;
            }
            prevDist = d;
            counts[k] += cur.empty() ? 0 : 1;
            prev = cur;
        }
    }
    for (size_t k = 1; k < counts.size(); ++k)
        EXPECT_LE(counts[k - 1], counts[k]);
    EXPECT_LT(counts.front(), counts.back());
}

TEST(CollisionChecker, GroundCatchesAHandBelowTheSoles)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    const CollisionModel cm(model);
    CollisionData cd(cm);
    robots::Data kin(model);
    const int hand = model.linkIndex("r_hand"), foot = model.linkIndex("r_foot");
    auto boxBottom = [&](int link, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
        const auto& T = kin.linkPose[static_cast<size_t>(link)];
        double z = INFINITY;
        for (int c = 0; c < 8; ++c)
        {
            const Eigen::Vector3d corner(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(),
                                         c & 4 ? half.z() : -half.z());
            z = std::min(z, T.act(centre + corner).z());
        }
        return z;
    };
    // Standing, arms down: the hand bottom is at 0.05 + 0.4 - 0.25 - 0.22 - 0.1 = -0.12, soles at -0.69.
    robots::forwardKinematics(model, kin, model.homeConfiguration());
    EXPECT_EQ(collision::check(cm, cd, kin), Verdict::Free);
    EXPECT_NEAR(boxBottom(hand, {0, 0, -0.05}, {0.02, 0.04, 0.05}), -0.12, 1e-12);
    EXPECT_NEAR(cm.groundHeightAt(kin), -0.69, 1e-12);

    // Squat with the root fixed: the legs fold, the floor comes up with the soles, and the hanging hand ends up
    // below them. The expected contact comes from the box corners, independently of the checker.
    for (double depth : {0.2, 0.6, 0.9, 1.1, 1.25})
    {
        Eigen::VectorXd q = model.homeConfiguration();
        for (const char* s : {"l", "r"})
        {
            q[model.qIndex(std::string(s) + "_hp")] = -depth;
            q[model.qIndex(std::string(s) + "_kn")] = 2 * depth;
            q[model.qIndex(std::string(s) + "_ap")] = -depth;
        }
        robots::forwardKinematics(model, kin, q);
        const double sole = boxBottom(foot, {0.03, 0, -0.02}, {0.1, 0.05, 0.02});
        const double handLow = boxBottom(hand, {0, 0, -0.05}, {0.02, 0.04, 0.05});
        EXPECT_NEAR(cm.groundHeightAt(kin), sole, 1e-12);
        std::vector<BodyPair> pairs;
        collision::collidingPairs(cm, cd, kin, pairs);
        const bool handHits = std::find(pairs.begin(), pairs.end(), BodyPair{hand, cm.groundBody()}) != pairs.end();
        EXPECT_EQ(handHits, handLow < sole) << "depth " << depth << " hand " << handLow << " sole " << sole;
        if (handLow < sole - 1e-3 && pairs.size() == 2)
        {
            EXPECT_EQ(collision::check(cm, cd, kin), Verdict::GroundCollision);
        }
    }
    // With the ground off, the same squat is free of the ground.
    CheckerOptions co;
    co.ground = false;
    const CollisionModel noGround(model, co);
    EXPECT_EQ(noGround.groundBody(), -1);
    // Fixed ground just above the standing hand: the hand (and the legs) hit it.
    co = {};
    co.groundMode = collision::GroundMode::Fixed;
    co.groundHeight = -0.11;
    const CollisionModel fixed(model, co);
    CollisionData fd(fixed);
    robots::forwardKinematics(model, kin, model.homeConfiguration());
    std::vector<BodyPair> pairs;
    collision::collidingPairs(fixed, fd, kin, pairs);
    EXPECT_NE(std::find(pairs.begin(), pairs.end(), BodyPair{hand, fixed.groundBody()}), pairs.end());
    const auto d = collision::minimumDistance(fixed, fd, kin);
    EXPECT_LT(d.distance, -0.1);  // the thighs reach 0.32 below the pelvis: -0.32 + 0.11 = -0.21 or lower
}

TEST(CollisionChecker, WorldBoxAndVerdictPrecedence)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    CheckerOptions co;
    collision::WorldBox table;
    table.name = "table";
    table.pose.translation = Eigen::Vector3d(0.45, -0.2, 0.45);
    table.size = Eigen::Vector3d(0.2, 0.2, 0.2);
    co.worldBoxes.push_back(table);
    const CollisionModel cm(model, co);
    CollisionData cd(cm);
    robots::Data kin(model);
    const int box = cm.bodyIndex("table");
    ASSERT_EQ(box, cm.numLinks() + 1);
    Eigen::VectorXd q = model.homeConfiguration();
    robots::forwardKinematics(model, kin, q);
    EXPECT_EQ(collision::check(cm, cd, kin), Verdict::Free);
    // Right arm raised forward (shoulder pitch -pi/2 points the arm along +x): the hand reaches x ~ 0.57.
    q[model.qIndex("r_sp")] = -M_PI / 2;
    robots::forwardKinematics(model, kin, q);
    EXPECT_EQ(collision::check(cm, cd, kin), Verdict::WorldCollision);
    std::vector<BodyPair> pairs;
    collision::collidingPairs(cm, cd, kin, pairs);
    EXPECT_NE(std::find(pairs.begin(), pairs.end(), BodyPair{model.linkIndex("r_hand"), box}), pairs.end());
    // Also push the left hand into the torso: self-collision takes precedence.
    q[model.qIndex("l_sr")] = -0.6;
    q[model.qIndex("l_eb")] = -2.0;
    robots::forwardKinematics(model, kin, q);
    collision::collidingPairs(cm, cd, kin, pairs);
    EXPECT_EQ(collision::check(cm, cd, kin), expectedVerdict(cm, pairs));
}

TEST(CollisionChecker, ThreadsShareTheModel)
{
    const robots::Model model = fromString(test::miniHumanoidUrdf());
    const CollisionModel cm(model);
    std::vector<Eigen::VectorXd> poses;
    std::mt19937_64 rng(5);
    for (int i = 0; i < 2000; ++i)
        poses.push_back(test::randomConfiguration(model, rng));
    std::vector<int> serial(poses.size()), par(poses.size());
    {
        CollisionData cd(cm);
        robots::Data kin(model);
        for (size_t i = 0; i < poses.size(); ++i)
        {
            robots::forwardKinematics(model, kin, poses[i]);
            serial[i] = static_cast<int>(collision::check(cm, cd, kin));
        }
    }
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t)
        threads.emplace_back([&, t]() {
            CollisionData cd(cm);
            robots::Data kin(model);
            for (size_t i = static_cast<size_t>(t); i < poses.size(); i += 2)
            {
                robots::forwardKinematics(model, kin, poses[i]);
                par[i] = static_cast<int>(collision::check(cm, cd, kin));
            }
        });
    for (auto& th : threads)
        th.join();
    EXPECT_EQ(serial, par);
}
