// The shipped Hubo KHR-4 model against the published facts (../shared/docs/hubo-facts.md), computed by hand.
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace throwkit::robots;

namespace
{
constexpr double kPi = 3.14159265358979323846;

const Model& hubo()
{
    static const Model m = loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    return m;
}

Eigen::VectorXd zeroPose(const Model& m)
{
    return Eigen::VectorXd::Zero(m.nq);
}

Eigen::Vector3d positionIn(const Model& m, const Data& d, const std::string& link)
{
    const int l = m.linkIndex(link);
    EXPECT_GE(l, 0) << link;
    return d.linkPose[static_cast<size_t>(l)].translation;
}
}  // namespace

TEST(HuboModel, JointsMassAndGroups)
{
    const Model& m = hubo();
    EXPECT_EQ(m.name, "hubo_khr4");
    EXPECT_EQ(m.nq, 40);  // hubo-facts §2.2: 7 x 2 arms + 6 x 2 legs + waist + 3 neck + 10 fingers
    // Every Hubo-Ach joint name (hubo-facts §2.1) is an actuated joint.
    for (const char* n : {"WST", "NKY", "NK1", "NK2", "RSP", "RSR", "RSY", "REB", "RWY", "RWR", "RWP", "LSP", "LSR",
                          "LSY", "LEB", "LWY", "LWR", "LWP", "RHY", "RHR", "RHP", "RKN", "RAP", "RAR", "LHY", "LHR",
                          "LHP", "LKN", "LAP", "LAR", "RF1", "RF2", "RF3", "RF4", "RF5", "LF1", "LF2", "LF3", "LF4",
                          "LF5"})
        EXPECT_GE(m.qIndex(n), 0) << n;
    EXPECT_GE(m.totalMass, 37.0);
    EXPECT_LE(m.totalMass, 40.0);
    for (const char* g : {"right_arm", "right_arm_waist", "left_arm", "left_leg", "right_leg", "whole_body"})
        EXPECT_NE(m.group(g), nullptr) << g;
    EXPECT_EQ(m.group("right_arm")->qIndices.size(), 7u);
    EXPECT_EQ(m.group("right_arm_waist")->qIndices.size(), 8u);
    EXPECT_EQ(m.namedStates.count("home"), 1u);
    for (const char* f : {"right_palm", "left_palm", "ball", "left_sole", "right_sole"})
        EXPECT_GE(m.linkIndex(f), 0) << f;
    // Every link with mass has a positive-definite inertia satisfying the triangle inequality.
    for (const auto& l : m.links)
        if (l.mass > 0)
        {
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(l.inertia);
            const Eigen::Vector3d ev = es.eigenvalues();
            EXPECT_GT(ev.minCoeff(), 0) << l.name;
            EXPECT_LE(ev.maxCoeff(), ev.sum() - ev.maxCoeff() + 1e-12) << l.name;
        }
}

