// SRM builder, file format and queries on small known-answer robots (no collision geometry needed).
#include "test_models.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/cache.hpp>
#include <throwkit/srm/map.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include <sys/resource.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace throwkit;

namespace
{

std::string tempDir(const std::string& name)
{
    const fs::path p = fs::path(THROWKIT_BINARY_DIR) / "srm_test_tmp" / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

std::vector<unsigned char> readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

srm::BuildOptions armOptions(std::uint64_t samples, unsigned threads = 2)
{
    srm::BuildOptions o;
    o.group = "arm";
    o.ee = "hand";
    o.samples = samples;
    o.resolution = 0.02;
    o.perCell = 4;
    o.seed = 7;
    o.threads = threads;
    o.collisionFilter = false;
    return o;
}

std::vector<unsigned char> buildBytes(const robots::Model& m, const srm::BuildOptions& o)
{
    srm::SrmBuilder b(m, o);
    return b.buildBytes();
}

}  // namespace

TEST(SrmHash, Xxh64KnownVectors)
{
    // Reference values of XXH64 (seed 0) from the xxHash distribution.
    EXPECT_EQ(srm::xxh64("", 0), 0xEF46DB3751D8E999ULL);
    EXPECT_EQ(srm::xxh64("abc", 3), 0x44BC2CF5AD770999ULL);
    // The streaming form agrees with the one-shot form for every split.
    std::string text;
    for (int k = 0; k < 300; ++k)
        text += static_cast<char>('a' + (k * 7) % 26);
    const std::uint64_t whole = srm::xxh64(text.data(), text.size(), 42);
    for (std::size_t cut = 0; cut <= text.size(); cut += 13)
    {
        srm::Xxh64Stream s(42);
        s.update(text.data(), cut);
        s.update(text.data() + cut, text.size() - cut);
        EXPECT_EQ(s.digest(), whole) << cut;
    }
}

TEST(SrmHash, CounterRngIsCounterBased)
{
    srm::CounterRng a(5, 9), b(5, 9), c(5, 10);
    for (int k = 0; k < 10; ++k)
    {
        const std::uint64_t x = a.next();
        EXPECT_EQ(x, b.draw(static_cast<std::uint64_t>(k)));
        EXPECT_NE(x, c.next());
    }
    double mean = 0;
    srm::CounterRng r(1);
    for (int k = 0; k < 100000; ++k)
        mean += r.uniform();
    EXPECT_NEAR(mean / 100000, 0.5, 0.01);
}

// Known answer: every stored point of the planar arm lies in the annulus [|l1-l2|, l1+l2] about the shoulder,
// on its plane, and with enough samples every cell lying wholly inside the annulus is occupied.
TEST(SrmBuild, PlanarArmAnnulusAndOccupancy)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(200000);
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    ASSERT_GT(map.numPoses(), 0u);
    const double rIn = 0.2, rOut = 0.8, d = o.resolution;
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
    {
        const Eigen::Vector3d p = map.position(i);
        const double r = std::hypot(p.x(), p.y());
        ASSERT_GE(r, rIn - 1e-6) << i;
        ASSERT_LE(r, rOut + 1e-6) << i;
        ASSERT_NEAR(p.z(), 1.01, 1e-6);
    }
    int inside = 0, occupied = 0;
    for (int ix = -41; ix <= 41; ++ix)
        for (int iy = -41; iy <= 41; ++iy)
        {
            bool allIn = true;
            for (int cx = 0; cx < 2; ++cx)
                for (int cy = 0; cy < 2; ++cy)
                {
                    const double r = std::hypot((ix + cx) * d, (iy + cy) * d);
                    allIn &= r > rIn && r < rOut;
                }
            if (!allIn)
                continue;
            ++inside;
            std::uint32_t first, count;
            occupied += map.cellPoses(Eigen::Vector3i(ix, iy, 50), first, count) ? 1 : 0;
        }
    EXPECT_GT(inside, 4000);
    EXPECT_EQ(occupied, inside);
    // No cell outside the annulus' cells, and K is respected.
    const srm::Occupancy occ = map.occupancy();
    EXPECT_EQ(occ.cellsWithCount.size(), o.perCell + 1);
    EXPECT_EQ(occ.cellsWithCount[0], 0u);
    EXPECT_LE(occ.cells, static_cast<std::uint64_t>(inside) + 2000);
    EXPECT_NEAR(map.bounds().max().x(), rOut, 0.01);
}

