// Loading: joint kinds, mimic resolution, SRDF groups and states, and refusal of bad input with a message that
// names the element.
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit;
using namespace throwkit::robots;

namespace
{

const char* kArm = R"(<robot name="arm">
  <link name="base"/>
  <link name="a"><inertial><mass value="1.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b"><inertial><mass value="0.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="c"/>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" velocity="3" effort="4"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/><mimic joint="j2" multiplier="2" offset="0.1"/></joint>
  <joint name="j4" type="fixed"><parent link="c"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
</robot>)";

std::string replace(std::string s, const std::string& from, const std::string& to)
{
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
}

void expectInputError(const std::string& urdf, const std::string& needle, const std::string& srdf = "")
{
    try
    {
        loadModelFromStrings(urdf, srdf, "", {}, "test.urdf", "test.srdf");
        ADD_FAILURE() << "no error for input containing: " << needle;
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(Loader, JointKindsAndMimic)
{
    const Model m = loadModelFromStrings(kArm);
    EXPECT_EQ(m.nq, 2);  // j1, j2; j3 mimics j2, j4 fixed
    EXPECT_EQ(m.links.size(), 5u);
    EXPECT_EQ(m.qIndex("j3"), -1);
    EXPECT_EQ(m.qIndex("j4"), -1);
    const Joint& j3 = m.joints[static_cast<size_t>(m.jointIndex("j3"))];
    EXPECT_TRUE(j3.mimic);
    EXPECT_EQ(j3.qIndex, m.qIndex("j2"));
    EXPECT_TRUE(std::isinf(m.lowerLimits[m.qIndex("j2")]));
    EXPECT_DOUBLE_EQ(m.velocityLimits[m.qIndex("j1")], 3.0);
    EXPECT_DOUBLE_EQ(m.totalMass, 2.0);

    // Planar check by hand: j1 = 0, j2 = a  => c at (1 + cos a, 0, -sin a); tip 0.5 further along b+c rotation.
    Data d(m);
    Eigen::VectorXd q(2);
    q << 0.0, 0.3;
    forwardKinematics(m, d, q);
    const double a = 0.3, b = 2 * 0.3 + 0.1;
    const Eigen::Vector3d tip = d.linkPose[static_cast<size_t>(m.linkIndex("tip"))].translation;
    EXPECT_NEAR(tip.x(), 1 + std::cos(a) + 0.5 * std::cos(a + b), 1e-12);
    EXPECT_NEAR(tip.z(), -std::sin(a) - 0.5 * std::sin(a + b), 1e-12);
}

TEST(Loader, MimicOfMimicResolvesToTheMaster)
{
    std::string xml = replace(kArm, "<link name=\"tip\"/>", "<link name=\"tip\"/><link name=\"d\"/>");
    xml = replace(xml, "</robot>",
                  "<joint name=\"j5\" type=\"revolute\"><parent link=\"tip\"/><child link=\"d\"/><axis xyz=\"1 0 0\"/>"
                  "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>"
                  "<mimic joint=\"j3\" multiplier=\"3\" offset=\"0.5\"/></joint></robot>");
    const Model m = loadModelFromStrings(xml);
    const Joint& j5 = m.joints[static_cast<size_t>(m.jointIndex("j5"))];
    EXPECT_EQ(j5.qIndex, m.qIndex("j2"));
    EXPECT_DOUBLE_EQ(j5.multiplier, 6.0);        // 3 * 2
    EXPECT_DOUBLE_EQ(j5.offset, 3 * 0.1 + 0.5);  // 3 * 0.1 + 0.5
}

TEST(Loader, SrdfGroupsStatesAndPairs)
{
    const std::string srdf = R"(<robot name="arm">
      <group name="g_chain"><chain base_link="base" tip_link="tip"/></group>
      <group name="g_joint"><joint name="j2"/><joint name="j3"/></group>
      <group name="g_all"><group name="g_joint"/><joint name="j1"/></group>
      <group_state name="home" group="g_all"><joint name="j1" value="0.5"/></group_state>
      <disable_collisions link1="a" link2="b" reason="Adjacent"/>
    </robot>)";
    const Model m = loadModelFromStrings(kArm, srdf);
    ASSERT_NE(m.group("g_chain"), nullptr);
    EXPECT_EQ(m.group("g_chain")->qIndices, (std::vector<int>{m.qIndex("j1"), m.qIndex("j2")}));
    EXPECT_EQ(m.group("g_chain")->tipLink, "tip");
    EXPECT_EQ(m.group("g_joint")->qIndices, (std::vector<int>{m.qIndex("j2")}));  // mimic j3 has no column
    EXPECT_EQ(m.group("g_all")->qIndices, (std::vector<int>{m.qIndex("j2"), m.qIndex("j1")}));
    EXPECT_DOUBLE_EQ(m.homeConfiguration()[m.qIndex("j1")], 0.5);
    ASSERT_EQ(m.disabledCollisions.size(), 1u);
    EXPECT_EQ(m.disabledReasons[0], "Adjacent");
}

TEST(Loader, BadUrdfIsRefusedWithTheElementNamed)
{
    expectInputError("<robot name=\"x\"><link name=\"a\"></robot>", "malformed XML");
    expectInputError("<nothing/>", "no <robot>");
    expectInputError(replace(kArm, "<link name=\"c\"/>", "<link name=\"c\"/><link name=\"c\"/>"),
                     "duplicate link name 'c'");
    expectInputError(replace(kArm, "<child link=\"tip\"/>", "<child link=\"nowhere\"/>"),
                     "child link 'nowhere', which does not exist");
    expectInputError(replace(kArm, "<parent link=\"c\"/>", "<parent link=\"ghost\"/>"),
                     "parent link 'ghost', which does not exist");
    expectInputError(replace(kArm, "<child link=\"tip\"/>", "<child link=\"b\"/>"), "link 'b' has two parent joints");
    expectInputError(replace(kArm, "<joint name=\"j4\"", "<joint name=\"j1\""), "duplicate joint name 'j1'");
    expectInputError(replace(kArm, "lower=\"-1\" upper=\"2\"", "lower=\"3\" upper=\"2\""), "lower limit");
    expectInputError(replace(kArm, "lower=\"-1\" upper=\"2\"", "lower=\"nan\" upper=\"2\""), "not finite");
    expectInputError(replace(kArm, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 inf 0\"/>"), "not finite");
    expectInputError(replace(kArm, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 0\"/>"), "needs 3 numbers");
    expectInputError(replace(kArm, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 zero 0\"/>"), "'zero' is not a number");
    expectInputError(replace(kArm, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"), "zero axis");
    expectInputError(replace(kArm, "<mass value=\"1.5\"/>", "<mass value=\"-1.5\"/>"), "negative");
    expectInputError(replace(kArm, "mimic joint=\"j2\"", "mimic joint=\"j9\""), "mimics joint 'j9'");
    expectInputError(replace(kArm, "type=\"continuous\"", "type=\"hinge\""), "unknown type 'hinge'");
    expectInputError(replace(kArm, "<link name=\"tip\"/>", "<link name=\"tip\"/><link name=\"orphan\"/>"),
                     "2 root links");
    // A cycle: base becomes the child of tip.
    expectInputError(replace(kArm, "</robot>",
                             "<joint name=\"loop\" type=\"fixed\"><parent link=\"tip\"/><child link=\"base\"/></joint>"
                             "</robot>"),
                     "cycle");
    // Line numbers are reported.
    expectInputError(replace(kArm, "lower=\"-1\" upper=\"2\"", "lower=\"3\" upper=\"2\""), "test.urdf:8:");
    expectInputError(replace(kArm, "<child link=\"tip\"/>", "<child link=\"tip\"/><child link=\"base\"/>"),
                     "joint 'j4' has more than one <child>");
}

TEST(Loader, ATreeUrdfdomReadsDifferentlyIsRefused)
{
    // Found by fuzz_urdf (corpus/urdf/regression-utf8-lead-byte-cycle). With an XML declaration, TinyXML 1 (inside
    // urdfdom) reads the file as UTF-8 and takes the lead byte 0xCA and the '<' after it as one character, so it
    // reads the comment's inside as a tag and sees j4's child as 'base': a cycle base..c..base beside a lone root
    // 'tip', whose links urdfdom leaked. tinyxml2 sees a comment and a valid tree, so only the check of urdfdom's
    // own tree catches it.
    const std::string hidden =
        replace(kArm, "<child link=\"tip\"/>", "\xCA<!--<child link=\"base\"/>--><child link=\"tip\"/>");
    expectInputError("<?xml version=\"1.0\"?>\n" + hidden, "is not connected to the root link 'tip'");
    EXPECT_NO_THROW(loadModelFromStrings(hidden));  // no declaration: both parsers read the comment
}

TEST(Loader, BadSrdfIsRefusedWithTheElementNamed)
{
    expectInputError(kArm, "names joint 'nope'", "<robot name=\"arm\"><group name=\"g\"><joint name=\"nope\"/></group></robot>");
    expectInputError(kArm, "names link 'ghost'",
                     "<robot name=\"arm\"><disable_collisions link1=\"a\" link2=\"ghost\" reason=\"Never\"/></robot>");
    expectInputError(kArm, "outside its limits",
                     "<robot name=\"arm\"><group name=\"g\"><joint name=\"j1\"/></group><group_state name=\"home\" "
                     "group=\"g\"><joint name=\"j1\" value=\"5\"/></group_state></robot>");
    expectInputError(kArm, "not an actuated joint",
                     "<robot name=\"arm\"><group name=\"g\"><joint name=\"j1\"/></group><group_state name=\"home\" "
                     "group=\"g\"><joint name=\"j3\" value=\"0\"/></group_state></robot>");
    expectInputError(kArm, "names group 'missing'",
                     "<robot name=\"arm\"><group name=\"g\"><group name=\"missing\"/></group></robot>");
    expectInputError(kArm, "contains itself", "<robot name=\"arm\"><group name=\"g\"><group name=\"g\"/></group></robot>");
    expectInputError(kArm, "is not an ancestor",
                     "<robot name=\"arm\"><group name=\"g\"><chain base_link=\"tip\" tip_link=\"a\"/></group></robot>");
    expectInputError(kArm, "malformed XML", "<robot name=\"arm\"><group name=\"g\"></robot>");
    expectInputError(kArm, "names group 'g', which is not defined",
                     "<robot name=\"arm\"><group_state name=\"home\" group=\"g\"><joint name=\"j1\" value=\"0\"/>"
                     "</group_state></robot>");
    expectInputError(kArm, "names robot 'ARM', but the URDF is robot 'arm'", "<robot name=\"ARM\"/>");
}

TEST(Loader, JointAssignments)
{
    const Model m = loadModelFromStrings(kArm);
    Eigen::VectorXd q = m.neutralConfiguration();
    parseJointAssignments(m, "j1=0.25, j2=-1.5", q);
    EXPECT_DOUBLE_EQ(q[m.qIndex("j1")], 0.25);
    EXPECT_DOUBLE_EQ(q[m.qIndex("j2")], -1.5);
    for (const char* bad : {"j7=1", "j1=abc", "j1=nan", "j1=inf", "j1", "j1=1,j1=2", "j3=0", "j4=0", "j1=1,,j2=1",
                            "=1"})
    {
        Eigen::VectorXd qq = m.neutralConfiguration();
        EXPECT_THROW(parseJointAssignments(m, bad, qq), InputError) << bad;
    }
}

TEST(Loader, MissingFileNamesThePath)
{
    try
    {
        loadModel("/nonexistent/robot.urdf");
        FAIL();
    }
    catch (const InputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
    }
}
