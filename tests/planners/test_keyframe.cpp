// The key-frame throw's quartic interpolation (analytic and finite-difference checks) and its planner.
#include <throwkit/planners/keyframe.hpp>
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace throwkit;
using planners::QuarticSpline;

namespace
{

/// Uneven knots and values, three channels (one constant).
QuarticSpline example()
{
    const std::vector<double> t = {0.0, 0.4, 0.55, 1.1, 1.3, 2.0};
    Eigen::MatrixXd y(6, 3);
    y << 0.0, 1.0, 0.3,  //
        1.2, -0.5, 0.3,  //
        0.9, 0.4, 0.3,   //
        -1.5, 2.0, 0.3,  //
        -1.0, 1.5, 0.3,  //
        0.2, 0.0, 0.3;
    return QuarticSpline(t, y);
}

const robots::Model& hubo()
{
    static const robots::Model m = robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    return m;
}

}  // namespace

TEST(QuarticSpline, PassesThroughEveryKeyAtItsTime)
{
    const QuarticSpline s = example();
    const std::vector<double>& t = s.knotTimes();
    for (int i = 0; i < static_cast<int>(t.size()); ++i)
    {
        const Eigen::VectorXd y = s.evaluate(t[static_cast<size_t>(i)]);
        // From both neighbouring segments' polynomials too.
        if (i > 0)
        {
            EXPECT_LT((s.evaluateOnSegment(i - 1, t[static_cast<size_t>(i)], 0) - y).cwiseAbs().maxCoeff(), 1e-9) << i;
        }
        if (i < s.segments())
        {
            EXPECT_LT((s.evaluateOnSegment(i, t[static_cast<size_t>(i)], 0) - y).cwiseAbs().maxCoeff(), 1e-9) << i;
        }
    }
    EXPECT_NEAR(s.evaluate(0.4)[0], 1.2, 1e-9);
    EXPECT_NEAR(s.evaluate(1.1)[1], 2.0, 1e-9);
    EXPECT_NEAR(s.evaluate(2.0)[0], 0.2, 1e-9);
    // A constant channel stays constant (zero jerk).
    EXPECT_NEAR(s.evaluate(0.77)[2], 0.3, 1e-9);
    EXPECT_LT(s.maxAbsJerk(2), 1e-6);
}

TEST(QuarticSpline, VelocityAndAccelerationAreContinuousAndZeroAtTheEnds)
{
    const QuarticSpline s = example();
    const std::vector<double>& t = s.knotTimes();
    for (int i = 1; i < s.segments(); ++i)
        for (int d = 1; d <= 2; ++d)
        {
            const Eigen::VectorXd left = s.evaluateOnSegment(i - 1, t[static_cast<size_t>(i)], d);
            const Eigen::VectorXd right = s.evaluateOnSegment(i, t[static_cast<size_t>(i)], d);
            EXPECT_LT((left - right).cwiseAbs().maxCoeff(), 1e-7 * (1 + left.cwiseAbs().maxCoeff()))
                << "knot " << i << " derivative " << d;
        }
    for (int d = 1; d <= 2; ++d)
    {
        EXPECT_LT(s.evaluateOnSegment(0, t.front(), d).cwiseAbs().maxCoeff(), 1e-8) << d;
        EXPECT_LT(s.evaluateOnSegment(s.segments() - 1, t.back(), d).cwiseAbs().maxCoeff(), 1e-7) << d;
    }
    // Finite differences across each knot: no jump in the first difference quotient of position or velocity.
    const double h = 1e-6;
    for (int i = 1; i < s.segments(); ++i)
    {
        const double k = t[static_cast<size_t>(i)];
        const Eigen::VectorXd vl = (s.evaluate(k) - s.evaluate(k - h)) / h, vr = (s.evaluate(k + h) - s.evaluate(k)) / h;
        EXPECT_LT((vl - vr).cwiseAbs().maxCoeff(), 1e-3) << i;
        const Eigen::VectorXd al = (s.evaluate(k, 1) - s.evaluate(k - h, 1)) / h;
        const Eigen::VectorXd ar = (s.evaluate(k + h, 1) - s.evaluate(k, 1)) / h;
        EXPECT_LT((al - ar).cwiseAbs().maxCoeff(), 1e-2 * (1 + al.cwiseAbs().maxCoeff())) << i;
    }
}

