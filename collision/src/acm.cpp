// Allowed-collision-matrix generator (as MoveIt's setup assistant: adjacent / always / never) and SRDF writer.
#include <throwkit/collision/acm.hpp>
#include <throwkit/collision/checker.hpp>

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <chrono>
#include <cmath>
#include <regex>
#include <sstream>

namespace throwkit::collision
{
namespace
{

/// splitmix64: a small counter-based generator, identical on every platform (std distributions are not).
inline std::uint64_t splitmix(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

inline double uniform01(std::uint64_t& state)
{
    return static_cast<double>(splitmix(state) >> 11) * 0x1.0p-53;
}

std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s)
    {
        switch (c)
        {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

AcmResult generateAcm(const robots::Model& model, const AcmOptions& options)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (options.samples < 1)
        throw InputError("--samples must be at least 1, got " + std::to_string(options.samples));
    CheckerOptions co;
    co.useSrdf = false;
    co.ground = false;
    const CollisionModel cm(model, co);
    CollisionData cd(cm);
    robots::Data kin(model);

    const int n = cm.numLinks();
    std::vector<int> slot(static_cast<size_t>(n * n), -1);
    AcmResult res;
    res.samples = options.samples;
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
        {
            if (!cm.hasGeometry(a) || !cm.hasGeometry(b))
                continue;
            AcmPair p;
            p.a = model.links[static_cast<size_t>(a)].name;
            p.b = model.links[static_cast<size_t>(b)].name;
            if (cm.isAdjacent(a, b))
                p.reason = "Adjacent";
            slot[static_cast<size_t>(a * n + b)] = static_cast<int>(res.pairs.size());
            res.pairs.push_back(p);
        }
    for (const auto& [ka, kb] : options.keep)
    {
        const int a = model.linkIndex(ka), b = model.linkIndex(kb);
        for (const auto& [name, idx] : {std::pair<std::string, int>{ka, a}, {kb, b}})
            if (idx < 0)
                throw InputError("--keep: unknown link '" + name + "'");
        const int lo = std::min(a, b), hi = std::max(a, b);
        const int s = lo == hi ? -1 : slot[static_cast<size_t>(lo * n + hi)];
        if (s < 0)
            throw InputError("--keep: " + ka + "," + kb + " is not a pair of two links with collision geometry");
        res.pairs[static_cast<size_t>(s)].kept = true;
    }

    std::vector<BodyPair> hits;
    hits.reserve(cm.enabledPairs().size());
    // Home.
    robots::forwardKinematics(model, kin, model.homeConfiguration());
    collidingPairs(cm, cd, kin, hits);
    for (const auto& h : hits)
        res.pairs[static_cast<size_t>(slot[static_cast<size_t>(h.a * n + h.b)])].atHome = true;

    // Random samples, uniform within the limits (continuous joints: one turn; unbounded prismatic: +-1 m).
    std::uint64_t state = options.seed;
    Eigen::VectorXd q(model.nq);
    const int step = std::max(1, options.samples / 100);
    for (int k = 0; k < options.samples; ++k)
    {
        for (int i = 0; i < model.nq; ++i)
        {
            double lo = model.lowerLimits[i], hi = model.upperLimits[i];
            if (!std::isfinite(lo) || !std::isfinite(hi))
            {
                const bool revolute = model.joints[static_cast<size_t>(model.qJoint[static_cast<size_t>(i)])].type !=
                                      robots::JointType::Prismatic;
                lo = std::isfinite(lo) ? lo : (revolute ? -M_PI : -1.0);
                hi = std::isfinite(hi) ? hi : (revolute ? M_PI : 1.0);
            }
            q[i] = lo + (hi - lo) * uniform01(state);
        }
        robots::forwardKinematics(model, kin, q);
        collidingPairs(cm, cd, kin, hits);
        for (const auto& h : hits)
            ++res.pairs[static_cast<size_t>(slot[static_cast<size_t>(h.a * n + h.b)])].collisions;
        if (options.progress && ((k + 1) % step == 0 || k + 1 == options.samples))
            options.progress(k + 1, options.samples);
    }

    for (auto& p : res.pairs)
    {
        if (p.reason.empty() && !p.kept)
        {
            if (p.collisions > options.alwaysFraction * options.samples)
                p.reason = "Always";
            else if (p.collisions == 0)
                p.reason = "Never";
        }
        if (!p.reason.empty())
            res.disabled.push_back(p);
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

std::string srdfWithDisabledPairs(const std::string& srdfText, const std::string& robotName,
                                  const std::vector<AcmPair>& pairs, const std::string& header)
{
    std::ostringstream block;
    if (!header.empty())
        block << "  <!-- " << header << " -->\n";
    for (const auto& p : pairs)
    {
        block << "  <disable_collisions link1=\"" << xmlEscape(p.a) << "\" link2=\"" << xmlEscape(p.b) << "\"";
        if (!p.reason.empty())
            block << " reason=\"" << xmlEscape(p.reason) << "\"";
        block << "/>\n";
    }
    if (srdfText.empty())
        return "<?xml version=\"1.0\"?>\n<robot name=\"" + xmlEscape(robotName) + "\">\n" + block.str() + "</robot>\n";

    // Drop the old elements (self-closing or with a closing tag), each with its own line when it had one.
    static const std::regex oldPairs(
        R"((\n[ \t]*)?<disable_collisions\b[^>]*?(/>|>[\s\S]*?</disable_collisions\s*>)[ \t]*)");
    static const std::regex oldHeader(R"(\n[ \t]*<!-- (generated by throwkit collision acm|throwkit collision acm)[^>]*-->[ \t]*)");
    std::string text = std::regex_replace(srdfText, oldPairs, "");
    text = std::regex_replace(text, oldHeader, "");
    const size_t end = text.rfind("</robot>");
    if (end == std::string::npos)
        throw InputError("SRDF has no closing </robot> element; cannot insert disable_collisions");
    std::string before = text.substr(0, end);
    while (!before.empty() && (before.back() == ' ' || before.back() == '\t'))
        before.pop_back();
    if (!before.empty() && before.back() != '\n')
        before += '\n';
    return before + block.str() + text.substr(end);
}

}  // namespace throwkit::collision
