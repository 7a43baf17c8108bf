// Jacobian-transpose and DLS tracking on the planar two-link arm (closed-form reachability) and random trees.
#include "../robots/random_urdf.hpp"

#include <throwkit/ik/tracker.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace throwkit;

namespace
{
robots::Model twoLink()
{
    return robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/tests/data/two_link.urdf");
}
}  // namespace

TEST(Tracker, ReachesPointsInsideTheAnnulusBothMethods)
{
    const robots::Model m = twoLink();
    const int hand = m.linkIndex("hand");
    for (auto method : {ik::Method::JacobianTranspose, ik::Method::DampedLeastSquares})
    {
        ik::TrackerOptions o;
        o.method = method;
        o.maxIterations = 2000;
        ik::PositionTracker tracker(m, {0, 1}, hand, Eigen::Vector3d::Zero(), o);
        robots::Data d(m);
        std::mt19937 rng(4);
        int converged = 0, total = 0;
        for (int i = 0; i < 50; ++i)
        {
            // radius in [|l1 - l2| + margin, l1 + l2 - margin]
            const double r = std::uniform_real_distribution<double>(0.15, 0.85)(rng);
            // Directions within +-2 rad: a solution exists with the shoulder inside its +-pi limits without
            // wrapping through them (a local method cannot cross a joint limit).
            const double a = std::uniform_real_distribution<double>(-2, 2)(rng);
            Eigen::VectorXd q = Eigen::VectorXd::Constant(2, 0.3);
            const ik::TrackResult res = tracker.solve(d, q, Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
            converged += res.converged ? 1 : 0;
            ++total;
            if (res.converged)
            {
                // The closed form: |p| = sqrt(l1^2 + l2^2 + 2 l1 l2 cos(q2)).
                EXPECT_NEAR(std::sqrt(0.25 + 0.16 + 0.4 * std::cos(q[1])), r, 1e-4);
            }
        }
        EXPECT_GE(converged, 48) << (method == ik::Method::JacobianTranspose ? "JT" : "DLS");
    }
}

TEST(Tracker, OutOfReachTargetStopsAtTheBoundaryWithoutConverging)
{
    const robots::Model m = twoLink();
    ik::PositionTracker tracker(m, {0, 1}, m.linkIndex("hand"));
    robots::Data d(m);
    Eigen::VectorXd q = Eigen::VectorXd::Constant(2, 0.5);
    const ik::TrackResult res = tracker.solve(d, q, Eigen::Vector3d(2.0, 0, 0));
    EXPECT_FALSE(res.converged);
    // The closest the arm gets is fully stretched towards it (1.1 m away); JT slows down near that singularity.
    EXPECT_GE(res.error, 2.0 - 0.9 - 1e-9);
    EXPECT_LT(res.error, 2.0 - 0.9 + 0.02);
}

TEST(Tracker, JointLimitsAreNeverExceeded)
{
    const robots::Model m = robots::loadModelFromStrings(test::randomUrdf(21, 12));
    std::vector<int> group;
    for (int k = 0; k < m.nq; ++k)
        group.push_back(k);
    const int tip = static_cast<int>(m.links.size()) - 1;
    ik::PositionTracker tracker(m, group, tip);
    robots::Data d(m);
    std::mt19937 rng(8);
    for (int i = 0; i < 30; ++i)
    {
        Eigen::VectorXd q = m.neutralConfiguration();
        Eigen::Vector3d target = Eigen::Vector3d::Random() * 2;
        tracker.solve(d, q, target);
        for (int k = 0; k < m.nq; ++k)
        {
            EXPECT_GE(q[k], m.lowerLimits[k]);
            EXPECT_LE(q[k], m.upperLimits[k]);
        }
    }
}

TEST(Tracker, FollowsALineWithSubMillimetreError)
{
    // A straight line inside the workspace, 1 cm per step: chained from the previous solution as in the paper.
    const robots::Model m = twoLink();
    ik::PositionTracker tracker(m, {0, 1}, m.linkIndex("hand"));
    robots::Data d(m);
    Eigen::VectorXd q(2);
    q << 0.2, 1.2;
    robots::forwardKinematics(m, d, q);
    const Eigen::Vector3d start = d.linkPose[static_cast<size_t>(m.linkIndex("hand"))].translation;
    for (int i = 1; i <= 30; ++i)
    {
        const Eigen::Vector3d target = start + Eigen::Vector3d(0.005 * i, -0.006 * i, 0);
        const ik::TrackResult res = tracker.solve(d, q, target);
        EXPECT_TRUE(res.converged);
        EXPECT_LT(res.error, 1e-3);
    }
}
