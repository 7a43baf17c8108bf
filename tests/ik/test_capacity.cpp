// Directional speed capacity: closed forms, a primal certificate and the dual bound on random Jacobians.
#include <throwkit/ik/capacity.hpp>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <random>

using throwkit::ik::speedCapacity;

TEST(SpeedCapacity, CartesianJointsGiveTheBoxExtent)
{
    // Three prismatic joints along x, y, z with limits v: the velocity box; its extent along u is
    // min_k v_k / |u_k|.
    const Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
    const Eigen::Vector3d v(1.0, 2.0, 0.5);
    const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 1).normalized();
    Eigen::VectorXd qdot(3);
    const double c = speedCapacity(J, v, u, qdot);
    EXPECT_NEAR(c, std::min({1.0, 2.0, 0.5}) * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR((J * qdot - c * u).norm(), 0.0, 1e-12);
}

TEST(SpeedCapacity, PlanarTwoLinkArmClosedForm)
{
    // Planar 2R arm, unit links, elbow at 90 degrees, embedded in 3-D (z row zero, plus a third joint that
    // only moves z so the problem stays 3-D). Moving along the tip's x direction: J_x = (-y1 - y2, -y2).
    const double q1 = 0.0, q2 = M_PI / 2;
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    J(0, 0) = -std::sin(q1) - std::sin(q1 + q2);
    J(1, 0) = std::cos(q1) + std::cos(q1 + q2);
    J(0, 1) = -std::sin(q1 + q2);
    J(1, 1) = std::cos(q1 + q2);
    J(2, 2) = 1.0;
    // J = [[-1, -1, 0], [1, 0, 0], [0, 0, 1]]. Along -x with vmax = 1: qdot1 + qdot2 = s and qdot1 = 0 (no y
    // motion), so s = 1 (joint 2 at its limit).
    const Eigen::Vector3d v(1, 1, 1);
    EXPECT_NEAR(speedCapacity(J, v, Eigen::Vector3d(-1, 0, 0)), 1.0, 1e-12);
    // Along +y: qdot1 = s, qdot2 = -s: s = 1.
    EXPECT_NEAR(speedCapacity(J, v, Eigen::Vector3d(0, 1, 0)), 1.0, 1e-12);
}

TEST(SpeedCapacity, PrimalCertificateMeetsDualBoundOnRandomJacobians)
{
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<double> vr(0.5, 20.0);
    for (int trial = 0; trial < 2000; ++trial)
    {
        const int n = 3 + trial % 6;
        Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
        Eigen::VectorXd v(n), qdot(n);
        for (int k = 0; k < n; ++k)
        {
            J.col(k) = Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
            v[k] = vr(rng);
        }
        const Eigen::Vector3d u = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
        const double c = speedCapacity(J, v, u, qdot);
        ASSERT_GT(c, 0.0);
        // Primal: the returned joint velocity is feasible and reaches c along u.
        EXPECT_LT((J * qdot - c * u).norm(), 1e-9 * (1 + c)) << "trial " << trial;
        for (int k = 0; k < n; ++k)
            EXPECT_LE(std::fabs(qdot[k]), v[k] * (1 + 1e-9)) << "trial " << trial << " joint " << k;
        // Dual: every lambda with u.lambda > 0 bounds c from above (weak duality), so c is the maximum.
        for (int s = 0; s < 50; ++s)
        {
            Eigen::Vector3d l(n01(rng), n01(rng), n01(rng));
            if (u.dot(l) <= 1e-3)
                continue;
            double h = 0;
            for (int k = 0; k < n; ++k)
                h += std::fabs(v[k] * J.col(k).dot(l));
            EXPECT_LE(c, h / u.dot(l) * (1 + 1e-12));
        }
    }
}

TEST(SpeedCapacity, ZeroWhenNoJointMovesAlongU)
{
    Eigen::Matrix<double, 3, 2> J;
    J << 1, 0, 0, 1, 0, 0;  // moves in x-y only
    EXPECT_EQ(speedCapacity(J, Eigen::Vector2d(1, 1), Eigen::Vector3d(0, 0, 1)), 0.0);
}

// ---- self-motion towards a faster posture, on the Hubo's right arm and waist --------------------------------

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

