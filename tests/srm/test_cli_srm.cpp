// The `throwkit srm` commands' external contract (docs/interfaces.md): JSON fields, cache, exit codes, messages.
#include "../common/cli_runner.hpp"
#include "test_models.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using throwkit::test::runCli;

namespace
{

struct Paths
{
    std::string dir, urdf, srdf, otherUrdf;
};

const Paths& paths()
{
    static const Paths p = [] {
        Paths out;
        out.dir = (fs::path(THROWKIT_BINARY_DIR) / "srm_cli_test" / std::to_string(::getpid())).string();
        fs::remove_all(out.dir);
        fs::create_directories(out.dir);
        out.urdf = out.dir + "/planar2.urdf";
        out.srdf = out.dir + "/planar2.srdf";
        std::ofstream(out.urdf) << throwkit::test::planarArmUrdf();
        std::ofstream(out.srdf) << throwkit::test::planarArmSrdf();
        out.otherUrdf = out.dir + "/other.urdf";
        std::string other = throwkit::test::planarArmUrdf();
        other.replace(other.find("0.3 0 0"), 7, "0.35 0 0");
        std::ofstream(out.otherUrdf) << other;
        std::ofstream(out.dir + "/other.srdf") << throwkit::test::planarArmSrdf();
        return out;
    }();
    return p;
}

std::string robotArgs()
{
    return " --robot " + paths().urdf + " ";
}

std::string buildArgs(const std::string& extra)
{
    return "srm build --json --quiet --group arm --ee hand --samples 20000 --no-collision --seed 3" + robotArgs() +
           extra;
}

std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

nlohmann::json okJson(const std::string& args)
{
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
    if (r.exitCode != 0)
        return nlohmann::json::object();
    return nlohmann::json::parse(r.out);
}

void expectBad(const std::string& args, const std::string& needle)
{
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out << r.err;
    EXPECT_FALSE(r.crashed) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
}

/// Removes this process' scratch folder when the tests end.
class ScratchCleanup : public ::testing::Environment
{
public:
    void TearDown() override
    {
        std::error_code ec;
        fs::remove_all(fs::path(THROWKIT_BINARY_DIR) / "srm_cli_test" / std::to_string(::getpid()), ec);
    }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

}  // namespace

TEST(CliSrm, BuildInfoQueryFields)
{
    const std::string file = paths().dir + "/a.srm";
    auto b = okJson(buildArgs("-o " + file));
    for (const char* k : {"file", "samples", "kept", "cells", "seconds", "cache_hit", "rejected"})
        EXPECT_TRUE(b.contains(k)) << k;
    EXPECT_EQ(b["file"], file);
    EXPECT_EQ(b["samples"], 20000);
    EXPECT_FALSE(b["cache_hit"].get<bool>());
    EXPECT_GT(b["kept"].get<int>(), 1000);

    auto i = okJson("srm info --json " + file);
    for (const char* k : {"version", "robot_hash", "group", "joints", "ee", "resolution", "samples", "kept", "cells",
                          "seed", "bounds"})
        EXPECT_TRUE(i.contains(k)) << k;
    EXPECT_EQ(i["version"], 1);
    EXPECT_EQ(i["group"], "arm");
    EXPECT_EQ(i["ee"], "hand");
    EXPECT_EQ(i["joints"], nlohmann::json::array({"shoulder", "elbow"}));
    EXPECT_EQ(i["samples"], 20000);
    EXPECT_EQ(i["seed"], 3);
    EXPECT_EQ(i["kept"], b["kept"]);
    EXPECT_EQ(i["cells"], b["cells"]);
    EXPECT_DOUBLE_EQ(i["resolution"].get<double>(), 0.02);
    EXPECT_NEAR(i["bounds"]["max"][0].get<double>(), 0.8, 0.01);
    const auto hash = okJson("robot info --json" + robotArgs())["hash"];
    EXPECT_EQ(i["robot_hash"], hash);

    auto q = okJson("srm query --json " + file + " --point 0.4,0.3,1.01");
    for (const char* k : {"found", "distance", "position", "joints"})
        EXPECT_TRUE(q.contains(k)) << k;
    EXPECT_TRUE(q["found"].get<bool>());
    EXPECT_LT(q["distance"].get<double>(), 0.02);
    const double a = q["joints"]["shoulder"], e = q["joints"]["elbow"];
    EXPECT_NEAR(q["position"][0].get<double>(), 0.5 * std::cos(a) + 0.3 * std::cos(a + e), 1e-6);
    EXPECT_NEAR(q["position"][1].get<double>(), 0.5 * std::sin(a) + 0.3 * std::sin(a + e), 1e-6);
    const double dx = q["position"][0].get<double>() - 0.4, dy = q["position"][1].get<double>() - 0.3,
                 dz = q["position"][2].get<double>() - 1.01;
    EXPECT_NEAR(q["distance"].get<double>(), std::sqrt(dx * dx + dy * dy + dz * dz), 1e-9);

    // --radius: found when the nearest lies within it; the list holds the poses within it.
    auto near = okJson("srm query --json " + file + " --point 0.4,0.3,1.01 --radius 0.03 --limit 3");
    EXPECT_TRUE(near["found"].get<bool>());
    EXPECT_GT(near["within_radius"].get<int>(), 3);
    EXPECT_EQ(near["poses"].size(), 3u);
    auto far = okJson("srm query --json " + file + " --point 0,0,1.01 --radius 0.05");  // inside the hole
    EXPECT_FALSE(far["found"].get<bool>());
    EXPECT_EQ(far["within_radius"], 0);
    auto farNo = okJson("srm query --json " + file + " --point 0,0,1.01");
    EXPECT_TRUE(farNo["found"].get<bool>());
    EXPECT_NEAR(farNo["distance"].get<double>(), 0.2, 0.01);

    // Human output exists too.
    const auto text = runCli("srm info " + file);
    EXPECT_EQ(text.exitCode, 0);
    EXPECT_NE(text.out.find("group arm"), std::string::npos);
    // No progress bar when stderr is not a terminal.
    const auto quietBuild = runCli("srm build --group arm --ee hand --samples 3000 --no-collision --force -o " +
                                   paths().dir + "/q.srm" + robotArgs());
    EXPECT_EQ(quietBuild.exitCode, 0) << quietBuild.err;
    EXPECT_EQ(quietBuild.err.find("samples/s"), std::string::npos);
}

TEST(CliSrm, CacheHitAndXdgFolder)
{
    const std::string cache = paths().dir + "/cache";
    auto first = okJson(buildArgs("--cache-dir " + cache));
    EXPECT_FALSE(first["cache_hit"].get<bool>());
    EXPECT_EQ(fs::path(first["file"].get<std::string>()).parent_path(), fs::path(cache));
    EXPECT_TRUE(fs::exists(first["file"].get<std::string>()));
    auto second = okJson(buildArgs("--cache-dir " + cache + " --threads 1"));
    EXPECT_TRUE(second["cache_hit"].get<bool>());
    EXPECT_EQ(second["file"], first["file"]);
    EXPECT_EQ(second["kept"], first["kept"]);
    // Another seed is another file.
    auto other = okJson("srm build --json --quiet --group arm --ee hand --samples 20000 --no-collision --seed 4" +
                        robotArgs() + "--cache-dir " + cache);
    EXPECT_FALSE(other["cache_hit"].get<bool>());
    EXPECT_NE(other["file"], first["file"]);
    // $XDG_CACHE_HOME/throwkit/srm by default.
    const std::string xdg = paths().dir + "/xdg";
    const char* old = std::getenv("XDG_CACHE_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
    auto viaXdg = okJson(buildArgs(""));
    EXPECT_EQ(fs::path(viaXdg["file"].get<std::string>()).parent_path(), fs::path(xdg) / "throwkit" / "srm");
    auto hit = okJson(buildArgs(""));
    EXPECT_TRUE(hit["cache_hit"].get<bool>());
    // -o with the map in the cache copies it.
    auto copied = okJson(buildArgs("-o " + paths().dir + "/copy.srm"));
    EXPECT_TRUE(copied["cache_hit"].get<bool>());
    EXPECT_EQ(slurp(paths().dir + "/copy.srm"), slurp(viaXdg["file"].get<std::string>()));
    if (old)
        ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
    else
        ::unsetenv("XDG_CACHE_HOME");
}

TEST(CliSrm, ShardsAndMergeGiveTheSingleBuild)
{
    const std::string d = paths().dir;
    okJson(buildArgs("--force -o " + d + "/single.srm"));
    for (int i = 0; i < 3; ++i)
    {
        auto s = okJson(buildArgs("--force --threads " + std::to_string(1 + i) + " --shard " + std::to_string(i) +
                                  "/3 -o " + d + "/shard" + std::to_string(i) + ".srm"));
        EXPECT_EQ(s["shard"][0], i);
    }
    auto m = okJson("srm merge --json " + d + "/shard2.srm " + d + "/shard0.srm " + d + "/shard1.srm -o " + d +
                    "/merged.srm");
    for (const char* k : {"version", "robot_hash", "group", "joints", "ee", "resolution", "samples", "kept", "cells",
                          "seed", "bounds"})
        EXPECT_TRUE(m.contains(k)) << k;
    EXPECT_EQ(slurp(d + "/merged.srm"), slurp(d + "/single.srm"));
    expectBad("srm merge " + d + "/shard0.srm " + d + "/shard1.srm -o " + d + "/bad.srm", "missing");
    EXPECT_FALSE(fs::exists(d + "/bad.srm"));
}

TEST(CliSrm, Export)
{
    const std::string d = paths().dir;
    okJson(buildArgs("--force -o " + d + "/e.srm"));
    const auto info = okJson("srm info --json " + d + "/e.srm");
    auto csv = okJson("srm export --json " + d + "/e.srm --csv -o " + d + "/e.csv");
    EXPECT_EQ(csv["points"], info["kept"]);
    std::ifstream in(d + "/e.csv");
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "x,y,z,qw,qx,qy,qz,shoulder,elbow,sample");
    std::size_t rows = 0;
    while (std::getline(in, line))
        ++rows;
    EXPECT_EQ(rows, info["kept"].get<std::size_t>());
    okJson("srm export --json " + d + "/e.srm --ply -o " + d + "/e.ply");
    const std::string ply = slurp(d + "/e.ply");
    EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    const std::size_t body = ply.find("end_header\n") + 11;
    EXPECT_EQ(ply.size() - body, 12 * info["kept"].get<std::size_t>());
    expectBad("srm export " + d + "/e.srm --csv --ply -o " + d + "/x", "exactly one");
}

TEST(CliSrm, BadInputExitsTwo)
{
    const std::string d = paths().dir;
    okJson(buildArgs("--force -o " + d + "/good.srm"));
    expectBad("srm build --group legs --ee hand --samples 10 --no-collision" + robotArgs() + "-o " + d + "/x.srm",
              "group 'legs'");
    expectBad("srm build --group arm --ee nose --samples 10 --no-collision" + robotArgs() + "-o " + d + "/x.srm",
              "ee link 'nose'");
    expectBad(buildArgs("--resolution 0 -o " + d + "/x.srm"), "resolution");
    expectBad(buildArgs("--resolution -0.1 -o " + d + "/x.srm"), "resolution");
    expectBad("srm build --group arm --ee hand --samples 0 --no-collision" + robotArgs() + "-o " + d + "/x.srm",
              "samples");
    expectBad(buildArgs("--shard 3/3 -o " + d + "/x.srm"), "--shard");
    expectBad(buildArgs("--shard 1 -o " + d + "/x.srm"), "--shard");
    expectBad(buildArgs("--shard a/b -o " + d + "/x.srm"), "--shard");
    expectBad(buildArgs("--force -o " + d + "/no/such/dir/x.srm"), "cannot write");
    expectBad(buildArgs("--joints elbow=0.1 -o " + d + "/x.srm"), "elbow");
    expectBad("srm build --ee hand --samples 10" + robotArgs(), "--group");
    EXPECT_FALSE(fs::exists(d + "/x.srm"));
    // Damaged and foreign files.
    std::ofstream(d + "/garbage.srm") << "hello, not a map";
    expectBad("srm info " + d + "/garbage.srm", "bad magic");
    const std::string good = slurp(d + "/good.srm");
    std::ofstream(d + "/cut.srm", std::ios::binary) << good.substr(0, good.size() / 2);
    expectBad("srm info " + d + "/cut.srm", "truncated");
    std::string flipped = good;
    flipped[good.size() - 100] ^= 0x04;
    std::ofstream(d + "/flip.srm", std::ios::binary) << flipped;
    expectBad("srm query " + d + "/flip.srm --point 0.5,0,1", "checksum");
    std::string v2 = good;
    v2[8] = 9;
    std::ofstream(d + "/v9.srm", std::ios::binary) << v2;
    expectBad("srm info " + d + "/v9.srm", "version 9");
    expectBad("srm info " + d + "/missing.srm", "missing.srm");
    expectBad("srm query " + d + "/good.srm --point 0.5,0,1 --robot " + paths().otherUrdf, "different robot");
    expectBad("srm query " + d + "/good.srm --point 0.5,0,1 --group elbow_only", "group 'arm'");
    expectBad("srm query " + d + "/good.srm --point 0.5,0", "--point");
    expectBad("srm query " + d + "/good.srm --point 0.5,0,1 --radius -1", "--radius");
    expectBad("srm merge " + d + "/good.srm " + d + "/garbage.srm -o " + d + "/m.srm", "garbage.srm");
}

// A write that fails midway (the file-size limit stands in for a full disk) exits 2 and leaves no file.
TEST(CliSrm, FailedWriteLeavesNoPartialFile)
{
    const std::string out = paths().dir + "/limited";
    fs::create_directories(out);
    const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 8; " + std::string(THROWKIT_BINARY_DIR) +
                            "/throwkit srm build --quiet --group arm --ee hand --samples 20000 --no-collision --force" +
                            robotArgs() + "-o " + out + "/m.srm\" >/dev/null 2>" + out + ".err";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_NE(slurp(out + ".err").find("cannot write"), std::string::npos) << slurp(out + ".err");
    EXPECT_TRUE(fs::is_empty(out)) << "partial or temporary file left behind";
}
