// throwkit CLI -- parsers of the JSON input files (--joints-file, collision case file, walking plan), kept out
// of the commands so the fuzz targets (tests/fuzz/) and the commands run the same code.
#pragma once

#include <throwkit/robots/errors.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#ifdef THROWKIT_HAVE_WALKING
#include <throwkit/walking/footstep.hpp>
#endif

namespace throwkit::cli
{

/// Whole contents of `path`. \throws InputError "<what> '<path>': cannot read the file (<cause>)".
std::string readTextFile(const std::string& path, const std::string& what);

/// Parse JSON text. \throws InputError "<where>: malformed JSON (...)" (also for nesting deeper than 256).
nlohmann::json parseJsonText(const std::string& text, const std::string& where);

/// {"NAME": number, ...} as (NAME, value) pairs in file order. \throws InputError "<where>: ...".
std::vector<std::pair<std::string, double>> jointObject(const nlohmann::json& j, const std::string& where);

/// One case of a collision case file (docs/interfaces.md).
struct CollisionCase
{
    std::string name;
    std::string where;  ///< "case file 'F' case i ('name')", for later messages
    std::vector<std::pair<std::string, double>> joints;
    bool collision = false;
    double padding = 0.0;
    bool ground = true;
    bool havePairs = false;
    std::vector<std::pair<std::string, std::string>> pairs;
};

struct CollisionCaseFile
{
    std::string robot;  ///< as written (empty: null or absent, the default robot)
    std::vector<CollisionCase> cases;
};

/// Parse and check a whole collision case file (names and joint values are checked against a model later).
/// \throws InputError "case file '<label>'...: <why>".
CollisionCaseFile parseCollisionCaseFile(const std::string& text, const std::string& label);

#ifdef THROWKIT_HAVE_WALKING
/// "left" or "right". \throws InputError "<where> must be "left" or "right" (got ...)".
walking::Side parseSide(const std::string& text, const std::string& where);

/// Walking plan file: {"stance": {"left": {x, y, yaw}, "right": {...}}, "steps": [{x, y, yaw, side}, ...]} or
/// just the steps array. yaw in radians (or "yaw_deg"); the stance defaults to the feet at (0, +-footSpacing/2).
/// \throws InputError "--plan <label>: <field> <why>".
walking::FootstepPlan parseWalkPlan(const std::string& text, const std::string& label, double footSpacing);
#endif

}  // namespace throwkit::cli
