// Floating-base inverse dynamics against independent computations: the momentum theorem (finite differences of
// the momentum computed from Jacobian velocities), the work-energy balance with the root wrench doing work, and
// the fixed-base special case.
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

/// A smooth motion of the root and the joints: root position p(t) = A sin(W t + P) per axis, orientation
/// Rz(a) Ry(b) Rx(c) with sinusoidal angles; joints q(t) = A sin(W t + P).
struct Motion
{
    Eigen::VectorXd A, W, P;  // joints
    Eigen::Matrix<double, 6, 1> bA, bW, bP;  // root: x y z a b c

    Motion(int n, unsigned seed, double baseScale)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        A.resize(n);
        W.resize(n);
        P.resize(n);
        for (int k = 0; k < n; ++k)
        {
            A[k] = 0.8 * u(rng);
            W[k] = 2 + u(rng);
            P[k] = u(rng);
        }
        for (int k = 0; k < 6; ++k)
        {
            bA[k] = baseScale * (k < 3 ? 0.3 : 0.6) * u(rng);
            bW[k] = 2 + u(rng);
            bP[k] = u(rng);
        }
    }
    static double s(double a, double w, double p, double t, int d)
    {
        // d-th derivative of a sin(w t + p)
        const double x = w * t + p;
        switch (d)
        {
        case 0: return a * std::sin(x);
        case 1: return a * w * std::cos(x);
        default: return -a * w * w * std::sin(x);
        }
    }
    Eigen::VectorXd q(double t, int d) const
    {
        Eigen::VectorXd out(A.size());
        for (int k = 0; k < A.size(); ++k)
            out[k] = s(A[k], W[k], P[k], t, d);
        return out;
    }
    double b(int k, double t, int d) const { return s(bA[k], bW[k], bP[k], t, d); }
    Transform pose(double t) const
    {
        Transform T;
        T.translation = Eigen::Vector3d(b(0, t, 0), b(1, t, 0), 1.0 + b(2, t, 0));
        T.rotation = (Eigen::AngleAxisd(b(3, t, 0), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(b(4, t, 0), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(b(5, t, 0), Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        return T;
    }
    /// omega = a' z + b' (Rz y) + c' (Rz Ry x); its derivative adds the rotation of those two axes.
    BaseMotion motion(double t) const
    {
        const Eigen::Matrix3d Rz = Eigen::AngleAxisd(b(3, t, 0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Matrix3d Ry = Eigen::AngleAxisd(b(4, t, 0), Eigen::Vector3d::UnitY()).toRotationMatrix();
        const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ(), ey = Rz * Eigen::Vector3d::UnitY(),
                              ex = Rz * Ry * Eigen::Vector3d::UnitX();
        const Eigen::Vector3d wz = b(3, t, 1) * ez, wzy = wz + b(4, t, 1) * ey;
        BaseMotion m;
        m.linearVelocity = Eigen::Vector3d(b(0, t, 1), b(1, t, 1), b(2, t, 1));
        m.linearAcceleration = Eigen::Vector3d(b(0, t, 2), b(1, t, 2), b(2, t, 2));
        m.angularVelocity = wzy + b(5, t, 1) * ex;
        m.angularAcceleration = b(3, t, 2) * ez + b(4, t, 2) * ey + b(4, t, 1) * wz.cross(ey) + b(5, t, 2) * ex +
                                b(5, t, 1) * wzy.cross(ex);
        return m;
    }
};

struct Momentum
{
    Eigen::Vector3d P = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();  // L about the world origin
    double kinetic = 0, potential = 0;
    Eigen::Vector3d weightMoment = Eigen::Vector3d::Zero();  // sum c x m g
    double mass = 0;
};

/// Momentum and energy from Jacobian velocities (independent of the Newton-Euler passes).
Momentum momentum(const Model& m, Data& d, const Motion& mo, double t, const PointMass* ball)
{
    const Transform T = mo.pose(t);
    const BaseMotion bm = mo.motion(t);
    const Eigen::VectorXd q = mo.q(t, 0), v = mo.q(t, 1);
    forwardKinematics(m, d, q, T);
    const JointSubset all = JointSubset::all(m);
    Eigen::MatrixXd J(6, m.nq);
    Momentum out;
    const Eigen::Vector3d g(0, 0, -9.81);
    auto add = [&](int link, const Eigen::Vector3d& local, double mass, const Eigen::Matrix3d& Ic) {
        const Eigen::Vector3d c = d.linkPose[static_cast<size_t>(link)].act(local);
        Eigen::Vector3d vc = bm.linearVelocity + bm.angularVelocity.cross(c - T.translation);
        Eigen::Vector3d w = bm.angularVelocity;
        if (link > 0)
        {
            computeJacobian(m, d, link, all, J, local);
            vc += J.topRows<3>() * v;
            w += J.bottomRows<3>() * v;
        }
        const Eigen::Matrix3d& R = d.linkPose[static_cast<size_t>(link)].rotation;
        const Eigen::Matrix3d I = R * Ic * R.transpose();
        out.P += mass * vc;
        out.L += c.cross(mass * vc) + I * w;
        out.kinetic += 0.5 * mass * vc.squaredNorm() + 0.5 * w.dot(I * w);
        out.potential += -mass * g.dot(c);
        out.weightMoment += c.cross(mass * g);
        out.mass += mass;
    };
    for (size_t l = 0; l < m.links.size(); ++l)
        add(static_cast<int>(l), m.links[l].com, m.links[l].mass, m.links[l].inertia);
    if (ball)
        add(ball->link, ball->point, ball->mass, Eigen::Matrix3d::Zero());
    return out;
}

}  // namespace

TEST(FloatingDynamics, ZeroBaseMotionIsTheFixedBase)
{
    const Model m = loadModelFromStrings(throwkit::test::randomUrdf(11, 12));
    Data d(m);
    const Motion mo(m.nq, 5, 1.0);
    Eigen::VectorXd t1(m.nq), t2(m.nq);
    Eigen::Matrix<double, 6, 1> w1, w2;
    const Transform T = mo.pose(0.3);
    forwardKinematics(m, d, mo.q(0.3, 0), T);
    rnea(m, d, mo.q(0.3, 1), mo.q(0.3, 2), t1, Eigen::Vector3d(0, 0, -9.81), {}, &w1);
    rneaFloating(m, d, BaseMotion{}, mo.q(0.3, 1), mo.q(0.3, 2), t2, Eigen::Vector3d(0, 0, -9.81), {}, &w2);
    EXPECT_LT((t1 - t2).norm(), 1e-12);
    // Same force; the moment is reported about the world origin instead of the root origin.
    EXPECT_LT((w1.head<3>() - w2.head<3>()).norm(), 1e-12);
    EXPECT_LT((w1.tail<3>() + T.translation.cross(w1.head<3>()) - w2.tail<3>()).norm(), 1e-10);
}

TEST(FloatingDynamics, ContactWrenchIsTheRateOfMomentumMinusWeight)
{
    // Newton-Euler for the whole system: f = dP/dt - M g, n_O = dL_O/dt - sum c x m g. P and L from Jacobian
    // velocities, their derivatives by central differences (h = 1e-5 s, error ~1e-9).
    for (unsigned seed : {1u, 2u, 3u, 4u})
    {
        const Model m = loadModelFromStrings(throwkit::test::randomUrdf(seed + 300, 12));
        Data d(m);
        const Motion mo(m.nq, seed, 1.0);
        const PointMass ball{static_cast<int>(m.links.size()) - 1, Eigen::Vector3d(0.05, -0.02, 0.1), 0.145};
        for (double t : {0.0, 0.37, 0.81})
        {
            const double h = 1e-5;
            const Momentum a = momentum(m, d, mo, t - h, &ball), b = momentum(m, d, mo, t + h, &ball),
                           c = momentum(m, d, mo, t, &ball);
            const Eigen::Vector3d f = (b.P - a.P) / (2 * h) - c.mass * Eigen::Vector3d(0, 0, -9.81);
            const Eigen::Vector3d n = (b.L - a.L) / (2 * h) - c.weightMoment;
            forwardKinematics(m, d, mo.q(t, 0), mo.pose(t));
            Eigen::VectorXd tau(m.nq);
            Eigen::Matrix<double, 6, 1> w;
            rneaFloating(m, d, mo.motion(t), mo.q(t, 1), mo.q(t, 2), tau, Eigen::Vector3d(0, 0, -9.81), {ball}, &w);
            EXPECT_LT((w.head<3>() - f).norm(), 1e-6 * std::max(1.0, f.norm())) << "seed " << seed << " t " << t;
            EXPECT_LT((w.tail<3>() - n).norm(), 1e-6 * std::max(1.0, n.norm())) << "seed " << seed << " t " << t;
        }
    }
}

TEST(FloatingDynamics, WorkEnergyBalanceWithTheRootWrench)
{
    // Power of the joint torques plus the power of the wrench applied at the root = d(T + V)/dt, integrated by
    // Simpson's rule over a random motion of the root and the joints.
    for (unsigned seed : {7u, 8u})
    {
        const Model m = loadModelFromStrings(throwkit::test::randomUrdf(seed + 400, 10));
        Data d(m);
        const Motion mo(m.nq, seed, 1.0);
        const PointMass ball{static_cast<int>(m.links.size()) / 2, Eigen::Vector3d(0.1, 0, 0), 0.145};
        const double T = 1.0;
        const int N = 2000;
        double work = 0;
        Eigen::VectorXd tau(m.nq);
        for (int i = 0; i <= N; ++i)
        {
            const double t = T * i / N;
            const Transform X = mo.pose(t);
            const BaseMotion bm = mo.motion(t);
            forwardKinematics(m, d, mo.q(t, 0), X);
            Eigen::Matrix<double, 6, 1> w;
            rneaFloating(m, d, bm, mo.q(t, 1), mo.q(t, 2), tau, Eigen::Vector3d(0, 0, -9.81), {ball}, &w);
            const Eigen::Vector3d f = w.head<3>(), nRoot = w.tail<3>() - X.translation.cross(f);
            const double p = tau.dot(mo.q(t, 1)) + f.dot(bm.linearVelocity) + nRoot.dot(bm.angularVelocity);
            work += (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2)) * p;
        }
        work *= T / N / 3;
        const Momentum e0 = momentum(m, d, mo, 0, &ball), e1 = momentum(m, d, mo, T, &ball);
        const double dE = (e1.kinetic + e1.potential) - (e0.kinetic + e0.potential);
        EXPECT_NEAR(work, dE, 1e-6 * std::max(1.0, std::fabs(dE))) << "seed " << seed;
    }
}

TEST(FloatingDynamics, SpatialAccelerationConversion)
{
    // A body spinning about a fixed axis through a point r: a point at the origin moves on a circle; its
    // classical acceleration is -w^2 r_perp (centripetal) while its spatial acceleration is zero
    // (Featherstone 2008 sect. 2.11: a steadily rotating body has zero spatial acceleration).
    const Eigen::Vector3d w(0, 0, 2.0), c(0.5, 0, 0);  // rotation axis through c
    const Eigen::Vector3d v = w.cross(-c);              // velocity of the origin
    const BaseMotion bm = BaseMotion::fromSpatial(v, w, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    EXPECT_LT((bm.linearAcceleration - w.cross(w.cross(-c))).norm(), 1e-14);
}
