// `throwkit throw keyframe FILE.json`: the key-frame throw (seed 002 §III-D), written like `throw plan`.
#include "commands.hpp"
#include "common.hpp"
#include "throw_export.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/keyframe.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>

namespace throwkit::cli
{
namespace
{

struct KeyframeArgs
{
    RobotOptions robot;
    std::string file, out;
    double wristBoost = NAN;
    double stepLength = 0.10;         ///< seed 002 Fig. 12, as `throw plan --step-length`
    double stepReleaseOffset = NAN;   ///< NaN: searched (planners::keyframeStepOffsets)
    bool json = false, step = false, stepLengthGiven = false, stepOffsetGiven = false;
};

double number(const nlohmann::json& v, const std::string& field)
{
    if (!v.is_number())
        throw InputError(field + ": expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x))
        throw InputError(field + ": not a finite number");
    return x;
}

void onlyKeys(const nlohmann::json& obj, const std::set<std::string>& allowed, const std::string& field)
{
    for (const auto& [k, v] : obj.items())
        if (!allowed.count(k))
        {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            throw InputError(field + ": unknown field '" + k + "' (known: " + list + ")");
        }
}

/// Read a key-frame file (format: robots/hubo_khr4/README.md, "Key-frame throws"). \throws InputError.
planners::KeyframeRequest readKeyframeFile(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw InputError(path + ": cannot open the key-frame file");
    nlohmann::json j;
    try
    {
        j = nlohmann::json::parse(in);
    }
    catch (const nlohmann::json::exception& e)  // syntax errors, and numbers beyond double (1e999)
    {
        throw InputError(path + ": not valid JSON: " + e.what());
    }
    if (!j.is_object())
        throw InputError(path + ": expected a JSON object with \"frames\" and \"release\"");
    onlyKeys(j, {"description", "source", "ee", "rate_hz", "release", "wrist_boost", "frames"}, path);
    planners::KeyframeRequest r;
    r.source = path;
    if (j.contains("ee"))
    {
        if (!j["ee"].is_string())
            throw InputError(path + ": ee: expected a link name");
        r.ee = j["ee"].get<std::string>();
    }
    if (j.contains("rate_hz"))
        r.rateHz = number(j["rate_hz"], path + ": rate_hz");
    if (j.contains("wrist_boost"))
        r.wristBoost = number(j["wrist_boost"], path + ": wrist_boost");
    if (!j.contains("release"))
        throw InputError(path + ": release: missing (a key frame's name, or {\"time\": seconds})");
    const auto& rel = j["release"];
    if (rel.is_string())
        r.releaseFrame = rel.get<std::string>();
    else if (rel.is_object())
    {
        onlyKeys(rel, {"frame", "time"}, path + ": release");
        if (rel.contains("frame"))
        {
            if (!rel["frame"].is_string())
                throw InputError(path + ": release.frame: expected a key frame's name");
            r.releaseFrame = rel["frame"].get<std::string>();
        }
        if (rel.contains("time"))
            r.releaseTime = number(rel["time"], path + ": release.time");
    }
    else
        throw InputError(path + ": release: expected a key frame's name or {\"time\": seconds}");
    if (!j.contains("frames") || !j["frames"].is_array())
        throw InputError(path + ": frames: missing or not an array of key frames");
    for (size_t i = 0; i < j["frames"].size(); ++i)
    {
        const auto& f = j["frames"][i];
        const std::string field = path + ": frames[" + std::to_string(i) + "]";
        if (!f.is_object())
            throw InputError(field + ": expected an object {\"name\", \"time\", \"joints\"}");
        onlyKeys(f, {"name", "time", "joints", "rest", "note"}, field);
        planners::KeyFrame k;
        if (f.contains("name"))
        {
            if (!f["name"].is_string())
                throw InputError(field + ".name: expected a string");
            k.name = f["name"].get<std::string>();
        }
        if (f.contains("rest"))
        {
            if (!f["rest"].is_boolean())
                throw InputError(field + ".rest: expected true or false");
            k.rest = f["rest"].get<bool>();
        }
        if (!f.contains("time"))
            throw InputError(field + ".time: missing");
        k.time = number(f["time"], field + ".time");
        if (f.contains("joints"))
        {
            if (!f["joints"].is_object())
                throw InputError(field + ".joints: expected {\"JOINT\": radians, ...}");
            for (const auto& [name, v] : f["joints"].items())
                k.joints[name] = number(v, field + ".joints." + name);
        }
        r.frames.push_back(std::move(k));
    }
    return r;
}

}  // namespace

void registerKeyframeCommand(CLI::App& app)
{
    CLI::App* thr = app.get_subcommand("throw");
    auto args = std::make_shared<KeyframeArgs>();
    auto* kf = thr->add_subcommand("keyframe", "key-frame throw: 4th-order (jerk-limiting) interpolation between key poses");
    addRobotOptions(kf, args->robot);
    kf->add_option("file", args->file, "key-frame file (JSON: frames with name, time, joints; release)")->required();
    kf->add_option("--wrist-boost", args->wristBoost,
                   "spring-loaded wrist: speed added along the release [m/s] (default: the file's, else 0)");
    kf->add_flag("--step", args->step,
                 "key-frame throw with a forward step of the left foot (the walking module's stepping stance, as "
                 "`throw plan --step`): the key-frame upper body over the stepping base, legs solved each sample");
    kf->add_option("--step-length", args->stepLength, "with --step: step length [m] (default 0.10, seed 002)")
        ->each([a = args.get()](const std::string&) { a->stepLengthGiven = true; });
    kf->add_option("--step-release-offset", args->stepReleaseOffset,
                   "with --step: release time minus the step's landing [s] (default: searched from lift-off to "
                   "0.5 s after landing, every 0.025 s, for the fastest release that passes every check; ties within 0.005 m/s "
                   "go to the larger ZMP margin)")
        ->each([a = args.get()](const std::string&) { a->stepOffsetGiven = true; });
    kf->add_option("-o,--output", args->out, "output folder for plan.json, trajectory.csv/.traj and figures");
    kf->add_flag("--json", args->json, "print plan.json on stdout");
    kf->callback([args]() {
        const KeyframeArgs& a = *args;
        if (!a.step && (a.stepLengthGiven || a.stepOffsetGiven))
            throw InputError(std::string(a.stepLengthGiven ? "--step-length" : "--step-release-offset") +
                             ": only with --step");
        if (a.step && !(std::isfinite(a.stepLength) && a.stepLength >= 0 && a.stepLength <= 0.5))
            throw InputError("--step-length: must be a number of metres in [0, 0.5]");
        if (a.step && a.stepOffsetGiven && !(std::isfinite(a.stepReleaseOffset) && std::fabs(a.stepReleaseOffset) <= 2))
            throw InputError("--step-release-offset: must be a number of seconds in [-2, 2]");
        planners::KeyframeRequest req = readKeyframeFile(a.file);
        req.step = a.step;
        req.stepOptions.length = a.stepLength;
        req.stepReleaseOffset = a.stepReleaseOffset;
        if (!std::isnan(a.wristBoost))
        {
            if (!std::isfinite(a.wristBoost) || a.wristBoost < 0)
                throw InputError("--wrist-boost: must be a finite number >= 0 m/s");
            req.wristBoost = a.wristBoost;
        }
        const robots::Model model = loadRobot(a.robot);
        const collision::CollisionModel cm(model);
        const planners::KeyframePlan kp = planners::planKeyframeThrow(model, cm, req);
        const planners::ThrowPlan& p = kp.plan;
        const nlohmann::json request = {{"method", "keyframe"},
                                        {"file", a.file},
                                        {"ee", req.ee},
                                        {"wrist_boost", req.wristBoost},
                                        {"step", a.step},
                                        {"step_length", a.step ? a.stepLength : 0.0},
                                        {"step_release_offset", num(a.stepReleaseOffset)},
                                        {"release_frame", req.releaseFrame.empty() ? nlohmann::json(nullptr)
                                                                                   : nlohmann::json(req.releaseFrame)},
                                        {"release_time", num(req.releaseTime)}};
        nlohmann::json out = throwPlanJson(model, p, request, req.rateHz, req.ball.drag);
        nlohmann::json frames = nlohmann::json::array();
        for (size_t i = 0; i < req.frames.size(); ++i)
            frames.push_back({{"name", req.frames[i].name},
                              {"time", req.frames[i].time},
                              {"sample", kp.keySamples[i]},
                              {"rest", req.frames[i].rest},
                              {"trajectory_time", p.times[static_cast<size_t>(kp.keySamples[i])]}});
        nlohmann::json jerk = nlohmann::json::object();
        for (const auto& name : p.groupJoints)
            jerk[name] = kp.maxAbsJerk[static_cast<size_t>(model.qIndex(name))];
        out["keyframes"] = {{"interpolation", "piecewise quartic, C2, at rest at both ends, least integrated squared jerk"},
                            {"frames", frames},
                            {"time_offset", kp.timeOffset},
                            {"max_abs_jerk", jerk}};
        if (a.step)
        {
            nlohmann::json contacts = nlohmann::json::array();
            for (const auto& c : p.contacts)
                contacts.push_back(c.both() ? "double" : c.left ? "left" : "right");
            nlohmann::json search = nlohmann::json::array();
            for (const auto& st : kp.stepSearch)
                search.push_back({{"release_offset", st.releaseOffset},
                                  {"speed", st.speed},
                                  {"zmp_min_margin", num(st.zmpMinMargin)},
                                  {"com_min_margin", num(st.comMinMargin)},
                                  {"all_passed", st.allPassed},
                                  {"failed", st.failed}});
            out["step"] = {{"length", req.stepOptions.length},
                           {"side", "left"},
                           {"single_support", req.stepOptions.singleSupport},
                           {"double_support", req.stepOptions.doubleSupport},
                           {"stance_start", kp.stepStart},
                           {"lift_off", kp.liftOff},
                           {"landing", kp.landing},
                           {"release_offset", kp.stepReleaseOffset},
                           {"release_offset_searched", std::isnan(a.stepReleaseOffset)},
                           {"base_contribution", vec(kp.baseContribution)},
                           {"max_leg_torque_ratio", kp.maxLegTorqueRatio},
                           {"max_leg_torque_joint", kp.maxLegTorqueJoint},
                           {"search", search},
                           {"contacts", contacts}};
        }
        if (!a.out.empty())
            writeThrowOutputs(a.out, model, cm, p, out, model.linkIndex(req.ee), req.ball, req.carryBall);
        if (a.json)
            printJson(out);
        else
        {
            const auto& r = p.release;
            constexpr double kDeg = M_PI / 180.0;
            std::printf("release at t = %.3f s: %.3f m/s from the joints at %.2f deg elevation, %.2f deg azimuth",
                        r.time, r.speed, r.elevation / kDeg, r.azimuth / kDeg);
            if (req.wristBoost > 0)
                std::printf("; %.3f m/s with the %.2f m/s wrist boost", p.boostedVelocity.norm(), req.wristBoost);
            std::printf("\n");
            if (a.step)
                std::printf("step: the left foot %.2f m forward, lift-off at t = %.3f s, landing at %.3f s; release "
                            "%+.3f s from the landing (%s); the base adds (%.3f, %.3f, %.3f) m/s at the ball; peak leg "
                            "torque ratio %.3f (%s)\n",
                            req.stepOptions.length, kp.liftOff, kp.landing, kp.stepReleaseOffset,
                            std::isnan(a.stepReleaseOffset) ? "searched: the fastest timing that passes every check" : "given",
                            kp.baseContribution.x(), kp.baseContribution.y(), kp.baseContribution.z(),
                            kp.maxLegTorqueRatio, kp.maxLegTorqueJoint.c_str());
            printChecks(p.checks);
            std::printf("%s\n", p.checks.allPassed() ? "every check passed" : "NOT every check passed");
            printLanding(p, a.out);
        }
    });
}

}  // namespace throwkit::cli