TEST(HuboModel, LimitsFromTheOpenHuboTables)
{
    const Model& m = hubo();
    // Velocity limits: OpenHUBO 2012-10 maxvel set (hubo-facts §5) [rad/s].
    const std::map<std::string, double> vel = {
        {"RSP", 6.48}, {"RSR", 9.42}, {"RSY", 9.42}, {"REB", 7.85}, {"RWY", 9.42}, {"RWP", 9.42}, {"WST", 3.77},
        {"RHY", 3.77}, {"RHR", 1.86}, {"RHP", 4.71}, {"RKN", 4.71}, {"RAP", 9.42}, {"RAR", 2.98}};
    for (const auto& [n, v] : vel)
    {
        ASSERT_GE(m.qIndex(n), 0) << n;
        EXPECT_DOUBLE_EQ(m.velocityLimits[m.qIndex(n)], v) << n;
        if (n[0] == 'R')
        {
            ASSERT_GE(m.qIndex("L" + n.substr(1)), 0) << n;
            EXPECT_DOUBLE_EQ(m.velocityLimits[m.qIndex("L" + n.substr(1))], v) << n;
        }
    }
    // Effort limits: OpenHUBO maxtorque (hubo-facts §5) [N m].
    const std::map<std::string, double> eff = {{"WST", 71}, {"RHY", 71}, {"RHR", 95}, {"RHP", 95}, {"RKN", 95},
                                               {"RAP", 71}, {"RAR", 71}, {"RSP", 35}, {"RSR", 35}, {"RSY", 25},
                                               {"REB", 25}, {"RWY", 9},  {"RWP", 9},  {"NKY", 2.7}};
    for (const auto& [n, e] : eff)
    {
        ASSERT_GE(m.qIndex(n), 0) << n;
        EXPECT_DOUBLE_EQ(m.effortLimits[m.qIndex(n)], e) << n;
    }
    // Position limits: Jaemi OpenRAVE model (hubo-facts §2.2), degrees.
    auto deg = [](double d) { return d * kPi / 180; };
    EXPECT_NEAR(m.lowerLimits[m.qIndex("REB")], deg(-144), 1e-5);
    EXPECT_NEAR(m.upperLimits[m.qIndex("REB")], deg(20), 1e-5);
    EXPECT_NEAR(m.lowerLimits[m.qIndex("RSR")], deg(-180), 1e-5);
    EXPECT_NEAR(m.upperLimits[m.qIndex("RSR")], deg(10), 1e-5);
    EXPECT_NEAR(m.lowerLimits[m.qIndex("LKN")], deg(-2), 1e-5);
    EXPECT_NEAR(m.upperLimits[m.qIndex("LKN")], deg(120), 1e-5);
    EXPECT_NEAR(m.upperLimits[m.qIndex("WST")], deg(90), 1e-5);
}

TEST(HuboModel, ZeroPoseMatchesTheJaemiAnchors)
{
    const Model& m = hubo();
    Data d(m);
    forwardKinematics(m, d, zeroPose(m));
    // The root is the pelvis; the torso frame (shoulder-pitch height, midline) is 0.1915 above the waist joint.
    const Eigen::Vector3d torso = positionIn(m, d, "Body_Torso");
    EXPECT_NEAR(torso.z(), 0.1915, 1e-9);
    // Soles 1.0745 m below the shoulder line (hubo-facts §2.2, sole row).
    for (const char* s : {"left_sole", "right_sole"})
        EXPECT_NEAR(positionIn(m, d, s).z() - torso.z(), -1.0745, 1e-9) << s;
    EXPECT_NEAR(positionIn(m, d, "left_sole").y(), -positionIn(m, d, "right_sole").y(), 1e-12);
    // Shoulder centre y = +-0.2145; elbow 0.1789 below the shoulder, 0.0204 forward; wrist 0.3419 below.
    EXPECT_NEAR(positionIn(m, d, "Body_RSR").y(), -0.2145, 1e-9);
    EXPECT_NEAR(positionIn(m, d, "Body_REB").z() - torso.z(), -0.1789, 1e-9);
    EXPECT_NEAR(positionIn(m, d, "Body_REB").x(), 0.0204, 1e-9);
    EXPECT_NEAR(positionIn(m, d, "Body_RWP").z() - torso.z(), -0.3419, 1e-9);
    // Palm: wrist pitch + (-0.000123, -0.00303, -0.060093) on the right (mirrored from the left row).
    const Eigen::Vector3d palm = positionIn(m, d, "right_palm") - torso;
    EXPECT_NEAR(palm.x(), -0.0016 - 0.000123, 1e-9);
    EXPECT_NEAR(palm.y(), -0.2145 - 0.00303, 1e-9);
    EXPECT_NEAR(palm.z(), -0.3419 - 0.060093, 1e-9);
    // Legs: hip yaw y +-0.0885, knee 0.3005 below the hip pitch, ankle 0.2999 below the knee.
    EXPECT_NEAR(positionIn(m, d, "Body_LHY").y(), 0.0885, 1e-9);
    EXPECT_NEAR(positionIn(m, d, "Body_LHP").z() - positionIn(m, d, "Body_LKN").z(), 0.3005, 1e-9);
    EXPECT_NEAR(positionIn(m, d, "Body_LKN").z() - positionIn(m, d, "Body_LAP").z(), 0.2999, 1e-4);
}

