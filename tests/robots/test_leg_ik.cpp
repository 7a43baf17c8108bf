// Leg IK: the closed form is exact on an ideal leg, closed form + Newton reaches the Hubo's soles to 1e-9 over
// random reachable poses, unreachable targets fail with a clear message, and whole-body stance configurations keep
// the feet still while the pelvis moves.
#include "../robots/biped_urdf.hpp"

#include <throwkit/robots/leg_ik.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace throwkit;
using namespace throwkit::robots;
using throwkit::robots::LegIk;
using throwkit::robots::WholeBodyIk;

namespace
{
const Model& hubo()
{
    static const Model m = loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    return m;
}

double rotationError(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B)
{
    return Eigen::AngleAxisd(A * B.transpose()).angle();
}

/// Random leg joint values inside the limits, knee at least 0.15 rad (away from the straight-knee singularity),
/// hip roll and ankle roll within +-0.4 rad.
Eigen::VectorXd randomLeg(const Model& m, const LegIk& leg, std::mt19937& rng, Eigen::VectorXd q)
{
    for (size_t k = 0; k < 6; ++k)
    {
        const int i = leg.qIndices()[k];
        double lo = m.lowerLimits[i], hi = m.upperLimits[i];
        if (k == 3)
            lo = std::max(lo, 0.15);
        if (k == 1 || k == 5)
        {
            lo = std::max(lo, -0.4);
            hi = std::min(hi, 0.4);
        }
        std::uniform_real_distribution<double> u(lo, hi);
        q[i] = u(rng);
    }
    return q;
}

Transform randomPelvis(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1, 1);
    Transform T;
    T.translation = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 0.8 + 0.1 * u(rng));
    T.rotation = (Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return T;
}
}  // namespace

TEST(LegIk, ClosedFormIsExactOnAnIdealLeg)
{
    const Model m = loadModelFromStrings(test::bipedUrdf(0.32, 0.28, 0.03, -0.09));
    Data d(m);
    std::mt19937 rng(1);
    for (const char* sole : {"left_sole", "right_sole"})
    {
        const LegIk leg(m, sole);
        ASSERT_TRUE(leg.hasClosedForm());
        EXPECT_NEAR(leg.thigh(), 0.32, 1e-15);
        EXPECT_NEAR(leg.shank(), 0.28, 1e-15);
        for (int trial = 0; trial < 200; ++trial)
        {
            const Eigen::VectorXd q = randomLeg(m, leg, rng, Eigen::VectorXd::Zero(m.nq));
            const Transform pelvis = randomPelvis(rng);
            forwardKinematics(m, d, q, pelvis);
            const Transform target = d.linkPose[static_cast<size_t>(leg.soleLink())];
            const robots::Vector6d sol = leg.closedForm(pelvis, target);
            for (size_t k = 0; k < 6; ++k)
                EXPECT_NEAR(sol[static_cast<Eigen::Index>(k)], q[leg.qIndices()[k]], 1e-9) << sole << " joint " << k;
        }
    }
}

TEST(LegIk, HuboRandomReachablePosesRoundTrip)
{
    const Model& m = hubo();
    Data d(m);
    std::mt19937 rng(2);
    int maxIterations = 0, kept = 0;
    double worstSeed = 0;
    for (const char* sole : {"left_sole", "right_sole"})
    {
        const LegIk leg(m, sole);
        ASSERT_TRUE(leg.hasClosedForm());
        for (int trial = 0; trial < 300; ++trial)
        {
            const Eigen::VectorXd qTrue = randomLeg(m, leg, rng, m.homeConfiguration());
            const Transform pelvis = randomPelvis(rng);
            forwardKinematics(m, d, qTrue, pelvis);
            const Transform target = d.linkPose[static_cast<size_t>(leg.soleLink())];
            // Skip poses near the singularity where the hip nears the ankle roll axis (the roll is then
            // undetermined and another solution lies close): keep the hip >= 0.15 m above the ankle along the
            // foot's z axis, as in any standing or stepping pose.
            const int hipLink = m.joints[static_cast<size_t>(m.qJoint[static_cast<size_t>(leg.qIndices()[1])])].childLink;
            const int ankleLink = m.joints[static_cast<size_t>(m.qJoint[static_cast<size_t>(leg.qIndices()[5])])].childLink;
            if ((d.linkPose[static_cast<size_t>(hipLink)].translation - d.linkPose[static_cast<size_t>(ankleLink)].translation)
                    .dot(target.rotation.col(2)) < 0.15)
                continue;
            ++kept;
            // The closed form ignores the Hubo's sub-millimetre offsets: a seed within ~2 mm.
            Eigen::VectorXd q = m.homeConfiguration();
            const robots::Vector6d seed = leg.closedForm(pelvis, target);
            for (size_t k = 0; k < 6; ++k)
                q[leg.qIndices()[k]] = seed[static_cast<Eigen::Index>(k)];
            forwardKinematics(m, d, q, pelvis);
            worstSeed = std::max(worstSeed, (d.linkPose[static_cast<size_t>(leg.soleLink())].translation -
                                             target.translation).norm());
            q = m.homeConfiguration();
            const robots::LegIkResult r = leg.solve(pelvis, target, q, d);
            forwardKinematics(m, d, q, pelvis);
            const Transform& got = d.linkPose[static_cast<size_t>(leg.soleLink())];
            EXPECT_LE((got.translation - target.translation).norm(), 1e-9);
            EXPECT_LE(rotationError(got.rotation, target.rotation), 1e-9);
            for (size_t k = 0; k < 6; ++k)
                EXPECT_NEAR(q[leg.qIndices()[k]], qTrue[leg.qIndices()[k]], 1e-7) << sole << " joint " << k;
            maxIterations = std::max(maxIterations, r.iterations);
            // Every other entry untouched.
            for (int i = 0; i < m.nq; ++i)
            {
                if (std::find(leg.qIndices().begin(), leg.qIndices().end(), i) == leg.qIndices().end())
                {
                    EXPECT_EQ(q[i], m.homeConfiguration()[i]);
                }
            }
        }
    }
    std::printf("leg IK: %d poses, closed-form seed within %.2f mm, at most %d Newton iterations\n", kept,
                worstSeed * 1e3, maxIterations);
    EXPECT_GT(kept, 400);
    EXPECT_LT(worstSeed, 3e-3);
    EXPECT_LE(maxIterations, 6);
}

