// Start the throwkit CLI (or any program) without a shell: argv as given, stdout and stderr to files, with a
// kill deadline. For tests that must not depend on quoting, or that signal the child (fault tests).
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace throwkit::test
{

struct Child
{
    pid_t pid = -1;
    std::filesystem::path out, err;
};

struct ChildResult
{
    int exitCode = -1;  ///< -1 when killed by a signal
    int signal = 0;     ///< the signal that ended it, 0 for a normal exit
    bool hung = false;  ///< still running at the deadline (then killed)
    std::string out, err;
};

inline std::string slurpFile(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Path of the CLI in this build tree.
inline std::string cliPath()
{
    return std::string(THROWKIT_BINARY_DIR) + "/throwkit";
}

/// Start `argv[0]` with `argv`; stdin /dev/null, stdout and stderr into files named after `tag` in the temp dir.
inline Child spawn(const std::vector<std::string>& argv, const std::string& tag)
{
    Child c;
    const auto base = std::filesystem::temp_directory_path() / ("throwkit_" + tag + "_" + std::to_string(::getpid()));
    c.out = base.string() + ".out";
    c.err = base.string() + ".err";
    std::vector<std::string> copy = argv;
    std::vector<char*> args;
    for (auto& a : copy)
        args.push_back(a.data());
    args.push_back(nullptr);
    c.pid = ::fork();
    if (c.pid == 0)
    {
        const int in = ::open("/dev/null", O_RDONLY);
        const int out = ::open(c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    return c;
}

/// Wait for a child (SIGKILL at the deadline) and collect its output.
inline ChildResult wait(const Child& c, std::chrono::milliseconds deadline = std::chrono::seconds(120))
{
    ChildResult r;
    int status = 0;
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (::waitpid(c.pid, &status, WNOHANG) == 0)
    {
        if (std::chrono::steady_clock::now() > end)
        {
            r.hung = true;
            ::kill(c.pid, SIGKILL);
            ::waitpid(c.pid, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFEXITED(status))
        r.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        r.signal = WTERMSIG(status);
    r.out = slurpFile(c.out);
    r.err = slurpFile(c.err);
    std::filesystem::remove(c.out);
    std::filesystem::remove(c.err);
    return r;
}

/// spawn + wait.
inline ChildResult run(const std::vector<std::string>& argv, const std::string& tag,
                       std::chrono::milliseconds deadline = std::chrono::seconds(120))
{
    return wait(spawn(argv, tag), deadline);
}

}  // namespace throwkit::test
