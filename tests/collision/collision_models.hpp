// Small URDFs for the collision tests: a random tree of primitive shells and a small humanoid with feet.
#pragma once

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace throwkit::test
{

/// A random tree whose links carry 1-3 random primitives (box, cylinder, sphere) at random, rotated origins,
/// so every primitive pair type and multi-element links are exercised. Deterministic for a seed.
inline std::string randomShellUrdf(unsigned seed, int links = 16)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> nShapes(1, 3), shapeKind(0, 2), kind(0, 9);
    std::ostringstream s;
    s.precision(17);
    s << "<robot name=\"shells_" << seed << "\">\n";
    auto link = [&](int i) {
        s << "  <link name=\"l" << i << "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
          << "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";
        const int n = (i % 5 == 4) ? 0 : nShapes(rng);  // some links without geometry
        for (int k = 0; k < n; ++k)
        {
            s << "<collision><origin xyz=\"" << 0.08 * u(rng) << " " << 0.08 * u(rng) << " " << 0.12 * u(rng)
              << "\" rpy=\"" << 3 * u(rng) << " " << 1.5 * u(rng) << " " << 3 * u(rng) << "\"/><geometry>";
            switch (shapeKind(rng))
            {
                case 0:
                    s << "<box size=\"" << 0.02 + 0.08 * std::abs(u(rng)) << " " << 0.02 + 0.08 * std::abs(u(rng))
                      << " " << 0.02 + 0.12 * std::abs(u(rng)) << "\"/>";
                    break;
                case 1:
                    s << "<cylinder radius=\"" << 0.01 + 0.04 * std::abs(u(rng)) << "\" length=\""
                      << 0.02 + 0.15 * std::abs(u(rng)) << "\"/>";
                    break;
                default: s << "<sphere radius=\"" << 0.01 + 0.05 * std::abs(u(rng)) << "\"/>"; break;
            }
            s << "</geometry></collision>";
        }
        s << "</link>\n";
    };
    link(0);
    for (int i = 1; i < links; ++i)
    {
        link(i);
        std::uniform_int_distribution<int> parentDist(std::max(0, i - 4), i - 1);
        const int parent = parentDist(rng);
        const int k = kind(rng);
        const std::string type = k < 6 ? "revolute" : k < 7 ? "continuous" : k < 9 ? "prismatic" : "fixed";
        s << "  <joint name=\"j" << i << "\" type=\"" << type << "\"><parent link=\"l" << parent
          << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << 0.25 * u(rng) << " " << 0.25 * u(rng) << " "
          << 0.35 * u(rng) << "\" rpy=\"" << 3 * u(rng) << " " << 1.5 * u(rng) << " " << 3 * u(rng) << "\"/>";
        if (type != "fixed")
        {
            s << "<axis xyz=\"" << u(rng) << " " << u(rng) << " " << u(rng) << "\"/>";
            if (type == "prismatic")
                s << "<limit lower=\"-0.1\" upper=\"0.1\" velocity=\"1\" effort=\"10\"/>";
            else if (type == "revolute")
                s << "<limit lower=\"-2.5\" upper=\"2.5\" velocity=\"3\" effort=\"10\"/>";
        }
        s << "</joint>\n";
    }
    s << "</robot>\n";
    return s.str();
}

