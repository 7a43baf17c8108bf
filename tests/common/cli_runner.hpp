// Run the throwkit CLI from a test and capture its exit code, stdout and stderr.
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace throwkit::test
{

struct CliResult
{
    int exitCode = -1;
    std::string out, err;
    bool crashed = false;  ///< killed by a signal
};

inline std::string readAll(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Run `build/throwkit ARGS` (args are passed to the shell as written; quote them yourself).
inline CliResult runCli(const std::string& args)
{
    static int counter = 0;
    const std::string base = std::string(THROWKIT_BINARY_DIR) + "/cli_test_" + std::to_string(::getpid()) + "_" +
                             std::to_string(counter++);
    const std::string cmd = std::string(THROWKIT_BINARY_DIR) + "/throwkit " + args + " >" + base + ".out 2>" + base +
                            ".err </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r;
    if (WIFEXITED(status))
        r.exitCode = WEXITSTATUS(status);
    // The shell reports a signal death as 128+N.
    r.crashed = !WIFEXITED(status) || r.exitCode > 128;
    r.out = readAll(base + ".out");
    r.err = readAll(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

}  // namespace throwkit::test
