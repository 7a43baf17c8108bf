#include "common.hpp"
#include "input_files.hpp"

#include <throwkit/robots/loader.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace throwkit::cli
{

void addRobotOptions(CLI::App* sub, RobotOptions& options)
{
    sub->add_option("--robot", options.robot, "URDF of the robot (default: the shipped Hubo KHR-4)");
    sub->add_option("--srdf", options.srdf, "SRDF of the robot (default: <urdf>.srdf beside it)");
    sub->add_option("--package-path", options.packagePaths,
                    "folder searched for package:// URIs (repeatable; ROS_PACKAGE_PATH is searched too)");
    sub->add_flag("--no-srdf", options.noSrdf, "load the URDF alone (no groups, states or disabled pairs)");
}

void addJointOptions(CLI::App* sub, RobotOptions& options)
{
    sub->add_option("--joints", options.joints,
                    "joint values \"NAME=VALUE,NAME=VALUE\" [rad or m]; unnamed joints take the SRDF home (or 0)");
    sub->add_option("--joints-file", options.jointsFile, "JSON file {\"NAME\": value} of joint values");
}

robots::Model loadRobot(const RobotOptions& options)
{
    robots::LoadOptions lo;
    lo.packagePaths = options.packagePaths;
    lo.findSrdfBesideUrdf = !options.noSrdf;
    if (options.noSrdf && !options.srdf.empty())
        throw InputError("--no-srdf and --srdf " + options.srdf + " contradict each other");
    const std::string urdf = options.robot.empty() ? robots::defaultRobotPath() : options.robot;
    return robots::loadModel(urdf, options.srdf, lo);
}

Eigen::VectorXd jointsFromOptions(const robots::Model& model, const RobotOptions& options)
{
    Eigen::VectorXd q = model.homeConfiguration();
    if (!options.jointsFile.empty())
    {
        const std::string where = "--joints-file '" + options.jointsFile + "'";
        const nlohmann::json j = parseJsonText(readTextFile(options.jointsFile, "--joints-file"), where);
        robots::assignJointValues(model, jointObject(j, where), q, where);
    }
    if (!options.joints.empty())
        robots::parseJointAssignments(model, options.joints, q, "--joints");
    return q;
}

void printJson(const nlohmann::json& value)
{
    std::cout << value.dump(2) << "\n";
}

std::vector<double> parseNumberList(const std::string& text, size_t count, const std::string& flag)
{
    std::vector<double> out;
    size_t start = 0;
    while (start <= text.size())
    {
        size_t end = text.find(',', start);
        if (end == std::string::npos)
            end = text.size();
        const std::string item = text.substr(start, end - start);
        char* e = nullptr;
        const double v = std::strtod(item.c_str(), &e);
        if (item.empty() || e == item.c_str() || *e != '\0')
            throw InputError(flag + ": '" + item + "' in \"" + text + "\" is not a number");
        if (!std::isfinite(v))
            throw InputError(flag + ": \"" + text + "\" has a non-finite value");
        out.push_back(v);
        start = end + 1;
    }
    if (count > 0 && out.size() != count)
        throw InputError(flag + ": expected " + std::to_string(count) + " comma-separated numbers, got " +
                         std::to_string(out.size()) + " in \"" + text + "\"");
    return out;
}

}  // namespace throwkit::cli
