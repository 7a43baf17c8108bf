// Jacobians and centre-of-mass Jacobians against central finite differences of our own FK.
#include "random_urdf.hpp"

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace throwkit::robots;

namespace
{

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R)
{
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

}  // namespace

TEST(JacobianFiniteDifference, RandomTreesLinearAngularAndCom)
{
    const double h = 1e-6;
    for (unsigned seed = 100; seed < 130; ++seed)
    {
        const Model model = loadModelFromStrings(throwkit::test::randomUrdf(seed, 15));
        Data data(model), plus(model), minus(model);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        Eigen::VectorXd q(model.nq);
        for (int k = 0; k < model.nq; ++k)
            q[k] = u(rng);
        const JointSubset all = JointSubset::all(model);
        forwardKinematics(model, data, q);
        centerOfMass(model, data);
        Eigen::MatrixXd Jcom(3, model.nq);
        computeCenterOfMassJacobian(model, data, all, Jcom);
        const Eigen::Vector3d point(0.05, -0.02, 0.1);
        for (size_t l = 1; l < model.links.size(); ++l)
        {
            Eigen::MatrixXd J(6, model.nq);
            computeJacobian(model, data, static_cast<int>(l), all, J, point);
            for (int k = 0; k < model.nq; ++k)
            {
                Eigen::VectorXd qp = q, qm = q;
                qp[k] += h;
                qm[k] -= h;
                forwardKinematics(model, plus, qp);
                forwardKinematics(model, minus, qm);
                const Eigen::Vector3d dp =
                    (plus.linkPose[l].act(point) - minus.linkPose[l].act(point)) / (2 * h);
                const Eigen::Vector3d dw =
                    rotationLog(plus.linkPose[l].rotation * minus.linkPose[l].rotation.transpose()) / (2 * h);
                EXPECT_LT((J.col(k).head<3>() - dp).norm(), 1e-6) << "seed " << seed << " link " << l;
                EXPECT_LT((J.col(k).tail<3>() - dw).norm(), 1e-6) << "seed " << seed << " link " << l;
                if (l == 1)
                {
                    const Eigen::Vector3d cp = centerOfMass(model, plus), cm = centerOfMass(model, minus);
                    EXPECT_LT((Jcom.col(k) - (cp - cm) / (2 * h)).norm(), 1e-6) << "seed " << seed;
                }
            }
        }
    }
}

TEST(JacobianFiniteDifference, SubsetColumnsEqualFullColumns)
{
    const Model model = loadModelFromStrings(throwkit::test::randomUrdf(5, 18));
    Data data(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq, 0.4);
    forwardKinematics(model, data, q);
    std::vector<int> subsetIdx;
    for (int k = model.nq - 1; k >= 0; k -= 2)
        subsetIdx.push_back(k);
    const JointSubset subset(model, subsetIdx);
    const int tip = static_cast<int>(model.links.size()) - 1;
    Eigen::MatrixXd Jfull(6, model.nq), Jsub(6, subset.size());
    computeJacobian(model, data, tip, JointSubset::all(model), Jfull);
    computeJacobian(model, data, tip, subset, Jsub);
    for (int c = 0; c < subset.size(); ++c)
        EXPECT_EQ(Jsub.col(c), Jfull.col(subsetIdx[static_cast<size_t>(c)]));
}

TEST(CenterOfMass, EqualsMassWeightedMeanOfLinkComs)
{
    const Model model = loadModelFromStrings(throwkit::test::randomUrdf(9, 20));
    Data data(model);
    const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.nq, -1.0, 1.3);
    forwardKinematics(model, data, q);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double mass = 0;
    for (size_t l = 0; l < model.links.size(); ++l)
    {
        sum += model.links[l].mass * data.linkPose[l].act(model.links[l].com);
        mass += model.links[l].mass;
    }
    EXPECT_NEAR(mass, model.totalMass, 1e-12);
    EXPECT_LT((centerOfMass(model, data) - sum / mass).norm(), 1e-12);
}
