// Every malformed input of tests/fuzz/corpus/<target>/malformed/ through the CLI: exit 2, a message on stderr
// naming the file (or the --joints flag), no signal, no hang (killed after 60 s; ctest TIMEOUT on top).
#include "../common/spawn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>


namespace fs = std::filesystem;

namespace
{

struct Input
{
    std::string target;  ///< corpus folder
    fs::path file;
};

void PrintTo(const Input& in, std::ostream* os)
{
    *os << in.file;
}

std::vector<Input> inputs()
{
    std::vector<Input> out;
    const fs::path root = fs::path(THROWKIT_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
    for (const char* t : {"urdf", "joints", "collision_cases", "walk_plan", "srm"})
    {
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(root / t / "malformed"))
            files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files)
            out.push_back({t, f});
    }
    return out;
}

class MalformedInput : public ::testing::TestWithParam<Input>
{
};

TEST_P(MalformedInput, ExitsTwoWithAMessage)
{
    const Input& in = GetParam();
    const std::string f = in.file.string();
    std::vector<std::string> args;
    std::string named = f;  // what the message must name
    const std::string ext = in.file.extension().string();
    if (in.target == "urdf" && ext == ".urdf")
        args = {"robot", "info", "--robot", f, "--no-srdf"};
    else if (in.target == "urdf")
        args = {"robot", "info", "--srdf", f};
    else if (in.target == "joints" && ext == ".joints")
    {
        args = {"fk", "--link", "Body_Torso", "--joints", throwkit::test::slurpFile(in.file)};
        named = "--joints";
    }
    else if (in.target == "joints")
        args = {"fk", "--link", "Body_Torso", "--joints-file", f};
    else if (in.target == "collision_cases")
        args = {"collision", "regress", f};
    else if (in.target == "walk_plan")
        args = {"walk", "--plan", f};
    else
        args = {"srm", "info", f};
    args.insert(args.begin(), throwkit::test::cliPath());
    const auto r = throwkit::test::run(args, "malformed_" + in.file.filename().string(), std::chrono::seconds(60));
    EXPECT_FALSE(r.hung) << f << ": still running after 60 s";
    EXPECT_EQ(r.signal, 0) << f << ": killed by signal " << r.signal << "\n" << r.err;
    EXPECT_EQ(r.exitCode, 2) << f << "\n" << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << f << ": no error message:\n" << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << f << ": the message does not name " << named << ":\n"
                                                     << r.err;
}

std::string testName(const ::testing::TestParamInfo<Input>& info)
{
    std::string name = info.param.target + "_" + info.param.file.filename().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(inputs()), testName);

}  // namespace
