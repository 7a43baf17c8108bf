// `throwkit collide`, `throwkit collision acm`, `throwkit collision regress`.
//
// Exit codes: 0 success (a pose in collision is an answer, not a failure); 2 bad input (missing mesh, unknown
// link or joint, malformed case file); `collision regress` exits 1 when any case fails (the failed names are
// listed on stdout), since a failing case is a result, not bad input.
#include "commands.hpp"
#include "common.hpp"
#include "input_files.hpp"

#include <throwkit/collision/acm.hpp>
#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace throwkit::cli
{
namespace
{

using collision::BodyPair;
using collision::CheckerOptions;
using collision::CollisionData;
using collision::CollisionModel;

/// Progress with ETA on stderr, only when stderr is a terminal.
class Progress
{
public:
    explicit Progress(std::string what) : what_(std::move(what)), tty_(::isatty(STDERR_FILENO) != 0),
                                          start_(std::chrono::steady_clock::now())
    {
    }
    void update(int done, int total)
    {
        if (!tty_)
            return;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = done > 0 ? el * (total - done) / done : 0.0;
        std::fprintf(stderr, "\r%s: %d/%d (%3.0f%%), elapsed %.1f s, ETA %.1f s   ", what_.c_str(), done, total,
                     100.0 * done / std::max(1, total), el, eta);
        if (done >= total)
            std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

private:
    std::string what_;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

nlohmann::json pairJson(const CollisionModel& cm, const BodyPair& p)
{
    return nlohmann::json::array({cm.bodyName(p.a), cm.bodyName(p.b)});
}

nlohmann::json outOfLimits(const robots::Model& model, const Eigen::VectorXd& q)
{
    nlohmann::json out = nlohmann::json::array();
    for (int k = 0; k < model.nq; ++k)
        if (q[k] < model.lowerLimits[k] - 1e-12 || q[k] > model.upperLimits[k] + 1e-12)
            out.push_back({{"joint", model.qName(k)},
                           {"value", q[k]},
                           {"lower", model.lowerLimits[k]},
                           {"upper", model.upperLimits[k]}});
    return out;
}

/// "x,y,z,sx,sy,sz" or "NAME:x,y,z,sx,sy,sz" -> an axis-aligned world box.
collision::WorldBox parseWorldBox(const std::string& text, int index)
{
    collision::WorldBox box;
    std::string numbers = text;
    const size_t colon = text.find(':');
    if (colon != std::string::npos)
    {
        box.name = text.substr(0, colon);
        numbers = text.substr(colon + 1);
    }
    if (box.name.empty())
        box.name = "world_box_" + std::to_string(index);
    const auto v = parseNumberList(numbers, 6, "--world-box");
    box.pose.translation = Eigen::Vector3d(v[0], v[1], v[2]);
    box.size = Eigen::Vector3d(v[3], v[4], v[5]);
    if (box.size.minCoeff() <= 0)
        throw InputError("--world-box: the extents sx,sy,sz must be positive, got \"" + text + "\"");
    return box;
}

std::pair<std::string, std::string> parseLinkPair(const std::string& text, const std::string& flag)
{
    const size_t comma = text.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == text.size())
        throw InputError(flag + ": expected LINK1,LINK2, got \"" + text + "\"");
    return {text.substr(0, comma), text.substr(comma + 1)};
}

// ---------------------------------------------------------------------------------------------------------

struct CollideArgs
{
    RobotOptions robot;
    double padding = 0.0;
    double scale = 1.0;
    bool noGround = false;
    double groundHeight = std::nan("");
    std::vector<std::string> worldBoxes;
    bool json = false;
};

void runCollide(const CollideArgs& args)
{
    const robots::Model model = loadRobot(args.robot);
    const Eigen::VectorXd q = jointsFromOptions(model, args.robot);
    CheckerOptions co;
    co.padding = args.padding;
    co.scale = args.scale;
    co.ground = !args.noGround;
    if (std::isfinite(args.groundHeight))
    {
        co.groundMode = collision::GroundMode::Fixed;
        co.groundHeight = args.groundHeight;
    }
    for (size_t i = 0; i < args.worldBoxes.size(); ++i)
        co.worldBoxes.push_back(parseWorldBox(args.worldBoxes[i], static_cast<int>(i)));
    const CollisionModel cm(model, co);
    CollisionData cd(cm);
    robots::Data kin(model);
    robots::forwardKinematics(model, kin, q);
    std::vector<BodyPair> pairs;
    collision::collidingPairs(cm, cd, kin, pairs);
    const collision::Verdict verdict = collision::check(cm, cd, kin);
    const collision::DistanceResult dist = collision::minimumDistance(cm, cd, kin);
    const nlohmann::json limits = outOfLimits(model, q);

    nlohmann::json jp = nlohmann::json::array();
    for (const auto& p : pairs)
        jp.push_back(pairJson(cm, p));
    const bool haveDist = std::isfinite(dist.distance);
    nlohmann::json out = {{"collision", !pairs.empty()},
                          {"verdict", collision::toString(verdict)},
                          {"pairs", jp},
                          {"min_distance", haveDist ? nlohmann::json(dist.distance) : nlohmann::json(nullptr)},
                          {"closest_pair", haveDist ? pairJson(cm, dist.pair) : nlohmann::json(nullptr)},
                          {"closest_points",
                           haveDist ? nlohmann::json::array({{dist.pointA.x(), dist.pointA.y(), dist.pointA.z()},
                                                             {dist.pointB.x(), dist.pointB.y(), dist.pointB.z()}})
                                    : nlohmann::json(nullptr)},
                          {"ground", co.ground},
                          {"ground_height", co.ground ? nlohmann::json(cm.groundHeightAt(kin)) : nlohmann::json(nullptr)},
                          {"padding", co.padding},
                          {"scale", co.scale},
                          {"checked_pairs", cm.enabledPairs().size()},
                          {"within_limits", limits.empty()},
                          {"out_of_limits", limits}};
    if (args.json)
    {
        printJson(out);
        return;
    }
    std::printf("collision: %s (%s)\n", pairs.empty() ? "no" : "yes", collision::toString(verdict));
    for (const auto& p : pairs)
        std::printf("  %s - %s\n", cm.bodyName(p.a).c_str(), cm.bodyName(p.b).c_str());
    if (haveDist)
        std::printf("min distance: %.6f m (%s - %s)\n", dist.distance, cm.bodyName(dist.pair.a).c_str(),
                    cm.bodyName(dist.pair.b).c_str());
    std::printf("checked %zu pairs%s\n", cm.enabledPairs().size(),
                co.ground ? (", ground at z = " + std::to_string(cm.groundHeightAt(kin)) + " m").c_str() : "");
    for (const auto& l : limits)
        std::fprintf(stderr, "warning: %s = %.6f is outside its limits [%.6f, %.6f] (checked anyway)\n",
                    l["joint"].get<std::string>().c_str(), l["value"].get<double>(), l["lower"].get<double>(),
                    l["upper"].get<double>());
}

// ---------------------------------------------------------------------------------------------------------

struct AcmArgs
{
    RobotOptions robot;
    int samples = 10000;
    std::uint64_t seed = 1;
    double always = 0.95;
    std::vector<std::string> keep;
    std::vector<std::string> focus;
    std::vector<std::string> disable;
    std::string comment;
    std::string output;
    bool json = false;
};

void runAcm(const AcmArgs& args)
{
    const robots::Model model = loadRobot(args.robot);
    collision::AcmOptions ao;
    ao.samples = args.samples;
    ao.seed = args.seed;
    ao.alwaysFraction = args.always;
    if (!(args.always > 0 && args.always <= 1))
        throw InputError("--always-fraction must be in (0, 1], got " + std::to_string(args.always));
    for (const auto& k : args.keep)
        ao.keep.push_back(parseLinkPair(k, "--keep"));
    ao.focus = args.focus;
    for (const auto& k : args.disable)
        ao.disable.push_back(parseLinkPair(k, "--disable"));
    Progress progress("collision acm");
    ao.progress = [&progress](int done, int total) { progress.update(done, total); };
    const collision::AcmResult res = collision::generateAcm(model, ao);

    std::string srdfText;
    if (!model.srdfPath.empty())
    {
        std::ifstream in(model.srdfPath);
        std::ostringstream ss;
        ss << in.rdbuf();
        srdfText = ss.str();
    }
    // The header comment records how the matrix was made (XML comments may not contain "--", so no flag syntax).
    std::ostringstream header;
    header << "generated by throwkit collision acm: samples " << args.samples << ", seed " << args.seed
           << ", always-fraction " << args.always;
    for (const auto& f : args.focus)
        header << "\n       focus " << f;
    for (const auto& k : args.keep)
        header << "\n       keep " << k;
    for (const auto& k : args.disable)
        header << "\n       disable " << k;
    if (!args.comment.empty())
    {
        if (args.comment.find("--") != std::string::npos || args.comment.find('>') != std::string::npos)
            throw InputError("--comment: the text may not contain \"--\" or '>' (it goes into an XML comment)");
        std::string c = args.comment;
        for (size_t pos = 0; (pos = c.find('\n', pos)) != std::string::npos; pos += 8)
            c.replace(pos, 1, "\n       ");
        header << "\n       " << c;
    }
    if (!args.output.empty())
        writeFileAtomic(args.output, collision::srdfWithDisabledPairs(srdfText, model.name, res.disabled, header.str()));

    nlohmann::json disabled = nlohmann::json::array();
    std::map<std::string, int> counts;
    for (const auto& p : res.disabled)
    {
        disabled.push_back({p.a, p.b, p.reason});
        ++counts[p.reason];
    }
    nlohmann::json enabled = nlohmann::json::array();
    nlohmann::json atHome = nlohmann::json::array();
    for (const auto& p : res.pairs)
    {
        if (p.reason.empty())
            enabled.push_back({{"pair", {p.a, p.b}},
                               {"fraction", double(p.collisions) / res.samples},
                               {"focus_hits", p.focusCollisions},
                               {"kept", p.kept}});
        if (p.atHome && p.reason.empty())
            atHome.push_back({p.a, p.b});
    }
    for (const auto& p : atHome)
        std::cerr << "warning: " << p[0].get<std::string>() << " - " << p[1].get<std::string>()
                  << " collide in the home configuration and stay checked: home is in collision (check the shells)\n";
    if (args.json)
    {
        printJson({{"disabled", disabled},
                   {"enabled", enabled},
                   {"colliding_at_home", atHome},
                   {"samples", res.samples},
                   {"seed", args.seed},
                   {"seconds", res.seconds},
                   {"counts", counts},
                   {"file", args.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.output)}});
        return;
    }
    std::printf("%d uniform + %zu x %d focused samples in %.2f s: %zu pairs of links with geometry, %zu disabled (",
                res.samples, args.focus.size(), res.samples, res.seconds, res.pairs.size(), res.disabled.size());
    bool first = true;
    for (const auto& [reason, c] : counts)
    {
        std::printf("%s%d %s", first ? "" : ", ", c, reason.c_str());
        first = false;
    }
    std::printf("), %zu checked\n", enabled.size());
    if (!args.output.empty())
        std::printf("wrote %s\n", args.output.c_str());
}

// ---------------------------------------------------------------------------------------------------------

struct RegressArgs
{
    RobotOptions robot;
    std::string file;
    bool json = false;
};

int runRegress(const RegressArgs& args)
{
    // Parse and check the whole file first, so a malformed case stops the run before any case is reported.
    const CollisionCaseFile doc = parseCollisionCaseFile(readTextFile(args.file, "case file"), args.file);
    RobotOptions ro = args.robot;
    if (ro.robot.empty() && !doc.robot.empty())
    {
        fs::path p = doc.robot;
        if (p.is_relative())
        {
            const fs::path besideFile = fs::path(args.file).parent_path() / p;
            std::error_code ec;
            if (fs::exists(besideFile, ec))
                p = besideFile;
        }
        ro.robot = p.string();
    }
    const robots::Model model = [&] {
        if (!args.robot.robot.empty() || doc.robot.empty())
            return loadRobot(ro);
        try
        {
            return loadRobot(ro);
        }
        catch (const InputError& e)
        {
            throw InputError("case file '" + args.file + "': \"robot\": " + e.what());
        }
    }();
    robots::Data kin(model);

    // One checker per distinct (padding, ground) option set.
    std::map<std::pair<double, bool>, std::pair<std::unique_ptr<CollisionModel>, std::unique_ptr<CollisionData>>> checkers;
    auto checker = [&](double padding, bool ground) -> std::pair<CollisionModel*, CollisionData*> {
        auto& slot = checkers[{padding, ground}];
        if (!slot.first)
        {
            CheckerOptions co;
            co.padding = padding;
            co.ground = ground;
            slot.first = std::make_unique<CollisionModel>(model, co);
            slot.second = std::make_unique<CollisionData>(*slot.first);
        }
        return {slot.first.get(), slot.second.get()};
    };

    nlohmann::json failed = nlohmann::json::array();
    nlohmann::json results = nlohmann::json::array();
    int passed = 0;
    const auto& cases = doc.cases;
    Progress progress("collision regress");
    for (size_t i = 0; i < cases.size(); ++i)
    {
        const CollisionCase& c = cases[i];
        const std::string& name = c.name;
        const std::string& where = c.where;
        const bool expect = c.collision;
        const bool ground = c.ground;
        auto [cm, cd] = checker(c.padding, c.ground);
        Eigen::VectorXd q = model.homeConfiguration();
        robots::assignJointValues(model, c.joints, q, where + ": \"joints\"");

        std::vector<BodyPair> expected;
        const bool havePairs = c.havePairs;
        for (const auto& [na, nb] : c.pairs)
        {
            int a = cm->bodyIndex(na), b = cm->bodyIndex(nb);
            for (const auto& [n, idx] : {std::pair<std::string, int>{na, a}, {nb, b}})
                if (idx < 0)
                    throw InputError(where + ": pair names '" + n + "', which is neither a link nor " +
                                     (ground ? "\"ground\"" : "a body (the ground is off in this case)"));
            if (a > b)
                std::swap(a, b);
            expected.push_back({a, b});
        }
        std::sort(expected.begin(), expected.end());
        expected.erase(std::unique(expected.begin(), expected.end()), expected.end());

        robots::forwardKinematics(model, kin, q);
        std::vector<BodyPair> got;
        collision::collidingPairs(*cm, *cd, kin, got);
        const bool verdict = collision::inCollision(*cm, *cd, kin);
        const collision::DistanceResult dist = collision::minimumDistance(*cm, *cd, kin);
        bool ok = verdict == expect && got.empty() == !verdict;
        nlohmann::json missing = nlohmann::json::array(), extra = nlohmann::json::array();
        std::vector<std::string> notes;
        if (havePairs)
        {
            for (const auto& p : expected)
                if (!std::binary_search(got.begin(), got.end(), p))
                {
                    missing.push_back(pairJson(*cm, p));
                    if (!cm->isEnabled(p.a, p.b))
                        notes.push_back(cm->bodyName(p.a) + " - " + cm->bodyName(p.b) +
                                        " is never checked (adjacent, disabled in the SRDF, or without geometry)");
                }
            for (const auto& p : got)
                if (!std::binary_search(expected.begin(), expected.end(), p))
                    extra.push_back(pairJson(*cm, p));
            ok = ok && missing.empty() && extra.empty();
        }
        nlohmann::json gotPairs = nlohmann::json::array();
        for (const auto& p : got)
            gotPairs.push_back(pairJson(*cm, p));
        const nlohmann::json limits = outOfLimits(model, q);
        nlohmann::json r = {{"name", name},
                            {"passed", ok},
                            {"expected_collision", expect},
                            {"collision", verdict},
                            {"pairs", gotPairs},
                            {"missing", missing},
                            {"extra", extra},
                            {"min_distance", std::isfinite(dist.distance) ? nlohmann::json(dist.distance) : nlohmann::json(nullptr)},
                            {"closest_pair", std::isfinite(dist.distance) ? pairJson(*cm, dist.pair) : nlohmann::json(nullptr)},
                            {"out_of_limits", limits}};
        if (!notes.empty())
            r["notes"] = notes;
        results.push_back(r);
        if (ok)
            ++passed;
        else
            failed.push_back(name);
        if (!args.json)
        {
            std::printf("%s %-40s %s", ok ? "PASS" : "FAIL", name.c_str(), verdict ? "collision" : "free");
            if (std::isfinite(dist.distance))
                std::printf("  d = %+.4f m (%s - %s)", dist.distance, cm->bodyName(dist.pair.a).c_str(),
                            cm->bodyName(dist.pair.b).c_str());
            std::printf("\n");
            if (!ok)
            {
                std::printf("     expected %s", expect ? "collision" : "free");
                if (!missing.empty())
                    std::printf(", missing %s", missing.dump().c_str());
                if (!extra.empty())
                    std::printf(", unexpected %s", extra.dump().c_str());
                std::printf("\n");
                for (const auto& n : notes)
                    std::printf("     note: %s\n", n.c_str());
            }
        }
        progress.update(static_cast<int>(i + 1), static_cast<int>(cases.size()));
    }
    const int total = static_cast<int>(cases.size());
    if (args.json)
        printJson({{"cases", total}, {"passed", passed}, {"failed", failed}, {"results", results}, {"robot", model.sourcePath}});
    else
        std::printf("%d/%d cases passed%s\n", passed, total, failed.empty() ? "" : (", failed: " + failed.dump()).c_str());
    if (!failed.empty())
    {
        // A failing case is a result, not bad input: exit 1 (main's error mapping would call it "infeasible").
        std::cerr << "error: " << failed.size() << " of " << total << " collision cases failed: " << failed.dump()
                  << "\n";
        return 1;
    }
    return 0;
}

}  // namespace

void registerCollisionCommands(CLI::App& app)
{
    auto collideArgs = std::make_shared<CollideArgs>();
    auto* collide = app.add_subcommand("collide", "self-collision (+ ground) check of one configuration");
    addRobotOptions(collide, collideArgs->robot);
    addJointOptions(collide, collideArgs->robot);
    collide->add_option("--padding", collideArgs->padding, "grow every robot shape by this margin [m] (default 0)");
    collide->add_option("--scale", collideArgs->scale, "scale every robot shape about its centre (default 1; the SRM paper used 1.05)");
    collide->add_flag("--no-ground", collideArgs->noGround, "do not check links against the ground");
    collide->add_option("--ground-height", collideArgs->groundHeight,
                        "fixed ground plane z [m] in the root frame (default: under the lowest sole of the pose)");
    collide->add_option("--world-box", collideArgs->worldBoxes,
                        "axis-aligned world box [NAME:]x,y,z,sx,sy,sz (centre and full extents, m; repeatable)");
    collide->add_flag("--json", collideArgs->json, "print one JSON object on stdout");
    collide->callback([collideArgs]() { runCollide(*collideArgs); });

    auto* group = app.add_subcommand("collision", "collision model tools: allowed-collision matrix, regression cases");
    group->require_subcommand(1);

    auto acmArgs = std::make_shared<AcmArgs>();
    auto* acm = group->add_subcommand("acm", "sample the allowed-collision matrix (adjacent / always / never) into an SRDF");
    addRobotOptions(acm, acmArgs->robot);
    acm->add_option("--samples", acmArgs->samples, "random configurations (default 10000)");
    acm->add_option("--seed", acmArgs->seed, "random seed (default 1; same seed, same matrix)");
    acm->add_option("--always-fraction", acmArgs->always, "pairs colliding in more than this fraction are 'Always' (default 0.95)");
    acm->add_option("--keep", acmArgs->keep,
                    "LINK1,LINK2: never disable this pair; names may be shell patterns (Body_RF*) (repeatable)");
    acm->add_option("--disable", acmArgs->disable,
                    "LINK1,LINK2: disable this pair whatever sampling says, reason 'User' (repeatable)");
    acm->add_option("--focus", acmArgs->focus,
                    "GROUP[+GROUP...]: --samples more configurations moving only these SRDF groups, the rest at home; "
                    "a pair hit there is not 'Never' (repeatable)");
    acm->add_option("--comment", acmArgs->comment, "text for the SRDF header comment (e.g. the hand review)");
    acm->add_option("-o,--output", acmArgs->output,
                    "SRDF to write: the robot's SRDF with its disable_collisions replaced (atomic write)");
    acm->add_flag("--json", acmArgs->json, "print one JSON object on stdout");
    acm->callback([acmArgs]() { runAcm(*acmArgs); });

    auto regressArgs = std::make_shared<RegressArgs>();
    auto* regress = group->add_subcommand("regress", "run a collision case file; exit 1 when a case fails");
    addRobotOptions(regress, regressArgs->robot);
    regress->add_option("file", regressArgs->file, "case file {\"robot\", \"cases\": [{name, joints, collision, pairs}]}")
        ->required();
    regress->add_flag("--json", regressArgs->json, "print one JSON object on stdout");
    regress->callback([regressArgs]() {
        if (runRegress(*regressArgs) != 0)
            throw CommandFailed{1};
    });
}

}  // namespace throwkit::cli
