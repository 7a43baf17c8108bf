// Every malformed input of tests/fuzz/corpus/<target>/malformed/ through the CLI: exit 2, a message on stderr
// naming the file (or the --joints flag), no signal, no hang (killed after 60 s; ctest TIMEOUT on top).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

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

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct CliRun
{
    int exitCode = -1;
    int signal = 0;
    bool hung = false;
    std::string err;
};

/// Run build/throwkit with these arguments (no shell), stdout discarded, stderr captured.
CliRun runCli(const std::vector<std::string>& args, const fs::path& errFile)
{
    std::vector<char*> argv;
    std::string exe = std::string(THROWKIT_BINARY_DIR) + "/throwkit";
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0)
    {
        const int devnull = ::open("/dev/null", O_RDWR);
        const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(devnull, 0);
        ::dup2(devnull, 1);
        ::dup2(err, 2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    CliRun r;
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (::waitpid(pid, &status, WNOHANG) == 0)
    {
        if (std::chrono::steady_clock::now() > deadline)
        {
            r.hung = true;
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (WIFEXITED(status))
        r.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        r.signal = WTERMSIG(status);
    r.err = slurp(errFile);
    fs::remove(errFile);
    return r;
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
        args = {"fk", "--link", "Body_Torso", "--joints", slurp(in.file)};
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
    const fs::path errFile = fs::temp_directory_path() /
                             ("throwkit_malformed_" + std::to_string(::getpid()) + "_" + in.file.filename().string());
    const CliRun r = runCli(args, errFile);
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
