// Kinematics speed on the Hubo KHR-4, with KDL (the peer) in the same binary:
//   FkRightArm/{throwkit,kdl}       FK of the right-arm chain, pelvis to right_palm
//   JacobianPalm/{throwkit,kdl}     FK + 6 x 8 Jacobian of right_palm over right_arm_waist
//   FkWholeBody/throwkit            FK of every link (40 DOF + mimic phalanges + frames)
//   CenterOfMass/throwkit           FK + CoM + 3 x 40 CoM Jacobian
// 1024 random poses within the limits are cycled so branch prediction cannot memorize one pose.
#include "kdl_peer.hpp"

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <fstream>
#include <random>
#include <sstream>

using namespace throwkit::robots;

namespace
{

struct Fixture
{
    Model model;
    KDL::Chain armChain;
    std::vector<Eigen::VectorXd> poses;
    std::vector<KDL::JntArray> kdlPoses;
    JointSubset rightArmWaist;
    int palm = -1;

    Fixture()
    {
        const std::string path = defaultRobotPath();
        model = loadModel(path);
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        const KDL::Tree tree = throwkit::test::kdlTreeFromUrdf(ss.str());
        palm = model.linkIndex("right_palm");
        tree.getChain(model.links[0].name, "right_palm", armChain);
        rightArmWaist = JointSubset(model, model.group("right_arm_waist")->qIndices);
        std::mt19937 rng(1);
        for (int i = 0; i < 1024; ++i)
        {
            Eigen::VectorXd q(model.nq);
            for (int k = 0; k < model.nq; ++k)
                q[k] = std::uniform_real_distribution<double>(model.lowerLimits[k], model.upperLimits[k])(rng);
            poses.push_back(q);
            KDL::JntArray v(armChain.getNrOfJoints());
            unsigned c = 0;
            for (const auto& seg : armChain.segments)
                if (seg.getJoint().getType() != KDL::Joint::None)
                    v(c++) = q[model.qIndex(seg.getJoint().getName())];
            kdlPoses.push_back(v);
        }
    }
};

const Fixture& fixture()
{
    static const Fixture f;
    return f;
}

void FkRightArm_throwkit(benchmark::State& state)
{
    const Fixture& f = fixture();
    Data data(f.model);
    const Chain chain(f.model, f.palm);
    size_t i = 0;
    for (auto _ : state)
    {
        const Transform& T = forwardKinematics(f.model, data, chain, f.poses[i++ & 1023]);
        benchmark::DoNotOptimize(T.translation.data());
    }
}

void FkRightArm_kdl(benchmark::State& state)
{
    const Fixture& f = fixture();
    KDL::ChainFkSolverPos_recursive fk(f.armChain);
    KDL::Frame out;
    size_t i = 0;
    for (auto _ : state)
    {
        fk.JntToCart(f.kdlPoses[i++ & 1023], out);
        benchmark::DoNotOptimize(out.p.data);
    }
}

void JacobianPalm_throwkit(benchmark::State& state)
{
    const Fixture& f = fixture();
    Data data(f.model);
    const Chain chain(f.model, f.palm);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, f.rightArmWaist.size());
    size_t i = 0;
    for (auto _ : state)
    {
        forwardKinematics(f.model, data, chain, f.poses[i++ & 1023]);
        computeJacobian(f.model, data, f.palm, f.rightArmWaist, J);
        benchmark::DoNotOptimize(J.data());
    }
}

void JacobianPalm_kdl(benchmark::State& state)
{
    const Fixture& f = fixture();
    KDL::ChainJntToJacSolver solver(f.armChain);
    KDL::Jacobian J(f.armChain.getNrOfJoints());
    size_t i = 0;
    for (auto _ : state)
    {
        solver.JntToJac(f.kdlPoses[i++ & 1023], J);
        benchmark::DoNotOptimize(J.data.data());
    }
}

void FkWholeBody_throwkit(benchmark::State& state)
{
    const Fixture& f = fixture();
    Data data(f.model);
    size_t i = 0;
    for (auto _ : state)
    {
        forwardKinematics(f.model, data, f.poses[i++ & 1023]);
        benchmark::DoNotOptimize(data.linkPose.back().translation.data());
    }
    state.counters["links"] = static_cast<double>(f.model.links.size());
}

void CenterOfMass_throwkit(benchmark::State& state)
{
    const Fixture& f = fixture();
    Data data(f.model);
    const JointSubset all = JointSubset::all(f.model);
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jcom(3, f.model.nq);
    size_t i = 0;
    for (auto _ : state)
    {
        forwardKinematics(f.model, data, f.poses[i++ & 1023]);
        centerOfMass(f.model, data);
        computeCenterOfMassJacobian(f.model, data, all, Jcom);
        benchmark::DoNotOptimize(Jcom.data());
    }
}

}  // namespace

BENCHMARK(FkRightArm_throwkit)->Name("FkRightArm/throwkit");
BENCHMARK(FkRightArm_kdl)->Name("FkRightArm/kdl");
BENCHMARK(JacobianPalm_throwkit)->Name("JacobianPalm/throwkit");
BENCHMARK(JacobianPalm_kdl)->Name("JacobianPalm/kdl");
BENCHMARK(FkWholeBody_throwkit)->Name("FkWholeBody/throwkit");
BENCHMARK(CenterOfMass_throwkit)->Name("CenterOfMass/throwkit");
BENCHMARK_MAIN();