TEST(QuarticSpline, DerivativesMatchFiniteDifferencesAndJerkIsBounded)
{
    const QuarticSpline s = example();
    const double h = 1e-4;
    for (int c = 0; c < 2; ++c)
    {
        const double bound = s.maxAbsJerk(c);
        EXPECT_TRUE(std::isfinite(bound));
        EXPECT_GT(bound, 0);
        double fdMax = 0;
        for (double t = 0.01; t < 1.99; t += 0.0137)
        {
            for (int d = 0; d < 3; ++d)
            {
                const double fd = (s.evaluate(t + h, d)[c] - s.evaluate(t - h, d)[c]) / (2 * h);
                EXPECT_NEAR(fd, s.evaluate(t, d + 1)[c], 1e-4 * (1 + std::fabs(fd))) << "t " << t << " d " << d;
            }
            EXPECT_LE(std::fabs(s.evaluate(t, 3)[c]), bound * (1 + 1e-9));
            // Third finite difference of the positions (what a controller sees at 200 Hz) within the bound.
            const double dt = 0.005;
            const double j3 = (s.evaluate(t + 1.5 * dt)[c] - 3 * s.evaluate(t + 0.5 * dt)[c] +
                               3 * s.evaluate(t - 0.5 * dt)[c] - s.evaluate(t - 1.5 * dt)[c]) /
                              (dt * dt * dt);
            fdMax = std::max(fdMax, std::fabs(j3));
        }
        EXPECT_LE(fdMax, bound * 1.01) << c;
    }
}

TEST(QuarticSpline, SymmetricKeysGiveASymmetricMotion)
{
    // Three knots: the 4N + 2 = 10 conditions fix the 10 coefficients, so the interpolant is unique; with
    // mirror-symmetric data it must be mirror-symmetric, with zero velocity at the middle key.
    const std::vector<double> t = {0, 1, 2};
    Eigen::MatrixXd y(3, 1);
    y << 0, 1, 0;
    const QuarticSpline s(t, y);
    // Symmetric data, symmetric spline: p(1 - u) = p(1 + u).
    for (double u : {0.1, 0.37, 0.8})
    {
        EXPECT_NEAR(s.evaluate(1 - u)[0], s.evaluate(1 + u)[0], 1e-9) << u;
    }
    EXPECT_NEAR(s.evaluate(1.0, 1)[0], 0.0, 1e-9);
}

TEST(QuarticSpline, RejectsTooFewOrUnorderedKnots)
{
    Eigen::MatrixXd y2(2, 1), y3(3, 1);
    y2 << 0, 1;
    y3 << 0, 1, 2;
    EXPECT_THROW(QuarticSpline({0, 1}, y2), InputError);
    EXPECT_THROW(QuarticSpline({0, 1, 1}, y3), InputError);
    EXPECT_THROW(QuarticSpline({0, 2, 1}, y3), InputError);
    y3(1, 0) = NAN;
    EXPECT_THROW(QuarticSpline({0, 1, 2}, y3), InputError);
}

namespace
{
planners::KeyframeRequest smallThrow()
{
    planners::KeyframeRequest r;
    r.source = "test.json";
    r.frames = {{"start", 0.0, {}},
                {"back", 0.6, {{"RSP", 0.6}, {"REB", -1.2}}},
                {"release", 0.9, {{"RSP", -0.6}, {"REB", -0.6}}},
                {"end", 1.5, {}}};
    r.releaseFrame = "release";
    return r;
}

/// validateKeyframes(r) throws an InputError whose message holds `needle` (and `source`, when not empty).
void expectInputError(const robots::Model& m, const planners::KeyframeRequest& r, const std::string& needle,
                      const std::string& source)
{
    try
    {
        planners::validateKeyframes(m, r);
        ADD_FAILURE() << "no error for " << needle;
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        if (!source.empty())
        {
            EXPECT_NE(std::string(e.what()).find(source), std::string::npos) << e.what();
        }
    }
}
}  // namespace