TEST(LegIk, NewtonAloneConvergesFromANearbySeed)
{
    const Model& m = hubo();
    Data d(m);
    const LegIk leg(m, "left_sole");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    for (int trial = 0; trial < 50; ++trial)
    {
        Eigen::VectorXd qTrue = m.homeConfiguration();
        for (int i : leg.qIndices())
            qTrue[i] += u(rng);
        forwardKinematics(m, d, qTrue, Transform());
        const Transform target = d.linkPose[static_cast<size_t>(leg.soleLink())];
        Eigen::VectorXd q = m.homeConfiguration();
        const robots::LegIkResult r = leg.solveNumeric(Transform(), target, q, d);
        EXPECT_FALSE(r.analyticSeed);
        EXPECT_LE(r.positionError, 1e-9);
        for (int i : leg.qIndices())
            EXPECT_NEAR(q[i], qTrue[i], 1e-7);
    }
}

TEST(LegIk, UnreachableTargetsFailClearly)
{
    const Model& m = hubo();
    Data d(m);
    const LegIk leg(m, "left_sole");
    const Eigen::VectorXd home = m.homeConfiguration();
    forwardKinematics(m, d, home, Transform());
    Transform target = d.linkPose[static_cast<size_t>(leg.soleLink())];
    // 0.2 m further down than a straight leg can go.
    target.translation.z() -= 0.3;
    Eigen::VectorXd q = home;
    try
    {
        leg.solve(Transform(), target, q, d);
        FAIL() << "no error";
    }
    catch (const InfeasibleError& e)
    {
        EXPECT_NE(std::string(e.what()).find("beyond the leg's reach"), std::string::npos) << e.what();
    }
    EXPECT_EQ(q, home);
    // Reachable by the geometry but not by the hip roll limit (-30 deg): the left foot far under the right one.
    target = d.linkPose[static_cast<size_t>(leg.soleLink())];
    target.translation.y() -= 0.35;
    target.translation.z() += 0.14;
    try
    {
        leg.solve(Transform(), target, q, d);
        FAIL() << "no error";
    }
    catch (const InfeasibleError& e)
    {
        EXPECT_NE(std::string(e.what()).find("outside its limits"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("LHR"), std::string::npos) << e.what();
    }
    EXPECT_EQ(q, home);
    EXPECT_THROW(LegIk(m, "ball"), InputError);
    EXPECT_THROW(LegIk(m, "no_such_link"), InputError);
}

TEST(WholeBodyIk, FeetStayPutWhileThePelvisMoves)
{
    // Double support: the soles stay where the home stance put them while the pelvis sways, bobs, leans and
    // turns; the solved configuration's FK puts both soles back within 1e-9 m (the issue asks <= 0.1 mm).
    const Model& m = hubo();
    Data d(m);
    const WholeBodyIk wb(m);
    Eigen::VectorXd q = m.homeConfiguration();
    forwardKinematics(m, d, q, Transform());
    const int ls = m.linkIndex("left_sole"), rs = m.linkIndex("right_sole");
    const Transform L = d.linkPose[static_cast<size_t>(ls)], R = d.linkPose[static_cast<size_t>(rs)];
    double worst = 0, worstRot = 0;
    for (int i = 0; i <= 400; ++i)
    {
        const double t = i * 0.005;
        Transform pelvis;
        pelvis.translation = Eigen::Vector3d(0.05 * std::sin(3 * t), 0.06 * std::sin(2 * t), -0.04 + 0.03 * std::cos(4 * t));
        pelvis.rotation = (Eigen::AngleAxisd(0.3 * std::sin(t), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(0.25 * std::sin(2 * t), Eigen::Vector3d::UnitY()))
                              .toRotationMatrix();
        q[m.qIndex("WST")] = 0.5 * std::sin(t);  // the upper body is left as given
        wb.solve(pelvis, L, R, q, d);
        EXPECT_EQ(q[m.qIndex("WST")], 0.5 * std::sin(t));
        forwardKinematics(m, d, q, pelvis);
        for (int s : {ls, rs})
        {
            const Transform& got = d.linkPose[static_cast<size_t>(s)];
            const Transform& want = s == ls ? L : R;
            worst = std::max(worst, (got.translation - want.translation).norm());
            worstRot = std::max(worstRot, rotationError(got.rotation, want.rotation));
        }
    }
    EXPECT_LE(worst, 1e-9);
    EXPECT_LE(worstRot, 1e-9);
}
