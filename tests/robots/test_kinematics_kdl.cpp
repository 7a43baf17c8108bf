// Our FK and Jacobians against KDL (an independent implementation) on random URDF trees.
#include "kdl_peer.hpp"
#include "random_urdf.hpp"

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace throwkit;
using namespace throwkit::robots;

namespace
{

/// Effective value of every KDL joint of a chain for our configuration q (mimic applied by hand).
KDL::JntArray kdlValues(const Model& model, const KDL::Chain& chain, const Eigen::VectorXd& q,
                        std::vector<int>* jointOfColumn = nullptr)
{
    KDL::JntArray v(chain.getNrOfJoints());
    unsigned c = 0;
    for (const auto& seg : chain.segments)
    {
        if (seg.getJoint().getType() == KDL::Joint::None)
            continue;
        const int j = model.jointIndex(seg.getJoint().getName());
        const Joint& jt = model.joints[static_cast<size_t>(j)];
        v(c) = jt.mimic ? jt.multiplier * q[jt.qIndex] + jt.offset : q[jt.qIndex];
        if (jointOfColumn)
            jointOfColumn->push_back(j);
        ++c;
    }
    return v;
}

Eigen::VectorXd randomQ(const Model& model, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    Eigen::VectorXd q(model.nq);
    for (int k = 0; k < model.nq; ++k)
        q[k] = u(rng);
    return q;
}

}  // namespace

TEST(KinematicsVsKdl, RandomTreesForwardKinematicsAndJacobians)
{
    int chainsChecked = 0;
    for (unsigned seed = 1; seed <= 40; ++seed)
    {
        const std::string xml = test::randomUrdf(seed, 6 + static_cast<int>(seed % 25));
        const Model model = loadModelFromStrings(xml);
        const KDL::Tree tree = test::kdlTreeFromUrdf(xml);
        Data data(model);
        std::mt19937 rng(seed);
        const JointSubset all = JointSubset::all(model);
        for (int trial = 0; trial < 5; ++trial)
        {
            const Eigen::VectorXd q = randomQ(model, rng);
            forwardKinematics(model, data, q);
            for (size_t l = 1; l < model.links.size(); ++l)
            {
                KDL::Chain chain;
                ASSERT_TRUE(tree.getChain(model.links[0].name, model.links[l].name, chain));
                std::vector<int> jointOfColumn;
                const KDL::JntArray v = kdlValues(model, chain, q, &jointOfColumn);
                KDL::ChainFkSolverPos_recursive fk(chain);
                KDL::Frame f;
                ASSERT_GE(fk.JntToCart(v, f), 0);
                const Transform& T = data.linkPose[l];
                for (int r = 0; r < 3; ++r)
                {
                    EXPECT_NEAR(T.translation[r], f.p(r), 1e-9) << "seed " << seed << " link " << l;
                    for (int c = 0; c < 3; ++c)
                        EXPECT_NEAR(T.rotation(r, c), f.M(r, c), 1e-9) << "seed " << seed << " link " << l;
                }
                // Chain-only FK gives the same pose.
                Data chainData(model);
                const Transform& Tc = forwardKinematics(model, chainData, Chain(model, static_cast<int>(l)), q);
                EXPECT_LT((Tc.translation - T.translation).norm(), 1e-12);
                EXPECT_LT((Tc.rotation - T.rotation).norm(), 1e-12);

                // Jacobian: KDL's columns are per KDL joint; mimic joints add into their master's column.
                KDL::ChainJntToJacSolver jacSolver(chain);
                KDL::Jacobian Jk(chain.getNrOfJoints());
                ASSERT_GE(jacSolver.JntToJac(v, Jk), 0);
                Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, model.nq);
                for (size_t c = 0; c < jointOfColumn.size(); ++c)
                {
                    const Joint& jt = model.joints[static_cast<size_t>(jointOfColumn[c])];
                    const double m = jt.mimic ? jt.multiplier : 1.0;
                    for (int r = 0; r < 6; ++r)
                        expected(r, jt.qIndex) += m * Jk(static_cast<unsigned>(r), static_cast<unsigned>(c));
                }
                Eigen::MatrixXd J(6, model.nq);
                computeJacobian(model, data, static_cast<int>(l), all, J);
                EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-9) << "seed " << seed << " link " << l;
                ++chainsChecked;
            }
        }
    }
    EXPECT_GT(chainsChecked, 1000);
}

TEST(KinematicsVsKdl, BasePoseComposes)
{
    const std::string xml = test::randomUrdf(7, 12);
    const Model model = loadModelFromStrings(xml);
    Data a(model), b(model);
    std::mt19937 rng(3);
    const Eigen::VectorXd q = randomQ(model, rng);
    const Transform base = Transform::fromPositionQuaternion(Eigen::Vector3d(0.3, -1.2, 0.7),
                                                             Eigen::Quaterniond(0.3, -0.5, 0.2, 0.8));
    forwardKinematics(model, a, q);
    forwardKinematics(model, b, q, base);
    for (size_t l = 0; l < model.links.size(); ++l)
    {
        const Transform expect = base * a.linkPose[l];
        EXPECT_LT((expect.translation - b.linkPose[l].translation).norm(), 1e-12);
        EXPECT_LT((expect.rotation - b.linkPose[l].rotation).norm(), 1e-12);
    }
}

TEST(KinematicsVsKdl, LargeAnglesOfContinuousJointsStayAccurate)
{
    // The fast trigonometry reduces by pi/2; large continuous-joint angles must still match libm.
    const std::string xml = test::randomUrdf(11, 15);
    const Model model = loadModelFromStrings(xml);
    const KDL::Tree tree = test::kdlTreeFromUrdf(xml);
    Data data(model);
    for (double scale : {10.0, 1e3, 1e6})
    {
        Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.nq, -scale, scale * 0.77);
        forwardKinematics(model, data, q);
        const size_t l = model.links.size() - 1;
        KDL::Chain chain;
        ASSERT_TRUE(tree.getChain(model.links[0].name, model.links[l].name, chain));
        const KDL::JntArray v = kdlValues(model, chain, q);
        KDL::ChainFkSolverPos_recursive fk(chain);
        KDL::Frame f;
        fk.JntToCart(v, f);
        // Prismatic joints move by up to `scale` metres: compare relative to the reach.
        const double tol = 1e-12 * std::max(1.0, scale) * 50;
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(data.linkPose[l].translation[r], f.p(r), tol) << "scale " << scale;
    }
}
