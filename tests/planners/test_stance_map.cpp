// whole_body_stance maps (srm::kStanceGroup) and the throws planned from them: every stored pose rechecked here with
// FK and the collision module (feet on their standing poses, no collision, the stored point is the ball's, the
// static CoM over the feet), builds are deterministic, a mismatched map is refused, and a plan from the map passes
// every check with the release recomputed from the exported samples matching the request.
#include "hubo_world.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/balance.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/cache.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit;

namespace
{
constexpr double kDeg = M_PI / 180;

const test::HuboWorld& world() { return test::huboWorld(); }

srm::BuildOptions stanceOptions(std::uint64_t samples)
{
    srm::BuildOptions o;
    o.group = srm::kStanceGroup;
    o.ee = "ball";
    o.samples = samples;
    return o;
}

/// The stance map the planner tests use: 200k samples (about 4 s on two cores), cached next to the shared map.
const srm::SparseReachableMap& stanceMap()
{
    static const srm::SparseReachableMap map = srm::findOrBuild(
        world().model, stanceOptions(200000), std::string(THROWKIT_BINARY_DIR) + "/test-srm-cache");
    return map;
}

/// Soles at home in the standing frame, computed here from FK alone (SRDF home, soles' midpoint at the origin).
void homeSoles(const robots::Model& m, robots::Transform& left, robots::Transform& right)
{
    robots::Data d(m);
    const int l = m.linkIndex("left_sole"), r = m.linkIndex("right_sole");
    robots::forwardKinematics(m, d, m.homeConfiguration());
    robots::Transform base;
    base.translation = -0.5 * (d.linkPose[static_cast<size_t>(l)].translation + d.linkPose[static_cast<size_t>(r)].translation);
    robots::forwardKinematics(m, d, m.homeConfiguration(), base);
    left = d.linkPose[static_cast<size_t>(l)];
    right = d.linkPose[static_cast<size_t>(r)];
}
}  // namespace

TEST(StanceMap, StoredPosesKeepTheFeetAreCollisionFreeAndBalanced)
{
    const auto& w = world();
    const auto& map = stanceMap();
    ASSERT_GT(map.numPoses(), 50000u);
    EXPECT_EQ(map.info().group, srm::kStanceGroup);
    EXPECT_EQ(map.info().frame, "world");
    const planners::StanceMapLayout L = planners::stanceMapLayout(w.model, map, "ball");
    EXPECT_EQ(L.arm.size(), 8u);   // WST and the seven right-arm joints
    EXPECT_EQ(L.legs.size(), 12u);
    robots::Transform left0, right0;
    homeSoles(w.model, left0, right0);
    const int ls = w.model.linkIndex("left_sole"), rs = w.model.linkIndex("right_sole"), ee = w.model.linkIndex("ball");
    const robots::Feet feet(w.model);
    robots::Data d(w.model);
    collision::CollisionData cd(w.cm);
    std::vector<Eigen::Vector2d> polygon;
    double worstFoot = 0, worstPoint = 0, minPitch = 1, maxPitch = -1, minZ = 1, maxZ = -1;
    int colliding = 0, outside = 0, checked = 0;
    // Every 7th pose (about 25k): FK with the stored joints and base, then the independent checks.
    for (std::uint32_t i = 0; i < map.numPoses(); i += 7, ++checked)
    {
        Eigen::VectorXd q = w.model.homeConfiguration();
        robots::Transform base;
        planners::stancePose(map, L, i, q, base);
        const float* v = map.jointValues(i);
        const double pitch = v[L.pitchColumn], z = v[L.zColumn];
        minPitch = std::min(minPitch, pitch);
        maxPitch = std::max(maxPitch, pitch);
        minZ = std::min(minZ, z);
        maxZ = std::max(maxZ, z);
        // The base is a pure pitch about y and a height change.
        EXPECT_LT((base.rotation - Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix()).norm(), 1e-12);
        robots::forwardKinematics(w.model, d, q, base);
        for (const auto& [link, home] : {std::pair{ls, left0}, std::pair{rs, right0}})
        {
            const robots::Transform& T = d.linkPose[static_cast<size_t>(link)];
            worstFoot = std::max(worstFoot, (T.translation - home.translation).norm());
            // Flat and with the home heading: 0.1 mm over a 0.1 m half-sole.
            worstFoot = std::max(worstFoot, 0.1 * Eigen::AngleAxisd(T.rotation * home.rotation.transpose()).angle());
        }
        worstPoint = std::max(worstPoint, (d.linkPose[static_cast<size_t>(ee)].translation - map.position(i)).norm());
        colliding += collision::check(w.cm, cd, d) != collision::Verdict::Free;
        feet.supportPolygon(d, robots::Contacts{}, polygon);
        outside += robots::signedDistance(polygon, robots::centerOfMass(w.model, d, {}).head<2>()) < 0;
        for (int k = 0; k < w.model.nq; ++k)
            ASSERT_TRUE(q[k] >= w.model.lowerLimits[k] - 1e-9 && q[k] <= w.model.upperLimits[k] + 1e-9)
                << w.model.qName(k) << " of pose " << i;
    }
    EXPECT_LT(worstFoot, 1e-4) << "feet moved (issue 7: <= 0.1 mm)";
    EXPECT_LT(worstPoint, 1e-6) << "stored point vs FK of the stored joints";
    EXPECT_EQ(colliding, 0) << "of " << checked;
    EXPECT_EQ(outside, 0) << "of " << checked;
    // The lean and crouch ranges are covered (defaults: -0.10..0.30 rad, -0.08..0 m).
    EXPECT_LT(minPitch, -0.09);
    EXPECT_GT(maxPitch, 0.29);
    EXPECT_LT(minZ, -0.075);
    EXPECT_GT(maxZ, -0.005);
}

