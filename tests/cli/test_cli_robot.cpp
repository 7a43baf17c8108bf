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

// Models urdfdom accepts but a planner must not: unusable collision geometry, impossible inertia, an SRDF written
// for another robot or naming undefined groups, a trailing comma in --joints. Each: exit 2, the file (or flag),
// the element and why.
TEST(CliRobot, LoaderRefusesUnusableModels)
{
    const std::string urdf = writeModel("two_link.urdf", kTwoLink);
    auto withHand = [](const std::string& handBody) {
        std::string xml = kTwoLink;
        const std::string hand = "<link name=\"hand\"/>";
        return xml.replace(xml.find(hand), hand.size(), "<link name=\"hand\">" + handBody + "</link>");
    };
    auto inertia = [](const std::string& mass, const std::string& moments) {
        return "<inertial><mass value=\"" + mass + "\"/><inertia " + moments + "/></inertial>";
    };
    const std::string group = "<group name=\"arm\"><joint name=\"shoulder\"/><joint name=\"elbow\"/></group>";
    auto srdf = [](const std::string& name, const std::string& body) {
        return "<robot name=\"" + name + "\">" + body + "</robot>";
    };
    struct Case
    {
        std::string file, xml;  ///< a URDF (*.urdf) or an SRDF for the two-link arm (*.srdf)
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        // (a) collision geometry that cannot be checked
        {"collision_empty.urdf", withHand("<collision/>"), {":4: <collision>", "link 'hand'", "has no <geometry>"}},
        {"collision_geometry_empty.urdf", withHand("<collision><geometry/></collision>"),
         {"<geometry>", "link 'hand'", "is empty"}},
        {"collision_capsule.urdf", withHand("<collision><geometry><capsule radius=\"0.1\" length=\"1\"/></geometry></collision>"),
         {"<capsule>", "link 'hand'", "not a shape throwkit can check"}},
        {"collision_two_shapes.urdf",
         withHand("<collision><geometry><box size=\"1 1 1\"/><sphere radius=\"1\"/></geometry></collision>"),
         {"<geometry>", "link 'hand'", "has 2 shapes"}},
        {"collision_mesh_empty_name.urdf", withHand("<collision><geometry><mesh filename=\"\"/></geometry></collision>"),
         {"<mesh>", "link 'hand'", "empty 'filename'"}},
        // (b) inertia no rigid body has
        {"mass_negative.urdf", withHand(inertia("-1", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"")),
         {"<mass>", "link 'hand'", "is negative"}},
        {"inertial_no_mass.urdf", withHand("<inertial><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"),
         {"<inertial>", "link 'hand'", "has no <mass>"}},
        {"inertia_missing_izz.urdf", withHand(inertia("1", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\"")),
         {"<inertia>", "missing the attribute 'izz'"}},
        {"inertia_negative_moment.urdf", withHand(inertia("1", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"-0.5\" iyz=\"0\" izz=\"1\"")),
         {"<inertia>", "link 'hand'", "iyy=-0.5 is negative"}},
        {"inertia_not_psd.urdf", withHand(inertia("1", "ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"")),
         {"<inertia>", "link 'hand'", "not positive semi-definite", "-1, 1, 3"}},
        {"inertia_triangle.urdf", withHand(inertia("1", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"")),
         {"<inertia>", "link 'hand'", "violates the triangle inequality", "1, 1, 3"}},
        // (c) an SRDF for another robot, or with no robot name
        {"other_robot.srdf", srdf("ur5", group), {"<robot>", "names robot 'ur5'", "the URDF is robot 'two_link'"}},
        {"no_robot_name.srdf", "<robot>" + group + "</robot>", {"<robot>", "has no 'name'", "'two_link'"}},
        // (d) references to undefined groups, links, joints
        {"state_unknown_group.srdf",
         srdf("two_link", group + "<group_state name=\"up\" group=\"legs\"><joint name=\"elbow\" value=\"0\"/></group_state>"),
         {"<group_state>", "group_state 'up' names group 'legs'", "not defined"}},
        {"state_no_group.srdf", srdf("two_link", group + "<group_state name=\"up\"><joint name=\"elbow\" value=\"0\"/></group_state>"),
         {"<group_state>", "'up' has no 'group'"}},
        {"state_unknown_joint.srdf",
         srdf("two_link", group + "<group_state name=\"up\" group=\"arm\"><joint name=\"knee\" value=\"0\"/></group_state>"),
         {"<joint>", "names joint 'knee'", "not an actuated joint"}},
        {"subgroup_unknown.srdf", srdf("two_link", "<group name=\"both\"><group name=\"arms\"/></group>"),
         {"<group>", "names group 'arms'", "does not exist"}},
        {"disable_unknown_link.srdf", srdf("two_link", "<disable_collisions link1=\"base\" link2=\"claw\" reason=\"Never\"/>"),
         {"<disable_collisions>", "names link 'claw'", "not in the URDF"}},
        {"group_unknown_joint.srdf", srdf("two_link", "<group name=\"g\"><joint name=\"knee\"/></group>"),
         {"<joint>", "in group 'g' names joint 'knee'"}},
    };
    for (const auto& c : cases)
    {
        const std::string path = writeModel(c.file, c.xml);
        const bool isSrdf = c.file.size() > 5 && c.file.substr(c.file.size() - 5) == ".srdf";
        const std::string args = isSrdf ? "robot info --robot " + urdf + " --srdf " + path
                                        : "robot info --no-srdf --robot " + path;
        const auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
        EXPECT_FALSE(r.crashed) << args;
        EXPECT_TRUE(r.out.empty()) << args;
        EXPECT_NE(r.err.find("error: " + path + ":"), std::string::npos) << args << "\nstderr: " << r.err;
        for (const auto& n : c.needles)
            EXPECT_NE(r.err.find(n), std::string::npos) << args << "\nmissing '" << n << "' in: " << r.err;
    }

    // (e) --joints: every comma separates two entries
    for (const char* joints : {"shoulder=0.1,", "shoulder=0.1,elbow=0.2,", ","})
    {
        const auto r = runCli("fk --robot " + urdf + " --link hand --joints " + std::string(joints));
        EXPECT_EQ(r.exitCode, 2) << joints << "\n" << r.err;
        EXPECT_NE(r.err.find("error: --joints: empty entry in \"" + std::string(joints) + "\""), std::string::npos)
            << joints << "\n" << r.err;
    }
}

// What is legal stays legal: a link without <collision>, zero mass and inertia (fixed and dummy links), a thin rod
// (principal moments 0, I, I: the triangle inequality with equality), a visual with a shape throwkit does not
// know (visuals are not used), an empty --joints.
TEST(CliRobot, LoaderKeepsLegalQuirks)
{
    std::string xml = kTwoLink;
    const std::string hand = "<link name=\"hand\"/>";
    xml.replace(xml.find(hand), hand.size(),
                "<link name=\"hand\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" "
                "iyz=\"0\" izz=\"0\"/></inertial><visual><geometry><capsule radius=\"0.1\" length=\"1\"/></geometry>"
                "</visual></link><link name=\"rod\"><inertial><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" "
                "ixz=\"0\" iyy=\"0.0833333\" iyz=\"0\" izz=\"0.0833333\"/></inertial><collision><geometry>"
                "<cylinder radius=\"0.01\" length=\"1\"/></geometry></collision></link>"
                "<joint name=\"rod_joint\" type=\"fixed\"><parent link=\"hand\"/><child link=\"rod\"/></joint>");
    const std::string urdf = writeModel("legal_quirks.urdf", xml);
    auto r = runCli("robot info --json --no-srdf --robot " + urdf);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["mass"].get<double>(), 4.0);
    r = runCli("fk --robot " + urdf + " --no-srdf --link rod --joints \"\"");
    EXPECT_EQ(r.exitCode, 0) << r.err;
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
