// URDF (urdfdom) + SRDF (tinyxml2) -> Model.
//
// urdfdom reports most errors only through console_bridge with little context, and accepts some inputs a planner
// must refuse (NaN values, lower > upper). So the XML is first validated here with tinyxml2, with messages that
// name the file, the element, its line and why; then urdfdom builds the tree that the Model is made from.
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace throwkit::robots
{
namespace
{

std::string readFile(const std::string& path, const char* what)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw InputError(std::string(what) + " file '" + path + "' does not exist");
    if (fs::is_directory(path, ec))
        throw InputError(std::string(what) + " path '" + path + "' is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(std::string(what) + " file '" + path + "' cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// 64-bit FNV-1a: a content hash that identifies a model (not a security hash).
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull)
{
    for (unsigned char c : bytes)
    {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex64(std::uint64_t v)
{
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4)
        s[static_cast<size_t>(i)] = digits[v & 0xf];
    return s;
}

struct XmlContext
{
    std::string label;  // file name for messages
    std::string where(const tinyxml2::XMLElement* e) const
    {
        return label + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
    }
};

/// Parse exactly `n` finite numbers from an attribute. Absent attribute -> `fallback` is kept.
void parseNumbers(const XmlContext& ctx, const tinyxml2::XMLElement* e, const char* attr, double* out, int n,
                  bool required = false)
{
    const char* text = e->Attribute(attr);
    if (!text)
    {
        if (required)
            throw InputError(ctx.where(e) + " is missing the attribute '" + attr + "'");
        return;
    }
    std::istringstream ss(text);
    ss.imbue(std::locale::classic());
    for (int i = 0; i < n; ++i)
    {
        std::string token;
        if (!(ss >> token))
            throw InputError(ctx.where(e) + " attribute " + attr + "=\"" + text + "\" needs " + std::to_string(n) +
                             " numbers");
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0')
            throw InputError(ctx.where(e) + " attribute " + attr + "=\"" + text + "\": '" + token +
                             "' is not a number");
        if (!std::isfinite(v))
            throw InputError(ctx.where(e) + " attribute " + attr + "=\"" + text + "\": value is not finite");
        out[i] = v;
    }
    std::string extra;
    if (ss >> extra)
        throw InputError(ctx.where(e) + " attribute " + attr + "=\"" + text + "\" has more than " +
                         std::to_string(n) + " numbers");
}

/// <inertial>: a <mass> >= 0 (0 is legal: fixed and dummy links) and, when given, an <inertia> with its six
/// values that is physically possible: principal moments >= 0 that satisfy the triangle inequality
/// (each <= the sum of the other two), up to a relative rounding tolerance. All-zero inertia is legal.
void validateInertial(const XmlContext& ctx, const tinyxml2::XMLElement* inertial, const std::string& link)
{
    auto* mass = inertial->FirstChildElement("mass");
    if (!mass)
        throw InputError(ctx.where(inertial) + " of link '" + link + "' has no <mass>");
    double m = 0;
    parseNumbers(ctx, mass, "value", &m, 1, true);
    if (m < 0)
        throw InputError(ctx.where(mass) + " of link '" + link + "' is negative");
    if (auto* o = inertial->FirstChildElement("origin"))
    {
        double v[3];
        parseNumbers(ctx, o, "xyz", v, 3);
        parseNumbers(ctx, o, "rpy", v, 3);
    }
    auto* in = inertial->FirstChildElement("inertia");
    if (!in)
        return;  // urdfdom takes a zero inertia
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    double v[6];
    for (int k = 0; k < 6; ++k)
        parseNumbers(ctx, in, names[k], &v[k], 1, true);
    Eigen::Matrix3d I;
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    const double tol = 1e-6 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]));  // p ascending
    for (int k : {0, 3, 5})
        if (v[k] < -tol)
            throw InputError(ctx.where(in) + " of link '" + link + "': " + names[k] + "=" + in->Attribute(names[k]) +
                             " is negative (a moment of inertia is >= 0)");
    auto moments = [&] {
        std::ostringstream ss;
        ss.precision(6);
        ss << p[0] << ", " << p[1] << ", " << p[2];
        return ss.str();
    };
    if (p[0] < -tol)
        throw InputError(ctx.where(in) + " of link '" + link + "' is not positive semi-definite: its principal "
                         "moments are " + moments() + " (the products of inertia are too large for the moments)");
    if (p[0] + p[1] < p[2] - tol)
        throw InputError(ctx.where(in) + " of link '" + link + "' violates the triangle inequality: its principal "
                         "moments " + moments() + " have the largest above the sum of the other two (no rigid body "
                         "has this inertia)");
}