TEST(StanceMap, SameSeedSameBytesAnyThreadCountAndTheKeyRecordsTheStance)
{
    const auto& w = world();
    srm::BuildOptions o = stanceOptions(20000);
    o.threads = 1;
    const auto a = srm::SrmBuilder(w.model, o).buildBytes();
    o.threads = 2;
    const auto b = srm::SrmBuilder(w.model, o).buildBytes();
    EXPECT_EQ(a, b);
    o.seed = 7;
    EXPECT_NE(srm::SrmBuilder(w.model, o).buildBytes(), a);
    // The lean range is part of the map: another range, another cache key and header.
    srm::BuildOptions o2 = stanceOptions(20000);
    o2.stance.pitchUpper = 0.2;
    EXPECT_NE(srm::SrmBuilder(w.model, o2).cacheKey(), srm::SrmBuilder(w.model, stanceOptions(20000)).cacheKey());
    const auto map = srm::SparseReachableMap::fromBytes(std::vector<unsigned char>(a));
    EXPECT_NE(map.info().json.find("\"stance\""), std::string::npos);
    EXPECT_EQ(map.info().joints[map.info().joints.size() - 2].name, "base_pitch");
    // Bad stance options are input errors.
    o2.stance.pitchLower = 0.5;
    EXPECT_THROW(srm::SrmBuilder(w.model, o2), InputError);
}

TEST(StanceMap, MismatchedMapsAreRefused)
{
    const auto& w = world();
    planners::ThrowRequest r;
    r.speed = 2.5;
    // The right_arm_waist map is not a stance map, and the stance map is not a right_arm_waist map.
    EXPECT_THROW(planners::planStanceThrow(w.model, w.cm, w.map, r, {}), InputError);
    r.group = "right_arm_waist";
    EXPECT_THROW(planners::planThrow(w.model, w.cm, stanceMap(), r), InputError);
    EXPECT_THROW(planners::stanceMapLayout(w.model, stanceMap(), "left_hand"), InputError);
}

