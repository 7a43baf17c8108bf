// Random URDF trees for property tests: branching, off-axis axes, rotated origins, and every joint kind
// (revolute, continuous, prismatic, fixed, mimic). Deterministic for a seed.
#pragma once

#include <cstdio>
#include <random>
#include <sstream>
#include <string>

namespace throwkit::test
{

inline std::string randomUrdf(unsigned seed, int links = 20)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> kind(0, 9);
    std::ostringstream s;
    s.precision(17);
    s << "<robot name=\"random_" << seed << "\">\n";
    auto link = [&](int i) {
        const double m = 0.1 + 2.0 * std::abs(u(rng));
        const double a = 0.01 + 0.1 * std::abs(u(rng)), b = 0.01 + 0.1 * std::abs(u(rng)),
                     c = 0.01 + 0.1 * std::abs(u(rng));
        s << "  <link name=\"l" << i << "\"><inertial><origin xyz=\"" << 0.2 * u(rng) << " " << 0.2 * u(rng) << " "
          << 0.2 * u(rng) << "\" rpy=\"" << u(rng) << " " << u(rng) << " " << u(rng) << "\"/><mass value=\"" << m
          << "\"/><inertia ixx=\"" << (b + c) << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << (a + c) << "\" iyz=\"0\" izz=\""
          << (a + b) << "\"/></inertial></link>\n";
    };
    link(0);
    std::vector<int> movable;
    for (int i = 1; i < links; ++i)
    {
        link(i);
        std::uniform_int_distribution<int> parentDist(0, i - 1);
        const int parent = parentDist(rng);
        const int k = kind(rng);
        std::string type = k < 4 ? "revolute" : k < 6 ? "continuous" : k < 8 ? "prismatic" : "fixed";
        s << "  <joint name=\"j" << i << "\" type=\"" << type << "\"><parent link=\"l" << parent
          << "\"/><child link=\"l" << i << "\"/>";
        s << "<origin xyz=\"" << 0.3 * u(rng) << " " << 0.3 * u(rng) << " " << 0.3 * u(rng) << "\"";
        if (k % 3 != 0)
            s << " rpy=\"" << 3 * u(rng) << " " << 1.5 * u(rng) << " " << 3 * u(rng) << "\"";
        s << "/>";
        if (type != "fixed")
        {
            if (k % 2 == 0)
                s << "<axis xyz=\"" << u(rng) << " " << u(rng) << " " << u(rng) << "\"/>";
            else
                s << "<axis xyz=\"" << (k == 1 ? "1 0 0" : k == 3 ? "0 1 0" : "0 0 1") << "\"/>";
            if (type != "continuous")
                s << "<limit lower=\"-2.5\" upper=\"2.5\" velocity=\"3\" effort=\"10\"/>";
            if (!movable.empty() && kind(rng) < 2)
            {
                std::uniform_int_distribution<size_t> pick(0, movable.size() - 1);
                s << "<mimic joint=\"j" << movable[pick(rng)] << "\" multiplier=\"" << 1.5 * u(rng)
                  << "\" offset=\"" << 0.3 * u(rng) << "\"/>";
            }
            movable.push_back(i);
        }
        s << "</joint>\n";
    }
    s << "</robot>\n";
    return s.str();
}

}  // namespace throwkit::test