/// A <collision> must hold a <geometry> with exactly one shape that throwkit can check: box, cylinder, sphere or
/// mesh (with a file name). urdfdom silently drops the others, which would leave the link unchecked.
void validateCollisionShape(const XmlContext& ctx, const tinyxml2::XMLElement* collision,
                            const tinyxml2::XMLElement* geometry, const std::string& link)
{
    if (!geometry)
        throw InputError(ctx.where(collision) + " of link '" + link + "' has no <geometry> (remove the <collision> "
                         "if the link should not collide)");
    int shapes = 0;
    for (auto* s = geometry->FirstChildElement(); s; s = s->NextSiblingElement())
    {
        const std::string shape = s->Name();
        if (shape != "box" && shape != "cylinder" && shape != "sphere" && shape != "mesh")
            throw InputError(ctx.where(s) + " in the <collision> of link '" + link + "' is not a shape throwkit "
                             "can check (box, cylinder, sphere or mesh)");
        ++shapes;
    }
    if (shapes == 0)
        throw InputError(ctx.where(geometry) + " in the <collision> of link '" + link + "' is empty (expected one "
                         "of box, cylinder, sphere, mesh)");
    if (shapes > 1)
        throw InputError(ctx.where(geometry) + " in the <collision> of link '" + link + "' has " +
                         std::to_string(shapes) + " shapes; a <geometry> holds one (use one <collision> per shape)");
    if (auto* m = geometry->FirstChildElement("mesh"))
        if (const char* f = m->Attribute("filename"); f && !*f)
            throw InputError(ctx.where(m) + " of link '" + link + "' has an empty 'filename'");
}