TEST(HuboModel, PalmWithTheElbowAt90Degrees)
{
    // REB = -pi/2 (flexion is negative, hubo-facts §5 walkReady): the forearm points forward, so the wrist centre
    // is 0.163 ahead of the elbow and 0.022 lower (the zero-pose elbow->wrist offset (-0.022, 0, -0.163)
    // rotated by -90 deg about y), and the palm another 0.060093 ahead.
    const Model& m = hubo();
    Data d(m);
    Eigen::VectorXd q = zeroPose(m);
    q[m.qIndex("REB")] = -kPi / 2;
    forwardKinematics(m, d, q);
    const Eigen::Vector3d torso = positionIn(m, d, "Body_Torso");
    const Eigen::Vector3d palm = positionIn(m, d, "right_palm") - torso;
    EXPECT_NEAR(palm.x(), 0.0204 + 0.163 + 0.060093, 1e-6);
    EXPECT_NEAR(palm.y(), -0.2145 - 0.00303, 1e-6);
    EXPECT_NEAR(palm.z(), -0.1789 - 0.022 - 0.000123, 1e-6);
    // Shoulder pitch forward by 90 deg (RSP = -pi/2) with a straight arm: the palm is ahead at shoulder height.
    q = zeroPose(m);
    q[m.qIndex("RSP")] = -kPi / 2;
    forwardKinematics(m, d, q);
    const Eigen::Vector3d reach = positionIn(m, d, "right_palm") - positionIn(m, d, "Body_Torso");
    EXPECT_NEAR(reach.x(), 0.3419 + 0.060093, 1e-6);
    EXPECT_NEAR(reach.z(), -0.0016 - 0.000123, 1e-6);
}

TEST(HuboModel, WaistRotatesTheUpperBodyAboutVertical)
{
    // WST axis is -z in the pelvis frame (OpenHUBO's TY, hip as child of the torso, is +z): positive WST turns the
    // torso clockwise seen from above (-0.5 rad about +z), so the right shoulder moves backward: the wind-up.
    // The shoulder-roll anchor is at (0.025, -0.2145) in the torso frame (hubo-facts §2.2, mirrored LSR row).
    const Model& m = hubo();
    Data d(m);
    Eigen::VectorXd q = zeroPose(m);
    q[m.qIndex("WST")] = 0.5;
    forwardKinematics(m, d, q);
    const Eigen::Vector3d rs = positionIn(m, d, "Body_RSR");
    const double c = std::cos(-0.5), s = std::sin(-0.5);
    EXPECT_NEAR(rs.x(), c * 0.025 - s * -0.2145, 1e-9);
    EXPECT_NEAR(rs.y(), s * 0.025 + c * -0.2145, 1e-9);
    EXPECT_LT(rs.x(), 0.0);
    // The feet do not move with the waist.
    EXPECT_NEAR(positionIn(m, d, "right_sole").y(), -positionIn(m, d, "left_sole").y(), 1e-12);
}

TEST(HuboModel, HomeStanceIsLevelAndSymmetric)
{
    const Model& m = hubo();
    Data d(m);
    forwardKinematics(m, d, m.homeConfiguration());
    const Eigen::Vector3d l = positionIn(m, d, "left_sole"), r = positionIn(m, d, "right_sole");
    EXPECT_NEAR(l.z(), r.z(), 1e-9);
    EXPECT_NEAR(l.x(), r.x(), 1e-9);
    // Feet flat: the sole frames keep their z axis vertical (hip pitch + knee + ankle pitch sum to zero).
    for (const char* s : {"left_sole", "right_sole"})
    {
        const Eigen::Matrix3d R = d.linkPose[static_cast<size_t>(m.linkIndex(s))].rotation;
        EXPECT_NEAR(R(2, 2), 1.0, 1e-9) << s;
    }
    // Knees bent: the soles are higher (closer to the pelvis) than at zero.
    Data z(m);
    forwardKinematics(m, z, zeroPose(m));
    EXPECT_GT(l.z(), positionIn(m, z, "left_sole").z() + 1e-3);
    // The centre of mass lies over the support area between the feet.
    const Eigen::Vector3d com = centerOfMass(m, d);
    EXPECT_LT(std::fabs(com.y()), 0.0885);
    EXPECT_LT(std::fabs(com.x() - l.x()), 0.10);
}
