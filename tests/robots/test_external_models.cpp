// Third-party models from ../shared/models load and match KDL (label: external; skipped when absent).
#include "kdl_peer.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace throwkit;
using namespace throwkit::robots;

namespace
{

const std::string kModels = std::string(THROWKIT_SHARED_DIR) + "/models/example-robot-data/robots";

std::string slurp(const std::string& p)
{
    std::ifstream in(p);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void expectMatchesKdl(const Model& model, const std::string& urdfPath)
{
    const KDL::Tree tree = test::kdlTreeFromUrdf(slurp(urdfPath));
    Data data(model);
    std::mt19937 rng(42);
    for (int trial = 0; trial < 20; ++trial)
    {
        Eigen::VectorXd q(model.nq);
        for (int k = 0; k < model.nq; ++k)
        {
            const double lo = std::max(model.lowerLimits[k], -3.0), hi = std::min(model.upperLimits[k], 3.0);
            q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        forwardKinematics(model, data, q);
        for (size_t l = 1; l < model.links.size(); ++l)
        {
            KDL::Chain chain;
            ASSERT_TRUE(tree.getChain(model.links[0].name, model.links[l].name, chain));
            KDL::JntArray v(chain.getNrOfJoints());
            unsigned c = 0;
            for (const auto& seg : chain.segments)
                if (seg.getJoint().getType() != KDL::Joint::None)
                {
                    const Joint& j = model.joints[static_cast<size_t>(model.jointIndex(seg.getJoint().getName()))];
                    v(c++) = j.mimic ? j.multiplier * q[j.qIndex] + j.offset : q[j.qIndex];
                }
            KDL::ChainFkSolverPos_recursive fk(chain);
            KDL::Frame f;
            ASSERT_GE(fk.JntToCart(v, f), 0);
            for (int r = 0; r < 3; ++r)
                EXPECT_NEAR(data.linkPose[l].translation[r], f.p(r), 1e-9) << model.links[l].name;
        }
    }
}

}  // namespace

TEST(ExternalModels, Ur5LoadsWithMeshesAndSrdfAndMatchesKdl)
{
    const std::string urdf = kModels + "/ur_description/urdf/ur5_robot.urdf";
    if (!std::filesystem::exists(urdf))
        GTEST_SKIP() << "shared models absent";
    const Model model = loadModel(urdf, kModels + "/ur_description/srdf/ur5.srdf");
    EXPECT_EQ(model.nq, 6);
    EXPECT_EQ(model.disabledCollisions.size(), 10u);
    int meshes = 0;
    for (const auto& l : model.links)
        for (const auto& g : l.collisions)
            if (g.shape == CollisionGeometry::Shape::Mesh)
            {
                ++meshes;
                EXPECT_TRUE(std::filesystem::exists(g.meshFile)) << g.meshUri << " -> '" << g.meshFile << "'";
            }
    EXPECT_EQ(meshes, 7);
    expectMatchesKdl(model, urdf);
}

TEST(ExternalModels, SimpleHumanoidMatchesKdlAndItsBrokenSrdfIsRefused)
{
    const std::string urdf = kModels + "/simple_humanoid_description/urdf/simple_humanoid.urdf";
    if (!std::filesystem::exists(urdf))
        GTEST_SKIP() << "shared models absent";
    // Its SRDF names link 'r_foot', which the URDF does not have: refused, naming it.
    try
    {
        loadModel(urdf);
        FAIL() << "the inconsistent SRDF was accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("r_foot"), std::string::npos) << e.what();
    }
    LoadOptions noSrdf;
    noSrdf.findSrdfBesideUrdf = false;
    const Model model = loadModel(urdf, "", noSrdf);
    EXPECT_EQ(model.nq, 29);
    expectMatchesKdl(model, urdf);
}