// Stored joints reproduce the stored pose by FK (in double, from the stored float joints).
TEST(SrmBuild, StoredJointsReproduceStoredPoses)
{
    const robots::Model m = test::planarArm();
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, armOptions(20000)));
    robots::Data data(m);
    Eigen::VectorXd q = m.homeConfiguration();
    const int ee = m.linkIndex("hand");
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
    {
        const float* j = map.jointValues(i);
        q[0] = j[0];
        q[1] = j[1];
        robots::forwardKinematics(m, data, q);
        const robots::Transform& T = data.linkPose[static_cast<std::size_t>(ee)];
        ASSERT_LT((T.translation - map.position(i)).norm(), 1e-6) << i;
        const Eigen::Quaterniond qt(T.rotation);
        ASSERT_LT(qt.angularDistance(map.orientation(i)), 1e-5) << i;
        // Closed form of the planar arm.
        const double a = j[0], b = j[1];
        ASSERT_NEAR(map.position(i).x(), 0.5 * std::cos(a) + 0.3 * std::cos(a + b), 1e-6);
        ASSERT_NEAR(map.position(i).y(), 0.5 * std::sin(a) + 0.3 * std::sin(a + b), 1e-6);
    }
}

// Sample i's joints depend only on (seed, i): the keep rule takes the lowest sample indices per cell.
TEST(SrmBuild, KeepRuleIsLowestSampleIndexPerCell)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(5000);
    o.perCell = 2;
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    // Recompute independently: every sample's cell, then the 2 lowest indices per cell.
    std::map<std::tuple<int, int, int>, std::vector<std::uint64_t>> cells;
    robots::Data data(m);
    robots::Chain chain(m, m.linkIndex("hand"));
    Eigen::VectorXd q = m.homeConfiguration();
    for (std::uint64_t i = 0; i < o.samples; ++i)
    {
        const std::uint64_t base = srm::streamSeed(o.seed, i);
        for (int k = 0; k < 2; ++k)
        {
            const double u = srm::unitDouble(srm::mix64(base + static_cast<std::uint64_t>(k + 1) * srm::kGolden));
            const double lo = m.lowerLimits[k], hi = m.upperLimits[k];
            q[k] = static_cast<double>(static_cast<float>(lo + (hi - lo) * u));
        }
        const Eigen::Vector3d p = robots::forwardKinematics(m, data, chain, q).translation;
        const double inv = 1.0 / o.resolution;  // the builder's cell rule: floor(p * (1/d))
        auto& v = cells[{static_cast<int>(std::floor(p.x() * inv)), static_cast<int>(std::floor(p.y() * inv)),
                         static_cast<int>(std::floor(p.z() * inv))}];
        if (v.size() < 2)
            v.push_back(i);
    }
    ASSERT_EQ(map.numCells(), cells.size());
    std::set<std::uint64_t> expected, got;
    for (const auto& [c, v] : cells)
        expected.insert(v.begin(), v.end());
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
        got.insert(map.sampleIndex(i));
    EXPECT_EQ(got, expected);
}

