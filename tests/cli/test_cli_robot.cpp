// The robot commands' external contract (docs/interfaces.md): JSON fields, exit codes, messages.
#include "../common/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using throwkit::test::runCli;

namespace
{

const std::string kDir = std::string(THROWKIT_BINARY_DIR) + "/cli_test_models";

std::string writeModel(const std::string& name, const std::string& xml)
{
    std::filesystem::create_directories(kDir);
    const std::string path = kDir + "/" + name;
    std::ofstream(path) << xml;
    return path;
}

const char* kTwoLink = R"(<robot name="two_link">
  <link name="base"/><link name="upper"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="hand"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="5"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="5"/></joint>
  <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/><origin xyz="0.4 0 0"/></joint>
</robot>)";

}  // namespace

TEST(CliRobot, InfoJsonFields)
{
    const std::string urdf = writeModel("two_link.urdf", kTwoLink);
    const auto r = runCli("robot info --json --robot " + urdf);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["name"], "two_link");
    EXPECT_EQ(j["dof"], 2);
    EXPECT_EQ(j["links"], 4);
    EXPECT_DOUBLE_EQ(j["mass"].get<double>(), 3.0);
    ASSERT_EQ(j["joints"].size(), 2u);
    EXPECT_EQ(j["joints"][1]["name"], "elbow");
    EXPECT_EQ(j["joints"][1]["type"], "revolute");
    EXPECT_DOUBLE_EQ(j["joints"][1]["velocity"].get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(j["joints"][1]["effort"].get<double>(), 5.0);
    EXPECT_TRUE(j["groups"].is_object());
}

TEST(CliRobot, FkAndJacobianClosedForm)
{
    const std::string urdf = writeModel("two_link.urdf", kTwoLink);
    const double a = 0.4, b = -0.9;
    auto r = runCli("fk --json --robot " + urdf + " --link hand --joints shoulder=" + std::to_string(a) +
                    ",elbow=" + std::to_string(b));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    const auto p = j["links"]["hand"]["position"];
    EXPECT_NEAR(p[0].get<double>(), 0.5 * std::cos(a) + 0.4 * std::cos(a + b), 1e-6);
    EXPECT_NEAR(p[1].get<double>(), 0.5 * std::sin(a) + 0.4 * std::sin(a + b), 1e-6);
    const auto qw = j["links"]["hand"]["quaternion"];
    EXPECT_NEAR(qw[0].get<double>(), std::cos((a + b) / 2), 1e-6);
    EXPECT_NEAR(qw[3].get<double>(), std::sin((a + b) / 2), 1e-6);

    r = runCli("jacobian --json --robot " + urdf + " --link hand --joints shoulder=" + std::to_string(a) +
               ",elbow=" + std::to_string(b));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["jacobian"].size(), 6u);
    EXPECT_EQ(j["joints"][0], "shoulder");
    // d(x)/d(shoulder) = -y, d(y)/d(shoulder) = x; d/d(elbow) = -(0.4 sin(a+b)), 0.4 cos(a+b)
    EXPECT_NEAR(j["jacobian"][0][0].get<double>(), -p[1].get<double>(), 1e-6);
    EXPECT_NEAR(j["jacobian"][1][0].get<double>(), p[0].get<double>(), 1e-6);
    EXPECT_NEAR(j["jacobian"][0][1].get<double>(), -0.4 * std::sin(a + b), 1e-6);
    EXPECT_NEAR(j["jacobian"][5][1].get<double>(), 1.0, 1e-12);

    // --base moves everything rigidly.
    r = runCli("fk --json --robot " + urdf + " --link base --base 1,2,3,1,0,0,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_DOUBLE_EQ(j["links"]["base"]["position"][2].get<double>(), 3.0);
}

TEST(CliRobot, BadInputExitsTwoWithAMessage)
{
    const std::string urdf = writeModel("two_link.urdf", kTwoLink);
    struct Case
    {
        std::string args, needle;
    };
    const std::vector<Case> cases = {
        {"fk --robot " + urdf + " --joints knee=1", "unknown joint 'knee'"},
        {"fk --robot " + urdf + " --joints shoulder=nan", "not finite"},
        {"fk --robot " + urdf + " --joints shoulder=x", "not a number"},
        {"fk --robot " + urdf + " --link nose", "unknown link 'nose'"},
        {"fk --robot " + urdf + " --base 1,2,3", "--base"},
        {"fk --robot " + urdf + " --joints-file /nonexistent.json", "--joints-file"},
        {"jacobian --robot " + urdf + " --link hand --group nogroup", "unknown group 'nogroup'"},
        {"jacobian --robot " + urdf, "--link"},
        {"robot info --robot /nonexistent/x.urdf", "/nonexistent/x.urdf"},
        {"robot info --robot " + writeModel("bad.urdf", "<robot name='x'><link name='a'></robot>"), "malformed XML"},
        {"robot info --robot " + writeModel("twoparents.urdf",
                                            "<robot name='x'><link name='a'/><link name='b'/><link name='c'/>"
                                            "<joint name='j1' type='fixed'><parent link='a'/><child link='c'/></joint>"
                                            "<joint name='j2' type='fixed'><parent link='b'/><child link='c'/></joint>"
                                            "</robot>"),
         "two parent joints"},
        {"robot info --robot " + urdf + " --no-such-flag", "no-such-flag"},
        {"nosuchcommand", "nosuchcommand"},
    };
    for (const auto& c : cases)
    {
        const auto r = runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.err;
        EXPECT_FALSE(r.crashed) << c.args;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\nstderr: " << r.err;
        EXPECT_TRUE(r.out.empty()) << c.args;
    }
}

TEST(CliRobot, HelpExitsZero)
{
    for (const char* cmd : {"--help", "robot info --help", "fk --help", "jacobian --help"})
    {
        const auto r = runCli(cmd);
        EXPECT_EQ(r.exitCode, 0) << cmd;
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
    }
}