TEST(StanceThrow, PlanFromTheStanceMapPassesEveryCheckAndItsReleaseMatches)
{
    const auto& w = world();
    planners::ThrowRequest r;
    r.group = srm::kStanceGroup;
    r.speed = 2.8;
    r.elevation = 45 * kDeg;
    r.seed = 1;
    const planners::WholeBodyPlan wp = planners::planStanceThrow(w.model, w.cm, stanceMap(), r, {});
    const planners::ThrowPlan& p = wp.plan;
    ASSERT_TRUE(p.checks.allPassed()) << planners::describeFailedCheck(p.checks);
    ASSERT_EQ(p.bases.size(), p.q.size());
    // Recompute from the exported samples: FK with each sample's base pose, central differences.
    const int ee = w.model.linkIndex("ball");
    const size_t i = static_cast<size_t>(p.release.sample);
    robots::Data d(w.model);
    robots::forwardKinematics(w.model, d, p.q[i - 1], p.bases[i - 1]);
    const Eigen::Vector3d a = d.linkPose[static_cast<size_t>(ee)].translation;
    robots::forwardKinematics(w.model, d, p.q[i + 1], p.bases[i + 1]);
    const Eigen::Vector3d b = d.linkPose[static_cast<size_t>(ee)].translation;
    const Eigen::Vector3d v = (b - a) / (p.times[i + 1] - p.times[i - 1]);
    const Eigen::Vector3d want = 2.8 * Eigen::Vector3d(std::cos(45 * kDeg), 0, std::sin(45 * kDeg));
    EXPECT_LT(std::fabs(v.norm() - 2.8) / 2.8, 0.02);
    EXPECT_LT(std::acos(std::clamp(v.normalized().dot(want.normalized()), -1.0, 1.0)), 1 * kDeg);
    // The release starts from the map: the released point is a stored point (release-anchored draw).
    EXPECT_LT((stanceMap().position(p.startPose) - p.release.position).norm(), 1e-3);
    // The lean is a degree of freedom of the plan: the pelvis pitches, and about the hip line only (the hips'
    // midpoint keeps its height offset), with the feet on their standing poses at every sample.
    robots::Transform left0, right0;
    homeSoles(w.model, left0, right0);
    double pitchMin = 1, pitchMax = -1, worstFoot = 0;
    for (size_t k = 0; k < p.q.size(); ++k)
    {
        const Eigen::AngleAxisd aa(p.bases[k].rotation);
        const double pitch = aa.angle() * aa.axis().y();
        EXPECT_LT(std::fabs(aa.angle() * aa.axis().x()) + std::fabs(aa.angle() * aa.axis().z()), 1e-9);
        pitchMin = std::min(pitchMin, pitch);
        pitchMax = std::max(pitchMax, pitch);
        robots::forwardKinematics(w.model, d, p.q[k], p.bases[k]);
        worstFoot = std::max({worstFoot,
                              (d.linkPose[static_cast<size_t>(w.model.linkIndex("left_sole"))].translation -
                               left0.translation).norm(),
                              (d.linkPose[static_cast<size_t>(w.model.linkIndex("right_sole"))].translation -
                               right0.translation).norm()});
    }
    EXPECT_GT(pitchMax - pitchMin, 0.01);
    EXPECT_LT(worstFoot, 1e-4);
    // Same seed, same plan.
    const planners::WholeBodyPlan again = planners::planStanceThrow(w.model, w.cm, stanceMap(), r, {});
    ASSERT_EQ(again.plan.q.size(), p.q.size());
    EXPECT_EQ(again.plan.startPose, p.startPose);
    EXPECT_LT((again.plan.q[i] - p.q[i]).norm(), 1e-12);
}

TEST(StanceThrow, TargetModeIsExactPerDraw)
{
    const auto& w = world();
    planners::ThrowRequest r;
    r.group = srm::kStanceGroup;
    r.hasTarget = true;
    r.target = Eigen::Vector3d(1.5, -0.3, 0.0);
    const planners::WholeBodyPlan wp = planners::planStanceThrow(w.model, w.cm, stanceMap(), r, {});
    EXPECT_TRUE(wp.plan.checks.allPassed()) << planners::describeFailedCheck(wp.plan.checks);
    ASSERT_TRUE(wp.plan.flight.reached);
    EXPECT_LT((wp.plan.flight.landing.head<2>() - r.target.head<2>()).norm(), 0.03);
    // Beyond the robot: infeasible, with the speed the target needs.
    r.target = Eigen::Vector3d(9.22, 0.0, 0.8);
    r.maxDraws = 300;
    try
    {
        planners::planStanceThrow(w.model, w.cm, stanceMap(), r, {});
        ADD_FAILURE() << "a 9 m target planned";
    }
    catch (const InfeasibleError& e)
    {
        EXPECT_NE(std::string(e.what()).find("the target needs about"), std::string::npos) << e.what();
    }
}
