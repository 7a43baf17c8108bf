// The collision commands' external contract (docs/interfaces.md): JSON fields, exit codes, messages.
#include "../common/cli_runner.hpp"
#include "collision_models.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>

using throwkit::test::runCli;

namespace
{

const std::string kDir = std::string(THROWKIT_BINARY_DIR) + "/cli_collision_models";

std::string writeFile(const std::string& name, const std::string& text)
{
    std::filesystem::create_directories(kDir);
    const std::string path = kDir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string mini()
{
    return writeFile("mini_humanoid.urdf", throwkit::test::miniHumanoidUrdf());
}

}  // namespace

TEST(CliCollision, CollideJson)
{
    const std::string urdf = mini();
    auto r = runCli("collide --json --robot " + urdf);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["collision"], false);
    EXPECT_TRUE(j["pairs"].is_array());
    EXPECT_TRUE(j["pairs"].empty());
    // The closest checked pair is a forearm (r 0.035 at |y| 0.2) beside the torso box (|y| <= 0.15): 0.015 m
    // (the upper arm vs the torso is adjacent through the geometry-less shoulder link).
    EXPECT_NEAR(j["min_distance"].get<double>(), 0.015, 1e-6);
    EXPECT_EQ(j["within_limits"], true);

    // Left forearm swung across into the torso (roll toward the body, elbow bent).
    r = runCli("collide --json --robot " + urdf + " --joints l_sr=-1.2,l_eb=-1.5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["collision"], true);
    EXPECT_LT(j["min_distance"].get<double>(), 0.0);
    bool torso = false;
    for (const auto& p : j["pairs"])
        torso |= p[0] == "torso" || p[1] == "torso";
    EXPECT_TRUE(torso) << j["pairs"].dump();

    // 1.5 cm of padding per shell closes gaps below 3 cm (the 1.5 cm forearm-torso gap at zero).
    r = runCli("collide --json --robot " + urdf + " --padding 0.015");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["collision"], true);
    EXPECT_EQ(j["padding"], 0.015);

    // Out-of-limit joints are still checked and reported.
    r = runCli("collide --json --robot " + urdf + " --joints l_kn=-0.5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["within_limits"], false);
    ASSERT_EQ(j["out_of_limits"].size(), 1u);
    EXPECT_EQ(j["out_of_limits"][0]["joint"], "l_kn");
    EXPECT_TRUE(j.contains("collision"));

    // A hand below the soles: fixed ground above the hanging hands.
    r = runCli("collide --json --robot " + urdf + " --ground-height -0.11");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    bool handGround = false;
    for (const auto& p : j["pairs"])
        handGround |= p[0] == "r_hand" && p[1] == "ground";
    EXPECT_TRUE(handGround) << j["pairs"].dump();
    r = runCli("collide --json --no-ground --robot " + urdf + " --ground-height -0.11");
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["collision"], false);
}

TEST(CliCollision, BadInputExitsTwoNamingTheCulprit)
{
    const std::string meshUrdf = writeFile(
        "missing_mesh.urdf", "<robot name=\"m\"><link name=\"a\"><collision><geometry><mesh filename=\"gone_part.stl\"/>"
                             "</geometry></collision></link></robot>");
    auto r = runCli("collide --robot " + meshUrdf);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("gone_part.stl"), std::string::npos) << r.err;

    writeFile("bad_part.stl", "not an stl");
    const std::string badMesh = writeFile(
        "bad_mesh.urdf", "<robot name=\"m\"><link name=\"a\"><collision><geometry><mesh filename=\"bad_part.stl\"/>"
                         "</geometry></collision></link></robot>");
    r = runCli("collide --robot " + badMesh);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad_part.stl"), std::string::npos) << r.err;

    const std::string urdf = mini();
    const std::string srdf = writeFile(
        "bad_pair.srdf", "<robot name=\"mini_humanoid\"><disable_collisions link1=\"head\" link2=\"r_glove\"/></robot>");
    r = runCli("collide --robot " + urdf + " --srdf " + srdf);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("r_glove"), std::string::npos) << r.err;

    r = runCli("collide --robot " + urdf + " --joints no_such_joint=1");
    EXPECT_EQ(r.exitCode, 2);
    r = runCli("collide --robot " + urdf + " --padding -1");
    EXPECT_EQ(r.exitCode, 2);
    r = runCli("collision acm --robot " + urdf + " --samples 0");
    EXPECT_EQ(r.exitCode, 2);
    r = runCli("collision regress " + kDir + "/no_such_cases.json");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no_such_cases.json"), std::string::npos);
}