TEST(SrmBuild, ByteIdenticalForAnyThreadCount)
{
    const robots::Model m = test::planarArm();
    const auto one = buildBytes(m, armOptions(60000, 1));
    for (unsigned t : {2u, 3u, 7u})
        EXPECT_TRUE(buildBytes(m, armOptions(60000, t)) == one) << t << " threads";
    // checkEverySample gives the same map too (it only changes the statistics).
    srm::BuildOptions o = armOptions(60000, 2);
    o.checkEverySample = true;
    EXPECT_TRUE(buildBytes(m, o) == one);
    // A different seed gives a different map.
    o.seed = 8;
    EXPECT_FALSE(buildBytes(m, o) == one);
}

TEST(SrmBuild, ShardsMergeToTheSingleBuildByteForByte)
{
    const robots::Model m = test::planarArm();
    const std::string dir = tempDir("shards");
    srm::BuildOptions o = armOptions(30001, 2);
    const std::string single = dir + "/single.srm";
    srm::SrmBuilder(m, o).build(single);
    for (std::uint32_t N : {1u, 3u, 5u})
    {
        std::vector<std::string> parts;
        for (std::uint32_t i = 0; i < N; ++i)
        {
            srm::BuildOptions s = o;
            s.shardIndex = i;
            s.shardCount = N;
            s.threads = 1 + i % 2;
            parts.push_back(dir + "/part" + std::to_string(N) + "_" + std::to_string(i) + ".srm");
            srm::SrmBuilder(m, s).build(parts.back());
            const auto shard = srm::SparseReachableMap::load(parts.back());
            EXPECT_EQ(shard.info().shardIndex, i);
            EXPECT_EQ(shard.info().complete(), N == 1);
        }
        std::reverse(parts.begin(), parts.end());  // order does not matter
        const std::string merged = dir + "/merged" + std::to_string(N) + ".srm";
        const srm::MapInfo info = srm::mergeShards(parts, merged);
        EXPECT_TRUE(info.complete());
        EXPECT_TRUE(readFile(merged) == readFile(single)) << N << " shards";
    }
    // A missing shard, an overlap, and a shard of another build are refused.
    srm::BuildOptions s0 = o, s1 = o, other = o;
    s0.shardCount = s1.shardCount = other.shardCount = 2;
    s1.shardIndex = other.shardIndex = 1;
    other.seed = 99;
    srm::SrmBuilder(m, s0).build(dir + "/s0.srm");
    srm::SrmBuilder(m, s1).build(dir + "/s1.srm");
    srm::SrmBuilder(m, other).build(dir + "/other.srm");
    EXPECT_THROW(srm::mergeShards({dir + "/s0.srm"}, dir + "/x.srm"), InputError);
    EXPECT_THROW(srm::mergeShards({dir + "/s0.srm", dir + "/s1.srm", dir + "/s1.srm"}, dir + "/x.srm"), InputError);
    EXPECT_THROW(srm::mergeShards({dir + "/s0.srm", dir + "/other.srm"}, dir + "/x.srm"), InputError);
    EXPECT_FALSE(fs::exists(dir + "/x.srm"));
    srm::mergeShards({dir + "/s1.srm", dir + "/s0.srm"}, dir + "/x.srm");
    EXPECT_TRUE(readFile(dir + "/x.srm") == readFile(single));
}

// Corrupted files are refused with InputError: every single byte flipped, truncation at every length.
TEST(SrmFile, EveryByteFlipAndEveryTruncationIsRefused)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(600);
    o.perCell = 2;
    o.resolution = 0.1;
    const std::vector<unsigned char> good = buildBytes(m, o);
    ASSERT_NO_THROW(srm::SparseReachableMap::fromBytes(good));
    ASSERT_GT(good.size(), 2000u);
    for (std::size_t k = 0; k < good.size(); ++k)
        for (unsigned char mask : {0x01, 0x80, 0xff})
        {
            std::vector<unsigned char> bad = good;
            bad[k] ^= mask;
            EXPECT_THROW(srm::SparseReachableMap::fromBytes(std::move(bad)), InputError)
                << "byte " << k << " ^ " << int(mask);
        }
    for (std::size_t len = 0; len < good.size(); ++len)
    {
        std::vector<unsigned char> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(len));
        EXPECT_THROW(srm::SparseReachableMap::fromBytes(std::move(cut)), InputError) << "length " << len;
    }
    std::vector<unsigned char> longer = good;
    longer.push_back(0);
    EXPECT_THROW(srm::SparseReachableMap::fromBytes(longer), InputError);
}

