// `throwkit walk`: the documented CSV and JSON, the circle that closes, plan files, and exit 2 on bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

namespace fs = std::filesystem;

struct CliRun
{
    int code = -1;
    std::string out;
    std::string err;
};

const std::string kCli = std::string(THROWKIT_BINARY_DIR) + "/throwkit";
const std::string kData = std::string(THROWKIT_SOURCE_DIR) + "/tests/data/walking/";

fs::path scratch()
{
    const fs::path dir = fs::temp_directory_path() / ("throwkit_walk_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

CliRun run(const std::string& args)
{
    const fs::path err = scratch() / "stderr.txt";
    const std::string command = kCli + " walk " + args + " 2> '" + err.string() + "'";
    CliRun r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr)
    {
        return r;
    }
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    {
        r.out.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    return r;
}

}  // namespace

TEST(WalkCli, CircleClosesAndCsvHasTheDocumentedHeader)
{
    const fs::path csv = scratch() / "walk.csv";
    const CliRun r = run("--steps 20 --turn-deg 18 -o '" + csv.string() + "' --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["footsteps"].size(), 20u);
    for (const auto& f : j["footsteps"])
    {
        EXPECT_TRUE(f.contains("x") && f.contains("y") && f.contains("yaw") && f.contains("side"));
    }
    EXPECT_TRUE(j["closure"]["closed"].get<bool>());
    EXPECT_LT(j["closure"]["position_error"].get<double>(), 0.005);
    EXPECT_LT(j["closure"]["heading_error"].get<double>(), 1e-9);
    EXPECT_TRUE(j["zmp_inside_support_polygon"].get<bool>());
    EXPECT_LT(j["final_com_speed"].get<double>(), 1e-9);
    const double duration = j["duration"].get<double>();
    EXPECT_EQ(j["samples"].get<std::size_t>(), static_cast<std::size_t>(std::floor(duration * 200.0 + 1e-9)) + 1);

    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header,
              "t,com_x,com_y,com_z,com_vx,com_vy,com_vz,zmp_x,zmp_y,dcm_x,dcm_y,lfoot_x,lfoot_y,lfoot_z,lfoot_yaw,"
              "rfoot_x,rfoot_y,rfoot_z,rfoot_yaw,phase");
    std::size_t rows = 0;
    std::string line;
    double lastT = -1.0;
    while (std::getline(in, line))
    {
        ++rows;
        const double t = std::stod(line.substr(0, line.find(',')));
        EXPECT_NEAR(t - lastT, rows == 1 ? 1.0 : 0.005, 1e-9);
        lastT = t;
        const std::string phase = line.substr(line.rfind(',') + 1);
        EXPECT_TRUE(phase == "double" || phase == "left" || phase == "right") << phase;
    }
    EXPECT_EQ(rows, j["samples"].get<std::size_t>());
}

TEST(WalkCli, RateAndGenerators)
{
    const CliRun lipm = run("--steps 4 --rate 50 --json");
    ASSERT_EQ(lipm.code, 0) << lipm.err;
    const nlohmann::json a = nlohmann::json::parse(lipm.out);
    EXPECT_EQ(a["rate_hz"].get<double>(), 50.0);
    EXPECT_EQ(a["generator"], "lipm");
    const CliRun fourier = run("--generator fourier --steps 6 --terms 101 --sigma-d 10 --json");
    ASSERT_EQ(fourier.code, 0) << fourier.err;
    const nlohmann::json f = nlohmann::json::parse(fourier.out);
    EXPECT_EQ(f["generator"], "fourier");
    EXPECT_NEAR(f["duration"].get<double>(), 9.0, 1e-12);  // 6 steps of T0 = 1.5 s
    EXPECT_EQ(f["footsteps"].size(), 6u);
    EXPECT_NEAR(f["footsteps"][0]["x"].get<double>(), 0.105, 1e-12);
    EXPECT_TRUE(f["zmp_inside_support_polygon"].get<bool>());
    const CliRun exact = run("--generator fourier --steps 2 --exact --json");
    EXPECT_EQ(exact.code, 0) << exact.err;
}

TEST(WalkCli, ThrowingStepPlanKeepsTheFoothold)
{
    for (const std::string& args : {"--plan '" + kData + "throw_step.json' --json", std::string("--throw-step --json")})
    {
        const CliRun r = run(args);
        ASSERT_EQ(r.code, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        ASSERT_EQ(j["footsteps"].size(), 1u);
        EXPECT_NEAR(j["footsteps"][0]["x"].get<double>(), 0.10, 1e-12);
        EXPECT_NEAR(j["footsteps"][0]["y"].get<double>(), 0.06, 1e-12);
        EXPECT_EQ(j["footsteps"][0]["side"], "left");
        EXPECT_EQ(j["footholds"], "plan");
    }
    const CliRun turn = run("--plan '" + kData + "turn_left.json' --json");
    ASSERT_EQ(turn.code, 0) << turn.err;
    EXPECT_EQ(nlohmann::json::parse(turn.out)["footsteps"].size(), 9u);
}

TEST(WalkCli, BadInputExitsTwoNamingTheFlagOrField)
{
    struct Case
    {
        std::string args;
        std::string mentions;
    };
    const Case cases[] = {
        {"--com-height -1", "--com-height"},
        {"--com-height 0", "--com-height"},
        {"--single-support 0", "--single-support"},
        {"--generator fourier --step-time -1", "--step-time"},
        {"--generator fourier --terms 0", "--terms"},
        {"--generator fourier --sigma-d 0", "--sigma-d"},
        {"--generator fourier --sigma-d -1", "--sigma-d"},
        {"--generator fourier --sigma wobbly", "--sigma"},
        {"--step-length 1.0", "beyond the leg reach"},
        {"--steps 0", "--steps"},
        {"--rate 0", "--rate"},
        {"--generator nope", "--generator"},
        {"--weights 0,0", "--weights"},
        {"--com-height abc", "--com-height"},
        {"--plan /nonexistent/plan.json", "cannot read"},
        {"--plan '" + kData + "malformed.json'", "malformed JSON"},
        {"--plan '" + kData + "bad_side.json'", "steps[0].side"},
        {"--plan '" + kData + "same_side.json'", "steps[1].side"},
        {"--plan '" + kData + "too_far.json'", "steps[0]"},
        {"--plan '" + kData + "missing_y.json'", "steps[0].y"},
        {"-o /nonexistent/folder/walk.csv", "-o"},
    };
    for (const Case& c : cases)
    {
        const CliRun r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << c.args;
    }
}
