// `throwkit throw keyframe`: the shipped overhand throw (every check true), the files it writes, the flight
// from the exported release state, the wrist boost, and bad key-frame files (exit 2 naming file and field).
#include "../common/cli_runner.hpp"

#include <throwkit/planners/ballistics.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdlib>

using throwkit::test::runCli;

namespace
{
const std::string kOverhand = std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/overhand_keyframes.json";

Eigen::Vector3d vec3(const nlohmann::json& j)
{
    return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

std::string writeTemp(const std::string& name, const std::string& text)
{
    const std::string path = std::string(THROWKIT_BINARY_DIR) + "/kf_test_" + name + ".json";
    std::ofstream(path) << text;
    return path;
}
}  // namespace

TEST(KeyframeCli, ShippedOverhandThrowPassesEveryCheckAndWritesEveryFile)
{
    const std::string out = std::string(THROWKIT_BINARY_DIR) + "/test-keyframe-out";
    std::filesystem::remove_all(out);
    const auto r = runCli("throw keyframe " + kOverhand + " -o " + out + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    const auto& c = plan["checks"];
    EXPECT_TRUE(c["self_collision_free"].get<bool>());
    EXPECT_TRUE(c["within_position_limits"].get<bool>());
    EXPECT_LE(c["max_velocity_ratio"].get<double>(), 1.0);
    EXPECT_LE(c["max_torque_ratio"].get<double>(), 1.0);
    EXPECT_GE(c["zmp_min_margin"].get<double>(), 0.0);
    EXPECT_GE(c["com_min_margin"].get<double>(), 0.0);
    EXPECT_TRUE(c["all_passed"].get<bool>());
    // Overhand: the ball is above the shoulder at release; a throw worth shipping (the paper's did 4.8 m/s).
    EXPECT_GT(plan["release"]["position"][2].get<double>(), 1.0);
    EXPECT_GT(plan["release"]["speed"].get<double>(), 4.0);
    for (const char* f : {"plan.json", "trajectory.csv", "trajectory.traj", "samples.csv", "skeleton.csv", "flight.csv",
                          "ball_speed.png", "joint_velocities.png", "joint_torques.png", "balance.png", "filmstrip.png",
                          "flight.png"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    // The same plan on disk; the samples file has one row per sample.
    const auto disk = nlohmann::json::parse(std::ifstream(out + "/plan.json"));
    EXPECT_EQ(disk["release"]["speed"], plan["release"]["speed"]);
    // samples.csv (what the figures draw) holds the checks' own numbers: its peak velocity and torque ratios
    // are plan.json's.
    std::ifstream samples(out + "/samples.csv");
    std::string header;
    std::getline(samples, header);
    std::vector<std::string> cols;
    for (std::stringstream hs(header); std::getline(hs, cols.emplace_back(), ',');)
        ;
    cols.pop_back();
    const auto names = plan["trajectory"]["joints"];
    const auto vlim = plan["trajectory"]["velocity_limits"], elim = plan["exports"]["effort_limits"];
    const auto checked = plan["checks"]["torque_checked_joints"].get<std::vector<std::string>>();
    double vr = 0, tr = 0;
    size_t rows = 0;
    for (std::string line; std::getline(samples, line); ++rows)
    {
        std::vector<std::string> f;
        for (std::stringstream ls(line); std::getline(ls, f.emplace_back(), ',');)
            ;
        for (size_t k = 0; k < names.size(); ++k)
        {
            const std::string n = names[k].get<std::string>();
            const size_t iv = std::find(cols.begin(), cols.end(), "v_" + n) - cols.begin();
            const size_t it = std::find(cols.begin(), cols.end(), "tau_" + n) - cols.begin();
            ASSERT_LT(iv, cols.size());
            ASSERT_LT(it, cols.size());
            if (vlim[k].get<double>() > 0)
                vr = std::max(vr, std::fabs(std::stod(f[iv])) / vlim[k].get<double>());
            if (elim[k].get<double>() > 0 && std::count(checked.begin(), checked.end(), n))
                tr = std::max(tr, std::fabs(std::stod(f[it])) / elim[k].get<double>());
        }
    }
    EXPECT_EQ(rows, plan["trajectory"]["samples"].get<size_t>());
    EXPECT_NEAR(vr, c["max_velocity_ratio"].get<double>(), 1e-6);
    EXPECT_NEAR(tr, c["max_torque_ratio"].get<double>(), 1e-6);
    std::filesystem::remove_all(out);
}

TEST(KeyframeCli, BallFlownFromTheExportedReleaseStateLandsWherePlanJsonSays)
{
    // 0: joints only; 3.0: the paper's spring-loaded wrist; 6.0: enough to carry the ball past the plate.
    for (const std::string boost : {"0", "3.0", "6.0"})
    {
        const auto r = runCli("throw keyframe " + kOverhand + " --wrist-boost " + boost + " --json");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto plan = nlohmann::json::parse(r.out);
        const auto& rel = plan["release"];
        const Eigen::Vector3d p = vec3(rel["position"]), v = vec3(rel["velocity_with_wrist_boost"]);
        // Joints-only and boosted release reported apart: the boost adds exactly its speed along the release.
        EXPECT_NEAR(v.norm(), rel["speed"].get<double>() + std::stod(boost), 1e-9);
        EXPECT_DOUBLE_EQ(rel["joints_only_speed"].get<double>(), rel["speed"].get<double>());
        EXPECT_NEAR(rel["speed_with_wrist_boost"].get<double>(), v.norm(), 1e-12);
        const throwkit::planners::Flight f = throwkit::planners::fly(p, v, 0.0, throwkit::planners::BallModel{});
        ASSERT_TRUE(f.reached);
        EXPECT_LT((f.landing - vec3(plan["ball"]["landing"])).norm(), 1e-6);
        const double travelled = (f.landing - p).head<2>().norm();
        if (plan["ball"]["crosses_plate"].get<bool>())
        {
            EXPECT_GE(travelled, plan["ball"]["plate_distance"].get<double>());
        }
        else
            EXPECT_LT(travelled, plan["ball"]["plate_distance"].get<double>() + 0.3);
        if (boost == "6.0")
        {
            EXPECT_TRUE(plan["ball"]["crosses_plate"].get<bool>()) << travelled;
        }
        if (boost == "0")
        {
            EXPECT_FALSE(plan["ball"]["crosses_plate"].get<bool>()) << travelled;
        }
    }
}

TEST(FirstPitch, BallFlownFromTheExportedReleaseStateReachesThePlate)
{
    // The first pitch (run.sh): home plate 9.22 m ahead at 0.8 m, 45 deg. When this build's planner reaches
    // it, the exported release state must carry the ball to the plate; when it cannot, it must say so (exit 1)
    // with the speed the target needs.
    const std::string cache = std::string(THROWKIT_BINARY_DIR) + "/test-srm-cache";
    const auto r = runCli("throw plan --target 9.22,0,0.8 --elevation-deg 45 --seed 1 --cache-dir " + cache + " --json");
    if (r.exitCode == 1)
    {
        EXPECT_NE(r.err.find("the target needs about"), std::string::npos) << r.err;
        GTEST_SKIP() << "the first pitch is out of this planner's reach: " << r.err;
    }
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    const Eigen::Vector3d p = vec3(plan["release"]["position"]), v = vec3(plan["release"]["velocity_with_wrist_boost"]);
    const throwkit::planners::Flight f = throwkit::planners::fly(p, v, 0.8, throwkit::planners::BallModel{});
    ASSERT_TRUE(f.reached);
    EXPECT_NEAR(f.landing.x(), 9.22, 0.25);
    EXPECT_TRUE(plan["ball"]["crosses_plate"].get<bool>());
}

TEST(KeyframeCli, BadFilesExitTwoNamingFileAndField)
{
    const std::string ok = R"("release": "r", "frames": [{"name": "a", "time": 0}, {"name": "r", "time": 0.5,
        "joints": {"RSP": -0.5}}, {"name": "b", "time": 1.0}])";
    struct Case
    {
        std::string name, text, needle;
    };
    const std::vector<Case> cases = {
        {"notjson", "{", "not valid JSON"},
        {"unknownfield", "{" + ok + R"(, "speed": 3})", "unknown field 'speed'"},
        {"unknownjoint", R"({"release": "r", "frames": [{"time": 0}, {"name": "r", "time": 0.5, "joints": {"RXX": 0}},
            {"time": 1}]})", "frames[1] ('r').joints.RXX: not a joint"},
        {"times", R"({"release": "r", "frames": [{"time": 0}, {"name": "r", "time": 0.5}, {"time": 0.5}]})",
         "frames[2].time"},
        {"infinite", R"({"release": "r", "frames": [{"time": 0}, {"name": "r", "time": 0.5, "joints": {"RSP": 1e999}},
            {"time": 1}]})", "number overflow parsing '1e999'"},
        {"string", R"({"release": "r", "frames": [{"time": "0"}, {"name": "r", "time": 0.5}, {"time": 1}]})",
         "frames[0].time: expected a number"},
        {"limits", R"({"release": "r", "frames": [{"time": 0}, {"name": "r", "time": 0.5, "joints": {"REB": 2.0}},
            {"time": 1}]})", "joints.REB: 2 rad is outside the joint's limits"},
        {"norelease", R"({"frames": [{"time": 0}, {"name": "r", "time": 0.5}, {"time": 1}]})", "release: missing"},
        {"badrelease", "{" + ok.substr(0, 12) + "x" + ok.substr(13) + "}", "no key frame is named 'x'"},
        {"twoframes", R"({"release": {"time": 0.2}, "frames": [{"time": 0}, {"time": 0.5}]})", "at least 3 key frames"},
    };
    for (const auto& c : cases)
    {
        const std::string path = writeTemp(c.name, c.text);
        const auto r = runCli("throw keyframe " + path);
        EXPECT_EQ(r.exitCode, 2) << c.name << "\n" << r.err;
        EXPECT_FALSE(r.crashed) << c.name;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(path), std::string::npos) << c.name << ": " << r.err;
        std::filesystem::remove(path);
    }
    const auto missing = runCli("throw keyframe /nonexistent/keys.json");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("/nonexistent/keys.json"), std::string::npos);
    const auto neg = runCli("throw keyframe " + kOverhand + " --wrist-boost -1");
    EXPECT_EQ(neg.exitCode, 2);
    EXPECT_NE(neg.err.find("--wrist-boost"), std::string::npos);
}