TEST(AscendSpeedCapacity, RaisesTheCapacityWhileTheBallStaysPut)
{
    using namespace throwkit;
    const robots::Model model = robots::loadModel(robots::defaultRobotPath());
    const robots::Group* g = model.group("right_arm_waist");
    ASSERT_NE(g, nullptr);
    const std::vector<int> q_idx = g->qIndices;
    const robots::JointSubset subset(model, q_idx);
    const int ball = model.linkIndex("ball");
    const Eigen::Vector3d u = Eigen::Vector3d(1, 0, 1).normalized();
    std::mt19937_64 rng(11);
    robots::Data data(model);
    Eigen::MatrixXd J(6, subset.size());
    Eigen::VectorXd vmax(subset.size());
    for (int c = 0; c < subset.size(); ++c)
        vmax[c] = model.velocityLimits[q_idx[static_cast<size_t>(c)]];
    int raised = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd q = model.homeConfiguration();
        for (int k : q_idx)
            q[k] = std::uniform_real_distribution<double>(model.lowerLimits[k], model.upperLimits[k])(rng);
        robots::forwardKinematics(model, data, q);
        const Eigen::Vector3d x0 = data.linkPose[static_cast<size_t>(ball)].translation;
        robots::computeJacobian(model, data, ball, subset, J);
        const double before = ik::speedCapacity(J.topRows<3>(), vmax, u);
        const double after = ik::ascendSpeedCapacity(model, data, subset, ball, u, q);
        // The returned value is the capacity of the returned posture, never below the start's.
        robots::forwardKinematics(model, data, q);
        robots::computeJacobian(model, data, ball, subset, J);
        EXPECT_NEAR(after, ik::speedCapacity(J.topRows<3>(), vmax, u), 1e-9);
        EXPECT_GE(after, before - 1e-12);
        EXPECT_LT((data.linkPose[static_cast<size_t>(ball)].translation - x0).norm(), 1e-6);
        for (int k : q_idx)
        {
            EXPECT_GE(q[k], model.lowerLimits[k] - 1e-12);
            EXPECT_LE(q[k], model.upperLimits[k] + 1e-12);
        }
        raised += after > before * 1.05;
    }
    EXPECT_GE(raised, 10);  // the arm is redundant: most random postures have a faster neighbour
}

TEST(SpeedCapacityGradient, MatchesCentralDifferencesOnTheHuboArm)
{
    // The closed-form gradient (envelope theorem + serial-chain Jacobian derivatives) against central
    // differences of speedCapacity() itself, on random postures of the waist and right arm.
    using namespace throwkit;
    const robots::Model model = robots::loadModel(robots::defaultRobotPath());
    const robots::Group* g = model.group("right_arm_waist");
    ASSERT_NE(g, nullptr);
    const robots::JointSubset subset(model, g->qIndices);
    const int ball = model.linkIndex("ball");
    const int n = subset.size();
    std::vector<int> rootFirst(static_cast<size_t>(n));
    for (int c = 0; c < n; ++c)
        rootFirst[static_cast<size_t>(c)] = c;
    std::sort(rootFirst.begin(), rootFirst.end(), [&](int a, int b) {
        return model.qJoint[static_cast<size_t>(g->qIndices[static_cast<size_t>(a)])] <
               model.qJoint[static_cast<size_t>(g->qIndices[static_cast<size_t>(b)])];
    });
    Eigen::VectorXd vmax(n), qdot(n), grad(n);
    for (int c = 0; c < n; ++c)
        vmax[c] = model.velocityLimits[g->qIndices[static_cast<size_t>(c)]];
    robots::Data data(model);
    Eigen::MatrixXd J(6, n);
    auto capacity = [&](const Eigen::VectorXd& q, const Eigen::Vector3d& u) {
        robots::forwardKinematics(model, data, q);
        robots::computeJacobian(model, data, ball, subset, J);
        return speedCapacity(J.topRows<3>(), vmax, u);
    };
    std::mt19937_64 rng(5);
    int compared = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        Eigen::VectorXd q = model.homeConfiguration();
        for (int k : g->qIndices)
            q[k] = std::uniform_real_distribution<double>(model.lowerLimits[k] + 0.01, model.upperLimits[k] - 0.01)(rng);
        const Eigen::Vector3d u = Eigen::Vector3d::Random().normalized();
        robots::forwardKinematics(model, data, q);
        robots::computeJacobian(model, data, ball, subset, J);
        const Eigen::Matrix<double, 6, Eigen::Dynamic> J6 = J;
        const double c = throwkit::ik::speedCapacityGradient(J6, vmax, u, rootFirst, qdot, grad);
        ASSERT_NEAR(c, speedCapacity(J6.topRows<3>(), vmax, u), 1e-12);
        if (!(c > 1e-3))
            continue;
        const double h = 1e-6;
        Eigen::VectorXd fd(n);
        bool smooth = true;
        for (int col = 0; col < n; ++col)
        {
            const int k = g->qIndices[static_cast<size_t>(col)];
            Eigen::VectorXd qp = q, qm = q;
            qp[k] += h;
            qm[k] -= h;
            const double cp = capacity(qp, u), cm = capacity(qm, u);
            // A kink of the piecewise-smooth optimum between q - h and q + h: one-sided slopes differ.
            const double c0 = capacity(q, u);
            if (std::fabs((cp - c0) - (c0 - cm)) > 1e-6 * std::max(1.0, std::fabs(cp - cm)))
                smooth = false;
            fd[col] = (cp - cm) / (2 * h);
        }
        if (!smooth)
            continue;
        ++compared;
        EXPECT_LT((grad - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << "trial " << trial << "\n"
                                                                     << grad.transpose() << "\n"
                                                                     << fd.transpose();
    }
    EXPECT_GE(compared, 150);
}
