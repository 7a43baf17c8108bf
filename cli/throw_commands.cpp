// `throwkit throw plan`: the whole throw, written as plan.json, trajectory.csv, trajectory.traj and figures.
#include "commands.hpp"
#include "common.hpp"
#include "throw_export.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/cache.hpp>

#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace throwkit::cli
{
namespace
{

constexpr double kDeg = M_PI / 180.0;

struct ThrowArgs
{
    RobotOptions robot;
    double speed = NAN, elevationDeg = 45.0, azimuthDeg = 0.0, hold = 0.1, wristBoost = 0.0;
    std::string target, group = "right_arm_waist", ee = "ball", srmFile, cacheDir, out, ikMethod = "jt";
    std::string anchor = "release";
    std::uint64_t seed = 1, samples = 1000000;
    bool noReleaseSearch = false;
    bool step = false, wholeBody = false, keepFailed = false, json = false, minSpeedElevation = false, elevationGiven = false;
    planners::WholeBodyOptions wb;
    double maxAccel = 60.0, maxJerk = 1500.0, rate = 200.0;
    int maxDraws = 3000;
    std::string logLevel = "warn";
};

nlohmann::json planJson(const robots::Model& model, const planners::ThrowPlan& plan, const ThrowArgs& a,
                        const planners::ThrowRequest& req, const std::string& srmPath, bool cacheHit)
{
    nlohmann::json request = {{"group", req.group},
                              {"ee", req.ee},
                              {"hold", req.profile.hold},
                              {"seed", req.seed},
                              {"max_ball_acceleration", req.profile.maxAcceleration},
                              {"max_ball_jerk", req.profile.maxJerk},
                              {"control_period", req.profile.controlPeriod},
                              {"wrist_boost", req.wristBoost},
                              {"step", a.step},
                              {"srm", srmPath},
                              {"srm_cache_hit", cacheHit}};
    if (req.hasTarget)
        request["target"] = vec(req.target);
    else
    {
        request["speed"] = req.speed;
        request["elevation_deg"] = a.elevationDeg;
        request["azimuth_deg"] = a.azimuthDeg;
    }
    nlohmann::json out = throwPlanJson(model, plan, request, req.rateHz, req.ball.drag);
    out["tracking"] = {{"max_error", plan.maxTrackingError},
                       {"max_hold_error", plan.maxHoldTrackingError},
                       {"line_length", plan.lineLength},
                       {"srm_draws", plan.draws},
                       {"srm_start_pose", plan.startPose}};
    out["setup"] = {{"waypoints", plan.setupWaypoints}, {"direct", plan.setupDirect}};
    out["return"] = {{"waypoints", plan.returnWaypoints}, {"direct", plan.returnDirect}};
    return out;
}

void setOmplLogLevel(const std::string& level)
{
    if (level == "debug")
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
    else if (level == "info")
        ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    else if (level == "warn")
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    else if (level == "error")
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    else if (level == "none")
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    else
        throw InputError("--log-level: '" + level + "' is not one of debug, info, warn, error, none");
}

}  // namespace

void registerThrowCommands(CLI::App& app)
{
    auto* thr = app.add_subcommand("throw", "plan throws");
    thr->require_subcommand(1);
    registerMaxSpeedCommand(thr);
    auto args = std::make_shared<ThrowArgs>();
    auto* plan = thr->add_subcommand("plan", "plan a whole throw: SRM start, JT tracking, OMPL setup, timing, checks");
    addRobotOptions(plan, args->robot);
    plan->add_option("--speed", args->speed, "release speed [m/s]");
    plan->add_option("--elevation-deg", args->elevationDeg, "release elevation above horizontal [deg] (default 45)")
        ->each([a = args.get()](const std::string&) { a->elevationGiven = true; });
    plan->add_option("--azimuth-deg", args->azimuthDeg, "release azimuth about +z, 0 = +x [deg]");
    plan->add_option("--target", args->target, "target point x,y,z [m, world]; the speed follows from the flight");
    plan->add_flag("--min-speed-elevation", args->minSpeedElevation,
                   "with --target: use the elevation that needs the least speed");
    plan->add_option("--hold", args->hold, "time at the release speed, centred on the release [s] (default 0.1)");
    plan->add_option("--group", args->group,
                     "planning group (default right_arm_waist, the paper's); whole_body_stance: whole-body throw from "
                     "the stance-constrained map (arm, waist and torso lean, legs solved)");
    plan->add_option("--ee", args->ee, "end-effector frame that carries the ball (default ball)");
    plan->add_flag("--whole-body", args->wholeBody,
                   "whole-body throw: the pelvis leans forward over the release (hip pitch, legs solved by the stance), "
                   "checks on the floating base");
    plan->add_flag("--step", args->step, "whole-body throw with a forward step of the left foot (implies --whole-body)");
    plan->add_option("--lean-deg", args->wb.leanForward, "whole-body: forward lean at the end of the throw [deg] (default 0)")
        ->transform([](std::string v) { return std::to_string(std::stod(v) * M_PI / 180); });
    plan->add_option("--lean-back-deg", args->wb.leanBack, "whole-body: wind-up lean before the throw [deg] (default 0)")
        ->transform([](std::string v) { return std::to_string(std::stod(v) * M_PI / 180); });
    plan->add_option("--lean-duration", args->wb.leanDuration, "whole-body: time of the lean and rise, centred on the release [s] (default 0.35)");
    plan->add_flag("--keep-failed", args->keepFailed,
                   "whole-body: write and print the plan even when a check fails (exit 1 still reports it)");
    plan->add_option("--lean-accel", args->wb.stanceLeanAcceleration,
                     "whole_body_stance: largest torso-lean acceleration along the release line [rad/s^2] (default 10)");
    plan->add_option("--rise", args->wb.rise, "whole-body: leg drive, pelvis rise over the lean [m] (default 0.08)");
    plan->add_option("--com-hold", args->wb.comHold,
                     "whole-body: fraction of the CoM shift the pelvis translation cancels, 0..1 (default 0.6)");
    plan->add_flag("--no-release-search", args->noReleaseSearch,
                   "with --step: release at the step's largest pelvis velocity along the throw instead of searching "
                   "the instant with the largest balance margin");
    plan->add_option("--step-length", args->wb.stepOptions.length, "with --step: step length [m] (default 0.10, seed 002)");
    plan->add_option("--wrist-boost", args->wristBoost, "spring-loaded wrist: speed added along the release [m/s]");
    plan->add_option("--srm", args->srmFile, "sparse reachable map file (default: the cache, built when missing)");
    plan->add_option("--cache-dir", args->cacheDir, "SRM cache folder (default $XDG_CACHE_HOME/throwkit/srm)");
    plan->add_option("--samples", args->samples, "samples of the map built into the cache (default 1000000)");
    plan->add_option("--seed", args->seed, "seed of every random choice (default 1)");
    plan->add_option("--max-accel", args->maxAccel, "ball acceleration limit along the line [m/s^2] (default 60)");
    plan->add_option("--max-jerk", args->maxJerk, "ball jerk limit along the line [m/s^3] (default 1500)");
    plan->add_option("--rate", args->rate, "sample rate of the trajectory [Hz] (default 200)");
    plan->add_option("--max-draws", args->maxDraws, "L_d(0) draws before giving up (default 3000)");
    plan->add_option("--anchor", args->anchor,
                     "map pose the line grows from: release (default; the hold starts from a fast posture) or start "
                     "(L_d(0), the paper's order)");
    plan->add_option("--ik", args->ikMethod, "jt (Jacobian transpose, eq. 5) or dls (damped least squares)");
    plan->add_option("--log-level", args->logLevel, "OMPL log level: debug, info, warn (default), error, none");
    plan->add_option("-o,--output", args->out, "output folder for plan.json, trajectory.csv/.traj and figures");
    plan->add_flag("--json", args->json, "print plan.json on stdout");
    plan->callback([args]() {
        const ThrowArgs& a = *args;
        setOmplLogLevel(a.logLevel);
        const bool stanceGroup = a.group == srm::kStanceGroup;
        if (stanceGroup && a.step)
            throw InputError("--step: the whole_body_stance map holds standing poses (both feet down); plan the step "
                             "with --whole-body --step on the right_arm_waist map");
        const bool wholeBody = a.wholeBody || a.step || stanceGroup;
        if (!(a.wb.stanceLeanAcceleration >= 0) || !std::isfinite(a.wb.stanceLeanAcceleration))
            throw InputError("--lean-accel: must be a finite acceleration >= 0 rad/s^2");
        if (wholeBody && !(a.wb.comHold >= 0 && a.wb.comHold <= 1))
            throw InputError("--com-hold: must lie in [0, 1]");
        planners::ThrowRequest req;
        req.group = a.group;
        req.ee = a.ee;
        req.seed = a.seed;
        if (!a.target.empty())
        {
            const auto t = parseNumberList(a.target, 3, "--target");
            req.hasTarget = true;
            req.target = Eigen::Vector3d(t[0], t[1], t[2]);
            if (!std::isnan(a.speed))
                throw InputError("--speed and --target exclude each other: the target fixes the speed");
            req.minimumSpeedElevation = a.minSpeedElevation && !a.elevationGiven;
        }
        else
        {
            if (std::isnan(a.speed))
                throw InputError("give --speed V (with --elevation-deg, --azimuth-deg) or --target x,y,z");
            if (!(a.speed > 0) || !std::isfinite(a.speed))
                throw InputError("--speed: must be a positive number of m/s");
            req.speed = a.speed;
        }
        for (auto [v, flag] : {std::pair{a.elevationDeg, "--elevation-deg"}, {a.azimuthDeg, "--azimuth-deg"},
                               {a.hold, "--hold"}, {a.wristBoost, "--wrist-boost"}, {a.maxAccel, "--max-accel"},
                               {a.maxJerk, "--max-jerk"}, {a.rate, "--rate"}})
            if (!std::isfinite(v))
                throw InputError(std::string(flag) + ": not a finite number");
        if (a.hold < 0)
            throw InputError("--hold: must be >= 0 s");
        if (a.wristBoost < 0)
            throw InputError("--wrist-boost: must be >= 0 m/s");
        if (!(a.maxAccel > 0) || !(a.maxJerk > 0))
            throw InputError("--max-accel / --max-jerk: must be positive");
        if (!(a.rate > 0) || a.rate > 10000)
            throw InputError("--rate: must be in (0, 10000] Hz");
        if (a.maxDraws <= 0)
            throw InputError("--max-draws: must be positive");
        if (a.samples == 0)
            throw InputError("--samples: must be positive");
        if (a.ikMethod == "dls")
            req.ik.method = ik::Method::DampedLeastSquares;
        else if (a.ikMethod != "jt")
            throw InputError("--ik: '" + a.ikMethod + "' is not jt or dls");
        if (a.anchor == "start")
            req.anchor = planners::LineAnchor::Start;
        else if (a.anchor != "release")
            throw InputError("--anchor: '" + a.anchor + "' is not release or start");
        req.elevation = a.elevationDeg * kDeg;
        req.azimuth = a.azimuthDeg * kDeg;
        req.profile.hold = a.hold;
        req.profile.maxAcceleration = a.maxAccel;
        req.profile.maxJerk = a.maxJerk;
        req.profile.controlPeriod = 1.0 / a.rate;
        req.rateHz = a.rate;
        req.maxDraws = a.maxDraws;
        req.wristBoost = a.wristBoost;

        const robots::Model model = loadRobot(a.robot);
        if (!model.group(a.group) && !stanceGroup)
            throw InputError("--group: unknown planning group '" + a.group + "' (an SRDF group or " +
                             srm::kStanceGroup + ")");
        if (model.linkIndex(a.ee) < 0)
            throw InputError("--ee: unknown link '" + a.ee + "'");
        const collision::CollisionModel cm(model);
        srm::SparseReachableMap map;
        std::string srmPath = a.srmFile;
        bool cacheHit = false;
        if (!a.srmFile.empty())
            map = srm::SparseReachableMap::load(a.srmFile, srm::LoadExpectations::forModel(model, a.group, a.ee));
        else
        {
            srm::BuildOptions bo;
            bo.group = a.group;
            bo.ee = a.ee;
            bo.samples = a.samples;
            srm::CacheReport report;
            const std::string dir = srm::cacheDirectory(a.cacheDir);
            srm::SrmBuilder probe(model, bo);
            std::error_code ec;
            if (!fs::exists(srm::cachePath(probe, dir), ec))
                std::cerr << "building the " << a.group << " / " << a.ee << " map (" << a.samples
                          << " samples) into the cache " << dir << " ...\n";
            map = srm::findOrBuild(model, bo, dir, &report);
            srmPath = report.path;
            cacheHit = report.cacheHit;
        }
        planners::WholeBodyPlan wbPlan;
        planners::ThrowPlan p;
        try
        {
            if (wholeBody)
            {
                planners::WholeBodyOptions wo = a.wb;
                wo.step = a.step;
                wo.stepReleaseSearch = !a.noReleaseSearch;
                wo.requireChecks = !a.keepFailed;
                wbPlan = stanceGroup ? planners::planStanceThrow(model, cm, map, req, wo)
                                     : planners::planWholeBodyThrow(model, cm, map, req, wo);
                p = wbPlan.plan;
            }
            else
                p = planners::planThrow(model, cm, map, req);
        }
        catch (const InfeasibleError& e)
        {
            // A map pose's speed capacity is an instantaneous bound far above what a whole line can hold; point
            // at the command that answers "how fast then?" with every check applied.
            if (req.hasTarget)
                throw;
            char hint[160];
            std::snprintf(hint, sizeof hint,
                          "; `throwkit throw max-speed --elevation-deg %g` finds the highest speed with every check true",
                          a.elevationDeg);
            throw InfeasibleError(e.what() + std::string(hint));
        }
        nlohmann::json out = planJson(model, p, a, req, srmPath, cacheHit);
        if (wholeBody)
        {
            nlohmann::json contacts = nlohmann::json::array();
            for (const auto& c : wbPlan.contacts)
                contacts.push_back(c.both() ? "double" : c.left ? "left" : "right");
            out["whole_body"] = {{"stance_map", stanceGroup},
                                 {"step", a.step},
                                 {"step_length", a.step ? a.wb.stepOptions.length : 0.0},
                                 {"lean_forward_deg", a.wb.leanForward / kDeg},
                                 {"lean_back_deg", a.wb.leanBack / kDeg},
                                 {"lean_duration", a.wb.leanDuration},
                                 {"com_hold", a.wb.comHold},
                                 {"rise", a.wb.rise},
                                 {"arm_request", vec(wbPlan.armRequest)},
                                 {"base_contribution", vec(wbPlan.baseContribution)},
                                 {"velocity_iterations", wbPlan.velocityIterations},
                                 {"max_leg_torque_ratio", wbPlan.maxLegTorqueRatio},
                                 {"max_leg_torque_joint", wbPlan.maxLegTorqueJoint},
                                 {"contacts", contacts}};
            if (a.step)
            {
                nlohmann::json search = nlohmann::json::array();
                for (const auto& [offset, score] : wbPlan.releaseSearch)
                    search.push_back({{"offset_from_landing", offset}, {"score", score}});
                out["whole_body"]["release_offset_from_landing"] = wbPlan.stepReleaseOffset;
                out["whole_body"]["release_search"] = search;
            }
            out["request"]["whole_body"] = true;
        }
        if (!a.out.empty())
            writeThrowOutputs(a.out, model, cm, p, out, model.linkIndex(a.ee), req.ball, req.carryBall);
        if (a.json)
            printJson(out);
        else
        {
            const auto& r = p.release;
            std::printf("release at t = %.3f s: %.3f m/s at %.2f deg elevation, %.2f deg azimuth (requested %.3f m/s)\n",
                        r.time, r.speed, r.elevation / kDeg, r.azimuth / kDeg, p.requestedVelocity.norm());
            printChecks(p.checks);
            if (wholeBody)
                std::printf("whole body: pelvis motion adds (%.3f, %.3f, %.3f) m/s at the ball, the arm (%.3f, %.3f, "
                            "%.3f) m/s in the pelvis frame; peak leg torque ratio %.3f (%s)\n",
                            wbPlan.baseContribution.x(), wbPlan.baseContribution.y(), wbPlan.baseContribution.z(),
                            wbPlan.armRequest.x(), wbPlan.armRequest.y(), wbPlan.armRequest.z(),
                            wbPlan.maxLegTorqueRatio, wbPlan.maxLegTorqueJoint.c_str());
            printLanding(p, a.out);
        }
    });
}

}  // namespace throwkit::cli