TEST(KeyframeCli, MalformedStepFlagsExitTwoNamingTheFlag)
{
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--step --step-length -0.1", "--step-length"},
        {"--step --step-length 0.9", "--step-length"},
        {"--step --step-length abc", "--step-length"},
        {"--step --step-length nan", "--step-length"},
        {"--step-length 0.1", "--step-length: only with --step"},
        {"--step-release-offset 0.1", "--step-release-offset: only with --step"},
        {"--step --step-release-offset 5", "--step-release-offset"},
        {"--step --step-release-offset inf", "--step-release-offset"},
    };
    for (const auto& [flags, needle] : cases)
    {
        const auto r = runCli("throw keyframe " + kOverhand + " " + flags);
        EXPECT_EQ(r.exitCode, 2) << flags << "\n" << r.err;
        EXPECT_FALSE(r.crashed) << flags;
        EXPECT_NE(r.err.find(needle), std::string::npos) << flags << ": " << r.err;
    }
    // A leg joint in a key frame is solved by the stance with --step: the file and the field are named.
    const std::string path = writeTemp("legjoint", R"({"release": "r", "frames": [{"time": 0},
        {"name": "r", "time": 0.5, "joints": {"RSP": -0.5, "LKN": 0.2}}, {"time": 1}]})");
    const auto leg = runCli("throw keyframe " + path + " --step");
    EXPECT_EQ(leg.exitCode, 2) << leg.err;
    EXPECT_NE(leg.err.find(path + ": frames[1].joints.LKN: a leg joint"), std::string::npos) << leg.err;
    std::filesystem::remove(path);
}