/// Structural and numeric validation of a URDF document, before urdfdom sees it.
void validateUrdf(const tinyxml2::XMLDocument& doc, const XmlContext& ctx)
{
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (!robot)
        throw InputError(ctx.label + ": no <robot> root element");
    if (!robot->Attribute("name"))
        throw InputError(ctx.where(robot) + " has no 'name' attribute");

    std::set<std::string> linkNames;
    for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    {
        const char* name = l->Attribute("name");
        if (!name || !*name)
            throw InputError(ctx.where(l) + " has no 'name' attribute");
        if (!linkNames.insert(name).second)
            throw InputError(ctx.where(l) + " duplicate link name '" + std::string(name) + "'");
        if (auto* inertial = l->FirstChildElement("inertial"))
            validateInertial(ctx, inertial, name);
        for (const char* tag : {"collision", "visual"})
            for (auto* c = l->FirstChildElement(tag); c; c = c->NextSiblingElement(tag))
            {
                if (auto* o = c->FirstChildElement("origin"))
                {
                    double v[3];
                    parseNumbers(ctx, o, "xyz", v, 3);
                    parseNumbers(ctx, o, "rpy", v, 3);
                }
                auto* g = c->FirstChildElement("geometry");
                // A link without <collision> never collides; a <collision> must say with what. Visuals are not
                // used by throwkit: one without a usable shape is skipped (its numbers are still checked).
                if (std::string(tag) == "collision")
                    validateCollisionShape(ctx, c, g, name);
                if (!g)
                    continue;
                if (auto* b = g->FirstChildElement("box"))
                {
                    double v[3];
                    parseNumbers(ctx, b, "size", v, 3, true);
                    if (v[0] < 0 || v[1] < 0 || v[2] < 0)
                        throw InputError(ctx.where(b) + " of link '" + name + "' has a negative size");
                }
                if (auto* cy = g->FirstChildElement("cylinder"))
                {
                    double r = 0, len = 0;
                    parseNumbers(ctx, cy, "radius", &r, 1, true);
                    parseNumbers(ctx, cy, "length", &len, 1, true);
                    if (r < 0 || len < 0)
                        throw InputError(ctx.where(cy) + " of link '" + name + "' has a negative size");
                }
                if (auto* s = g->FirstChildElement("sphere"))
                {
                    double r = 0;
                    parseNumbers(ctx, s, "radius", &r, 1, true);
                    if (r < 0)
                        throw InputError(ctx.where(s) + " of link '" + name + "' has a negative radius");
                }
                if (auto* m = g->FirstChildElement("mesh"))
                {
                    if (!m->Attribute("filename"))
                        throw InputError(ctx.where(m) + " of link '" + name + "' has no 'filename'");
                    double v[3];
                    parseNumbers(ctx, m, "scale", v, 3);
                }
            }
    }
    if (linkNames.empty())
        throw InputError(ctx.label + ": the robot has no <link>");

    std::set<std::string> jointNames;
    std::map<std::string, std::string> parentOf;      // child link -> joint name
    std::map<std::string, std::string> parentLinkOf;  // child link -> parent link
    std::set<std::string> children;
    std::map<std::string, const tinyxml2::XMLElement*> jointElements;
    for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    {
        const char* name = j->Attribute("name");
        if (!name || !*name)
            throw InputError(ctx.where(j) + " has no 'name' attribute");
        const std::string jn = name;
        if (!jointNames.insert(jn).second)
            throw InputError(ctx.where(j) + " duplicate joint name '" + jn + "'");
        jointElements[jn] = j;
        const char* type = j->Attribute("type");
        const std::string t = type ? type : "";
        static const std::set<std::string> known = {"revolute", "continuous", "prismatic", "fixed", "floating",
                                                    "planar"};
        if (!known.count(t))
            throw InputError(ctx.where(j) + " joint '" + jn + "' has unknown type '" + t + "'");
        if (t == "floating" || t == "planar")
            throw InputError(ctx.where(j) + " joint '" + jn + "' is of type '" + t +
                             "', which throwkit does not support (the floating base is given separately)");
        auto* parent = j->FirstChildElement("parent");
        auto* child = j->FirstChildElement("child");
        if (!parent || !parent->Attribute("link"))
            throw InputError(ctx.where(j) + " joint '" + jn + "' has no <parent link=...>");
        if (!child || !child->Attribute("link"))
            throw InputError(ctx.where(j) + " joint '" + jn + "' has no <child link=...>");
        for (const char* tag : {"parent", "child"})
            if (j->FirstChildElement(tag)->NextSiblingElement(tag))
                throw InputError(ctx.where(j) + " joint '" + jn + "' has more than one <" + tag +
                                 "> (a joint has one of each)");
        const std::string p = parent->Attribute("link"), c = child->Attribute("link");
        if (!linkNames.count(p))
            throw InputError(ctx.where(j) + " joint '" + jn + "' names parent link '" + p + "', which does not exist");
        if (!linkNames.count(c))
            throw InputError(ctx.where(j) + " joint '" + jn + "' names child link '" + c + "', which does not exist");
        if (p == c)
            throw InputError(ctx.where(j) + " joint '" + jn + "' connects link '" + p + "' to itself");
        if (parentOf.count(c))
            throw InputError(ctx.where(j) + " link '" + c + "' has two parent joints ('" + parentOf[c] + "' and '" +
                             jn + "')");
        parentOf[c] = jn;
        parentLinkOf[c] = p;
        if (auto* o = j->FirstChildElement("origin"))
        {
            double v[3];
            parseNumbers(ctx, o, "xyz", v, 3);
            parseNumbers(ctx, o, "rpy", v, 3);
        }
        if (auto* a = j->FirstChildElement("axis"))
        {
            double v[3] = {1, 0, 0};
            parseNumbers(ctx, a, "xyz", v, 3);
            if (t != "fixed" && std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < 1e-12)
                throw InputError(ctx.where(a) + " joint '" + jn + "' has a zero axis");
        }
        auto* limit = j->FirstChildElement("limit");
        if ((t == "revolute" || t == "prismatic") && !limit)
            throw InputError(ctx.where(j) + " joint '" + jn + "' of type " + t + " needs a <limit> element");
        if (limit)
        {
            double lo = 0, hi = 0, vel = 0, eff = 0;
            parseNumbers(ctx, limit, "lower", &lo, 1);
            parseNumbers(ctx, limit, "upper", &hi, 1);
            parseNumbers(ctx, limit, "velocity", &vel, 1);
            parseNumbers(ctx, limit, "effort", &eff, 1);
            if (t != "continuous" && lo > hi)
                throw InputError(ctx.where(limit) + " joint '" + jn + "' has lower limit " + std::to_string(lo) +
                                 " > upper limit " + std::to_string(hi));
            if (vel < 0 || eff < 0)
                throw InputError(ctx.where(limit) + " joint '" + jn + "' has a negative velocity or effort limit");
        }
        if (auto* m = j->FirstChildElement("mimic"))
        {
            if (!m->Attribute("joint"))
                throw InputError(ctx.where(m) + " joint '" + jn + "' mimics no joint (attribute 'joint' missing)");
            double v = 0;
            parseNumbers(ctx, m, "multiplier", &v, 1);
            parseNumbers(ctx, m, "offset", &v, 1);
        }
    }
    for (auto& [jn, j] : jointElements)
        if (auto* m = j->FirstChildElement("mimic"))
        {
            const std::string target = m->Attribute("joint");
            if (!jointElements.count(target))
                throw InputError(ctx.where(m) + " joint '" + jn + "' mimics joint '" + target +
                                 "', which does not exist");
        }

    int roots = 0;
    std::string rootName;
    for (const auto& l : linkNames)
        if (!parentOf.count(l))
        {
            ++roots;
            rootName = l;
        }
    if (roots == 0)
        throw InputError(ctx.label + ": the joints form a cycle (every link has a parent)");
    if (roots > 1)
    {
        std::string names;
        int shown = 0;
        for (const auto& l : linkNames)
            if (!parentOf.count(l) && shown++ < 4)
                names += (names.empty() ? "'" : ", '") + l + "'";
        throw InputError(ctx.label + ": the model has " + std::to_string(roots) +
                         " root links (" + names + "); a URDF must be one tree");
    }
    // One root, one parent each: a link that does not reach the root sits on a cycle (urdfdom would accept it
    // and leak the cycle's links).
    std::set<std::string> reachesRoot{rootName};
    for (const auto& l : linkNames)
    {
        std::vector<std::string> path;
        std::string at = l;
        while (!reachesRoot.count(at))
        {
            path.push_back(at);
            if (path.size() > linkNames.size())
                throw InputError(ctx.where(jointElements.at(parentOf.at(l))) + " joint '" + parentOf.at(l) +
                                 "': the joints form a cycle through link '" + l + "' (it is not connected to the "
                                 "root link '" + rootName + "')");
            at = parentLinkOf.at(at);
        }
        reachesRoot.insert(path.begin(), path.end());
    }
}

