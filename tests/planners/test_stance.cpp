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
    const robots::WholeBodyIk wb(m);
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
    const robots::WholeBodyIk wb(m);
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
    const robots::WholeBodyIk wb(m);
    StepOptions o;
    o.length = -0.1;
    EXPECT_THROW(planSteppingStance(m, wb, m.homeConfiguration(), o), InputError);
}

TEST(Stance, LegTorquesUnderTheSplitBalanceTheEnergyOfAFeetFixedMotion)
{
    // Double support, soles fixed, the pelvis sways, bobs and pitches while the arms move: the ground does no work
    // (the feet do not move), so the joint power of all torques -- legs under the contact split -- integrated over the
    // motion equals the change of kinetic plus potential energy (energies from Jacobian velocities, no RNEA).
    const Model& m = hubo();
    const robots::WholeBodyIk wb(m);
    const StandingStance st = standingStance(m, m.homeConfiguration());
    const int rsp = m.qIndex("RSP"), reb = m.qIndex("REB"), wst = m.qIndex("WST"), lsp = m.qIndex("LSP");
    Data d(m);
    auto pelvisAt = [&](double t) {
        Transform T = st.pelvis;
        T.translation += Eigen::Vector3d(0.03 * std::sin(3 * t), 0.04 * std::sin(2 * t), 0.02 * std::cos(4 * t) - 0.02);
        T.rotation = Eigen::AngleAxisd(0.1 * std::sin(2 * t), Eigen::Vector3d::UnitY()).toRotationMatrix();
        return T;
    };
    auto baseAt = [&](double t) {
        BaseMotion b;
        b.linearVelocity = Eigen::Vector3d(0.09 * std::cos(3 * t), 0.08 * std::cos(2 * t), -0.08 * std::sin(4 * t));
        b.linearAcceleration = Eigen::Vector3d(-0.27 * std::sin(3 * t), -0.16 * std::sin(2 * t), -0.32 * std::cos(4 * t));
        b.angularVelocity = Eigen::Vector3d(0, 0.2 * std::cos(2 * t), 0);
        b.angularAcceleration = Eigen::Vector3d(0, -0.4 * std::sin(2 * t), 0);
        return b;
    };
    auto qAt = [&](double t) {
        Eigen::VectorXd q = m.homeConfiguration();
        q[rsp] += 0.4 * std::sin(2.5 * t);
        q[reb] += 0.3 * std::sin(3 * t + 0.5);
        q[lsp] += 0.3 * std::sin(2 * t);
        q[wst] += 0.4 * std::sin(1.5 * t);
        wb.solve(pelvisAt(t), st.leftSole, st.rightSole, q, d);
        return q;
    };
    const JointSubset all = JointSubset::all(m);
    Eigen::MatrixXd J(6, m.nq);
    auto energy = [&](double t, const Eigen::VectorXd& qd) {
        const Transform T = pelvisAt(t);
        const BaseMotion b = baseAt(t);
        forwardKinematics(m, d, qAt(t), T);
        double E = 0;
        for (size_t l = 0; l < m.links.size(); ++l)
        {
            const Link& L = m.links[l];
            const Eigen::Vector3d c = d.linkPose[l].act(L.com);
            Eigen::Vector3d v = b.linearVelocity + b.angularVelocity.cross(c - T.translation), w = b.angularVelocity;
            if (l > 0)
            {
                computeJacobian(m, d, static_cast<int>(l), all, J, L.com);
                v += J.topRows<3>() * qd;
                w += J.bottomRows<3>() * qd;
            }
            const Eigen::Matrix3d I = d.linkPose[l].rotation * L.inertia * d.linkPose[l].rotation.transpose();
            E += 0.5 * L.mass * v.squaredNorm() + 0.5 * w.dot(I * w) + L.mass * 9.81 * c.z();
        }
        return E;
    };
    ContactDynamics cd(m, Feet(m));
    BalanceState bs;
    Eigen::VectorXd tau(m.nq);
    const double T = 1.0, h = 1e-4;
    const int N = 400;
    double work = 0;
    auto rates = [&](double t, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
        const Eigen::VectorXd a = qAt(t - h), b = qAt(t), c = qAt(t + h);
        qd = (c - a) / (2 * h);
        qdd = (c - 2 * b + a) / (h * h);
    };
    Eigen::VectorXd qd, qdd;
    for (int i = 0; i <= N; ++i)
    {
        const double t = T * i / N;
        rates(t, qd, qdd);
        forwardKinematics(m, d, qAt(t), pelvisAt(t));
        cd.compute(d, baseAt(t), qd, qdd, Contacts{}, tau, bs);
        work += (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2)) * tau.dot(qd);
    }
    work *= T / N / 3;
    Eigen::VectorXd qd0, qd1, dummy;
    rates(0, qd0, dummy);
    rates(T, qd1, dummy);
    const double dE = energy(T, qd1) - energy(0, qd0);
    std::printf("feet-fixed motion: joint work %.6f J, energy change %.6f J\n", work, dE);
    EXPECT_NEAR(work, dE, 1e-5 * std::max(1.0, std::fabs(dE)));  // measured agreement ~1e-7
    EXPECT_GT(std::fabs(dE), 0.1);  // the motion does change the energy
}
