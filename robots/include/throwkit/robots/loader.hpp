// throwkit::robots -- building a Model from URDF (urdfdom) and SRDF (tinyxml2).
#pragma once

#include <throwkit/robots/model.hpp>

#include <string>
#include <utility>
#include <vector>

namespace throwkit::robots
{

/// Options for loading a model.
struct LoadOptions
{
    /// Folders searched for `package://NAME/...` URIs (a ROS_PACKAGE_PATH-style list). The model's own folder,
    /// its parents, and ROS_PACKAGE_PATH are always searched after these.
    std::vector<std::string> packagePaths;
    /// Whether to look for `<urdf stem>.srdf` beside the URDF (or in ../srdf/) when no SRDF path is given.
    bool findSrdfBesideUrdf = true;
};

/// Load a URDF file and an optional SRDF file (empty path: look beside the URDF when options say so).
/// \throws InputError naming the file and the element when either file is malformed or inconsistent.
Model loadModel(const std::string& urdfPath, const std::string& srdfPath = "", const LoadOptions& options = {});

/// Build a model from URDF and SRDF text (SRDF may be empty). `baseDir` resolves relative mesh paths.
Model loadModelFromStrings(const std::string& urdfXml, const std::string& srdfXml = "",
                           const std::string& baseDir = "", const LoadOptions& options = {},
                           const std::string& urdfLabel = "<urdf string>", const std::string& srdfLabel = "<srdf string>");

/// Path of the shipped Hubo KHR-4 URDF (source tree, else the installed data folder,
/// else $THROWKIT_DATA_DIR/hubo_khr4/hubo_khr4.urdf).
std::string defaultRobotPath();

/// Parse "NAME=VALUE,NAME=VALUE" into q, starting from `q` (unnamed joints keep their value).
/// \throws InputError for unknown or non-actuated names, duplicates, or non-finite values.
void parseJointAssignments(const Model& model, const std::string& text, Eigen::VectorXd& q,
                           const std::string& flag = "--joints");

/// Set named joints from (NAME, value) pairs (a parsed --joints-file or case-file "joints" object), starting
/// from `q`. Names are taken whole (a name with ',' or '=' is just an unknown joint).
/// \throws InputError for unknown or non-actuated names, duplicates, or non-finite values.
void assignJointValues(const Model& model, const std::vector<std::pair<std::string, double>>& values,
                       Eigen::VectorXd& q, const std::string& flag);

}  // namespace throwkit::robots