TEST(KeyframeCli, StepThrowReleaseRecomputedFromTrajectoryCsvAndFasterThanWithoutTheStep)
{
    const std::string out = std::string(THROWKIT_BINARY_DIR) + "/test-keyframe-step-out";
    std::filesystem::remove_all(out);
    ::setenv("THROWKIT_NO_FIGURES", "1", 1);  // the figures are tested above; this test is about the samples
    const auto r = runCli("throw keyframe " + kOverhand + " --step -o " + out + " --json");
    ::unsetenv("THROWKIT_NO_FIGURES");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto plan = nlohmann::json::parse(r.out);
    const auto flat = runCli("throw keyframe " + kOverhand + " --json");
    ASSERT_EQ(flat.exitCode, 0) << flat.err;
    const double stepSpeed = plan["release"]["speed"].get<double>();
    const double flatSpeed = nlohmann::json::parse(flat.out)["release"]["speed"].get<double>();
    // The step's timing was searched; the plan kept passes every check (the search keeps such a timing first).
    EXPECT_TRUE(plan["step"]["release_offset_searched"].get<bool>());
    EXPECT_TRUE(plan["checks"]["all_passed"].get<bool>()) << plan["checks"].dump();
    EXPECT_GT(stepSpeed, flatSpeed) << "the step adds " << plan["step"]["base_contribution"].dump();
    // trajectory.csv carries the base pose; the release velocity recomputed from its rows (FK of the ball frame
    // with each row's base pose, central difference) is plan.json's.
    const auto model = throwkit::robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    std::ifstream csv(out + "/trajectory.csv");
    std::string line;
    std::getline(csv, line);
    ASSERT_EQ(line.rfind("t,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,", 0), 0u) << line;
    std::vector<double> times;
    std::vector<Eigen::VectorXd> q;
    std::vector<throwkit::robots::Transform> bases;
    while (std::getline(csv, line))
    {
        std::vector<double> f;
        for (std::stringstream ls(line); std::getline(ls, line, ',');)
            f.push_back(std::stod(line));
        ASSERT_EQ(f.size(), static_cast<size_t>(8 + model.nq));
        times.push_back(f[0]);
        throwkit::robots::Transform b;
        b.translation = Eigen::Vector3d(f[1], f[2], f[3]);
        b.rotation = Eigen::Quaterniond(f[4], f[5], f[6], f[7]).normalized().toRotationMatrix();
        bases.push_back(b);
        q.push_back(Eigen::Map<const Eigen::VectorXd>(f.data() + 8, model.nq));
    }
    const int rel = plan["release"]["sample"].get<int>();
    ASSERT_GT(rel, 0);
    ASSERT_LT(rel + 1, static_cast<int>(q.size()));
    const Eigen::Vector3d v = throwkit::planners::ballVelocity(model, times, q, bases, model.linkIndex("ball"), rel);
    EXPECT_LT((v - vec3(plan["release"]["velocity"])).norm(), 1e-6) << v.transpose();
    EXPECT_GT((bases.back().translation - bases.front().translation).norm(), 0.03);  // the base moved
    // Per-sample contacts are exported, with a single support on the right foot while the left one steps.
    const auto contacts = plan["step"]["contacts"].get<std::vector<std::string>>();
    EXPECT_EQ(contacts.size(), q.size());
    EXPECT_GT(std::count(contacts.begin(), contacts.end(), "right"), 60);
    EXPECT_EQ(std::count(contacts.begin(), contacts.end(), "left"), 0);
    std::filesystem::remove_all(out);
}
