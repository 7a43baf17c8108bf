// Parsers of the JSON input files the CLI reads (see input_files.hpp).
#include "input_files.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace throwkit::cli
{
namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxJsonDepth = 256;

/// Thrown by the parser callback; turned into InputError by parseJsonText.
struct TooDeep
{
};

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(what + " '" + path + "': cannot read the file (" + std::strerror(errno) + ")");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        throw InputError(what + " '" + path + "': cannot read the file (" + std::strerror(errno) + ")");
    return ss.str();
}

nlohmann::json parseJsonText(const std::string& text, const std::string& where)
{
    // Bound the nesting: printing or comparing a value recurses once per level.
    const nlohmann::json::parser_callback_t limit = [](int depth, nlohmann::json::parse_event_t,
                                                        nlohmann::json&) -> bool {
        if (depth > kMaxJsonDepth)
            throw TooDeep{};
        return true;
    };
    try
    {
        return nlohmann::json::parse(text, limit);
    }
    catch (const TooDeep&)
    {
        throw InputError(where + ": malformed JSON (nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels)");
    }
    catch (const nlohmann::json::exception& e)
    {
        throw InputError(where + ": malformed JSON (" + e.what() + ")");
    }
}

std::vector<std::pair<std::string, double>> jointObject(const nlohmann::json& j, const std::string& where)
{
    if (!j.is_object())
        throw InputError(where + ": expected an object {\"NAME\": value} of joint values (got " +
                         std::string(j.type_name()) + ")");
    std::vector<std::pair<std::string, double>> out;
    for (auto it = j.begin(); it != j.end(); ++it)
    {
        if (!it.value().is_number())
            throw InputError(where + ": value of joint '" + it.key() + "' is not a number");
        out.emplace_back(it.key(), it.value().get<double>());
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------

CollisionCaseFile parseCollisionCaseFile(const std::string& text, const std::string& label)
{
    const std::string file = "case file '" + label + "'";
    const nlohmann::json doc = parseJsonText(text, file);
    if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array())
        throw InputError(file + ": expected {\"robot\": ..., \"cases\": [...]}");
    CollisionCaseFile out;
    if (doc.contains("robot") && !doc["robot"].is_null())
    {
        if (!doc["robot"].is_string() || doc["robot"].get<std::string>().empty())
            throw InputError(file + ": \"robot\" must be a path or null");
        out.robot = doc["robot"].get<std::string>();
    }
    std::set<std::string> names;
    const auto& cases = doc["cases"];
    for (size_t i = 0; i < cases.size(); ++i)
    {
        const auto& c = cases[i];
        CollisionCase k;
        k.where = file + " case " + std::to_string(i);
        if (!c.is_object() || !c.contains("name") || !c["name"].is_string())
            throw InputError(k.where + ": every case needs a \"name\" string");
        k.name = c["name"].get<std::string>();
        k.where += " ('" + k.name + "')";
        if (!names.insert(k.name).second)
            throw InputError(k.where + ": the name is used twice");
        if (!c.contains("collision") || !c["collision"].is_boolean())
            throw InputError(k.where + ": \"collision\" must be true or false");
        k.collision = c["collision"].get<bool>();
        if (c.contains("padding"))
        {
            if (!c["padding"].is_number())
                throw InputError(k.where + ": \"padding\" must be a number of metres");
            k.padding = c["padding"].get<double>();
            if (!std::isfinite(k.padding) || k.padding < 0.0)
                throw InputError(k.where + ": \"padding\" must be a finite number of metres >= 0");
        }
        if (c.contains("ground"))
        {
            if (!c["ground"].is_boolean())
                throw InputError(k.where + ": \"ground\" must be true or false");
            k.ground = c["ground"].get<bool>();
        }
        if (c.contains("joints"))
            k.joints = jointObject(c["joints"], k.where + ": \"joints\"");
        k.havePairs = c.contains("pairs") && !c["pairs"].is_null();
        if (k.havePairs)
        {
            if (!c["pairs"].is_array())
                throw InputError(k.where + ": \"pairs\" must be [[a, b], ...]");
            for (const auto& p : c["pairs"])
            {
                if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
                    throw InputError(k.where + ": each pair must be [\"linkA\", \"linkB\"]");
                k.pairs.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
            }
        }
        out.cases.push_back(std::move(k));
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------

#ifdef THROWKIT_HAVE_WALKING
namespace
{

namespace tw = throwkit::walking;
using nlohmann::json;

double numberField(const json& object, const char* key, const std::string& where, bool required, double fallback)
{
    const auto it = object.find(key);
    if (it == object.end())
    {
        if (required)
            throw InputError(where + "." + key + " is missing");
        return fallback;
    }
    if (!it->is_number())
        throw InputError(where + "." + key + " must be a number (got " + it->dump() + ")");
    const double v = it->get<double>();
    if (!std::isfinite(v))
        throw InputError(where + "." + key + " must be finite");
    return v;
}

tw::Footstep footFromJson(const json& j, const std::string& where, tw::Side defaultSide, bool sideRequired)
{
    if (!j.is_object())
        throw InputError(where + " must be an object {\"x\", \"y\", \"yaw\", \"side\"} (got " + j.dump() + ")");
    tw::Footstep f;
    f.x = numberField(j, "x", where, true, 0.0);
    f.y = numberField(j, "y", where, true, 0.0);
    f.yaw = numberField(j, "yaw", where, false, 0.0);
    if (j.contains("yaw_deg"))
        f.yaw = numberField(j, "yaw_deg", where, true, 0.0) * kPi / 180.0;
    f.side = defaultSide;
    const auto side = j.find("side");
    if (side == j.end())
    {
        if (sideRequired)
            throw InputError(where + ".side is missing (\"left\" or \"right\")");
    }
    else
    {
        if (!side->is_string())
            throw InputError(where + ".side must be \"left\" or \"right\" (got " + side->dump() + ")");
        f.side = parseSide(side->get<std::string>(), where + ".side");
    }
    return f;
}

}  // namespace

walking::Side parseSide(const std::string& text, const std::string& where)
{
    if (text == "left")
        return tw::Side::Left;
    if (text == "right")
        return tw::Side::Right;
    throw InputError(where + " must be \"left\" or \"right\" (got \"" + text + "\")");
}

walking::FootstepPlan parseWalkPlan(const std::string& text, const std::string& label, double footSpacing)
{
    const std::string where = "--plan " + label + ": ";
    const json j = parseJsonText(text, "--plan " + label);
    tw::FootstepPlan plan;
    plan.stanceLeft = {0.0, 0.5 * footSpacing, 0.0, tw::Side::Left};
    plan.stanceRight = {0.0, -0.5 * footSpacing, 0.0, tw::Side::Right};
    const json* steps = nullptr;
    if (j.is_array())
    {
        steps = &j;
    }
    else if (j.is_object())
    {
        const auto it = j.find("steps");
        if (it == j.end())
            throw InputError(where + "\"steps\" is missing (a list of {\"x\", \"y\", \"yaw\", \"side\"})");
        steps = &*it;
        const auto stance = j.find("stance");
        if (stance != j.end())
        {
            if (!stance->is_object())
                throw InputError(where + "\"stance\" must be an object {\"left\": {...}, \"right\": {...}}");
            for (const char* key : {"left", "right"})
            {
                const auto foot = stance->find(key);
                if (foot == stance->end())
                    throw InputError(where + "stance." + key + " is missing");
                const tw::Side side = std::string(key) == "left" ? tw::Side::Left : tw::Side::Right;
                tw::Footstep f;
                try
                {
                    f = footFromJson(*foot, std::string("stance.") + key, side, false);
                }
                catch (const InputError& e)
                {
                    throw InputError(where + e.what());
                }
                if (f.side != side)
                    throw InputError(where + "stance." + key + ".side contradicts its key");
                (side == tw::Side::Left ? plan.stanceLeft : plan.stanceRight) = f;
            }
        }
    }
    else
    {
        throw InputError(where + "expected an object with \"steps\" or an array of steps (got " +
                         std::string(j.type_name()) + ")");
    }
    if (!steps->is_array())
        throw InputError(where + "\"steps\" must be an array (got " + std::string(steps->type_name()) + ")");
    for (std::size_t k = 0; k < steps->size(); ++k)
    {
        try
        {
            plan.steps.push_back(footFromJson((*steps)[k], "steps[" + std::to_string(k) + "]", tw::Side::Left, true));
        }
        catch (const InputError& e)
        {
            throw InputError(where + e.what());
        }
    }
    return plan;
}
#endif

}  // namespace throwkit::cli