/// A small humanoid (root = pelvis at the origin): torso box, head sphere, two 3-joint arms (cylinders) with
/// box hands, two 3-joint legs (cylinders) with box feet and sole frames. Legs: hip at y = +-0.08, z = -0.05;
/// thigh and shank 0.3 m each; foot box 0.2 x 0.1 x 0.04 hanging below the ankle, so at
/// q = 0 the soles are at z = -0.05 - 0.3 - 0.3 - 0.04 = -0.69. Arms hang from shoulders at y = +-0.2, z = 0.4:
/// upper arm 0.25, forearm 0.22, hand box 0.04 x 0.08 x 0.1 below the wrist.
inline std::string miniHumanoidUrdf()
{
    std::ostringstream s;
    auto inertial = []() {
        return std::string("<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
                           "iyz=\"0\" izz=\"0.01\"/></inertial>");
    };
    auto cyl = [](double r, double len, double z) {
        std::ostringstream c;
        c << "<collision><origin xyz=\"0 0 " << z << "\"/><geometry><cylinder radius=\"" << r << "\" length=\"" << len
          << "\"/></geometry></collision>";
        return c.str();
    };
    auto joint = [&](const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& xyz, const std::string& axis, double lo, double hi) {
        s << "<joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\""
          << child << "\"/><origin xyz=\"" << xyz << "\"/><axis xyz=\"" << axis << "\"/><limit lower=\"" << lo
          << "\" upper=\"" << hi << "\" velocity=\"5\" effort=\"50\"/></joint>\n";
    };
    s << "<robot name=\"mini_humanoid\">\n";
    s << "<link name=\"pelvis\">" << inertial()
      << "<collision><origin xyz=\"0 0 0\"/><geometry><box size=\"0.16 0.26 0.1\"/></geometry></collision></link>\n";
    s << "<link name=\"torso\">" << inertial()
      << "<collision><origin xyz=\"0 0 0.22\"/><geometry><box size=\"0.18 0.3 0.34\"/></geometry></collision></link>\n";
    joint("waist", "pelvis", "torso", "0 0 0.05", "0 0 1", -1.5, 1.5);
    s << "<link name=\"head\">" << inertial()
      << "<collision><origin xyz=\"0 0 0.1\"/><geometry><sphere radius=\"0.09\"/></geometry></collision></link>\n";
    joint("neck", "torso", "head", "0 0 0.42", "0 0 1", -1.0, 1.0);
    for (const char* side : {"l", "r"})
    {
        const std::string S = side;
        const double y = S == "l" ? 1.0 : -1.0;
        std::ostringstream sh, hp;
        sh << "0 " << 0.2 * y << " 0.4";
        hp << "0 " << 0.08 * y << " -0.05";
        s << "<link name=\"" << S << "_shoulder\">" << inertial() << "</link>\n";
        joint(S + "_sp", "torso", S + "_shoulder", sh.str(), "0 1 0", -3.0, 3.0);
        s << "<link name=\"" << S << "_upper_arm\">" << inertial() << cyl(0.04, 0.2, -0.125) << "</link>\n";
        joint(S + "_sr", S + "_shoulder", S + "_upper_arm", "0 0 0", "1 0 0", -2.5, 2.5);
        s << "<link name=\"" << S << "_forearm\">" << inertial() << cyl(0.035, 0.18, -0.11) << "</link>\n";
        joint(S + "_eb", S + "_upper_arm", S + "_forearm", "0 0 -0.25", "0 1 0", -2.5, 0.0);
        s << "<link name=\"" << S << "_hand\">" << inertial()
          << "<collision><origin xyz=\"0 0 -0.05\"/><geometry><box size=\"0.04 0.08 0.1\"/></geometry></collision>"
          << "</link>\n";
        s << "<joint name=\"" << S << "_wrist\" type=\"fixed\"><parent link=\"" << S
          << "_forearm\"/><child link=\"" << S << "_hand\"/><origin xyz=\"0 0 -0.22\"/></joint>\n";
        s << "<link name=\"" << S << "_thigh\">" << inertial() << cyl(0.06, 0.24, -0.15) << "</link>\n";
        joint(S + "_hp", "pelvis", S + "_thigh", hp.str(), "0 1 0", -1.8, 1.2);
        s << "<link name=\"" << S << "_shank\">" << inertial() << cyl(0.05, 0.24, -0.15) << "</link>\n";
        joint(S + "_kn", S + "_thigh", S + "_shank", "0 0 -0.3", "0 1 0", 0.0, 2.5);
        s << "<link name=\"" << S << "_foot\">" << inertial()
          << "<collision><origin xyz=\"0.03 0 -0.02\"/><geometry><box size=\"0.2 0.1 0.04\"/></geometry></collision>"
          << "</link>\n";
        joint(S + "_ap", S + "_shank", S + "_foot", "0 0 -0.3", "0 1 0", -1.0, 1.0);
        s << "<link name=\"" << S << "_sole\"/>\n";
        s << "<joint name=\"" << S << "_sole_fixed\" type=\"fixed\"><parent link=\"" << S << "_foot\"/><child link=\""
          << S << "_sole\"/><origin xyz=\"0 0 -0.04\"/></joint>\n";
    }
    s << "</robot>\n";
    return s.str();
}

/// Uniform random configuration within the limits (continuous: one turn).
inline Eigen::VectorXd randomConfiguration(const robots::Model& model, std::mt19937_64& rng)
{
    Eigen::VectorXd q(model.nq);
    for (int k = 0; k < model.nq; ++k)
    {
        double lo = model.lowerLimits[k], hi = model.upperLimits[k];
        if (!std::isfinite(lo) || !std::isfinite(hi))
        {
            lo = -M_PI;
            hi = M_PI;
        }
        q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
}

}  // namespace throwkit::test