TEST(SrmFile, MessagesSayWhy)
{
    const robots::Model m = test::planarArm();
    const std::vector<unsigned char> good = buildBytes(m, armOptions(2000));
    auto messageOf = [](std::vector<unsigned char> bytes, const srm::LoadExpectations& e = {}) {
        try
        {
            srm::SparseReachableMap::fromBytes(std::move(bytes), "f.srm", e);
        }
        catch (const InputError& err)
        {
            return std::string(err.what());
        }
        return std::string("accepted");
    };
    auto bad = good;
    bad[0] = 'X';
    EXPECT_NE(messageOf(bad).find("bad magic"), std::string::npos);
    bad = good;
    bad[8] = 2;  // version 2
    EXPECT_NE(messageOf(bad).find("unknown format version 2"), std::string::npos);
    bad = good;
    bad[good.size() / 2] ^= 0x10;
    EXPECT_NE(messageOf(bad).find("checksum"), std::string::npos);
    bad.assign(good.begin(), good.begin() + 100);
    EXPECT_NE(messageOf(bad).find("truncated"), std::string::npos);
    EXPECT_NE(messageOf({}).find("empty"), std::string::npos);
    srm::LoadExpectations e;
    e.robotHash = "0123456789abcdef";
    EXPECT_NE(messageOf(good, e).find("different robot"), std::string::npos);
    e = srm::LoadExpectations::forModel(m, "elbow_only");
    EXPECT_NE(messageOf(good, e).find("group 'arm'"), std::string::npos);
    e = srm::LoadExpectations::forModel(m, "arm", "fore");
    EXPECT_NE(messageOf(good, e).find("end-effector"), std::string::npos);
    EXPECT_EQ(messageOf(good, srm::LoadExpectations::forModel(m, "arm", "hand")), "accepted");
    EXPECT_THROW(srm::SparseReachableMap::load("/nonexistent/file.srm"), InputError);
}

TEST(SrmFile, HeaderCarriesTheBuild)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(4000);
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    const srm::MapInfo& I = map.info();
    EXPECT_EQ(I.version, srm::kFormatVersion);
    EXPECT_EQ(I.robotHash, m.contentHash);
    EXPECT_EQ(I.robotName, "planar2");
    EXPECT_EQ(I.group, "arm");
    EXPECT_EQ(I.ee, "hand");
    EXPECT_EQ(I.frame, "base");
    ASSERT_EQ(I.joints.size(), 2u);
    EXPECT_EQ(I.joints[1].name, "elbow");
    EXPECT_NEAR(I.joints[1].upper, 3.14159265358979, 1e-12);
    EXPECT_EQ(I.resolution, 0.02);
    EXPECT_EQ(I.perCell, 4u);
    EXPECT_EQ(I.samples, 4000u);
    EXPECT_EQ(I.seed, 7u);
    EXPECT_TRUE(I.complete());
    EXPECT_EQ(I.kept, map.numPoses());
    EXPECT_NE(I.json.find("\"tool_version\""), std::string::npos);
    EXPECT_NE(I.json.find("\"keep_rule\":\"lowest-sample-index\""), std::string::npos);
}