TEST(CliCollision, AcmWritesADeterministicSrdf)
{
    const std::string urdf = mini();
    const std::string a = kDir + "/acm_a.srdf", b = kDir + "/acm_b.srdf";
    auto r = runCli("collision acm --json --robot " + urdf + " --samples 1500 --seed 3 -o " + a);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["disabled"].is_array());
    ASSERT_FALSE(j["disabled"].empty());
    for (const auto& d : j["disabled"])
    {
        ASSERT_EQ(d.size(), 3u);
        EXPECT_TRUE(d[2] == "Adjacent" || d[2] == "Always" || d[2] == "Never") << d.dump();
    }
    r = runCli("collision acm --robot " + urdf + " --samples 1500 --seed 3 -o " + b);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(a), readFile(b));
    EXPECT_NE(readFile(a).find("reason=\"Never\""), std::string::npos);
    // The written SRDF loads and its pairs are off.
    r = runCli("collide --json --robot " + urdf + " --srdf " + a);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runCli("robot info --json --robot " + urdf + " --srdf " + a);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["disabled_collision_pairs"], j["disabled"].size());
    // Unwritable destination: exit 2 naming it.
    r = runCli("collision acm --robot " + urdf + " --samples 10 -o /no/such/folder/x.srdf");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/no/such/folder"), std::string::npos);
}

TEST(CliCollision, RegressPassesAndFails)
{
    const std::string urdf = mini();
    nlohmann::json doc = {
        {"robot", urdf},
        {"cases",
         {{{"name", "zero"}, {"joints", nlohmann::json::object()}, {"collision", false}, {"pairs", nlohmann::json::array()}},
          {{"name", "left forearm into torso"},
           {"joints", {{"l_sr", -1.2}, {"l_eb", -1.5}}},
           {"collision", true}}}}};
    const std::string good = writeFile("good_cases.json", doc.dump(2));
    auto r = runCli("collision regress --json " + good);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["cases"], 2);
    EXPECT_EQ(j["passed"], 2);
    EXPECT_TRUE(j["failed"].empty());

    // Wrong expectations fail: exit 1 with the failed names.
    doc["cases"][0]["collision"] = true;
    doc["cases"][1]["pairs"] = nlohmann::json::array({nlohmann::json::array({"head", "l_hand"})});
    const std::string bad = writeFile("bad_cases.json", doc.dump(2));
    r = runCli("collision regress --json " + bad);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["passed"], 0);
    EXPECT_EQ(j["failed"], (nlohmann::json{"zero", "left forearm into torso"}));

    // Malformed case files are bad input.
    doc["cases"][0]["joints"] = {{"no_such_joint", 1.0}};
    r = runCli("collision regress " + writeFile("unknown_joint.json", doc.dump()));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no_such_joint"), std::string::npos);
    doc["cases"][0]["joints"] = nlohmann::json::object();
    doc["cases"][1]["pairs"] = nlohmann::json::array({nlohmann::json::array({"head", "no_such_link"})});
    r = runCli("collision regress " + writeFile("unknown_link.json", doc.dump()));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no_such_link"), std::string::npos);
    r = runCli("collision regress " + writeFile("not_json.json", "{cases: oops"));
    EXPECT_EQ(r.exitCode, 2);
}

TEST(CliCollision, ShippedHuboCasesAreWellFormedAndPass)
{
    const std::string file = std::string(THROWKIT_SOURCE_DIR) + "/tests/data/collision_cases.json";
    std::ifstream in(file);
    ASSERT_TRUE(in.good()) << file;
    const auto doc = nlohmann::json::parse(in);
    ASSERT_TRUE(doc["cases"].is_array());
    EXPECT_GE(doc["cases"].size(), 40u);
    std::set<std::string> names;
    int colliding = 0;
    for (const auto& c : doc["cases"])
    {
        const std::string name = c["name"];
        EXPECT_TRUE(names.insert(name).second) << name;
        ASSERT_TRUE(c.contains("comment")) << name;
        EXPECT_GT(c["comment"].get<std::string>().size(), 40u) << name << ": justify the case by the geometry";
        ASSERT_TRUE(c.contains("pairs")) << name << ": every shipped case lists its exact pairs";
        EXPECT_EQ(c["collision"].get<bool>(), !c["pairs"].empty()) << name;
        colliding += c["collision"].get<bool>() ? 1 : 0;
    }
    EXPECT_GE(colliding, 15);
    const auto r = runCli("collision regress --json " + file);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["cases"], doc["cases"].size());
    EXPECT_EQ(j["passed"], doc["cases"].size());
}
