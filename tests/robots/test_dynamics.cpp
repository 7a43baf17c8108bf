// Inverse dynamics against hand-computed one- and two-link cases and the work-energy balance.
#include "random_urdf.hpp"

#include <throwkit/robots/dynamics.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace throwkit::robots;

namespace
{
// A pendulum about y: point-like mass m at distance l along -z... modelled as a link with com at (0,0,-l) and
// inertia Ic about its com (diagonal).
const char* kPendulum = R"(<robot name="p"><link name="base"/>
  <link name="bob"><inertial><origin xyz="0 0 -0.7"/><mass value="2.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="bob"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="5" effort="50"/></joint></robot>)";

// Planar two-link arm in the x-z plane about y, masses at the link ends' midpoints.
const char* kTwoLink = R"(<robot name="t"><link name="base"/>
  <link name="l1"><inertial><origin xyz="0.25 0 0"/><mass value="2"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.04"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="1.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="5" effort="50"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="5" effort="50"/></joint></robot>)";
}  // namespace

TEST(Dynamics, PendulumClosedForm)
{
    const Model m = loadModelFromStrings(kPendulum);
    Data d(m);
    const double M = 2.5, l = 0.7, Iyy = 0.02, g = 9.81;
    for (double q : {-1.0, 0.0, 0.4, 2.0})
        for (double qd : {0.0, 3.0})
            for (double qdd : {-2.0, 0.0, 5.0})
            {
                Eigen::VectorXd Q(1), V(1), A(1), tau(1);
                Q << q;
                V << qd;
                A << qdd;
                forwardKinematics(m, d, Q);
                rnea(m, d, V, A, tau);
                // Rotation about +y moves -z towards -x: the com is at (-l sin q, 0, -l cos q); gravity torque
                // about +y is r x F = m g l sin q (restoring), so tau = (I + m l^2) qdd + m g l sin q.
                EXPECT_NEAR(tau[0], (Iyy + M * l * l) * qdd + M * g * l * std::sin(q), 1e-10) << q;
            }
}

TEST(Dynamics, TwoLinkArmClosedForm)
{
    // Standard planar 2R dynamics (e.g. Spong, Robot Modeling and Control, sect. 7.4), plane x-z, axes +y.
    const Model m = loadModelFromStrings(kTwoLink);
    Data d(m);
    const double m1 = 2, m2 = 1.5, l1 = 0.5, lc1 = 0.25, lc2 = 0.2, I1 = 0.04, I2 = 0.02, g = 9.81;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd q(2), v(2), a(2), tau(2);
        q << u(rng), u(rng);
        v << u(rng), u(rng);
        a << u(rng), u(rng);
        forwardKinematics(m, d, q);
        rnea(m, d, v, a, tau);
        // With angles about +y, x = cos, z = -sin: same equations as the usual x-y planar arm with angle -q,
        // so the torques flip sign for the inertial terms and gravity acts along the arm's "y" = -z.
        const double c2 = std::cos(q[1]);
        const double s2 = std::sin(q[1]);
        const double d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
        const double d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
        const double d22 = m2 * lc2 * lc2 + I2;
        const double h = -m2 * l1 * lc2 * s2;
        // Gravity: potential P = g (m1 lc1 z1 + ...) with z = -sin(angle): tau_g = dP/dq.
        const double g1 = -(m1 * lc1 + m2 * l1) * g * std::cos(q[0]) - m2 * lc2 * g * std::cos(q[0] + q[1]);
        const double g2 = -m2 * lc2 * g * std::cos(q[0] + q[1]);
        const double t1 = d11 * a[0] + d12 * a[1] + h * v[1] * v[1] + 2 * h * v[0] * v[1] + g1;
        const double t2 = d12 * a[0] + d22 * a[1] - h * v[0] * v[0] + g2;
        EXPECT_NEAR(tau[0], t1, 1e-10);
        EXPECT_NEAR(tau[1], t2, 1e-10);
    }
}