// nearest() and withinRadius() agree with brute force everywhere (inside, on the edge, far away).
TEST(SrmQuery, NearestAndRadiusMatchBruteForce)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(20000);
    o.resolution = 0.03;
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    srm::CounterRng rng(3);
    std::vector<srm::Neighbor> near;
    for (int t = 0; t < 600; ++t)
    {
        const double scale = t < 400 ? 1.0 : (t < 550 ? 3.0 : 100.0);
        const Eigen::Vector3d x((2 * rng.uniform() - 1) * scale, (2 * rng.uniform() - 1) * scale,
                                1.01 + (2 * rng.uniform() - 1) * 0.1 * scale);
        double best = INFINITY;
        for (std::uint32_t i = 0; i < map.numPoses(); ++i)
            best = std::min(best, (map.position(i) - x).norm());
        srm::Neighbor n;
        ASSERT_TRUE(map.nearest(x, n));
        ASSERT_NEAR(n.distance, best, 1e-12) << x.transpose();
        ASSERT_NEAR((map.position(n.pose) - x).norm(), best, 1e-12);
        EXPECT_EQ(map.withinDistance(x, o.resolution), best < o.resolution);
        srm::Neighbor capped;
        EXPECT_EQ(map.nearest(x, capped, 0.05), best <= 0.05);
        const double radius = 0.04;
        map.withinRadius(x, radius, near);
        std::size_t count = 0;
        for (std::uint32_t i = 0; i < map.numPoses(); ++i)
            count += (map.position(i) - x).norm() <= radius ? 1 : 0;
        ASSERT_EQ(near.size(), count);
        for (std::size_t k = 1; k < near.size(); ++k)
            ASSERT_LE(near[k - 1].distance, near[k].distance);
    }
    // Radius larger than the map: every pose.
    map.withinRadius(Eigen::Vector3d(0, 0, 1.01), 10.0, near);
    EXPECT_EQ(near.size(), map.numPoses());
}

TEST(SrmQuery, RandomPoseIsSeededAndUniform)
{
    const robots::Model m = test::planarArm();
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, armOptions(20000)));
    srm::CounterRng a(11), b(11);
    std::vector<int> hits(map.numPoses(), 0);
    for (int k = 0; k < 200000; ++k)
    {
        const std::uint32_t i = map.randomPose(a);
        ASSERT_EQ(i, map.randomPose(b));
        ASSERT_LT(i, map.numPoses());
        ++hits[i];
    }
    // Uniform over stored poses: the outer half of the index range gets about half the draws.
    int upper = 0;
    for (std::uint32_t i = map.numPoses() / 2; i < map.numPoses(); ++i)
        upper += hits[i];
    EXPECT_NEAR(upper / 200000.0, 0.5, 0.01);
    std::uint32_t pick;
    srm::CounterRng r(2);
    ASSERT_TRUE(map.randomPoseNear(Eigen::Vector3d(0.5, 0, 1.01), 0.05, r, pick));
    EXPECT_LE((map.position(pick) - Eigen::Vector3d(0.5, 0, 1.01)).norm(), 0.05);
    EXPECT_FALSE(map.randomPoseNear(Eigen::Vector3d(5, 5, 5), 0.05, r, pick));
}