TEST(KeyframePlanner, SamplesPassThroughTheKeyPosesAndReleaseThere)
{
    const auto& m = hubo();
    const collision::CollisionModel cm(m);
    const auto kp = planners::planKeyframeThrow(m, cm, smallThrow());
    const auto& p = kp.plan;
    ASSERT_EQ(kp.keySamples.size(), 4u);
    const int rsp = m.qIndex("RSP"), reb = m.qIndex("REB");
    EXPECT_NEAR(p.q[static_cast<size_t>(kp.keySamples[1])][rsp], 0.6, 1e-9);
    EXPECT_NEAR(p.q[static_cast<size_t>(kp.keySamples[2])][reb], -0.6, 1e-9);
    EXPECT_NEAR(p.times[static_cast<size_t>(kp.keySamples[2])], 0.9 - kp.timeOffset, 1e-12);
    EXPECT_EQ(p.release.sample, kp.keySamples[2]);
    EXPECT_GT(p.release.speed, 0.5);
    // Untouched joints stay at home; the moving ones are listed.
    EXPECT_NEAR(p.q[static_cast<size_t>(kp.keySamples[2])][m.qIndex("WST")], m.homeConfiguration()[m.qIndex("WST")], 1e-12);
    EXPECT_EQ(p.groupJoints, (std::vector<std::string>{"RSP", "REB"}));
    // The exported release agrees with the FK finite difference of the samples, and the checks are recomputed.
    const int ee = m.linkIndex("ball");
    EXPECT_LT((planners::ballVelocity(m, p.times, p.q, p.base, ee, p.release.sample) - p.release.velocity).norm(), 1e-12);
    EXPECT_TRUE(p.checks.withinPositionLimits);
    EXPECT_GT(p.checks.maxVelocityRatio, 0);
}

TEST(KeyframePlanner, WristBoostAddsAlongTheReleaseAndKeepsTheJointsOnlySpeed)
{
    const auto& m = hubo();
    const collision::CollisionModel cm(m);
    auto r = smallThrow();
    const auto a = planners::planKeyframeThrow(m, cm, r);
    r.wristBoost = 3.0;
    const auto b = planners::planKeyframeThrow(m, cm, r);
    EXPECT_DOUBLE_EQ(a.plan.release.speed, b.plan.release.speed);
    EXPECT_NEAR(b.plan.boostedVelocity.norm(), a.plan.release.speed + 3.0, 1e-12);
    EXPECT_NEAR(b.plan.boostedVelocity.normalized().dot(a.plan.release.velocity.normalized()), 1.0, 1e-12);
    EXPECT_GT(b.plan.flight.landing.head<2>().norm(), a.plan.flight.landing.head<2>().norm());
}

TEST(KeyframePlanner, BadRequestsNameTheFieldAndWhy)
{
    const auto& m = hubo();
    auto expectError = [&](const planners::KeyframeRequest& r, const std::string& needle) {
        expectInputError(m, r, needle, "test.json");
    };
    auto r = smallThrow();
    r.frames[1].joints["XYZ"] = 0.1;
    expectError(r, "frames[1] ('back').joints.XYZ: not a joint");
    r = smallThrow();
    r.frames[2].time = 0.6;
    expectError(r, "frames[2] ('release').time");
    r = smallThrow();
    r.frames[1].joints["RSP"] = NAN;
    expectError(r, "joints.RSP: not a finite number");
    r = smallThrow();
    r.frames[1].joints["REB"] = 1.0;
    expectError(r, "joints.REB: 1 rad is outside the joint's limits");
    r = smallThrow();
    r.releaseFrame = "nope";
    expectError(r, "no key frame is named 'nope'");
    r = smallThrow();
    r.releaseTime = 0.5;
    expectError(r, "release: give either");
    r = smallThrow();
    r.frames.resize(2);
    expectError(r, "at least 3 key frames");
    r = smallThrow();
    r.releaseFrame = "start";
    expectError(r, "is the first or last key frame");
    r = smallThrow();
    r.frames.back().time = 1e9;
    expectError(r, "frames: the key frames span");
    r = smallThrow();
    r.frames[1].rest = r.frames[2].rest = true;
    expectError(r, "2 inner key frames rest, at most 1");
    r = smallThrow();
    r.wristBoost = -1;
    expectError(r, "wrist_boost");
}