std::vector<std::string> splitPathList(const char* env)
{
    std::vector<std::string> out;
    if (!env)
        return out;
    std::string s = env;
    size_t start = 0;
    while (start <= s.size())
    {
        size_t end = s.find(':', start);
        if (end == std::string::npos)
            end = s.size();
        if (end > start)
            out.push_back(s.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

/// Resolve a mesh URI: package://PKG/rest, file://abs, absolute or relative to the URDF folder.
/// Returns an empty string when nothing on the search path has the file.
std::string resolveMesh(const std::string& uri, const std::string& baseDir, const LoadOptions& options)
{
    std::error_code ec;
    const std::string pkgPrefix = "package://";
    const std::string filePrefix = "file://";
    if (uri.rfind(filePrefix, 0) == 0)
    {
        std::string p = uri.substr(filePrefix.size());
        return fs::exists(p, ec) ? p : "";
    }
    if (uri.rfind(pkgPrefix, 0) == 0)
    {
        const std::string rest = uri.substr(pkgPrefix.size());
        const size_t slash = rest.find('/');
        const std::string pkg = rest.substr(0, slash);
        const std::string sub = slash == std::string::npos ? "" : rest.substr(slash + 1);
        std::vector<std::string> roots = options.packagePaths;
        for (auto& p : splitPathList(std::getenv("ROS_PACKAGE_PATH")))
            roots.push_back(p);
        // Each root may be the package itself or a folder holding it.
        for (const auto& r : roots)
        {
            for (const fs::path& cand : {fs::path(r) / pkg / sub, fs::path(r) / sub})
                if (fs::exists(cand, ec) && (fs::path(r).filename() == pkg || cand == fs::path(r) / pkg / sub))
                    return cand.string();
        }
        // The model's own folder and its parents: a parent named PKG is the package root.
        if (!baseDir.empty())
        {
            fs::path dir = fs::absolute(baseDir, ec);
            for (; !dir.empty(); dir = dir.parent_path())
            {
                if (dir.filename() == pkg && fs::exists(dir / sub, ec))
                    return (dir / sub).string();
                if (fs::exists(dir / pkg / sub, ec))
                    return (dir / pkg / sub).string();
                if (dir == dir.root_path())
                    break;
            }
        }
        return "";
    }
    fs::path p(uri);
    if (p.is_relative() && !baseDir.empty())
        p = fs::path(baseDir) / p;
    return fs::exists(p, ec) ? p.string() : "";
}

Transform toTransform(const urdf::Pose& pose)
{
    Transform t;
    t.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    t.rotation = q.normalized().toRotationMatrix();
    return t;
}

void parseSrdf(Model& model, const std::string& srdfXml, const std::string& label)
{
    tinyxml2::XMLDocument doc;
    if (doc.Parse(srdfXml.c_str(), srdfXml.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(label + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " +
                         std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
    XmlContext ctx{label};
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (!robot)
        throw InputError(label + ": no <robot> root element");
    const char* robotName = robot->Attribute("name");
    if (!robotName)
        throw InputError(ctx.where(robot) + " has no 'name' attribute (it must name the URDF's robot, '" +
                         model.name + "')");
    if (model.name != robotName)
        throw InputError(ctx.where(robot) + " names robot '" + std::string(robotName) + "', but the URDF is robot '" +
                         model.name + "' (the SRDF was written for another model)");

    // Groups may refer to groups defined later: collect elements first.
    std::map<std::string, const tinyxml2::XMLElement*> groupElements;
    std::vector<std::string> groupOrder;
    for (auto* g = robot->FirstChildElement("group"); g; g = g->NextSiblingElement("group"))
    {
        const char* name = g->Attribute("name");
        if (!name || !*name)
            throw InputError(ctx.where(g) + " has no 'name' attribute");
        if (groupElements.count(name))
            throw InputError(ctx.where(g) + " duplicate group '" + std::string(name) + "'");
        groupElements[name] = g;
        groupOrder.push_back(name);
    }
    std::map<std::string, Group> built;
    std::set<std::string> inProgress;
    std::function<const Group&(const std::string&, const tinyxml2::XMLElement*)> build =
        [&](const std::string& name, const tinyxml2::XMLElement* from) -> const Group& {
        auto done = built.find(name);
        if (done != built.end())
            return done->second;
        auto it = groupElements.find(name);
        if (it == groupElements.end())
            throw InputError(ctx.where(from) + " names group '" + name + "', which does not exist");
        if (!inProgress.insert(name).second)
            throw InputError(ctx.where(it->second) + " group '" + name + "' contains itself");
        Group g;
        g.name = name;
        std::set<int> seen;
        auto addQ = [&](int jointIdx) {
            const Joint& j = model.joints[static_cast<size_t>(jointIdx)];
            if (j.moves() && !j.mimic && seen.insert(j.qIndex).second)
                g.qIndices.push_back(j.qIndex);
        };
        for (auto* e = it->second->FirstChildElement(); e; e = e->NextSiblingElement())
        {
            const std::string tag = e->Name();
            if (tag == "joint")
            {
                const char* jn = e->Attribute("name");
                const int j = jn ? model.jointIndex(jn) : -1;
                if (j < 0)
                    throw InputError(ctx.where(e) + " in group '" + name + "' names joint '" +
                                     std::string(jn ? jn : "") + "', which is not in the URDF");
                addQ(j);
            }
            else if (tag == "link")
            {
                const char* ln = e->Attribute("name");
                if (!ln || model.linkIndex(ln) < 0)
                    throw InputError(ctx.where(e) + " in group '" + name + "' names link '" +
                                     std::string(ln ? ln : "") + "', which is not in the URDF");
                g.links.push_back(ln);
            }
            else if (tag == "chain")
            {
                const char* base = e->Attribute("base_link");
                const char* tip = e->Attribute("tip_link");
                const int b = base ? model.linkIndex(base) : -1;
                const int t = tip ? model.linkIndex(tip) : -1;
                if (b < 0 || t < 0)
                    throw InputError(ctx.where(e) + " in group '" + name + "' names link '" +
                                     std::string(b < 0 ? (base ? base : "") : (tip ? tip : "")) +
                                     "', which is not in the URDF");
                std::vector<int> path;
                int l = t;
                while (l != b && l > 0)
                {
                    path.push_back(l);
                    l = model.links[static_cast<size_t>(l)].parent;
                }
                if (l != b)
                    throw InputError(ctx.where(e) + " in group '" + name + "': link '" + std::string(base) +
                                     "' is not an ancestor of '" + std::string(tip) + "'");
                for (auto r = path.rbegin(); r != path.rend(); ++r)
                {
                    addQ(*r);
                    g.links.push_back(model.links[static_cast<size_t>(*r)].name);
                }
                g.tipLink = tip;
            }
            else if (tag == "group")
            {
                const char* sub = e->Attribute("name");
                const Group& s = build(sub ? sub : "", e);
                for (int k : s.qIndices)
                    if (seen.insert(k).second)
                        g.qIndices.push_back(k);
                g.links.insert(g.links.end(), s.links.begin(), s.links.end());
                if (!s.tipLink.empty())
                    g.tipLink = s.tipLink;
            }
        }
        inProgress.erase(name);
        return built[name] = g;
    };
    for (const auto& name : groupOrder)
        model.groups.push_back(build(name, groupElements[name]));

    for (auto* s = robot->FirstChildElement("group_state"); s; s = s->NextSiblingElement("group_state"))
    {
        const char* name = s->Attribute("name");
        if (!name || !*name)
            throw InputError(ctx.where(s) + " has no 'name' attribute");
        const char* group = s->Attribute("group");
        if (!group || !*group)
            throw InputError(ctx.where(s) + " group_state '" + std::string(name) + "' has no 'group' attribute");
        if (!groupElements.count(group))
            throw InputError(ctx.where(s) + " group_state '" + std::string(name) + "' names group '" + group +
                             "', which is not defined in the SRDF");
        auto it = model.namedStates.find(name);
        if (it == model.namedStates.end())
            it = model.namedStates.emplace(name, model.neutralConfiguration()).first;
        for (auto* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
        {
            const char* jn = j->Attribute("name");
            const int k = jn ? model.qIndex(jn) : -1;
            if (k < 0)
                throw InputError(ctx.where(j) + " in group_state '" + std::string(name) + "' names joint '" +
                                 std::string(jn ? jn : "") + "', which is not an actuated joint of the URDF");
            double v = 0;
            parseNumbers(ctx, j, "value", &v, 1, true);
            if (v < model.lowerLimits[k] - 1e-9 || v > model.upperLimits[k] + 1e-9)
                throw InputError(ctx.where(j) + " in group_state '" + std::string(name) + "': " + jn + "=" +
                                 std::to_string(v) + " is outside its limits [" +
                                 std::to_string(model.lowerLimits[k]) + ", " + std::to_string(model.upperLimits[k]) +
                                 "]");
            it->second[k] = v;
        }
    }

    for (auto* d = robot->FirstChildElement("disable_collisions"); d; d = d->NextSiblingElement("disable_collisions"))
    {
        const char* a = d->Attribute("link1");
        const char* b = d->Attribute("link2");
        for (const char* l : {a, b})
            if (!l || model.linkIndex(l) < 0)
                throw InputError(ctx.where(d) + " names link '" + std::string(l ? l : "") +
                                 "', which is not in the URDF");
        model.disabledCollisions.emplace_back(a, b);
        const char* reason = d->Attribute("reason");
        model.disabledReasons.emplace_back(reason ? reason : "");
    }
}

}  // namespace

Model loadModelFromStrings(const std::string& urdfXml, const std::string& srdfXml, const std::string& baseDir,
                           const LoadOptions& options, const std::string& urdfLabel, const std::string& srdfLabel)
{
    tinyxml2::XMLDocument doc;
    if (doc.Parse(urdfXml.c_str(), urdfXml.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(urdfLabel + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " +
                         std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
    XmlContext ctx{urdfLabel};
    validateUrdf(doc, ctx);

    // urdfdom prints its own diagnostics through console_bridge; ours are more precise, so silence it.
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    urdf::ModelInterfaceSharedPtr urdf;
    try
    {
        urdf = urdf::parseURDF(urdfXml);
    }
    catch (const std::exception& e)
    {
        throw InputError(urdfLabel + ": urdfdom rejected the model: " + e.what());
    }
    if (!urdf || !urdf->getRoot())
        throw InputError(urdfLabel + ": urdfdom could not build the kinematic tree");
    Model model;
    model.name = urdf->getName();
    // Depth-first, children in the order urdfdom lists them: parents always precede children.
    std::vector<urdf::LinkConstSharedPtr> order;
    std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& l) {
        order.push_back(l);
        for (const auto& c : l->child_links)
            visit(c);
    };
    visit(urdf->getRoot());
    std::map<std::string, int> index;
    for (size_t i = 0; i < order.size(); ++i)
        index[order[i]->name] = static_cast<int>(i);
    // The checks above read the file with tinyxml2, urdfdom reads it with TinyXML 1, and the two can disagree on
    // broken bytes (TinyXML 1 takes a UTF-8 lead byte and the '<' after it as one character, so the next tag
    // becomes text). Use urdfdom's tree only if it holds every link urdfdom read: one it left out sits on a
    // joint cycle, whose shared_ptrs (Link::child_links) would never be freed, so break them before refusing.
    if (order.size() != urdf->links_.size())
    {
        std::string missing;
        for (const auto& [name, link] : urdf->links_)
        {
            if (missing.empty() && !index.count(name))
                missing = name;
            link->child_links.clear();
            link->child_joints.clear();
            link->parent_joint.reset();
        }
        throw InputError(urdfLabel + ": as urdfdom reads the file, link '" + missing +
                         "' is not connected to the root link '" + order.front()->name +
                         "' (a joint cycle); look for stray non-ASCII bytes between the tags");
    }
    model.links.resize(order.size());
    model.joints.resize(order.size());

    for (size_t i = 0; i < order.size(); ++i)
    {
        const auto& ul = order[i];
        Link& link = model.links[i];
        link.name = ul->name;
        link.joint = i == 0 ? -1 : static_cast<int>(i);
        if (ul->inertial)
        {
            link.mass = ul->inertial->mass;
            const Transform io = toTransform(ul->inertial->origin);
            link.com = io.translation;
            Eigen::Matrix3d I;
            I << ul->inertial->ixx, ul->inertial->ixy, ul->inertial->ixz, ul->inertial->ixy, ul->inertial->iyy,
                ul->inertial->iyz, ul->inertial->ixz, ul->inertial->iyz, ul->inertial->izz;
            link.inertia = io.rotation * I * io.rotation.transpose();
        }
        for (const auto& c : ul->collision_array)
        {
            if (!c || !c->geometry)
                continue;
            CollisionGeometry g;
            g.origin = toTransform(c->origin);
            switch (c->geometry->type)
            {
                case urdf::Geometry::BOX: {
                    auto* b = static_cast<const urdf::Box*>(c->geometry.get());
                    g.shape = CollisionGeometry::Shape::Box;
                    g.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
                    break;
                }
                case urdf::Geometry::CYLINDER: {
                    auto* cy = static_cast<const urdf::Cylinder*>(c->geometry.get());
                    g.shape = CollisionGeometry::Shape::Cylinder;
                    g.radius = cy->radius;
                    g.length = cy->length;
                    break;
                }
                case urdf::Geometry::SPHERE: {
                    auto* s = static_cast<const urdf::Sphere*>(c->geometry.get());
                    g.shape = CollisionGeometry::Shape::Sphere;
                    g.radius = s->radius;
                    break;
                }
                case urdf::Geometry::MESH: {
                    auto* m = static_cast<const urdf::Mesh*>(c->geometry.get());
                    g.shape = CollisionGeometry::Shape::Mesh;
                    g.meshUri = m->filename;
                    g.meshFile = resolveMesh(m->filename, baseDir, options);
                    g.meshScale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
                    break;
                }
            }
            link.collisions.push_back(g);
        }
        if (i == 0)
            continue;
        const auto& uj = ul->parent_joint;
        Joint& joint = model.joints[i];
        joint.name = uj->name;
        joint.parentLink = index.at(uj->parent_link_name);
        joint.childLink = static_cast<int>(i);
        link.parent = joint.parentLink;
        model.links[static_cast<size_t>(joint.parentLink)].children.push_back(static_cast<int>(i));
        joint.origin = toTransform(uj->parent_to_joint_origin_transform);
        joint.originRotationIsIdentity = joint.origin.rotation.isIdentity(0.0);
        switch (uj->type)
        {
            case urdf::Joint::REVOLUTE: joint.type = JointType::Revolute; break;
            case urdf::Joint::CONTINUOUS: joint.type = JointType::Continuous; break;
            case urdf::Joint::PRISMATIC: joint.type = JointType::Prismatic; break;
            default: joint.type = JointType::Fixed; break;
        }
        Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (joint.moves())
            axis.normalize();
        else
            axis = Eigen::Vector3d::UnitZ();
        joint.axis = axis;
        joint.axisKind = AxisKind::General;
        if (axis == Eigen::Vector3d::UnitX())
            joint.axisKind = AxisKind::X;
        else if (axis == Eigen::Vector3d::UnitY())
            joint.axisKind = AxisKind::Y;
        else if (axis == Eigen::Vector3d::UnitZ())
            joint.axisKind = AxisKind::Z;
        if (joint.type == JointType::Continuous)
        {
            joint.lower = -std::numeric_limits<double>::infinity();
            joint.upper = std::numeric_limits<double>::infinity();
        }
        else if (uj->limits && joint.moves())
        {
            joint.lower = uj->limits->lower;
            joint.upper = uj->limits->upper;
        }
        if (uj->limits)
        {
            joint.velocity = uj->limits->velocity;
            joint.effort = uj->limits->effort;
        }
        if (uj->mimic && joint.moves())
        {
            joint.mimic = true;
            joint.multiplier = uj->mimic->multiplier;
            joint.offset = uj->mimic->offset;
        }
    }
    model.rebuildIndex();

    // Configuration entries: actuated non-mimic joints in topological order.
    for (size_t i = 1; i < model.joints.size(); ++i)
    {
        Joint& j = model.joints[i];
        if (j.moves() && !j.mimic)
        {
            j.qIndex = model.nq++;
            model.qJoint.push_back(static_cast<int>(i));
        }
    }
    // Mimic joints take the configuration index of the joint they follow (chains of mimics are resolved).
    for (size_t i = 1; i < model.joints.size(); ++i)
    {
        Joint& j = model.joints[i];
        if (!j.mimic)
            continue;
        double mult = j.multiplier, off = j.offset;
        int target = model.jointIndex(order[i]->parent_joint->mimic->joint_name);
        std::set<int> visited{static_cast<int>(i)};
        while (target >= 0 && model.joints[static_cast<size_t>(target)].mimic)
        {
            if (!visited.insert(target).second)
                throw InputError(urdfLabel + ": mimic joints form a cycle through joint '" + j.name + "'");
            const Joint& t = model.joints[static_cast<size_t>(target)];
            // v = m1 * (m2 * q + o2) + o1
            off += mult * t.offset;
            mult *= t.multiplier;
            target = model.jointIndex(order[static_cast<size_t>(target)]->parent_joint->mimic->joint_name);
        }
        if (target < 0 || !model.joints[static_cast<size_t>(target)].moves())
            throw InputError(urdfLabel + ": joint '" + j.name + "' mimics a joint that is fixed or missing");
        j.qIndex = model.joints[static_cast<size_t>(target)].qIndex;
        j.multiplier = mult;
        j.offset = off;
    }
    model.lowerLimits.resize(model.nq);
    model.upperLimits.resize(model.nq);
    model.velocityLimits.resize(model.nq);
    model.effortLimits.resize(model.nq);
    for (int k = 0; k < model.nq; ++k)
    {
        const Joint& j = model.joints[static_cast<size_t>(model.qJoint[static_cast<size_t>(k)])];
        model.lowerLimits[k] = j.lower;
        model.upperLimits[k] = j.upper;
        model.velocityLimits[k] = j.velocity;
        model.effortLimits[k] = j.effort;
    }
    for (const auto& l : model.links)
        model.totalMass += l.mass;

    if (!srdfXml.empty())
        parseSrdf(model, srdfXml, srdfLabel);

    std::uint64_t h = fnv1a(urdfXml);
    h = fnv1a(std::string(1, '\0') + srdfXml, h);
    model.contentHash = hex64(h);
    return model;
}

Model loadModel(const std::string& urdfPath, const std::string& srdfPath, const LoadOptions& options)
{
    const std::string urdfXml = readFile(urdfPath, "URDF");
    std::string srdf = srdfPath;
    if (srdf.empty() && options.findSrdfBesideUrdf)
    {
        const fs::path p(urdfPath);
        std::error_code ec;
        for (const fs::path& cand : {fs::path(p).replace_extension(".srdf"),
                                     p.parent_path().parent_path() / "srdf" / p.filename().replace_extension(".srdf")})
            if (fs::exists(cand, ec))
            {
                srdf = cand.string();
                break;
            }
    }
    const std::string srdfXml = srdf.empty() ? std::string() : readFile(srdf, "SRDF");
    std::error_code ec;
    const std::string baseDir = fs::absolute(fs::path(urdfPath), ec).parent_path().string();
    Model model = loadModelFromStrings(urdfXml, srdfXml, baseDir, options, urdfPath, srdf.empty() ? "" : srdf);
    model.sourcePath = urdfPath;
    model.srdfPath = srdf;
    return model;
}

std::string defaultRobotPath()
{
    const char* env = std::getenv("THROWKIT_DATA_DIR");
    std::vector<std::string> candidates;
    if (env && *env)
        candidates.push_back(std::string(env) + "/hubo_khr4/hubo_khr4.urdf");
    candidates.push_back(std::string(THROWKIT_SOURCE_DATA_DIR) + "/hubo_khr4/hubo_khr4.urdf");
    candidates.push_back(std::string(THROWKIT_INSTALL_DATA_DIR) + "/hubo_khr4/hubo_khr4.urdf");
    std::error_code ec;
    for (const auto& c : candidates)
        if (fs::exists(c, ec))
            return c;
    throw InputError("the default robot model (hubo_khr4.urdf) was not found; looked in " + candidates.front() +
                     (candidates.size() > 1 ? " and " + candidates.back() : std::string()) +
                     "; pass --robot PATH or set THROWKIT_DATA_DIR");
}

}  // namespace throwkit::robots
