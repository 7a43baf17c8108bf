// throwkit CLI -- helpers shared by every command (flags, JSON output, atomic writes, error mapping).
#pragma once

#include <throwkit/robots/files.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/model.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace throwkit::cli
{

/// Flags every robot-using command shares.
struct RobotOptions
{
    std::string robot;                      ///< --robot (empty: the shipped Hubo KHR-4)
    std::string srdf;                       ///< --srdf (empty: beside the URDF)
    std::vector<std::string> packagePaths;  ///< --package-path (repeatable)
    bool noSrdf = false;                    ///< --no-srdf: ignore any SRDF beside the URDF
    std::string joints;                     ///< --joints "NAME=VALUE,..."
    std::string jointsFile;                 ///< --joints-file F.json
};

/// Thrown by a command that has printed its result and must end with a non-zero exit code that is neither bad
/// input nor infeasible (`collision regress` with a failing case exits 1). main() returns `code`.
struct CommandFailed
{
    int code;
};

/// Add --robot, --srdf and --package-path to a subcommand.
void addRobotOptions(CLI::App* sub, RobotOptions& options);
/// Add --joints and --joints-file.
void addJointOptions(CLI::App* sub, RobotOptions& options);
/// Load the model the flags name. \throws InputError.
robots::Model loadRobot(const RobotOptions& options);
/// Home configuration (SRDF `home`, else zeros) with --joints / --joints-file applied. \throws InputError.
Eigen::VectorXd jointsFromOptions(const robots::Model& model, const RobotOptions& options);

/// Print one JSON object on stdout (pretty, newline-terminated).
void printJson(const nlohmann::json& value);

/// Every command's output goes through the crash-safe writer (temporary file, fsync, rename).
using robots::writeFileAtomic;

/// Parse "x,y,z" (or n comma-separated numbers) from a flag value. \throws InputError naming the flag.
std::vector<double> parseNumberList(const std::string& text, size_t count, const std::string& flag);

}  // namespace throwkit::cli