TEST(KeyframePlanner, ReleaseAtANamedTimeBetweenKeyFrames)
{
    const auto& m = hubo();
    const collision::CollisionModel cm(m);
    auto r = smallThrow();
    r.releaseFrame.clear();
    r.releaseTime = 0.8237;  // not on the 5 ms grid of the key times: the samples are shifted to put it on one
    const auto kp = planners::planKeyframeThrow(m, cm, r);
    const auto& p = kp.plan;
    EXPECT_NEAR(p.times[static_cast<size_t>(p.release.sample)] + kp.timeOffset, 0.8237, 1e-9);
    EXPECT_LE(kp.timeOffset, 0.0);
    EXPECT_GT(kp.timeOffset, -0.005);
    // The samples are the spline at their key-frame times; the lead-in before the first key rests there.
    for (size_t i = 0; i < p.q.size(); i += 17)
    {
        EXPECT_LT((p.q[i] - kp.spline.evaluate(p.times[i] + kp.timeOffset)).cwiseAbs().maxCoeff(), 1e-12) << i;
    }
    EXPECT_LT((p.q.front() - m.homeConfiguration()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GE(p.times.back() + kp.timeOffset, 1.5 - 1e-9);
}

// ---- the key-frame throw with the step -----------------------------------------------------------------------

namespace
{
/// World pose of a sole at sample i, from FK of the plan's own samples (joints and base pose).
robots::Transform solePose(const robots::Model& m, const planners::ThrowPlan& p, size_t i, const char* sole)
{
    robots::Data d(m);
    robots::forwardKinematics(m, d, p.q[i], p.bases[i]);
    return d.linkPose[static_cast<size_t>(m.linkIndex(sole))];
}
}  // namespace

TEST(KeyframeStep, FeetStayPutTheLeftFootStepsAndTheReleaseComesFromTheSamples)
{
    const auto& m = hubo();
    const collision::CollisionModel cm(m);
    auto r = smallThrow();
    r.step = true;
    r.stepReleaseOffset = 0.05;  // fixed timing: this test is about the composition, not the search
    const auto kp = planners::planKeyframeThrow(m, cm, r);
    const auto& p = kp.plan;
    ASSERT_EQ(p.bases.size(), p.q.size());
    ASSERT_EQ(p.contacts.size(), p.q.size());
    EXPECT_TRUE(kp.stepSearch.empty());
    EXPECT_NEAR(kp.stepReleaseOffset, 0.05, 1e-9);
    EXPECT_NEAR(p.times[static_cast<size_t>(p.release.sample)] - kp.landing, 0.05, 1e-9);
    EXPECT_NEAR(kp.landing - kp.liftOff, r.stepOptions.singleSupport, 0.006);
    // The key-frame joints are played unchanged at their key samples (the upper body is not touched by the step).
    EXPECT_NEAR(p.q[static_cast<size_t>(kp.keySamples[1])][m.qIndex("RSP")], 0.6, 1e-9);
    EXPECT_EQ(p.release.sample, kp.keySamples[2]);
    // Feet: each foot in contact stays where it is for the whole run of samples it is in contact (single support:
    // the stance foot; double support within 0.1 mm), and the left foot lands step-length ahead.
    int single = 0;
    for (int side = 0; side < 2; ++side)
    {
        const char* sole = side == 0 ? "left_sole" : "right_sole";
        std::vector<robots::Transform> runStart;
        bool inRun = false;
        robots::Transform first;
        for (size_t i = 0; i < p.q.size(); ++i)
        {
            const bool c = side == 0 ? p.contacts[i].left : p.contacts[i].right;
            if (!c)
            {
                inRun = false;
                continue;
            }
            const robots::Transform T = solePose(m, p, i, sole);
            if (!inRun)
            {
                first = T;
                runStart.push_back(T);
                inRun = true;
            }
            const double tol = p.contacts[i].both() ? 1e-4 : 1e-6;
            single += p.contacts[i].both() ? 0 : 1;
            EXPECT_LT((T.translation - first.translation).norm(), tol) << sole << " sample " << i;
            EXPECT_LT((T.rotation - first.rotation).norm(), 1e-4) << sole << " sample " << i;
            EXPECT_NEAR(T.translation.z(), 0.0, 1e-4) << sole << " sample " << i;
        }
        if (side == 0)
        {
            ASSERT_EQ(runStart.size(), 2u);  // before the step and after the landing
            EXPECT_NEAR(runStart[1].translation.x() - runStart[0].translation.x(), r.stepOptions.length, 1e-4);
            EXPECT_NEAR(runStart[1].translation.y() - runStart[0].translation.y(), 0.0, 1e-4);
        }
        else
            EXPECT_EQ(runStart.size(), 1u);  // the right foot never leaves the ground
    }
    EXPECT_GT(single, 60);  // 0.4 s of single support at 200 Hz on the right foot
    // The base moves (the pelvis carries the CoM onto the front foot), and the release velocity is the FK finite
    // difference of the samples with their base poses: the base's share is what a fixed root would miss.
    const int ee = m.linkIndex("ball");
    const auto rel = static_cast<size_t>(p.release.sample);
    EXPECT_GT((p.bases.back().translation - p.bases.front().translation).norm(), 0.03);
    const Eigen::Vector3d v = planners::ballVelocity(m, p.times, p.q, p.bases, ee, p.release.sample);
    EXPECT_LT((v - p.release.velocity).norm(), 1e-12);
    const Eigen::Vector3d fixedRoot = planners::ballVelocity(m, p.times, p.q, p.bases[rel], ee, p.release.sample);
    EXPECT_LT((v - fixedRoot - kp.baseContribution).norm(), 1e-12);
    EXPECT_GT(kp.baseContribution.norm(), 1e-3);
    // The checks are those of the samples on the floating base (contacts per sample, the ball carried to release).
    const auto c = planners::computeWholeBodyChecks(m, cm, p.times, p.q, p.bases, p.contacts, ee, r.ball.mass,
                                                    p.release.sample);
    EXPECT_EQ(c.maxTorqueRatio, p.checks.maxTorqueRatio);
    EXPECT_EQ(c.maxTorqueJoint, p.checks.maxTorqueJoint);
    EXPECT_EQ(c.zmpMinMargin, p.checks.zmpMinMargin);
    EXPECT_EQ(c.maxVelocityRatio, p.checks.maxVelocityRatio);
    // Leg joints are part of the motion now.
    EXPECT_NE(std::find(p.groupJoints.begin(), p.groupJoints.end(), "LKN"), p.groupJoints.end());
}

TEST(KeyframeStep, SearchKeepsTheFastestTimingThatPassesEveryCheck)
{
    const auto& m = hubo();
    const collision::CollisionModel cm(m);
    auto r = smallThrow();
    r.step = true;
    const auto kp = planners::planKeyframeThrow(m, cm, r);
    ASSERT_EQ(kp.stepSearch.size(), planners::keyframeStepOffsets(r.stepOptions).size());
    bool anyPass = false;
    double fastest = 0;
    for (const auto& t : kp.stepSearch)
        if (t.allPassed)
        {
            anyPass = true;
            fastest = std::max(fastest, t.speed);
        }
    if (anyPass)
    {
        // The fastest passing timing, or one within 0.005 m/s of it with a larger ZMP margin.
        EXPECT_TRUE(kp.plan.checks.allPassed());
        EXPECT_GE(kp.plan.release.speed, fastest - 0.005);
        for (const auto& t : kp.stepSearch)
            if (t.allPassed && t.speed >= fastest - 0.005)
            {
                EXPECT_GE(kp.plan.checks.zmpMinMargin, t.zmpMinMargin);
            }
    }
    else
    {
        double bestMargin = -1e9;
        for (const auto& t : kp.stepSearch)
            bestMargin = std::max(bestMargin, t.zmpMinMargin);
        EXPECT_DOUBLE_EQ(kp.plan.checks.zmpMinMargin, bestMargin);
    }
    // Deterministic: the same request gives the same plan.
    const auto again = planners::planKeyframeThrow(m, cm, r);
    EXPECT_EQ(again.stepReleaseOffset, kp.stepReleaseOffset);
    EXPECT_EQ(again.plan.release.speed, kp.plan.release.speed);
}

TEST(KeyframeStep, BadStepRequestsNameTheFieldAndWhy)
{
    const auto& m = hubo();
    auto expectError = [&](const planners::KeyframeRequest& r, const std::string& needle) {
        expectInputError(m, r, needle, "");
    };
    auto r = smallThrow();
    r.step = true;
    r.frames[1].joints["LKN"] = 0.3;
    expectError(r, "frames[1].joints.LKN: a leg joint");
    r = smallThrow();
    r.step = true;
    r.stepOptions.length = 0.8;
    expectError(r, "--step-length");
    r = smallThrow();
    r.step = true;
    r.stepReleaseOffset = INFINITY;
    expectError(r, "--step-release-offset");
    // Without the step a leg joint is a key-frame joint like any other.
    r = smallThrow();
    r.frames[1].joints["LKN"] = 0.3;
    EXPECT_NO_THROW(planners::validateKeyframes(m, r));
}
