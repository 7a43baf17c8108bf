// throwkit CLI -- the files every throw command writes (see throw_export.hpp).
#include "throw_export.hpp"

#include "common.hpp"

#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace throwkit::cli
{
namespace
{

constexpr double kDeg = M_PI / 180.0;

/// hubo-read-trajectory column order (hubo-facts §5, HRT src/hubo-read-trajectory.c).
const char* kHuboTrajOrder[40] = {"RHY", "RHR", "RHP", "RKN", "RAP", "RAR", "LHY", "LHR", "LHP", "LKN",
                                  "LAP", "LAR", "RSP", "RSR", "RSY", "REB", "RWY", "RWR", "RWP", "LSP",
                                  "LSR", "LSY", "LEB", "LWY", "LWR", "LWP", "NKY", "NK1", "NK2", "WST",
                                  "RF1", "RF2", "RF3", "RF4", "RF5", "LF1", "LF2", "LF3", "LF4", "LF5"};

/// Draw the figures with Debian's matplotlib; a missing python is a warning, not an error. THROWKIT_NO_FIGURES=1
/// in the environment skips them (batch runs such as scripts/table1.py).
void drawFigures(const std::string& dir)
{
    if (const char* no = std::getenv("THROWKIT_NO_FIGURES"); no && std::string(no) == "1")
        return;
    const std::string script = std::string(THROWKIT_SOURCE_DIR) + "/scripts/plot_throw.py";
    std::error_code ec;
    if (!fs::exists(script, ec) || !fs::exists("/usr/bin/python3", ec))
    {
        std::cerr << "note: figures skipped (no /usr/bin/python3 or " << script << ")\n";
        return;
    }
    const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir + "' >&2";
    if (std::system(cmd.c_str()) != 0)
        std::cerr << "warning: drawing the figures failed (" << cmd << ")\n";
}

}  // namespace

nlohmann::json vec(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

nlohmann::json num(double v)
{
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void printChecks(const planners::PlanChecks& c)
{
    std::printf("checks: collision-free %s, position limits %s, velocity ratio %.3f (%s), torque ratio %.3f "
                "(%s), ZMP margin %.4f m, CoM margin %.4f m\n",
                c.selfCollisionFree ? "yes" : "NO", c.withinPositionLimits ? "yes" : "NO", c.maxVelocityRatio,
                c.maxVelocityJoint.c_str(), c.maxTorqueRatio, c.maxTorqueJoint.c_str(), c.zmpMinMargin, c.comMinMargin);
}

void printLanding(const planners::ThrowPlan& p, const std::string& dir)
{
    std::printf("ball lands at (%.3f, %.3f, %.3f) after %.3f s%s\n", p.flight.landing.x(), p.flight.landing.y(),
                p.flight.landing.z(), p.flight.time, p.crossesPlate ? ", over the plate" : "");
    if (!dir.empty())
        std::printf("wrote %s/{plan.json, trajectory.csv, trajectory.traj, samples.csv, skeleton.csv, flight.csv}\n",
                    dir.c_str());
}

std::string trajectoryCsv(const robots::Model& model, const planners::ThrowPlan& plan)
{
    std::ostringstream s;
    s.precision(10);
    s << "t,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz";
    for (int k = 0; k < model.nq; ++k)
        s << "," << model.qName(k);
    s << "\n";
    for (size_t i = 0; i < plan.q.size(); ++i)
    {
        const robots::Transform& base = plan.baseAt(i);
        const Eigen::Quaterniond bq(base.rotation);
        s << plan.times[i] << "," << base.translation.x() << "," << base.translation.y() << ","
          << base.translation.z() << "," << bq.w() << "," << bq.x() << "," << bq.y() << "," << bq.z();
        for (int k = 0; k < model.nq; ++k)
            s << "," << plan.q[i][k];
        s << "\n";
    }
    return s.str();
}

std::string trajectoryTraj(const robots::Model& model, const planners::ThrowPlan& plan)
{
    int cols[40];
    for (int c = 0; c < 40; ++c)
        if ((cols[c] = model.qIndex(kHuboTrajOrder[c])) < 0)
            return "";
    std::ostringstream s;
    s.precision(8);
    for (const auto& q : plan.q)
    {
        for (int c = 0; c < 40; ++c)
            s << (c ? " " : "") << q[cols[c]];
        s << "\n";
    }
    return s.str();
}

nlohmann::json throwPlanJson(const robots::Model& model, const planners::ThrowPlan& plan, const nlohmann::json& request,
                             double rateHz, bool drag)
{
    const auto& r = plan.release;
    nlohmann::json joints = nlohmann::json::array();
    for (int k = 0; k < model.nq; ++k)
        joints.push_back(model.qName(k));
    nlohmann::json timing = nlohmann::json::object();
    for (const auto& [k, v] : plan.timingMs)
        timing[k] = v;
    const auto& c = plan.checks;
    const Eigen::Vector3d req_v = plan.requestedVelocity;
    const bool requested = req_v.norm() > 0;  // the key-frame throw requests no velocity
    const double angleErr =
        std::acos(std::clamp(req_v.normalized().dot(r.velocity.normalized()), -1.0, 1.0)) / kDeg;
    return {
        {"robot", {{"name", model.name}, {"hash", model.contentHash}}},
        {"request", request},
        {"release",
         {{"time", r.time},
          {"sample", r.sample},
          {"position", vec(r.position)},
          {"velocity", vec(r.velocity)},
          {"speed", r.speed},
          {"elevation_deg", r.elevation / kDeg},
          {"azimuth_deg", r.azimuth / kDeg},
          {"requested_velocity", requested ? vec(req_v) : nlohmann::json(nullptr)},
          {"speed_error", requested ? num((r.speed - req_v.norm()) / req_v.norm()) : nlohmann::json(nullptr)},
          {"direction_error_deg", requested ? num(angleErr) : nlohmann::json(nullptr)},
          {"velocity_with_wrist_boost", vec(plan.boostedVelocity)},
          {"speed_with_wrist_boost", plan.boostedVelocity.norm()},
          {"joints_only_speed", r.speed}}},
        {"ball",
         {{"landing", vec(plan.flight.landing)},
          {"flight_time", plan.flight.time},
          {"reached_target_height", plan.flight.reached},
          {"crosses_plate", plan.crossesPlate},
          {"plate_distance", plan.plateDistance},
          {"drag", drag}}},
        {"trajectory",
         {{"file", "trajectory.csv"},
          {"traj_file", "trajectory.traj"},
          {"rate_hz", rateHz},
          {"duration", plan.times.back()},
          {"samples", plan.times.size()},
          {"joints", joints},
          {"group_joints", plan.groupJoints},
          {"velocity_limits", std::vector<double>(model.velocityLimits.data(),
                                                  model.velocityLimits.data() + model.nq)},
          {"ball_speed", plan.ballSpeed},
          {"phases",
           {{"setup", {0, plan.throwStart}},
            {"throw", {plan.throwStart, plan.throwEnd}},
            {"hold", {plan.holdStart, plan.holdEnd}},
            {"return", {plan.throwEnd, static_cast<int>(plan.times.size()) - 1}}}}}},
        {"checks",
         {{"self_collision_free", c.selfCollisionFree},
          {"within_position_limits", c.withinPositionLimits},
          {"max_velocity_ratio", c.maxVelocityRatio},
          {"max_velocity_joint", c.maxVelocityJoint},
          {"max_torque_ratio", c.maxTorqueRatio},
          {"max_torque_joint", c.maxTorqueJoint},
          {"torque_checked_joints", c.torqueJoints},
          {"zmp_min_margin", num(c.zmpMinMargin)},
          {"com_min_margin", num(c.comMinMargin)},
          {"all_passed", c.allPassed()}}},
        {"timing_ms", timing},
        {"seed", plan.seed}};
}

std::string samplesCsv(const robots::Model& model, const planners::ThrowPlan& plan,
                       const std::vector<planners::SampleDynamics>& dyn, int eeLink)
{
    std::ostringstream s;
    s.precision(8);
    s << "t,ball_x,ball_y,ball_z,ball_speed,com_x,com_y,com_z,zmp_x,zmp_y,zmp_margin,com_margin,carrying,support";
    for (int k = 0; k < model.nq; ++k)
        s << ",v_" << model.qName(k);
    for (int k = 0; k < model.nq; ++k)
        s << ",tau_" << model.qName(k);
    s << "\n";
    robots::Data d(model);
    for (size_t i = 0; i < plan.q.size() && i < dyn.size(); ++i)
    {
        robots::forwardKinematics(model, d, plan.q[i], plan.baseAt(i));
        const Eigen::Vector3d b = d.linkPose[static_cast<size_t>(eeLink)].translation;
        const auto& x = dyn[i];
        auto f = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string("nan"); };
        s << plan.times[i] << "," << b.x() << "," << b.y() << "," << b.z() << ","
          << (i < plan.ballSpeed.size() ? plan.ballSpeed[i] : 0.0) << "," << x.com.x() << "," << x.com.y() << ","
          << x.com.z() << "," << x.zmp.x() << "," << x.zmp.y() << "," << f(x.zmpMargin) << "," << f(x.comMargin) << ","
          << (static_cast<int>(i) <= plan.release.sample ? 1 : 0) << ",";
        for (size_t c = 0; c < x.support.size(); ++c)
            s << (c ? ";" : "") << x.support[c].x() << " " << x.support[c].y();
        for (int k = 0; k < model.nq; ++k)
            s << "," << x.velocity[k];
        for (int k = 0; k < model.nq; ++k)
            s << "," << x.torque[k];
        s << "\n";
    }
    return s.str();
}

std::vector<int> skeletonLinks(const robots::Model& model)
{
    static const char* kHubo[] = {"Body_Hip",   "Body_Torso", "Body_NK2",   "Body_RSP", "Body_REB",   "Body_RWP",
                                  "right_palm", "ball",       "Body_LSP",   "Body_LEB", "Body_LWP",   "left_palm",
                                  "Body_RHY",   "Body_RKN",   "Body_RAR",   "right_sole", "Body_LHY", "Body_LKN",
                                  "Body_LAR",   "left_sole"};
    std::vector<int> out;
    for (const char* name : kHubo)
        if (model.linkIndex(name) >= 0)
            out.push_back(model.linkIndex(name));
    if (out.size() < 8)
    {
        out.clear();
        for (size_t l = 0; l < model.links.size(); ++l)
            out.push_back(static_cast<int>(l));
    }
    std::sort(out.begin(), out.end());  // topological order: parents first
    return out;
}

std::string skeletonCsv(const robots::Model& model, const planners::ThrowPlan& plan, const std::vector<int>& links)
{
    std::ostringstream s;
    s.precision(6);
    s << "t";
    for (int l : links)
        for (const char* axis : {"_x", "_y", "_z"})
            s << "," << model.links[static_cast<size_t>(l)].name << axis;
    s << "\n";
    robots::Data d(model);
    for (size_t i = 0; i < plan.q.size(); ++i)
    {
        robots::forwardKinematics(model, d, plan.q[i], plan.baseAt(i));
        s << plan.times[i];
        for (int l : links)
        {
            const Eigen::Vector3d& p = d.linkPose[static_cast<size_t>(l)].translation;
            s << "," << p.x() << "," << p.y() << "," << p.z();
        }
        s << "\n";
    }
    return s.str();
}

void writeThrowOutputs(const std::string& dir, const robots::Model& model, const collision::CollisionModel& cm,
                       const planners::ThrowPlan& plan, nlohmann::json& planJson, int eeLink,
                       const planners::BallModel& ball, bool carryBall)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw InputError("-o: cannot create the output folder '" + dir + "': " + ec.message());
    writeFileAtomic((fs::path(dir) / "trajectory.csv").string(), trajectoryCsv(model, plan));
    const std::string traj = trajectoryTraj(model, plan);
    if (!traj.empty())
        writeFileAtomic((fs::path(dir) / "trajectory.traj").string(), traj);
    else
        std::cerr << "note: trajectory.traj skipped: the model lacks the 40 Hubo joint names\n";
    // Per-sample dynamics (the same computation as the checks), the stick figure and the ball's flight.
    std::vector<planners::SampleDynamics> dyn;
    if (plan.bases.empty())
        planners::computeChecks(model, cm, plan.times, plan.q, plan.base, eeLink, carryBall ? ball.mass : 0.0,
                                plan.release.sample, &dyn);
    else
        planners::computeWholeBodyChecks(
            model, cm, plan.times, plan.q, plan.bases,
            plan.contacts.empty() ? std::vector<robots::Contacts>(plan.q.size()) : plan.contacts, eeLink,
            carryBall ? ball.mass : 0.0, plan.release.sample, nullptr, nullptr, &dyn);
    writeFileAtomic((fs::path(dir) / "samples.csv").string(), samplesCsv(model, plan, dyn, eeLink));
    const std::vector<int> links = skeletonLinks(model);
    writeFileAtomic((fs::path(dir) / "skeleton.csv").string(), skeletonCsv(model, plan, links));
    std::vector<Eigen::Vector4d> path;
    planners::fly(plan.release.position, plan.boostedVelocity, 0.0, ball, 1e-4, 20.0, &path, 0.01);
    std::ostringstream fl;
    fl.precision(8);
    fl << "t,x,y,z\n";
    for (const auto& p : path)
        fl << p[0] << "," << p[1] << "," << p[2] << "," << p[3] << "\n";
    writeFileAtomic((fs::path(dir) / "flight.csv").string(), fl.str());
    nlohmann::json names = nlohmann::json::array(), bones = nlohmann::json::array();
    for (int l : links)
    {
        names.push_back(model.links[static_cast<size_t>(l)].name);
        for (int a = model.links[static_cast<size_t>(l)].parent; a >= 0; a = model.links[static_cast<size_t>(a)].parent)
            if (std::find(links.begin(), links.end(), a) != links.end())
            {
                bones.push_back({model.links[static_cast<size_t>(a)].name, model.links[static_cast<size_t>(l)].name});
                break;
            }
    }
    planJson["exports"] = {
        {"samples", "samples.csv"},
        {"skeleton", "skeleton.csv"},
        {"flight", "flight.csv"},
        {"skeleton_links", names},
        {"skeleton_bones", bones},
        {"effort_limits", std::vector<double>(model.effortLimits.data(), model.effortLimits.data() + model.nq)}};
    writeFileAtomic((fs::path(dir) / "plan.json").string(), planJson.dump(2) + "\n");
    drawFigures(dir);
}

}  // namespace throwkit::cli