TEST(SrmBuild, BadOptionsAreInputErrors)
{
    const robots::Model m = test::planarArm();
    auto expectBad = [&](srm::BuildOptions o, const std::string& needle) {
        try
        {
            srm::SrmBuilder b(m, o);
            ADD_FAILURE() << "accepted; expected: " << needle;
        }
        catch (const InputError& e)
        {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    srm::BuildOptions o = armOptions(100);
    o.group = "legs";
    expectBad(o, "group 'legs'");
    o = armOptions(100);
    o.ee = "nose";
    expectBad(o, "ee link 'nose'");
    o.ee = "base";
    expectBad(o, "moves ee link 'base'");
    o = armOptions(100);
    o.resolution = 0;
    expectBad(o, "resolution");
    o.resolution = -1;
    expectBad(o, "resolution");
    o.resolution = NAN;
    expectBad(o, "resolution");
    o = armOptions(0);
    expectBad(o, "samples");
    o = armOptions(100);
    o.perCell = 0;
    expectBad(o, "per-cell");
    o = armOptions(100);
    o.shardIndex = 3;
    o.shardCount = 3;
    expectBad(o, "shard 3/3");
    o.shardCount = 0;
    o.shardIndex = 0;
    expectBad(o, "shard");
    o = armOptions(100);
    o.fixedJoints = Eigen::VectorXd::Zero(5);
    expectBad(o, "fixed joints");
}

TEST(SrmFile, UnwritableOutputAndFailedWritesLeaveNothing)
{
    const robots::Model m = test::planarArm();
    const std::string dir = tempDir("writefail");
    srm::SrmBuilder b(m, armOptions(20000));
    EXPECT_THROW(b.build(dir + "/no/such/folder/map.srm"), InputError);
    EXPECT_THROW(b.build(dir), InputError);  // a folder
    // A write that fails midway (file-size limit, as a full disk would): no file, no temporary left.
    struct rlimit old;
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim = old;
    lim.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
    bool threw = false;
    try
    {
        b.build(dir + "/map.srm");
    }
    catch (const InputError& e)
    {
        threw = true;
        EXPECT_NE(std::string(e.what()).find("map.srm"), std::string::npos);
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_TRUE(threw);
    EXPECT_TRUE(fs::is_empty(dir)) << "a partial or temporary file was left in " << dir;
    // And the same build succeeds once the limit is gone.
    b.build(dir + "/map.srm");
    EXPECT_NO_THROW(srm::SparseReachableMap::load(dir + "/map.srm"));
}

TEST(SrmCache, FindOrBuildHitsTheSecondTime)
{
    const robots::Model m = test::planarArm();
    const std::string dir = tempDir("cache");
    srm::BuildOptions o = armOptions(5000);
    srm::CacheReport r1, r2;
    const auto a = srm::findOrBuild(m, o, dir + "/c", &r1);
    EXPECT_FALSE(r1.cacheHit);
    EXPECT_TRUE(fs::exists(r1.path));
    EXPECT_EQ(fs::path(r1.path).parent_path(), fs::path(dir + "/c"));
    o.threads = 1;  // threads do not change the map: still a hit
    const auto b = srm::findOrBuild(m, o, dir + "/c", &r2);
    EXPECT_TRUE(r2.cacheHit);
    EXPECT_EQ(r1.path, r2.path);
    EXPECT_EQ(a.numPoses(), b.numPoses());
    // A damaged cache file is rebuilt.
    {
        std::fstream f(r1.path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(200);
        f.put('\x55');
    }
    srm::CacheReport r3;
    srm::findOrBuild(m, o, dir + "/c", &r3);
    EXPECT_FALSE(r3.cacheHit);
    EXPECT_TRUE(r3.rebuiltDamaged);
    EXPECT_NO_THROW(srm::SparseReachableMap::load(r1.path));
}

TEST(SrmCache, KeyCoversEveryInputThatChangesTheMap)
{
    const robots::Model m = test::planarArm();
    const srm::BuildOptions base = armOptions(5000);
    const std::string k0 = srm::SrmBuilder(m, base).cacheKey();
    std::vector<srm::BuildOptions> variants(10, base);
    variants[0].samples = 5001;
    variants[1].resolution = 0.021;
    variants[2].perCell = 5;
    variants[3].seed = 8;
    variants[4].group = "elbow_only";
    variants[5].ee = "fore";
    variants[6].fixedJoints = m.homeConfiguration();
    variants[6].group = "elbow_only";
    variants[6].fixedJoints[0] = 0.25;  // the shoulder, outside group elbow_only
    variants[7].collisionFilter = true;
    variants[7].collision.ground = false;
    variants[8].shardCount = 2;
    variants[9].checkEverySample = true;  // does not change the map
    std::set<std::string> keys{k0};
    for (std::size_t k = 0; k < variants.size(); ++k)
    {
        const std::string key = srm::SrmBuilder(m, variants[k]).cacheKey();
        if (k == 9)
            EXPECT_EQ(key, k0);
        else
            EXPECT_TRUE(keys.insert(key).second) << "variant " << k << " shares a cache key";
    }
    // variant 6 vs the same group at home: the fixed shoulder value is part of the key
    srm::BuildOptions home = base;
    home.group = "elbow_only";
    EXPECT_NE(srm::SrmBuilder(m, home).cacheKey(), srm::SrmBuilder(m, variants[6]).cacheKey());
    // Another robot model (different content hash) gets another key.
    const robots::Model other = robots::loadModelFromStrings(
        std::string(test::planarArmUrdf()).replace(std::string(test::planarArmUrdf()).find("0.3 0 0"), 7, "0.31 0 0"),
        test::planarArmSrdf());
    EXPECT_NE(srm::SrmBuilder(other, base).cacheKey(), k0);
}

TEST(SrmCache, FolderFollowsXdg)
{
    const char* oldXdg = std::getenv("XDG_CACHE_HOME");
    const std::string saved = oldXdg ? oldXdg : "";
    ::setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(srm::cacheDirectory(), "/tmp/xdg-test/throwkit/srm");
    EXPECT_EQ(srm::cacheDirectory("/elsewhere"), "/elsewhere");
    ::unsetenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if (home != nullptr)
    {
        EXPECT_EQ(srm::cacheDirectory(), std::string(home) + "/.cache/throwkit/srm");
    }
    if (oldXdg != nullptr)
        ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}

// Groups that fix some joints: the fixed ones stay at the given values (here the SRDF home, elbow 0.5).
TEST(SrmBuild, FixedJointsStayFixed)
{
    const robots::Model m = test::planarArm();
    srm::BuildOptions o = armOptions(20000);
    o.group = "shoulder_only";
    const auto map = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    ASSERT_EQ(map.numJoints(), 1);
    const double r = std::abs(0.5 + 0.3 * std::exp(std::complex<double>(0, 0.5)));
    for (std::uint32_t i = 0; i < map.numPoses(); ++i)
        ASSERT_NEAR(std::hypot(map.position(i).x(), map.position(i).y()), r, 1e-6);
    o.fixedJoints = m.homeConfiguration();
    o.fixedJoints[1] = 0.0;
    const auto straight = srm::SparseReachableMap::fromBytes(buildBytes(m, o));
    for (std::uint32_t i = 0; i < straight.numPoses(); ++i)
        ASSERT_NEAR(std::hypot(straight.position(i).x(), straight.position(i).y()), 0.8, 1e-6);
}

TEST(SrmFile, LoadModesAgree)
{
    const robots::Model m = test::planarArm();
    const std::string dir = tempDir("modes");
    srm::SrmBuilder(m, armOptions(20000)).build(dir + "/m.srm");
    const auto a = srm::SparseReachableMap::load(dir + "/m.srm", {}, srm::LoadMode::Map);
    const auto b = srm::SparseReachableMap::load(dir + "/m.srm", {}, srm::LoadMode::Read);
    ASSERT_EQ(a.numPoses(), b.numPoses());
    EXPECT_EQ(a.info().json, b.info().json);
    EXPECT_EQ(a.fileSize(), b.fileSize());
    srm::Neighbor na, nb;
    ASSERT_TRUE(a.nearest(Eigen::Vector3d(0.3, 0.3, 1.0), na));
    ASSERT_TRUE(b.nearest(Eigen::Vector3d(0.3, 0.3, 1.0), nb));
    EXPECT_EQ(na.pose, nb.pose);
    // A damaged file is refused in both modes.
    {
        std::fstream f(dir + "/m.srm", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(5000);
        f.put('\x7f');
    }
    EXPECT_THROW(srm::SparseReachableMap::load(dir + "/m.srm", {}, srm::LoadMode::Map), InputError);
    EXPECT_THROW(srm::SparseReachableMap::load(dir + "/m.srm", {}, srm::LoadMode::Read), InputError);
}
