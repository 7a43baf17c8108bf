// `throwkit robot info`, `throwkit fk`, `throwkit jacobian`.
#include "commands.hpp"
#include "common.hpp"

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace throwkit::cli
{
namespace
{

nlohmann::json limitJson(double v)
{
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json poseJson(const robots::Transform& T)
{
    const Eigen::Quaterniond q(T.rotation);
    return {{"position", {T.translation.x(), T.translation.y(), T.translation.z()}},
            {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

robots::Transform parseBase(const std::string& text)
{
    if (text.empty())
        return {};
    const auto v = parseNumberList(text, 7, "--base");
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (q.norm() < 1e-9)
        throw InputError("--base: the quaternion (qw,qx,qy,qz) has zero norm");
    return robots::Transform::fromPositionQuaternion(Eigen::Vector3d(v[0], v[1], v[2]), q);
}

int requireLink(const robots::Model& model, const std::string& name, const std::string& flag)
{
    const int l = model.linkIndex(name);
    if (l < 0)
        throw InputError(flag + ": unknown link '" + name + "' (see `throwkit robot info --json`)");
    return l;
}

}  // namespace

void registerRobotCommands(CLI::App& app)
{
    // robot info
    auto* robot = app.add_subcommand("robot", "robot model commands");
    robot->require_subcommand(1);
    auto infoOpts = std::make_shared<RobotOptions>();
    auto infoJson = std::make_shared<bool>(false);
    auto* info = robot->add_subcommand("info", "summary of the robot model: joints, limits, links, mass, groups");
    addRobotOptions(info, *infoOpts);
    info->add_flag("--json", *infoJson, "print one JSON object on stdout");
    info->callback([infoOpts, infoJson]() {
        const robots::Model model = loadRobot(*infoOpts);
        nlohmann::json joints = nlohmann::json::array();
        for (int k = 0; k < model.nq; ++k)
        {
            const auto& j = model.joints[static_cast<size_t>(model.qJoint[static_cast<size_t>(k)])];
            joints.push_back({{"name", j.name},
                              {"type", robots::toString(j.type)},
                              {"lower", limitJson(j.lower)},
                              {"upper", limitJson(j.upper)},
                              {"velocity", j.velocity},
                              {"effort", j.effort}});
        }
        nlohmann::json groups = nlohmann::json::object();
        for (const auto& g : model.groups)
        {
            nlohmann::json names = nlohmann::json::array();
            for (int k : g.qIndices)
                names.push_back(model.qName(k));
            groups[g.name] = names;
        }
        int mimic = 0, fixed = 0;
        for (size_t i = 1; i < model.joints.size(); ++i)
        {
            mimic += model.joints[i].mimic ? 1 : 0;
            fixed += model.joints[i].moves() ? 0 : 1;
        }
        nlohmann::json states = nlohmann::json::array();
        for (const auto& [name, q] : model.namedStates)
            states.push_back(name);
        const nlohmann::json out = {{"name", model.name},
                                    {"urdf", model.sourcePath},
                                    {"srdf", model.srdfPath},
                                    {"hash", model.contentHash},
                                    {"dof", model.nq},
                                    {"mimic_joints", mimic},
                                    {"fixed_joints", fixed},
                                    {"joints", joints},
                                    {"links", model.links.size()},
                                    {"root_link", model.links.front().name},
                                    {"mass", model.totalMass},
                                    {"groups", groups},
                                    {"states", states},
                                    {"disabled_collision_pairs", model.disabledCollisions.size()}};
        if (*infoJson)
        {
            printJson(out);
            return;
        }
        std::printf("robot %s (%s)\n", model.name.c_str(), model.sourcePath.c_str());
        std::printf("  %d actuated DOF (+%d mimic, %d fixed joints), %zu links, mass %.3f kg, root %s\n", model.nq,
                    mimic, fixed, model.links.size(), model.totalMass, model.links.front().name.c_str());
        std::printf("  %-12s %-10s %10s %10s %8s %8s\n", "joint", "type", "lower", "upper", "vel", "effort");
        for (const auto& j : joints)
            std::printf("  %-12s %-10s %10.4f %10.4f %8.3f %8.3f\n", j["name"].get<std::string>().c_str(),
                        j["type"].get<std::string>().c_str(), j["lower"].is_null() ? -INFINITY : j["lower"].get<double>(),
                        j["upper"].is_null() ? INFINITY : j["upper"].get<double>(), j["velocity"].get<double>(),
                        j["effort"].get<double>());
        for (const auto& g : model.groups)
            std::printf("  group %-16s %zu joints\n", g.name.c_str(), g.qIndices.size());
    });

    // fk
    struct FkArgs
    {
        RobotOptions robot;
        std::vector<std::string> links;
        std::string base;
        bool json = false;
    };
    auto fkArgs = std::make_shared<FkArgs>();
    auto* fk = app.add_subcommand("fk", "forward kinematics: world poses of links");
    addRobotOptions(fk, fkArgs->robot);
    addJointOptions(fk, fkArgs->robot);
    fk->add_option("--link", fkArgs->links, "link to report (repeatable; default: every link)");
    fk->add_option("--base", fkArgs->base, "world pose of the root link x,y,z,qw,qx,qy,qz (default: identity)");
    fk->add_flag("--json", fkArgs->json, "print one JSON object on stdout");
    fk->callback([fkArgs]() {
        const robots::Model model = loadRobot(fkArgs->robot);
        const Eigen::VectorXd q = jointsFromOptions(model, fkArgs->robot);
        const robots::Transform base = parseBase(fkArgs->base);
        std::vector<int> which;
        for (const auto& l : fkArgs->links)
            which.push_back(requireLink(model, l, "--link"));
        if (which.empty())
            for (size_t i = 0; i < model.links.size(); ++i)
                which.push_back(static_cast<int>(i));
        robots::Data data(model);
        robots::forwardKinematics(model, data, q, base);
        nlohmann::json links = nlohmann::json::object();
        for (int l : which)
            links[model.links[static_cast<size_t>(l)].name] = poseJson(data.linkPose[static_cast<size_t>(l)]);
        if (fkArgs->json)
        {
            printJson({{"links", links}});
            return;
        }
        for (int l : which)
        {
            const auto& T = data.linkPose[static_cast<size_t>(l)];
            const Eigen::Quaterniond qq(T.rotation);
            std::printf("%-16s p = [% .6f % .6f % .6f]  q(wxyz) = [% .6f % .6f % .6f % .6f]\n",
                        model.links[static_cast<size_t>(l)].name.c_str(), T.translation.x(), T.translation.y(),
                        T.translation.z(), qq.w(), qq.x(), qq.y(), qq.z());
        }
    });

    // jacobian
    struct JacArgs
    {
        RobotOptions robot;
        std::string link, group, base;
        bool json = false;
    };
    auto jacArgs = std::make_shared<JacArgs>();
    auto* jac = app.add_subcommand("jacobian", "6 x n geometric Jacobian of a link (world frame, linear rows first)");
    addRobotOptions(jac, jacArgs->robot);
    addJointOptions(jac, jacArgs->robot);
    jac->add_option("--link", jacArgs->link, "link whose origin the Jacobian is for")->required();
    jac->add_option("--group", jacArgs->group, "SRDF group giving the columns (default: every actuated joint)");
    jac->add_option("--base", jacArgs->base, "world pose of the root link x,y,z,qw,qx,qy,qz");
    jac->add_flag("--json", jacArgs->json, "print one JSON object on stdout");
    jac->callback([jacArgs]() {
        const robots::Model model = loadRobot(jacArgs->robot);
        const Eigen::VectorXd q = jointsFromOptions(model, jacArgs->robot);
        const int link = requireLink(model, jacArgs->link, "--link");
        robots::JointSubset subset = robots::JointSubset::all(model);
        if (!jacArgs->group.empty())
        {
            const robots::Group* g = model.group(jacArgs->group);
            if (!g)
                throw InputError("--group: unknown group '" + jacArgs->group + "'");
            subset = robots::JointSubset(model, g->qIndices);
        }
        robots::Data data(model);
        robots::forwardKinematics(model, data, q, parseBase(jacArgs->base));
        Eigen::MatrixXd J(6, subset.size());
        robots::computeJacobian(model, data, link, subset, J);
        nlohmann::json names = nlohmann::json::array();
        for (int k : subset.qIndices())
            names.push_back(model.qName(k));
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 6; ++r)
        {
            nlohmann::json row = nlohmann::json::array();
            for (int c = 0; c < J.cols(); ++c)
                row.push_back(J(r, c));
            rows.push_back(row);
        }
        if (jacArgs->json)
        {
            printJson({{"link", jacArgs->link}, {"joints", names}, {"jacobian", rows}});
            return;
        }
        std::printf("%-8s", "");
        for (const auto& n : names)
            std::printf(" %9s", n.get<std::string>().c_str());
        std::printf("\n");
        const char* rowNames[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
        for (int r = 0; r < 6; ++r)
        {
            std::printf("%-8s", rowNames[r]);
            for (int c = 0; c < J.cols(); ++c)
                std::printf(" % 9.5f", J(r, c));
            std::printf("\n");
        }
    });
}

}  // namespace throwkit::cli
