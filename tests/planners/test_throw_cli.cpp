// `throwkit throw plan`: files written, exit codes and messages of the external contract.
#include "../common/cli_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using throwkit::test::runCli;

namespace
{
const std::string kCache = std::string(THROWKIT_BINARY_DIR) + "/test-srm-cache";
}

TEST(ThrowCli, WritesPlanTrajectoriesAndFigures)
{
    const std::string out = std::string(THROWKIT_BINARY_DIR) + "/test-throw-out";
    std::filesystem::remove_all(out);
    const auto r = runCli("throw plan --speed 3.0 --elevation-deg 45 --seed 1 --cache-dir " + kCache + " -o " + out +
                          " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    for (const char* k : {"robot", "request", "release", "ball", "trajectory", "checks", "timing_ms", "seed"})
        EXPECT_TRUE(plan.contains(k)) << k;
    EXPECT_TRUE(plan["checks"]["self_collision_free"].get<bool>());
    EXPECT_LE(plan["checks"]["max_velocity_ratio"].get<double>(), 1.0);
    EXPECT_NEAR(plan["release"]["speed"].get<double>(), 3.0, 0.06);
    // trajectory.csv: the documented header and one row per sample.
    std::ifstream csv(out + "/trajectory.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("t,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,", 0), 0u) << header;
    size_t rows = 0;
    for (std::string line; std::getline(csv, line);)
        ++rows;
    EXPECT_EQ(rows, plan["trajectory"]["samples"].get<size_t>());
    // trajectory.traj: 40 columns, no header, same row count.
    std::ifstream traj(out + "/trajectory.traj");
    std::string first;
    std::getline(traj, first);
    std::istringstream ss(first);
    int cols = 0;
    for (double v; ss >> v;)
        ++cols;
    EXPECT_EQ(cols, 40);
    const auto plan2 = nlohmann::json::parse(std::ifstream(out + "/plan.json"));
    EXPECT_EQ(plan2["release"]["speed"], plan["release"]["speed"]);
    EXPECT_TRUE(std::filesystem::exists(out + "/ball_speed.png"));
    EXPECT_TRUE(std::filesystem::exists(out + "/joint_velocities.png"));
}

TEST(ThrowCli, BadInputExitsTwoInfeasibleExitsOne)
{
    struct Case
    {
        std::string args, needle;
        int code;
    };
    const std::vector<Case> cases = {
        {"throw plan", "--speed", 2},
        {"throw plan --speed nan", "--speed", 2},
        {"throw plan --speed -1", "--speed", 2},
        {"throw plan --speed abc", "--speed", 2},
        {"throw plan --speed 3 --target 1,2,3", "exclude", 2},
        {"throw plan --target 1,2", "--target", 2},
        {"throw plan --speed 3 --hold -0.1", "--hold", 2},
        {"throw plan --speed 3 --group nogroup", "unknown planning group", 2},
        {"throw plan --speed 3 --srm /nonexistent.srm", "/nonexistent.srm", 2},
        {"throw plan --speed 3 --ik newton", "--ik", 2},
        {"throw plan --speed 3 --step --com-hold 2", "--com-hold", 2},
        {"throw plan --target -5,0,0.8 --whole-body --cache-dir " + kCache, "behind", 1},
        {"throw plan --speed 3 --group whole_body_stance --step", "--step", 2},
        {"throw plan --speed 3 --group whole_body_stance --lean-accel -1", "--lean-accel", 2},
        {"throw max-speed --elevation-deg 45 --mode bogus", "--mode", 2},
        {"throw max-speed --elevation-deg 95", "--elevation-deg", 2},
        {"throw max-speed", "--elevation-deg", 2},
        {"throw plan --target -5,0,0.8 --cache-dir " + kCache, "behind", 1},
        {"throw plan --speed 12 --max-draws 200 --cache-dir " + kCache, "no throw found", 1},
        // A speed beyond reach points at the search for the reachable one, at the requested elevation.
        {"throw plan --speed 12 --elevation-deg 30 --max-draws 200 --cache-dir " + kCache,
         "`throwkit throw max-speed --elevation-deg 30` finds the highest speed", 1},
    };
    for (const auto& c : cases)
    {
        const auto r = runCli(c.args);
        EXPECT_EQ(r.exitCode, c.code) << c.args << "\n" << r.err;
        EXPECT_FALSE(r.crashed) << c.args;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\nstderr: " << r.err;
    }
}

TEST(ThrowCli, WholeBodyPlanCarriesTheBasePose)
{
    const std::string out = std::string(THROWKIT_BINARY_DIR) + "/test-throw-wb-out";
    std::filesystem::remove_all(out);
    const auto r = runCli("throw plan --speed 3.0 --elevation-deg 45 --whole-body --seed 1 --cache-dir " + kCache +
                          " -o " + out + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    ASSERT_TRUE(plan.contains("whole_body"));
    EXPECT_TRUE(plan["checks"]["all_passed"].get<bool>());
    EXPECT_NEAR(plan["release"]["speed"].get<double>(), 3.0, 0.03);
    const auto joints = plan["checks"]["torque_checked_joints"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(joints.begin(), joints.end(), "LKN"), joints.end());
    // trajectory.csv: the base height changes (the legs crouch and drive the pelvis up through the release).
    std::ifstream csv(out + "/trajectory.csv");
    std::string line;
    std::getline(csv, line);
    double zMin = 1e9, zMax = -1e9;
    while (std::getline(csv, line))
    {
        std::istringstream ss(line);
        std::string cell;
        for (int c = 0; c < 4 && std::getline(ss, cell, ','); ++c)
            if (c == 3)
            {
                zMin = std::min(zMin, std::stod(cell));
                zMax = std::max(zMax, std::stod(cell));
            }
    }
    EXPECT_NEAR(zMax - zMin, 0.08, 0.01);
}

TEST(ThrowCli, StanceGroupBuildsItsMapAndPlansFromIt)
{
    // `srm build --group whole_body_stance` through the cache, then `throw plan --group whole_body_stance` from it
    // (the same 200k-sample map test_stance_map uses; whichever runs first builds it).
    const auto b = runCli("srm build --group whole_body_stance --ee ball --samples 200000 --cache-dir " + kCache +
                          " --json");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const auto built = nlohmann::json::parse(b.out);
    EXPECT_NE(built["file"].get<std::string>().find("whole_body_stance"), std::string::npos);
    const auto r = runCli("throw plan --group whole_body_stance --speed 2.8 --elevation-deg 45 --samples 200000 "
                          "--cache-dir " + kCache + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    EXPECT_TRUE(plan["request"]["srm_cache_hit"].get<bool>());
    EXPECT_EQ(plan["request"]["group"], "whole_body_stance");
    EXPECT_TRUE(plan["whole_body"]["stance_map"].get<bool>());
    EXPECT_TRUE(plan["checks"]["all_passed"].get<bool>());
    EXPECT_NEAR(plan["release"]["speed"].get<double>(), 2.8, 0.056);
}

TEST(ThrowCli, MaxSpeedReportsEachModeWithItsBindingLimit)
{
    const auto r = runCli("throw max-speed --elevation-deg 45 --mode waist_arm --resolution 0.5 --max-draws 300 "
                          "--cache-dir " + kCache + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["modes"].contains("waist_arm"));
    const auto& m = j["modes"]["waist_arm"];
    EXPECT_GT(m["speed"].get<double>(), 1.0);
    EXPECT_GT(m["failed_speed"].get<double>(), m["speed"].get<double>());
    EXPECT_FALSE(m["binding_limit"].get<std::string>().empty());
}
