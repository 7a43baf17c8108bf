// The allowed-collision-matrix generator and the SRDF writer.
#include "collision_models.hpp"

#include <throwkit/collision/acm.hpp>
#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace throwkit;

namespace
{

/// Root box; "twin" overlaps the root's sibling "overlap" always (both fixed-offset spheres around the same
/// point on two different revolute joints about that point); "far" can never reach "twin".
const char* kAcmRobot = R"(<robot name="acm_robot">
  <link name="root"><collision><origin xyz="0 0 -1"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="twin"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="overlap"><collision><origin xyz="0.01 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="swing"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="far"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="root"/><child link="twin"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="root"/><child link="overlap"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j3" type="revolute"><parent link="root"/><child link="swing"/><axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" velocity="1" effort="1"/></joint>
  <joint name="j4" type="fixed"><parent link="root"/><child link="far"/><origin xyz="5 0 0"/></joint>
</robot>)";

/// Reason of every pair, under both orders of the names.
std::map<std::pair<std::string, std::string>, std::string> reasons(const collision::AcmResult& r)
{
    std::map<std::pair<std::string, std::string>, std::string> out;
    for (const auto& p : r.pairs)
    {
        out[{p.a, p.b}] = p.reason;
        out[{p.b, p.a}] = p.reason;
    }
    return out;
}

}  // namespace

TEST(CollisionAcm, AdjacentAlwaysNever)
{
    const robots::Model model = robots::loadModelFromStrings(kAcmRobot);
    collision::AcmOptions o;
    o.samples = 2000;
    const auto res = collision::generateAcm(model, o);
    const auto r = reasons(res);
    EXPECT_EQ(r.at({"root", "twin"}), "Adjacent");
    EXPECT_EQ(r.at({"root", "far"}), "Adjacent");
    EXPECT_EQ(r.at({"twin", "overlap"}), "Always");  // centres 0.01 apart, radii 0.1: every sample
    EXPECT_EQ(r.at({"twin", "far"}), "Never");       // 5 m apart
    EXPECT_EQ(r.at({"overlap", "far"}), "Never");
    // swing (r 0.05 on a 0.5 m arm) never reaches the twins (0.1 at the axis): 0.5 - 0.05 > 0.11.
    EXPECT_EQ(r.at({"twin", "swing"}), "Never");
    EXPECT_EQ(res.samples, 2000);
    for (const auto& p : res.disabled)
        EXPECT_FALSE(p.reason.empty());
}

TEST(CollisionAcm, SometimesCollidingPairsStayAndKeepIsHonoured)
{
    const robots::Model model = robots::loadModelFromStrings(test::miniHumanoidUrdf());
    collision::AcmOptions o;
    o.samples = 3000;
    o.seed = 42;
    o.keep = {{"r_hand", "head"}};
    const auto a = collision::generateAcm(model, o);
    const auto b = collision::generateAcm(model, o);
    ASSERT_EQ(a.pairs.size(), b.pairs.size());
    for (size_t i = 0; i < a.pairs.size(); ++i)
    {
        EXPECT_EQ(a.pairs[i].reason, b.pairs[i].reason);  // deterministic for a seed
        EXPECT_EQ(a.pairs[i].collisions, b.pairs[i].collisions);
    }
    const auto r = reasons(a);
    // A hand can really hit the torso and the other forearm: sampled, not disabled.
    EXPECT_EQ(r.at({"torso", "r_hand"}), "");
    EXPECT_EQ(r.at({"head", "r_hand"}), "");  // kept even if sampling never saw it
    EXPECT_EQ(r.at({"torso", "l_upper_arm"}), "Adjacent");  // through the geometry-less shoulder
    // A foot cannot reach the head with the pelvis fixed (legs 0.64 m, head 0.47 m above the pelvis).
    EXPECT_EQ(r.at({"head", "l_foot"}), "Never");
    // Every "Never" pair really never collided and every enabled pair sometimes did (or was kept).
    for (const auto& p : a.pairs)
    {
        if (p.reason == "Never")
        {
            EXPECT_EQ(p.collisions, 0);
        }
        if (p.reason.empty() && !p.kept)
        {
            EXPECT_GT(p.collisions, 0);
        }
    }
    o.keep = {{"r_hand", "no_such_link"}};
    EXPECT_THROW(collision::generateAcm(model, o), InputError);
}

TEST(CollisionAcm, SrdfWriterReplacesPairsAndKeepsTheRest)
{
    const std::string srdf = R"(<?xml version="1.0"?>
<robot name="mini_humanoid">
  <group name="right_arm"><joint name="r_sp"/><joint name="r_sr"/><joint name="r_eb"/></group>
  <group_state name="home" group="right_arm"><joint name="r_sp" value="-0.1"/></group_state>
  <disable_collisions link1="head" link2="r_hand" reason="Never"/>
  <disable_collisions link1="head" link2="l_hand"></disable_collisions>
</robot>
)";
    const robots::Model model = robots::loadModelFromStrings(test::miniHumanoidUrdf(), srdf);
    ASSERT_EQ(model.disabledCollisions.size(), 2u);
    collision::AcmOptions o;
    o.samples = 500;
    const auto res = collision::generateAcm(model, o);  // ignores the SRDF's own pairs
    const std::string text = collision::srdfWithDisabledPairs(srdf, model.name, res.disabled, "generated by throwkit collision acm: samples 500");
    EXPECT_EQ(text.find("link1=\"head\" link2=\"l_hand\"></disable"), std::string::npos);
    const robots::Model back = robots::loadModelFromStrings(test::miniHumanoidUrdf(), text);
    EXPECT_EQ(back.disabledCollisions.size(), res.disabled.size());
    EXPECT_NE(back.group("right_arm"), nullptr);
    EXPECT_NEAR(back.homeConfiguration()[back.qIndex("r_sp")], -0.1, 1e-12);
    for (size_t i = 0; i < res.disabled.size(); ++i)
    {
        EXPECT_EQ(back.disabledCollisions[i].first, res.disabled[i].a);
        EXPECT_EQ(back.disabledReasons[i], res.disabled[i].reason);
    }
    // Rewriting the rewritten file gives the same text (the old header comment is replaced, not stacked).
    EXPECT_EQ(collision::srdfWithDisabledPairs(text, model.name, res.disabled, "generated by throwkit collision acm: samples 500"), text);
    // No SRDF at all: a minimal document.
    const std::string minimal = collision::srdfWithDisabledPairs("", "mini_humanoid", res.disabled);
    EXPECT_EQ(robots::loadModelFromStrings(test::miniHumanoidUrdf(), minimal).disabledCollisions.size(),
              res.disabled.size());
}