TEST(Dynamics, WorkEnergyBalanceOnRandomMotion)
{
    // Integral of tau . qdot over a smooth motion = change of kinetic + potential energy (fixed base, no friction).
    for (unsigned seed : {1u, 2u, 3u})
    {
        const Model m = loadModelFromStrings(throwkit::test::randomUrdf(seed + 200, 10));
        Data d(m);
        const int n = m.nq;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        Eigen::VectorXd A(n), W(n), P(n);
        for (int k = 0; k < n; ++k)
        {
            A[k] = 0.8 * u(rng);
            W[k] = 2 + u(rng);
            P[k] = u(rng);
        }
        auto q = [&](double t) { return Eigen::VectorXd((A.array() * (W.array() * t + P.array()).sin()).matrix()); };
        auto qd = [&](double t) {
            return Eigen::VectorXd((A.array() * W.array() * (W.array() * t + P.array()).cos()).matrix());
        };
        auto qdd = [&](double t) {
            return Eigen::VectorXd((-A.array() * W.array().square() * (W.array() * t + P.array()).sin()).matrix());
        };
        auto energy = [&](double t) {
            // Kinetic energy from link velocities (by Jacobians), potential from CoM height.
            const Eigen::VectorXd Q = q(t), V = qd(t);
            forwardKinematics(m, d, Q);
            const JointSubset all = JointSubset::all(m);
            double E = 0;
            for (size_t l = 1; l < m.links.size(); ++l)
            {
                const Link& L = m.links[l];
                Eigen::MatrixXd J(6, n);
                computeJacobian(m, d, static_cast<int>(l), all, J, L.com);
                const Eigen::Vector3d vc = J.topRows<3>() * V, w = J.bottomRows<3>() * V;
                const Eigen::Matrix3d I = d.linkPose[l].rotation * L.inertia * d.linkPose[l].rotation.transpose();
                E += 0.5 * L.mass * vc.squaredNorm() + 0.5 * w.dot(I * w) +
                     L.mass * 9.81 * d.linkPose[l].act(L.com).z();
            }
            return E;
        };
        // Simpson's rule over [0, T].
        const double T = 1.0;
        const int N = 2000;
        double work = 0;
        Eigen::VectorXd tau(n);
        for (int i = 0; i <= N; ++i)
        {
            const double t = T * i / N;
            forwardKinematics(m, d, q(t));
            rnea(m, d, qd(t), qdd(t), tau);
            const double p = tau.dot(qd(t));
            work += (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2)) * p;
        }
        work *= T / N / 3;
        const double dE = energy(T) - energy(0);
        EXPECT_NEAR(work, dE, 1e-6 * std::max(1.0, std::fabs(dE))) << "seed " << seed;
    }
}

TEST(Dynamics, StaticBaseWrenchCarriesTheWeight)
{
    // At rest the base supports the total weight (plus carried masses), and its moment is the weight's moment.
    const Model m = loadModelFromStrings(throwkit::test::randomUrdf(77, 14));
    Data d(m);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(m.nq, 0.3), z = Eigen::VectorXd::Zero(m.nq);
    forwardKinematics(m, d, q);
    const Eigen::Vector3d com = centerOfMass(m, d);
    Eigen::VectorXd tau(m.nq);
    Eigen::Matrix<double, 6, 1> w;
    const PointMass ball{static_cast<int>(m.links.size()) - 1, Eigen::Vector3d(0.1, 0, 0), 0.145};
    rnea(m, d, z, z, tau, Eigen::Vector3d(0, 0, -9.81), {ball}, &w);
    const double M = m.totalMass + ball.mass;
    EXPECT_NEAR(w[2], M * 9.81, 1e-9);
    const Eigen::Vector3d ballPos = d.linkPose.back().act(ball.point);
    const Eigen::Vector3d c = (m.totalMass * com + ball.mass * ballPos) / M;
    const Eigen::Vector3d moment = c.cross(Eigen::Vector3d(0, 0, M * 9.81));
    EXPECT_LT((w.tail<3>() - moment).norm(), 1e-9);
}
