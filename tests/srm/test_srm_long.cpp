// Long runs (label `long`): the done-check on the shipped Hubo model, and determinism at size.
//   build/throwkit srm build --group right_arm_waist --ee ball --samples 1000000  -> cache, reload, hit
#include "../common/cli_runner.hpp"

#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/map.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace throwkit;

namespace
{

bool haveHubo()
{
    return fs::exists(robots::defaultRobotPath());
}

}  // namespace

TEST(SrmLong, HuboMillionSampleBuildLandsInTheCacheAndReloads)
{
    if (!haveHubo())
        GTEST_SKIP() << "no shipped Hubo model yet";
    const std::string cache = (fs::path(THROWKIT_BINARY_DIR) / "srm_long_cache").string();
    fs::remove_all(cache);
    const std::string args =
        "srm build --json --group right_arm_waist --ee ball --samples 1000000 --cache-dir " + cache;
    const auto r = test::runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["cache_hit"].get<bool>());
    EXPECT_EQ(j["samples"], 1000000);
    const std::string file = j["file"];
    EXPECT_EQ(fs::path(file).parent_path(), fs::path(cache));
    const auto map = srm::SparseReachableMap::load(file);
    EXPECT_EQ(map.info().group, "right_arm_waist");
    EXPECT_GT(map.numPoses(), 10000u);
    const auto again = test::runCli(args);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_TRUE(nlohmann::json::parse(again.out)["cache_hit"].get<bool>());
    const auto info = test::runCli("srm info --json " + file);
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["kept"], j["kept"]);
}

TEST(SrmLong, HuboThreadsAndShardsAreByteIdentical)
{
    if (!haveHubo())
        GTEST_SKIP() << "no shipped Hubo model yet";
    const robots::Model m = robots::loadModel(robots::defaultRobotPath());
    srm::BuildOptions o;
    o.group = "right_arm_waist";
    o.ee = "ball";
    o.samples = 300000;
    o.seed = 12345;
    o.threads = 1;
    const auto one = srm::SrmBuilder(m, o).buildBytes();
    o.threads = 2;
    EXPECT_TRUE(srm::SrmBuilder(m, o).buildBytes() == one);
    const std::string dir = (fs::path(THROWKIT_BINARY_DIR) / "srm_long_shards").string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> parts;
    for (std::uint32_t i = 0; i < 4; ++i)
    {
        srm::BuildOptions s = o;
        s.shardIndex = i;
        s.shardCount = 4;
        parts.push_back(dir + "/p" + std::to_string(i) + ".srm");
        srm::SrmBuilder(m, s).build(parts.back());
    }
    srm::mergeShards(parts, dir + "/merged.srm");
    std::ifstream in(dir + "/merged.srm", std::ios::binary);
    const std::vector<unsigned char> merged((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(merged == one);
}
