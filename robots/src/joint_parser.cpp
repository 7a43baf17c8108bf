#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>

#include <cmath>
#include <cstdlib>
#include <set>

namespace throwkit::robots
{

namespace
{

/// Index in q of actuated joint `name`, once only. \throws InputError naming `flag`.
int jointSlot(const Model& model, const std::string& name, std::set<std::string>& seen, const std::string& flag)
{
    const int j = model.jointIndex(name);
    if (j < 0)
        throw InputError(flag + ": unknown joint '" + name + "' (see `throwkit robot info`)");
    const int k = model.qIndex(name);
    if (k < 0)
        throw InputError(flag + ": joint '" + name + "' is " +
                         (model.joints[static_cast<size_t>(j)].mimic ? "a mimic joint" : "fixed") +
                         " and takes no value");
    if (!seen.insert(name).second)
        throw InputError(flag + ": joint '" + name + "' is given twice");
    return k;
}

}  // namespace

void parseJointAssignments(const Model& model, const std::string& text, Eigen::VectorXd& q, const std::string& flag)
{
    if (q.size() != model.nq)
        q = model.homeConfiguration();
    std::set<std::string> seen;
    if (text.empty())
        return;  // no values: the defaults
    // Every comma separates two entries: "A=1," has an empty last entry, an error like "A=1,,B=2".
    for (size_t start = 0; start <= text.size();)
    {
        size_t end = text.find(',', start);
        if (end == std::string::npos)
            end = text.size();
        std::string item = text.substr(start, end - start);
        start = end + 1;
        // trim
        const auto b = item.find_first_not_of(" \t");
        const auto e = item.find_last_not_of(" \t");
        if (b == std::string::npos)
            throw InputError(flag + ": empty entry in \"" + text + "\" (expected NAME=VALUE,NAME=VALUE)");
        item = item.substr(b, e - b + 1);
        const size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw InputError(flag + ": '" + item + "' is not NAME=VALUE");
        const std::string name = item.substr(0, eq);
        const std::string value = item.substr(eq + 1);
        char* endp = nullptr;
        const double v = std::strtod(value.c_str(), &endp);
        const int k = jointSlot(model, name, seen, flag);
        if (endp == value.c_str() || *endp != '\0')
            throw InputError(flag + ": value '" + value + "' of joint '" + name + "' is not a number");
        if (!std::isfinite(v))
            throw InputError(flag + ": value of joint '" + name + "' is not finite");
        q[k] = v;
    }
}

void assignJointValues(const Model& model, const std::vector<std::pair<std::string, double>>& values,
                       Eigen::VectorXd& q, const std::string& flag)
{
    if (q.size() != model.nq)
        q = model.homeConfiguration();
    std::set<std::string> seen;
    for (const auto& [name, v] : values)
    {
        const int k = jointSlot(model, name, seen, flag);
        if (!std::isfinite(v))
            throw InputError(flag + ": value of joint '" + name + "' is not finite");
        q[k] = v;
    }
}

}  // namespace throwkit::robots
