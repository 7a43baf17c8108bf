// Allowed-collision-matrix generator (as MoveIt's setup assistant: adjacent / always / never) and SRDF writer.
#include <throwkit/collision/acm.hpp>
#include <throwkit/collision/checker.hpp>

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>

#include <fnmatch.h>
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
    auto isPattern = [](const std::string& t) { return t.find_first_of("*?[") != std::string::npos; };
    for (const auto& [ka, kb] : options.keep)
    {
        if (isPattern(ka) || isPattern(kb))
        {
            int matched = 0;
            for (auto& p : res.pairs)
            {
                const bool hit = (::fnmatch(ka.c_str(), p.a.c_str(), 0) == 0 && ::fnmatch(kb.c_str(), p.b.c_str(), 0) == 0) ||
                                 (::fnmatch(ka.c_str(), p.b.c_str(), 0) == 0 && ::fnmatch(kb.c_str(), p.a.c_str(), 0) == 0);
                if (hit && p.reason.empty())
                {
                    p.kept = true;
                    ++matched;
                }
            }
            if (matched == 0)
                throw InputError("--keep: " + ka + "," + kb + " matches no pair of links with collision geometry");
            continue;
        }
        const int a = model.linkIndex(ka), b = model.linkIndex(kb);
        for (const auto& [name, idx] : {std::pair<std::string, int>{ka, a}, {kb, b}})
            if (idx < 0)
                throw InputError("--keep: unknown link '" + name + "'");
        const int lo = std::min(a, b), hi = std::max(a, b);
        const int s = lo == hi ? -1 : slot[static_cast<size_t>(lo * n + hi)];
        if (s < 0)
            throw InputError("--keep: " + ka + "," + kb + " is not a pair of two links with collision geometry");
        if (res.pairs[static_cast<size_t>(s)].reason == "Adjacent")
            throw InputError("--keep: " + ka + "," + kb + " are adjacent; adjacent pairs are never checked");
        res.pairs[static_cast<size_t>(s)].kept = true;
    }
    std::vector<int> userDisabled;
    for (const auto& [da, db] : options.disable)
    {
        const int a = model.linkIndex(da), b = model.linkIndex(db);
        for (const auto& [name, idx] : {std::pair<std::string, int>{da, a}, {db, b}})
            if (idx < 0)
                throw InputError("--disable: unknown link '" + name + "'");
        const int lo = std::min(a, b), hi = std::max(a, b);
        const int s = lo == hi ? -1 : slot[static_cast<size_t>(lo * n + hi)];
        if (s < 0)
            throw InputError("--disable: " + da + "," + db + " is not a pair of two links with collision geometry");
        if (res.pairs[static_cast<size_t>(s)].kept)
            throw InputError("--disable: " + da + "," + db + " is also kept by --keep");
        userDisabled.push_back(s);
    }

    // Focus sets: q indices moved in each focused pass.
    std::vector<std::vector<int>> focusSets;
    for (const auto& f : options.focus)
    {
        std::vector<int> set;
        size_t start = 0;
        while (start <= f.size())
        {
            size_t end = f.find('+', start);
            if (end == std::string::npos)
                end = f.size();
            const std::string name = f.substr(start, end - start);
            const robots::Group* g = model.group(name);
            if (!g)
                throw InputError("--focus: unknown group '" + name + "' (see `throwkit robot info`)");
            for (int k : g->qIndices)
                if (std::find(set.begin(), set.end(), k) == set.end())
                    set.push_back(k);
            start = end + 1;
        }
        focusSets.push_back(set);
    }

    std::vector<BodyPair> hits;
    hits.reserve(cm.enabledPairs().size());
    // Home.
    robots::forwardKinematics(model, kin, model.homeConfiguration());
    collidingPairs(cm, cd, kin, hits);
    for (const auto& h : hits)
        res.pairs[static_cast<size_t>(slot[static_cast<size_t>(h.a * n + h.b)])].atHome = true;

    // Random samples, uniform within the limits (continuous joints: one turn; unbounded prismatic: +-1 m):
    // first over every joint, then over each focus set with the other joints at home.
    std::uint64_t state = options.seed;
    auto draw = [&](int i) {
        double lo = model.lowerLimits[i], hi = model.upperLimits[i];
        if (!std::isfinite(lo) || !std::isfinite(hi))
        {
            const bool revolute = model.joints[static_cast<size_t>(model.qJoint[static_cast<size_t>(i)])].type !=
                                  robots::JointType::Prismatic;
            lo = std::isfinite(lo) ? lo : (revolute ? -M_PI : -1.0);
            hi = std::isfinite(hi) ? hi : (revolute ? M_PI : 1.0);
        }
        return lo + (hi - lo) * uniform01(state);
    };
    const Eigen::VectorXd home = model.homeConfiguration();
    Eigen::VectorXd q(model.nq);
    const int total = options.samples * static_cast<int>(1 + focusSets.size());
    const int step = std::max(1, total / 100);
    int done = 0;
    for (int pass = -1; pass < static_cast<int>(focusSets.size()); ++pass)
        for (int k = 0; k < options.samples; ++k)
        {
            if (pass < 0)
                for (int i = 0; i < model.nq; ++i)
                    q[i] = draw(i);
            else
            {
                q = home;
                for (int i : focusSets[static_cast<size_t>(pass)])
                    q[i] = draw(i);
            }
            robots::forwardKinematics(model, kin, q);
            collidingPairs(cm, cd, kin, hits);
            for (const auto& h : hits)
            {
                AcmPair& p = res.pairs[static_cast<size_t>(slot[static_cast<size_t>(h.a * n + h.b)])];
                ++(pass < 0 ? p.collisions : p.focusCollisions);
            }
            ++done;
            if (options.progress && (done % step == 0 || done == total))
                options.progress(done, total);
        }

    for (int s : userDisabled)
        if (res.pairs[static_cast<size_t>(s)].reason.empty())
            res.pairs[static_cast<size_t>(s)].reason = "User";
    for (auto& p : res.pairs)
    {
        if (p.reason.empty() && !p.kept)
        {
            if (p.collisions > options.alwaysFraction * options.samples)
                p.reason = "Always";
            else if (p.collisions == 0 && p.focusCollisions == 0)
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

    // The old pairs usually form one block (elements, their comments, whitespace): replace the block in place.
    // Otherwise drop the elements one by one and append the new block before </robot>.
    static const std::regex element(R"(<disable_collisions\b[^>]*?(/>|>[\s\S]*?</disable_collisions\s*>))");
    static const std::regex comment(R"(<!--[\s\S]*?-->)");
    std::smatch first;
    if (std::regex_search(srdfText, first, element))
    {
        size_t begin = static_cast<size_t>(first.position(0)), stop = begin;
        for (auto it = std::sregex_iterator(srdfText.begin(), srdfText.end(), element); it != std::sregex_iterator(); ++it)
            stop = static_cast<size_t>(it->position(0) + it->length(0));
        // Trailing comment on the last element's line, and comments/whitespace right before the first element.
        const size_t eol = srdfText.find('\n', stop);
        const std::string tail = srdfText.substr(stop, eol == std::string::npos ? std::string::npos : eol - stop);
        if (std::regex_match(tail, std::regex(R"([ \t]*(<!--[\s\S]*?-->[ \t]*)*)")))
            stop = eol == std::string::npos ? srdfText.size() : eol;
        while (true)
        {
            size_t b = begin;
            while (b > 0 && std::isspace(static_cast<unsigned char>(srdfText[b - 1])))
                --b;
            if (b >= 3 && srdfText.compare(b - 3, 3, "-->") == 0)
            {
                const size_t open = srdfText.rfind("<!--", b - 3);
                if (open == std::string::npos || srdfText.compare(open, 4, "<!--") != 0 ||
                    srdfText.find("-->", open) != b - 3)
                    break;
                begin = open;
                continue;
            }
            break;
        }
        // Back to the start of the first line of the block.
        while (begin > 0 && (srdfText[begin - 1] == ' ' || srdfText[begin - 1] == '\t'))
            --begin;
        const std::string region = srdfText.substr(begin, stop - begin);
        const std::string rest = std::regex_replace(std::regex_replace(region, element, ""), comment, "");
        if (std::all_of(rest.begin(), rest.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
        {
            std::string blockText = block.str();
            if (!blockText.empty() && blockText.back() == '\n')
                blockText.pop_back();
            return srdfText.substr(0, begin) + blockText + srdfText.substr(stop);
        }
    }
    static const std::regex oldPairs(
        R"((\n[ \t]*)?<disable_collisions\b[^>]*?(/>|>[\s\S]*?</disable_collisions\s*>)[ \t]*)");
    static const std::regex oldHeader(R"(\n[ \t]*<!-- generated by throwkit collision acm[\s\S]*?-->[ \t]*)");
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
