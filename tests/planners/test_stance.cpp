// Standing and stepping stances: the feet stay where the stance puts them (double support: both; single
// support: the stance foot), the whole-body CoM follows the walking module's reference, the step lands where asked,
// and the multibody ZMP of the sampled motion stays near the LIPM reference and inside the support polygon.
#include <throwkit/planners/stance.hpp>
#include <throwkit/robots/balance.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace throwkit;
using namespace throwkit::robots;
using namespace throwkit::planners;

namespace
{
const Model& hubo()
{
    static const Model m = loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    return m;
}
}  // namespace

TEST(Stance, StandingStanceIsCentredOnTheGround)
{
    const Model& m = hubo();
    const StandingStance s = standingStance(m, m.homeConfiguration());
    EXPECT_NEAR(s.leftSole.translation.z(), 0.0, 1e-12);
    EXPECT_NEAR(s.rightSole.translation.z(), 0.0, 1e-12);
    EXPECT_LT((s.leftSole.translation + s.rightSole.translation).norm(), 1e-12);
    EXPECT_LT((s.leftSole.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(s.soleLength, 0.215, 1e-9);  // FootBase box (hubo-facts 2.2)
    EXPECT_NEAR(s.soleWidth, 0.124, 1e-9);
    EXPECT_GT(s.com.z(), 0.5);
}

TEST(Stance, SteppingStanceKeepsTheFeetAndFollowsTheCom)
{
    const Model& m = hubo();
    const ik::WholeBodyIk wb(m);
    StepOptions o;
    o.length = 0.10;
    const SteppingStance st = planSteppingStance(m, wb, m.homeConfiguration(), o);
    ASSERT_FALSE(st.samples.empty());
    ASSERT_GT(st.singleSupportEnd, st.singleSupportBegin);
    Data d(m);
    const int ls = m.linkIndex("left_sole"), rs = m.linkIndex("right_sole");
    const Transform L0 = st.standing.leftSole, R0 = st.standing.rightSole;
    double dsMove = 0, ssMove = 0, comErr = 0, worstTarget = 0;
    int singles = 0;
    for (size_t i = 0; i < st.samples.size(); ++i)
    {
        const StanceSample& s = st.samples[i];
        forwardKinematics(m, d, st.q[i], s.pelvis);
        const Transform& L = d.linkPose[static_cast<size_t>(ls)];
        const Transform& R = d.linkPose[static_cast<size_t>(rs)];
        worstTarget = std::max({worstTarget, (L.translation - s.leftSole.translation).norm(),
                                (R.translation - s.rightSole.translation).norm()});
        comErr = std::max(comErr, (centerOfMass(m, d) - s.comReference).norm());
        // The right foot never lifts; the left one only during the single support.
        EXPECT_TRUE(s.contacts.right);
        ssMove = std::max(ssMove, (R.translation - R0.translation).norm());
        if (s.contacts.left && s.t < st.singleSupportBegin)
            dsMove = std::max(dsMove, (L.translation - L0.translation).norm());
        if (s.contacts.left && s.t > st.singleSupportEnd)
        {
            const Eigen::Vector3d landed = L0.translation + Eigen::Vector3d(o.length, 0, 0);
            dsMove = std::max(dsMove, (L.translation - landed).norm());
        }
        if (!s.contacts.left)
            ++singles;
    }
    std::printf("stepping stance: %zu samples, %d single support; feet move <= %.2e m (double), stance foot %.2e m, "
                "CoM error %.2e m\n",
                st.samples.size(), singles, dsMove, ssMove, comErr);
    EXPECT_NEAR(singles, o.singleSupport * o.rateHz, 2);
    EXPECT_LE(dsMove, 1e-9);
    EXPECT_LE(ssMove, 1e-9);
    EXPECT_LE(worstTarget, 1e-9);
    EXPECT_LE(comErr, 1e-9);
}

TEST(Stance, SteppingMultibodyZmpStaysNearTheLipmReference)
{
    // Inverse dynamics of the sampled whole-body motion (finite differences of q and of the pelvis pose): the
    // multibody ZMP differs from the LIPM one by the legs' and the swing foot's own dynamics, and stays inside the
    // support polygon of the feet in contact.
    const Model& m = hubo();
    const ik::WholeBodyIk wb(m);
    StepOptions o;
    const SteppingStance st = planSteppingStance(m, wb, m.homeConfiguration(), o);
    const size_t n = st.samples.size();
    std::vector<double> t(n);
    std::vector<Transform> poses(n);
    for (size_t i = 0; i < n; ++i)
    {
        t[i] = st.samples[i].t;
        poses[i] = st.samples[i].pelvis;
    }
    const std::vector<BaseMotion> bm = baseMotionFromSamples(t, poses);
    Data d(m);
    ContactDynamics cd(m, Feet(m));
    Eigen::VectorXd v(m.nq), a(m.nq), tau(m.nq);
    BalanceState bs;
    double worstDev = 0, worstMargin = 1e9;
    for (size_t i = 1; i + 1 < n; ++i)
    {
        const double h = t[i + 1] - t[i];
        v = (st.q[i + 1] - st.q[i - 1]) / (2 * h);
        a = (st.q[i + 1] - 2 * st.q[i] + st.q[i - 1]) / (h * h);
        forwardKinematics(m, d, st.q[i], poses[i]);
        cd.compute(d, bm[i], v, a, st.samples[i].contacts, tau, bs);
        worstDev = std::max(worstDev, (bs.zmp - st.samples[i].zmpReference).norm());
        worstMargin = std::min(worstMargin, bs.zmpMargin);
    }
    std::printf("stepping stance: multibody ZMP within %.1f mm of the LIPM reference, min margin %.1f mm\n",
                worstDev * 1e3, worstMargin * 1e3);
    EXPECT_LT(worstDev, 0.05);  // measured 39 mm (swing-leg and leg inertia, not in the LIPM)
    EXPECT_GT(worstMargin, 0.0);
}

TEST(Stance, BaseMotionFromSamplesIsExactForUniformMotion)
{
    // Constant spin and a parabola: central differences are exact for both.
    std::vector<double> t;
    std::vector<Transform> T;
    const Eigen::Vector3d w(0.3, -0.2, 0.5), a(1.0, 2.0, -0.5);
    for (int i = 0; i < 11; ++i)
    {
        const double ti = 0.01 * i;
        t.push_back(ti);
        Transform X;
        X.translation = 0.5 * a * ti * ti;
        X.rotation = Eigen::AngleAxisd(w.norm() * ti, w.normalized()).toRotationMatrix();
        T.push_back(X);
    }
    const std::vector<BaseMotion> bm = baseMotionFromSamples(t, T);
    for (int i = 1; i < 10; ++i)
    {
        EXPECT_LT((bm[static_cast<size_t>(i)].angularVelocity - w).norm(), 1e-12);
        EXPECT_LT(bm[static_cast<size_t>(i)].angularAcceleration.norm(), 1e-9);
        EXPECT_LT((bm[static_cast<size_t>(i)].linearAcceleration - a).norm(), 1e-9);
        EXPECT_LT((bm[static_cast<size_t>(i)].linearVelocity - a * t[static_cast<size_t>(i)]).norm(), 1e-12);
    }
}

TEST(Stance, BadStepLengthIsAnInputError)
{
    const Model& m = hubo();
    const ik::WholeBodyIk wb(m);
    StepOptions o;
    o.length = -0.1;
    EXPECT_THROW(planSteppingStance(m, wb, m.homeConfiguration(), o), InputError);
}
