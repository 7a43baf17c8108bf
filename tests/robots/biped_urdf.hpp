// A mirror-symmetric test biped with ideal Kajita legs (hip yaw/roll/pitch, knee, ankle pitch/roll; the hip
// roll/pitch and ankle pitch/roll axes intersect, thigh and shank straight), a torso on a waist yaw joint and a
// one-joint arm. Exactly symmetric about the x-z plane (the arm sits on the midline), so in a symmetric pose each
// foot carries half the weight.
#pragma once

#include <sstream>
#include <string>

namespace throwkit::test
{

/// \param thigh, shank [m]. \param soleX, soleZ ankle-to-sole offset in the foot frame [m].
/// \param offsets when true, add small Hubo-like offsets (knee x, ankle roll y/z) that break the ideal geometry.
inline std::string bipedUrdf(double thigh = 0.3, double shank = 0.3, double soleX = 0.02, double soleZ = -0.1,
                             bool offsets = false)
{
    std::ostringstream s;
    s.precision(17);
    auto inertial = [&](double m, double x, double y, double z) {
        s << "<inertial><origin xyz=\"" << x << " " << y << " " << z << "\"/><mass value=\"" << m
          << "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.012\" iyz=\"0\" izz=\"0.008\"/></inertial>";
    };
    auto joint = [&](const std::string& name, const std::string& parent, const std::string& child, double x,
                     double y, double z, const char* axis, double lo, double hi) {
        s << "<joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\""
          << child << "\"/><origin xyz=\"" << x << " " << y << " " << z << "\"/><axis xyz=\"" << axis
          << "\"/><limit lower=\"" << lo << "\" upper=\"" << hi << "\" velocity=\"5\" effort=\"100\"/></joint>\n";
    };
    s << "<robot name=\"biped\">\n<link name=\"pelvis\">";
    inertial(5.0, 0, 0, 0.02);
    s << "</link>\n<link name=\"torso\">";
    inertial(8.0, 0.01, 0, 0.2);
    s << "</link>\n";
    joint("WST", "pelvis", "torso", 0, 0, 0.1, "0 0 1", -1.5, 1.5);
    s << "<link name=\"arm\">";
    inertial(1.5, 0.1, 0, -0.1);
    s << "</link>\n";
    joint("ARM", "torso", "arm", 0.1, 0, 0.3, "0 1 0", -3, 3);
    const double kx = offsets ? -0.0017 : 0.0, ay = offsets ? -0.0007 : 0.0, az = offsets ? -0.0001 : 0.0;
    for (const char* side : {"L", "R"})
    {
        const std::string S(side);
        const double y = S == "L" ? 0.09 : -0.09;
        const double sign = S == "L" ? 1.0 : -1.0;
        const std::string p = S + "_";
        s << "<link name=\"" << p << "hy\">";
        inertial(0.5, 0, 0, -0.04);
        s << "</link><link name=\"" << p << "hr\">";
        inertial(1.0, 0, 0, 0);
        s << "</link><link name=\"" << p << "thigh\">";
        inertial(3.0, 0, 0.01 * sign, -thigh / 2);
        s << "</link><link name=\"" << p << "shank\">";
        inertial(1.5, 0.005, 0, -shank / 2);
        s << "</link><link name=\"" << p << "ap\">";
        inertial(0.4, 0, 0, 0);
        s << "</link><link name=\"" << p << "foot\">";
        inertial(0.6, 0.02, 0, -0.06);
        s << "<collision><origin xyz=\"" << soleX << " 0 " << soleZ + 0.01
          << "\"/><geometry><box size=\"0.22 0.12 0.02\"/></geometry></collision>"
          << "<collision><origin xyz=\"0 0 -0.04\"/><geometry><box size=\"0.1 0.08 0.05\"/></geometry></collision>";
        s << "</link><link name=\"" << (S == "L" ? "left_sole" : "right_sole") << "\"/>\n";
        joint(S + "HY", "pelvis", p + "hy", 0, y, -0.05, "0 0 1", -1.0, 1.0);
        joint(S + "HR", p + "hy", p + "hr", 0, 0, -0.08, "1 0 0", -0.6, 0.6);
        joint(S + "HP", p + "hr", p + "thigh", 0, 0, 0, "0 1 0", -1.6, 1.6);
        joint(S + "KN", p + "thigh", p + "shank", kx, 0, -thigh, "0 1 0", -0.03, 2.2);
        joint(S + "AP", p + "shank", p + "ap", 0, 0, -shank, "0 1 0", -1.6, 1.6);
        joint(S + "AR", p + "ap", p + "foot", 0, ay * sign, az, "1 0 0", -0.6, 0.6);
        s << "<joint name=\"" << S << "_sole_joint\" type=\"fixed\"><parent link=\"" << p
          << "foot\"/><child link=\"" << (S == "L" ? "left_sole" : "right_sole") << "\"/><origin xyz=\"" << soleX
          << " 0 " << soleZ << "\"/></joint>\n";
    }
    s << "</robot>\n";
    return s.str();
}

}  // namespace throwkit::test
