// `throwkit throw max-speed`: the highest release speed with every check true, per mode (docs/interfaces.md).
#include "commands.hpp"
#include "common.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/max_speed.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/srm/cache.hpp>

#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace throwkit::cli
{
namespace
{
constexpr double kDeg = M_PI / 180.0;

struct MaxSpeedArgs
{
    RobotOptions robot;
    double elevationDeg = NAN, azimuthDeg = 0.0, hold = 0.1, maxAccel = 60.0, maxJerk = 1500.0;
    double resolution = 0.05, start = 3.0, ceiling = 14.0;
    std::string mode = "all", cacheDir, ee = "ball";
    std::uint64_t seed = 1, samples = 1000000;
    int maxDraws = 1000;
    bool json = false, noStep = false, noStanceMap = false;
};

/// The map of a group from the cache (built there when missing).
srm::SparseReachableMap mapFor(const robots::Model& model, const MaxSpeedArgs& a, const std::string& group)
{
    srm::BuildOptions bo;
    bo.group = group;
    bo.ee = a.ee;
    bo.samples = a.samples;
    const std::string dir = srm::cacheDirectory(a.cacheDir);
    srm::SrmBuilder probe(model, bo);
    std::error_code ec;
    if (!std::filesystem::exists(srm::cachePath(probe, dir), ec))
        std::cerr << "building the " << group << " / " << a.ee << " map (" << a.samples << " samples) into the cache "
                  << dir << " ...\n";
    return srm::findOrBuild(model, bo, dir, nullptr);
}
}  // namespace

void registerMaxSpeedCommand(CLI::App* thr)
{
    auto args = std::make_shared<MaxSpeedArgs>();
    auto* ms = thr->add_subcommand("max-speed",
                                   "highest release speed with every check true, for the arm, waist_arm and "
                                   "whole_body modes, naming the binding limit");
    addRobotOptions(ms, args->robot);
    ms->add_option("--elevation-deg", args->elevationDeg, "release elevation above horizontal [deg]")->required();
    ms->add_option("--azimuth-deg", args->azimuthDeg, "release azimuth about +z, 0 = +x [deg] (default 0)");
    ms->add_option("--mode", args->mode, "arm, waist_arm, whole_body or all (default all)");
    ms->add_option("--hold", args->hold, "time at the release speed [s] (default 0.1)");
    ms->add_option("--max-accel", args->maxAccel, "ball acceleration limit along the line [m/s^2] (default 60)");
    ms->add_option("--max-jerk", args->maxJerk, "ball jerk limit along the line [m/s^3] (default 1500)");
    ms->add_option("--max-draws", args->maxDraws, "map draws per planning attempt (default 1000)");
    ms->add_option("--resolution", args->resolution, "bisection resolution [m/s] (default 0.05)");
    ms->add_option("--start", args->start, "first speed tried [m/s] (default 3)");
    ms->add_option("--ceiling", args->ceiling, "highest speed tried [m/s] (default 14)");
    ms->add_option("--seed", args->seed, "seed of every random choice (default 1)");
    ms->add_option("--cache-dir", args->cacheDir, "SRM cache folder (default $XDG_CACHE_HOME/throwkit/srm)");
    ms->add_option("--samples", args->samples, "samples of maps built into the cache (default 1000000)");
    ms->add_flag("--no-step", args->noStep, "whole_body mode without the forward step (leg drive only)");
    ms->add_flag("--no-stance-map", args->noStanceMap,
                 "whole_body mode without the stance_map variant (throw plan --group whole_body_stance)");
    ms->add_flag("--json", args->json, "print the result as JSON on stdout");
    ms->callback([args]() {
        const MaxSpeedArgs& a = *args;
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        for (auto [v, flag] : {std::pair{a.elevationDeg, "--elevation-deg"}, {a.azimuthDeg, "--azimuth-deg"},
                               {a.hold, "--hold"}, {a.maxAccel, "--max-accel"}, {a.maxJerk, "--max-jerk"},
                               {a.resolution, "--resolution"}, {a.start, "--start"}, {a.ceiling, "--ceiling"}})
            if (!std::isfinite(v))
                throw InputError(std::string(flag) + ": not a finite number");
        if (std::fabs(a.elevationDeg) >= 90)
            throw InputError("--elevation-deg: must lie strictly between -90 and 90 degrees");
        if (!(a.resolution > 0) || !(a.start > 0) || !(a.ceiling >= a.start))
            throw InputError("--resolution, --start, --ceiling: need resolution > 0 and 0 < start <= ceiling");
        if (a.maxDraws <= 0)
            throw InputError("--max-draws: must be positive");
        std::vector<planners::ThrowMode> modes;
        if (a.mode == "all")
            modes = {planners::ThrowMode::Arm, planners::ThrowMode::WaistArm, planners::ThrowMode::WholeBody};
        else if (a.mode == "arm")
            modes = {planners::ThrowMode::Arm};
        else if (a.mode == "waist_arm")
            modes = {planners::ThrowMode::WaistArm};
        else if (a.mode == "whole_body")
            modes = {planners::ThrowMode::WholeBody};
        else
            throw InputError("--mode: '" + a.mode + "' is not arm, waist_arm, whole_body or all");

        const robots::Model model = loadRobot(a.robot);
        const collision::CollisionModel cm(model);
        planners::MaxSpeedOptions so;
        so.start = a.start;
        so.ceiling = a.ceiling;
        so.resolution = a.resolution;
        nlohmann::json out = {{"elevation_deg", a.elevationDeg}, {"azimuth_deg", a.azimuthDeg}};
        nlohmann::json jm = nlohmann::json::object();
        std::map<std::string, srm::SparseReachableMap> maps;
        for (planners::ThrowMode mode : modes)
        {
            const auto t0 = std::chrono::steady_clock::now();
            const std::string group = mode == planners::ThrowMode::Arm ? "right_arm" : "right_arm_waist";
            if (!model.group(group))
                throw InputError("--mode " + std::string(planners::toString(mode)) + ": the model has no group '" +
                                 group + "'");
            if (!maps.count(group))
                maps.emplace(group, mapFor(model, a, group));
            const srm::SparseReachableMap& map = maps.at(group);
            planners::ThrowRequest req;
            req.group = group;
            req.ee = a.ee;
            req.seed = a.seed;
            req.elevation = a.elevationDeg * kDeg;
            req.azimuth = a.azimuthDeg * kDeg;
            req.profile.hold = a.hold;
            req.profile.maxAcceleration = a.maxAccel;
            req.profile.maxJerk = a.maxJerk;
            req.maxDraws = a.maxDraws;
            // Whole body: the leg drive alone (rise 0.08 m) and, unless --no-step, with the forward step (rise
            // 0.04 m: the stance knee carries the whole weight in single support); the faster variant is reported.
            struct Variant
            {
                std::string name;
                planners::WholeBodyOptions options;
                bool stanceMap = false;  ///< planStanceThrow on the whole_body_stance map
            };
            std::vector<Variant> variants{{"", {}}};
            if (mode == planners::ThrowMode::WholeBody)
            {
                variants = {{"leg_drive", {}}};
                if (!a.noStep)
                {
                    planners::WholeBodyOptions step;
                    step.step = true;
                    step.rise = 0.04;
                    variants.push_back({"step", step});
                }
                if (!a.noStanceMap)
                {
                    variants.push_back({"stance_map", {}, true});
                    if (!maps.count(srm::kStanceGroup))
                        maps.emplace(srm::kStanceGroup, mapFor(model, a, srm::kStanceGroup));
                }
            }
            nlohmann::json entry;
            double bestSpeed = -1;
            for (const Variant& var : variants)
            {
                auto plan = [&](double speed) {
                    planners::ThrowRequest r = req;
                    r.speed = speed;
                    std::cerr << planners::toString(mode) << (var.name.empty() ? "" : " (" + var.name + ")") << ": "
                              << speed << " m/s ... " << std::flush;
                    try
                    {
                        if (var.stanceMap)
                            planners::planStanceThrow(model, cm, maps.at(srm::kStanceGroup), r, var.options);
                        else if (mode == planners::ThrowMode::WholeBody)
                            planners::planWholeBodyThrow(model, cm, map, r, var.options);
                        else
                        {
                            const planners::ThrowPlan p = planners::planThrow(model, cm, map, r);
                            if (!p.checks.allPassed())
                                throw InfeasibleError("throw at " + std::to_string(speed) +
                                                      " m/s: " + planners::describeFailedCheck(p.checks));
                        }
                    }
                    catch (const InfeasibleError& e)
                    {
                        std::cerr << "no (" << planners::bindingLimitFromMessage(e.what()) << ")\n";
                        throw;
                    }
                    std::cerr << "yes\n";
                };
                const planners::MaxSpeedResult res = planners::searchMaxSpeed(plan, so);
                nlohmann::json tried = nlohmann::json::array();
                for (const auto& [sp, ok] : res.tried)
                    tried.push_back({sp, ok});
                nlohmann::json e = {
                    {"speed", res.speed},
                    {"binding_limit", res.failedSpeed > 0 ? res.bindingLimit
                                                          : "none below the --ceiling of " + std::to_string(a.ceiling)},
                    {"failed_speed", res.failedSpeed},
                    {"group", var.stanceMap ? std::string(srm::kStanceGroup) : group},
                    {"tried", tried}};
                if (!var.name.empty())
                {
                    e["variant"] = var.name;
                    e["step"] = var.options.step;
                    e["rise"] = var.options.rise;
                    entry["variants"][var.name] = e;
                }
                if (res.speed > bestSpeed)
                {
                    bestSpeed = res.speed;
                    for (const auto& [k, v] : e.items())
                        entry[k] = v;
                }
            }
            entry["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            jm[planners::toString(mode)] = entry;
            if (!a.json)
                std::printf("%-10s %.2f m/s  (binding: %s)\n", planners::toString(mode), bestSpeed,
                            jm[planners::toString(mode)]["binding_limit"].get<std::string>().c_str());
        }
        out["modes"] = jm;
        if (a.json)
            printJson(out);
    });
}

}  // namespace throwkit::cli
