// `throwkit srm build | info | query | merge | export` (docs/interfaces.md: the SRM rows, file format, cache).
#include "commands.hpp"
#include "common.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/cache.hpp>
#include <throwkit/srm/map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace throwkit::cli
{
namespace
{

nlohmann::json vec3Json(const Eigen::Vector3d& v)
{
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

void parseShard(const std::string& text, std::uint32_t& index, std::uint32_t& count)
{
    const auto slash = text.find('/');
    auto number = [&](const std::string& s, std::uint32_t& out) {
        if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
            throw InputError("--shard: expected i/N with whole numbers 0 <= i < N, got \"" + text + "\"");
        out = static_cast<std::uint32_t>(std::stoul(s));
    };
    if (slash == std::string::npos)
        throw InputError("--shard: expected i/N (e.g. 3/16), got \"" + text + "\"");
    number(text.substr(0, slash), index);
    number(text.substr(slash + 1), count);
    if (count == 0 || index >= count)
        throw InputError("--shard " + text + ": need 0 <= i < N (shards are numbered from 0)");
}

/// The `srm info` object of a loaded map.
nlohmann::json infoJson(const srm::SparseReachableMap& map)
{
    const srm::MapInfo& I = map.info();
    nlohmann::json names = nlohmann::json::array(), limits = nlohmann::json::array();
    for (const auto& j : I.joints)
    {
        names.push_back(j.name);
        limits.push_back({{"name", j.name}, {"lower", j.lower}, {"upper", j.upper}});
    }
    const srm::Occupancy occ = map.occupancy();
    const nlohmann::json header = nlohmann::json::parse(I.json);
    nlohmann::json out = {{"file", map.path()},
                          {"file_bytes", map.fileSize()},
                          {"version", I.version},
                          {"tool_version", I.toolVersion},
                          {"robot", I.robotName},
                          {"robot_hash", I.robotHash},
                          {"group", I.group},
                          {"joints", names},
                          {"joint_limits", limits},
                          {"ee", I.ee},
                          {"frame", I.frame},
                          {"resolution", I.resolution},
                          {"per_cell", I.perCell},
                          {"samples", I.samples},
                          {"sample_range", {I.rangeBegin, I.rangeEnd}},
                          {"shard", {I.shardIndex, I.shardCount}},
                          {"complete", I.complete()},
                          {"kept", I.kept},
                          {"cells", I.cells},
                          {"seed", I.seed},
                          {"bounds", map.empty() ? nlohmann::json(nullptr)
                                                 : nlohmann::json{{"min", vec3Json(I.boundsMin)},
                                                                  {"max", vec3Json(I.boundsMax)}}},
                          {"occupancy",
                           {{"cells_with_count", occ.cellsWithCount},
                            {"mean_per_cell", occ.meanPerCell},
                            {"full_fraction", occ.fullFraction},
                            {"volume", occ.volume}}},
                          {"build", header.at("build")}};
    return out;
}

void printInfoText(const nlohmann::json& j)
{
    std::printf("SRM %s (format %d, %s)\n", j["file"].get<std::string>().c_str(), j["version"].get<int>(),
                j["tool_version"].get<std::string>().c_str());
    std::printf("  robot %s (hash %s), group %s, ee %s, frame %s\n", j["robot"].get<std::string>().c_str(),
                j["robot_hash"].get<std::string>().c_str(), j["group"].get<std::string>().c_str(),
                j["ee"].get<std::string>().c_str(), j["frame"].get<std::string>().c_str());
    std::string names;
    for (const auto& n : j["joints"])
        names += (names.empty() ? "" : " ") + n.get<std::string>();
    std::printf("  joints: %s\n", names.c_str());
    std::printf("  resolution %.4g m, K %u, samples %llu (range %llu..%llu, shard %u/%u), seed %llu\n",
                j["resolution"].get<double>(), j["per_cell"].get<unsigned>(),
                static_cast<unsigned long long>(j["samples"].get<std::uint64_t>()),
                static_cast<unsigned long long>(j["sample_range"][0].get<std::uint64_t>()),
                static_cast<unsigned long long>(j["sample_range"][1].get<std::uint64_t>()),
                j["shard"][0].get<unsigned>(), j["shard"][1].get<unsigned>(),
                static_cast<unsigned long long>(j["seed"].get<std::uint64_t>()));
    std::printf("  kept %llu poses in %llu cells (%.2f per cell, %.1f%% full, %.4f m^3), %llu bytes\n",
                static_cast<unsigned long long>(j["kept"].get<std::uint64_t>()),
                static_cast<unsigned long long>(j["cells"].get<std::uint64_t>()),
                j["occupancy"]["mean_per_cell"].get<double>(), 100.0 * j["occupancy"]["full_fraction"].get<double>(),
                j["occupancy"]["volume"].get<double>(),
                static_cast<unsigned long long>(j["file_bytes"].get<std::uint64_t>()));
    if (!j["bounds"].is_null())
        std::printf("  bounds [%.4f %.4f %.4f] .. [%.4f %.4f %.4f] m\n", j["bounds"]["min"][0].get<double>(),
                    j["bounds"]["min"][1].get<double>(), j["bounds"]["min"][2].get<double>(),
                    j["bounds"]["max"][0].get<double>(), j["bounds"]["max"][1].get<double>(),
                    j["bounds"]["max"][2].get<double>());
}

/// A progress bar with rate and ETA on stderr (only used when stderr is a terminal).
class ProgressBar
{
public:
    void operator()(std::uint64_t done, std::uint64_t total)
    {
        const auto now = std::chrono::steady_clock::now();
        const double t = std::chrono::duration<double>(now - start_).count();
        const double frac = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
        const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
        const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
        constexpr int width = 30;
        const int fill = static_cast<int>(frac * width);
        char bar[width + 1];
        for (int k = 0; k < width; ++k)
            bar[k] = k < fill ? '#' : '.';
        bar[width] = '\0';
        std::fprintf(stderr, "\rsrm build [%s] %5.1f%%  %8.0f samples/s  ETA %d:%02d  ", bar, 100.0 * frac, rate,
                     static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
        if (done >= total)
            std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::vector<unsigned char> readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError("cannot read '" + path + "'");
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct BuildArgs
{
    RobotOptions robot;
    std::string group, ee, shard, output, cacheDir;
    std::uint64_t samples = srm::kDefaultSamples;
    double resolution = srm::kDefaultResolution;
    std::uint32_t perCell = srm::kDefaultPerCell;
    std::uint64_t seed = 0;
    unsigned threads = 0;
    bool force = false, noCollision = false, noGround = false, checkEvery = false, json = false, quiet = false;
    double padding = 0.0, scale = 1.0;
};

void runBuild(const BuildArgs& a)
{
    const robots::Model model = loadRobot(a.robot);
    srm::BuildOptions o;
    o.group = a.group;
    o.ee = a.ee;
    o.samples = a.samples;
    o.resolution = a.resolution;
    o.perCell = a.perCell;
    o.seed = a.seed;
    o.threads = a.threads;
    o.collisionFilter = !a.noCollision;
    o.collision.padding = a.padding;
    o.collision.scale = a.scale;
    o.collision.ground = !a.noGround;
    o.checkEverySample = a.checkEvery;
    if (!a.shard.empty())
        parseShard(a.shard, o.shardIndex, o.shardCount);
    if (!(a.padding >= 0.0) || !std::isfinite(a.padding))
        throw InputError("--padding must be a length >= 0 in metres");
    if (!(a.scale > 0.0) || !std::isfinite(a.scale))
        throw InputError("--scale must be a positive factor");
    o.fixedJoints = jointsFromOptions(model, a.robot);
    if (const robots::Group* g = model.group(a.group))
    {
        const Eigen::VectorXd home = model.homeConfiguration();
        for (int k : g->qIndices)
            if (o.fixedJoints[k] != home[k])
                throw InputError("--joints: joint '" + model.qName(k) + "' is in group '" + a.group +
                                 "', whose joints are sampled; give only joints outside the group");
    }
    std::shared_ptr<ProgressBar> bar;
    if (!a.quiet && ::isatty(STDERR_FILENO))
    {
        bar = std::make_shared<ProgressBar>();
        o.progress = [bar](std::uint64_t done, std::uint64_t total) { (*bar)(done, total); };
    }

    srm::BuildStats stats;
    std::string file;
    bool hit = false;
    const auto t0 = std::chrono::steady_clock::now();
    if (a.output.empty())
    {
        srm::CacheReport rep;
        srm::findOrBuild(model, o, a.cacheDir, &rep, a.force);
        if (rep.rebuiltDamaged)
            std::cerr << "note: the cached map '" << rep.path << "' could not be used and was rebuilt\n";
        stats = rep.stats;
        file = rep.path;
        hit = rep.cacheHit;
    }
    else
    {
        srm::SrmBuilder builder(model, o);
        const std::string cached = srm::cachePath(builder, a.cacheDir);
        std::error_code ec;
        if (!a.force && fs::exists(cached, ec))
        {
            try
            {
                // The same map is in the cache: copy it instead of rebuilding.
                std::vector<unsigned char> bytes = readBytes(cached);
                const auto map = srm::SparseReachableMap::fromBytes(
                    bytes, cached, srm::LoadExpectations::forModel(model, a.group, a.ee));
                srm::writeFileAtomic(a.output, bytes.data(), bytes.size());
                stats.samples = map.info().rangeEnd - map.info().rangeBegin;
                stats.kept = map.info().kept;
                stats.cells = map.info().cells;
                hit = true;
            }
            catch (const InputError& e)
            {
                if (std::string(e.what()).find("cannot write") != std::string::npos)
                    throw;
            }
        }
        if (!hit)
            stats = builder.build(a.output);
        file = a.output;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json out = {
        {"file", file},
        {"samples", stats.samples},
        {"total_samples", o.samples},
        {"shard", {o.shardIndex, o.shardCount}},
        {"kept", stats.kept},
        {"cells", stats.cells},
        {"seconds", seconds},
        {"cache_hit", hit},
        {"rate", hit || seconds <= 0 ? 0.0 : static_cast<double>(stats.samples) / seconds},
        {"threads", stats.threads},
        {"checked", stats.checked},
        {"skipped_full_cell", stats.skipped},
        {"free", stats.free},
        {"rejected",
         {{"self_collision", stats.selfCollision},
          {"ground_collision", stats.groundCollision},
          {"world_collision", stats.worldCollision},
          {"out_of_grid", stats.outOfGrid},
          {"leg_ik", stats.legFailures},
          {"unbalanced", stats.unbalanced}}}};
    if (a.json)
    {
        printJson(out);
        return;
    }
    if (hit)
        std::printf("cache hit: %s (%llu poses in %llu cells)\n", file.c_str(),
                    static_cast<unsigned long long>(stats.kept), static_cast<unsigned long long>(stats.cells));
    else
        std::printf("built %s: %llu samples in %.2f s (%.0f samples/s, %u threads), %llu poses in %llu cells;\n"
                    "  checked %llu (self %llu, ground %llu, world %llu rejected), %llu skipped in full cells\n",
                    file.c_str(), static_cast<unsigned long long>(stats.samples), seconds,
                    out["rate"].get<double>(), stats.threads, static_cast<unsigned long long>(stats.kept),
                    static_cast<unsigned long long>(stats.cells), static_cast<unsigned long long>(stats.checked),
                    static_cast<unsigned long long>(stats.selfCollision),
                    static_cast<unsigned long long>(stats.groundCollision),
                    static_cast<unsigned long long>(stats.worldCollision),
                    static_cast<unsigned long long>(stats.skipped));
    if (!hit && a.group == srm::kStanceGroup)
        std::printf("  stance: %llu legs could not hold the soles, %llu static CoM outside the support polygon\n",
                    static_cast<unsigned long long>(stats.legFailures), static_cast<unsigned long long>(stats.unbalanced));
}

/// Load a map; with --robot (or --group) given, also check it was built for that model (and group).
srm::SparseReachableMap loadChecked(const std::string& file, const RobotOptions& robot, const std::string& group)
{
    srm::LoadExpectations e;
    if (!robot.robot.empty())
        e.robotHash = loadRobot(robot).contentHash;
    e.group = group;
    return srm::SparseReachableMap::load(file, e);
}

nlohmann::json poseJson(const srm::SparseReachableMap& map, std::uint32_t i, double distance)
{
    const srm::MapInfo& I = map.info();
    nlohmann::json joints = nlohmann::json::object();
    const float* v = map.jointValues(i);
    for (std::size_t k = 0; k < I.joints.size(); ++k)
        joints[I.joints[k].name] = static_cast<double>(v[k]);
    const Eigen::Quaterniond q = map.orientation(i);
    return {{"distance", distance},
            {"position", vec3Json(map.position(i))},
            {"quaternion", {q.w(), q.x(), q.y(), q.z()}},
            {"joints", joints},
            {"sample", map.sampleIndex(i)},
            {"index", i}};
}

}  // namespace

void registerSrmCommands(CLI::App& app)
{
    auto* srmCmd = app.add_subcommand("srm", "sparse reachable maps: build, inspect, query, merge, export");
    srmCmd->require_subcommand(1);

    // srm build
    auto b = std::make_shared<BuildArgs>();
    auto* build = srmCmd->add_subcommand(
        "build", "build a sparse reachable map: sample the group's joints, drop colliding poses, keep K poses per "
                 "cell of edge d (no -o: into the cache, reused when it exists)");
    addRobotOptions(build, b->robot);
    addJointOptions(build, b->robot);
    build->add_option("--group", b->group, "planning group whose joints are sampled (SRDF)")->required();
    build->add_option("--ee", b->ee, "end-effector link whose position is stored")->required();
    build->add_option("--samples", b->samples, "number of joint-space samples (default 1000000)");
    build->add_option("--resolution", b->resolution, "cell edge d [m] (default 0.02)");
    build->add_option("--per-cell", b->perCell, "K: poses kept per cell, those of lowest sample index (default 8)");
    build->add_option("--seed", b->seed, "random seed; sample i depends only on (seed, i) (default 0)");
    build->add_option("--threads", b->threads, "worker threads (default 0: all cores)");
    build->add_option("--shard", b->shard, "build only slice i of N of the sample range (i/N, 0 <= i < N)");
    build->add_option("-o,--output", b->output, "write the map here instead of the cache");
    build->add_option("--cache-dir", b->cacheDir,
                      "cache folder (default $XDG_CACHE_HOME/throwkit/srm, else ~/.cache/throwkit/srm)");
    build->add_flag("--force", b->force, "rebuild even when the cache has the map");
    build->add_flag("--no-collision", b->noCollision, "keep every sample (no self/ground collision filter)");
    build->add_flag("--no-ground", b->noGround, "do not reject poses touching the ground");
    build->add_option("--padding", b->padding, "grow every collision shape by this margin [m] (default 0)");
    build->add_option("--scale", b->scale, "scale every collision shape (default 1; the paper padded by 5%: 1.05)");
    build->add_flag("--check-every-sample", b->checkEvery,
                    "collision-check samples in full cells too (exact rejection counts; same map, slower)");
    build->add_flag("--quiet", b->quiet, "no progress bar");
    build->add_flag("--json", b->json, "print one JSON object on stdout");
    build->callback([b]() { runBuild(*b); });

    // srm info
    struct InfoArgs
    {
        std::string file, group;
        RobotOptions robot;
        bool json = false;
    };
    auto ia = std::make_shared<InfoArgs>();
    auto* info = srmCmd->add_subcommand("info", "header and occupancy statistics of an SRM file");
    info->add_option("FILE", ia->file, "the .srm file")->required();
    addRobotOptions(info, ia->robot);
    info->add_option("--group", ia->group, "refuse the map unless it was built for this group");
    info->add_flag("--json", ia->json, "print one JSON object on stdout");
    info->callback([ia]() {
        const auto map = loadChecked(ia->file, ia->robot, ia->group);
        const nlohmann::json j = infoJson(map);
        if (ia->json)
            printJson(j);
        else
            printInfoText(j);
    });

    // srm query
    struct QueryArgs
    {
        std::string file, point, group;
        RobotOptions robot;
        double radius = -1.0;
        std::size_t limit = 10;
        bool json = false;
    };
    auto qa = std::make_shared<QueryArgs>();
    auto* query = srmCmd->add_subcommand("query", "the stored pose nearest to a point (and those within a radius)");
    query->add_option("FILE", qa->file, "the .srm file")->required();
    query->add_option("--point", qa->point, "query point x,y,z [m] in the map's frame (the root link)")->required();
    auto* radiusOpt = query->add_option("--radius", qa->radius, "also list stored poses within this distance [m]; found = nearest "
                                              "within it");
    query->add_option("--limit", qa->limit, "at most this many poses in the radius list (default 10)");
    addRobotOptions(query, qa->robot);
    query->add_option("--group", qa->group, "refuse the map unless it was built for this group");
    query->add_flag("--json", qa->json, "print one JSON object on stdout");
    query->callback([qa, radiusOpt]() {
        const auto p = parseNumberList(qa->point, 3, "--point");
        const Eigen::Vector3d x(p[0], p[1], p[2]);
        const bool hasRadius = radiusOpt->count() > 0;
        if (hasRadius && (!(qa->radius >= 0.0) || !std::isfinite(qa->radius)))
            throw InputError("--radius must be a finite distance >= 0 [m]");
        const auto map = loadChecked(qa->file, qa->robot, qa->group);
        srm::Neighbor n;
        const bool found = map.nearest(x, n, hasRadius ? qa->radius : std::numeric_limits<double>::infinity());
        nlohmann::json out = {{"found", found}, {"point", vec3Json(x)}};
        if (found)
        {
            const nlohmann::json pj = poseJson(map, n.pose, n.distance);
            for (auto it = pj.begin(); it != pj.end(); ++it)
                out[it.key()] = it.value();
            out["within_resolution"] = n.distance < map.resolution();  // eq. 6 with d = the map's resolution
        }
        else
        {
            out["distance"] = nullptr;
            out["position"] = nullptr;
            out["joints"] = nlohmann::json::object();
            out["within_resolution"] = false;
            srm::Neighbor any;
            if (map.nearest(x, any))
                out["nearest_distance"] = any.distance;
        }
        if (hasRadius)
        {
            std::vector<srm::Neighbor> near;
            map.withinRadius(x, qa->radius, near);
            out["radius"] = qa->radius;
            out["within_radius"] = near.size();
            nlohmann::json list = nlohmann::json::array();
            for (std::size_t k = 0; k < near.size() && k < qa->limit; ++k)
                list.push_back(poseJson(map, near[k].pose, near[k].distance));
            out["poses"] = list;
        }
        if (qa->json)
        {
            printJson(out);
            return;
        }
        if (!found)
        {
            std::printf("no stored pose%s\n",
                        hasRadius ? (" within " + std::to_string(qa->radius) + " m").c_str() : "");
            return;
        }
        std::printf("nearest stored pose at %.5f m: position [%.4f %.4f %.4f]\n", n.distance,
                    out["position"][0].get<double>(), out["position"][1].get<double>(),
                    out["position"][2].get<double>());
        for (auto it = out["joints"].begin(); it != out["joints"].end(); ++it)
            std::printf("  %-16s %+.6f\n", it.key().c_str(), it.value().get<double>());
        if (hasRadius)
            std::printf("%zu stored poses within %.4f m\n", out["within_radius"].get<std::size_t>(), qa->radius);
    });

    // srm merge
    struct MergeArgs
    {
        std::vector<std::string> inputs;
        std::string output;
        bool json = false;
    };
    auto ma = std::make_shared<MergeArgs>();
    auto* merge = srmCmd->add_subcommand("merge", "merge the shards of one build (--shard i/N) into the map the "
                                                  "single build writes, byte for byte");
    merge->add_option("FILES", ma->inputs, "shard files (any order)")->required();
    merge->add_option("-o,--output", ma->output, "merged map")->required();
    merge->add_flag("--json", ma->json, "print one JSON object on stdout");
    merge->callback([ma]() {
        srm::mergeShards(ma->inputs, ma->output);
        const auto map = srm::SparseReachableMap::load(ma->output);
        const nlohmann::json j = infoJson(map);
        if (ma->json)
            printJson(j);
        else
            printInfoText(j);
    });

    // srm export
    struct ExportArgs
    {
        std::string file, output;
        bool csv = false, ply = false, json = false;
    };
    auto ea = std::make_shared<ExportArgs>();
    auto* exp = srmCmd->add_subcommand("export", "write the stored points as CSV (with joints) or PLY");
    exp->add_option("FILE", ea->file, "the .srm file")->required();
    exp->add_flag("--csv", ea->csv, "CSV: x,y,z,qw,qx,qy,qz,<joint>...,sample");
    exp->add_flag("--ply", ea->ply, "PLY (binary little-endian float x,y,z)");
    exp->add_option("-o,--output", ea->output, "output file")->required();
    exp->add_flag("--json", ea->json, "print one JSON object on stdout");
    exp->callback([ea]() {
        if (ea->csv == ea->ply)
            throw InputError("srm export: give exactly one of --csv and --ply");
        const auto map = srm::SparseReachableMap::load(ea->file);
        const std::uint32_t P = map.numPoses();
        std::string text;
        if (ea->csv)
        {
            text = "x,y,z,qw,qx,qy,qz";
            for (const auto& j : map.info().joints)
                text += "," + j.name;
            text += ",sample\n";
            text.reserve(text.size() + static_cast<std::size_t>(P) * (16 * (7 + map.info().joints.size()) + 12));
            char buf[64];
            for (std::uint32_t i = 0; i < P; ++i)
            {
                const Eigen::Vector3d p = map.position(i);
                const Eigen::Quaterniond q = map.orientation(i);
                const double v[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
                for (int k = 0; k < 7; ++k)
                {
                    std::snprintf(buf, sizeof buf, k == 0 ? "%.9g" : ",%.9g", v[k]);
                    text += buf;
                }
                const float* jv = map.jointValues(i);
                for (int k = 0; k < map.numJoints(); ++k)
                {
                    std::snprintf(buf, sizeof buf, ",%.9g", static_cast<double>(jv[k]));
                    text += buf;
                }
                std::snprintf(buf, sizeof buf, ",%llu\n", static_cast<unsigned long long>(map.sampleIndex(i)));
                text += buf;
            }
        }
        else
        {
            text = "ply\nformat binary_little_endian 1.0\ncomment throwkit SRM " + map.info().robotName + " " +
                   map.info().group + " ee " + map.info().ee + " frame " + map.info().frame + "\nelement vertex " +
                   std::to_string(P) + "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
            const std::size_t head = text.size();
            text.resize(head + 12ULL * P);
            for (std::uint32_t i = 0; i < P; ++i)
            {
                const Eigen::Vector3d p = map.position(i);
                const float f[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
                std::memcpy(&text[head + 12ULL * i], f, 12);
            }
        }
        srm::writeFileAtomic(ea->output, text.data(), text.size());
        const nlohmann::json out = {{"file", ea->output}, {"points", P}, {"format", ea->csv ? "csv" : "ply"}};
        if (ea->json)
            printJson(out);
        else
            std::printf("wrote %u points to %s\n", P, ea->output.c_str());
    });
}

}  // namespace throwkit::cli
