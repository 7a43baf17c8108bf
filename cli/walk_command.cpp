// throwkit CLI -- `walk`: walking references from the 3D-LIPM (Kajita 2001) or natural-ZMP Fourier series
// (Erbatur & Kurt), written as a CSV with a documented header.
//
// CSV columns (one row per sample at --rate, header line first):
//   t                                   time [s]
//   com_x,com_y,com_z                   CoM [m] (com_z = z_c)
//   com_vx,com_vy,com_vz                CoM velocity [m/s]
//   zmp_x,zmp_y                         ZMP reference [m]
//   dcm_x,dcm_y                         capture point c + T_c c' [m]
//   lfoot_x,lfoot_y,lfoot_z,lfoot_yaw   left sole centre [m] and heading [rad]
//   rfoot_x,rfoot_y,rfoot_z,rfoot_yaw   right sole centre [m] and heading [rad]
//   phase                               double | left | right (left = single support on the left foot)
#include "commands.hpp"
#include "common.hpp"
#include "input_files.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/walking/walking.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace throwkit::cli
{

namespace
{

namespace tw = throwkit::walking;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

/// Every flag of `walk`. Defaults marked (lipm) / (fourier) depend on --generator.
struct WalkOptions
{
    std::string generator = "lipm";
    std::string plan;
    int steps = 10;
    double stepLength = 0.15;       // (lipm) walking-math §2.2 reference step; (fourier) 0.105 = 7 cm/s x 1.5 s
    double turnDeg = 0.0;
    std::string firstSide = "left";
    bool throwStep = false;
    double throwForward = 0.10;     // seed 002 §V: "stepped forward 10cm with the left"
    std::string footholds;          // law | plan; default: law for generated walks, plan for --plan
    double footSpacing = 0.12;      // (lipm) Kajita Table 1 pelvis width; (fourier) 0.08, E&K Table II
    double comHeight = 0.542;       // (lipm) Kajita §5; (fourier) 0.7, walking-math §2.5
    double gravity = tw::kDefaultGravity;
    double singleSupport = 0.4;     // Kajita Fig. 5
    double doubleSupport = 0.1;     // Kajita Fig. 5
    double startTime = 1.0;
    double stopTime = 0.5;
    double settleTime = 1.0;
    std::string weights = "10,1";   // PythonRobotics bipedal_planner a = 10, b = 1
    double stepHeight = 0.02;       // E&K Table II
    double footLength = 0.21;       // (lipm) Kajita §5; (fourier) 0.25, E&K Table I
    double footWidth = 0.10;        // (lipm) Kajita §5; (fourier) 0.12, E&K Table I
    double zmpTravel = 0.0;         // (lipm, --footholds plan) 0; (fourier) b = 0.03, walking-math §2.5
    double legLength = 0.6;         // (lipm) Kajita Table 1 thigh + shank; (fourier) 0 = no check
    double ankleHeight = 0.11;      // Kajita Table 1 ankle-sole distance
    double hipWidth = 0.12;         // Kajita Table 1 pelvis width
    double minFootSeparation = 0.0;
    double stepTime = 1.5;          // (fourier) T0, walking-math §2.5
    double zmpLateral = 0.05;       // (fourier) A, E&K Table II (0.1 m foot-to-foot ZMP distance)
    int terms = 101;                // (fourier) N
    std::string sigma = "fixed";    // (fourier) none | lanczos | fixed
    double sigmaD = 10.0;           // (fourier) d: double support 2 T0/d = 0.3 s (walking-math §2.6)
    bool exact = false;
    double rate = 200.0;            // hubo-facts §2.1: HUBO_LOOP_PERIOD 0.005 s = 200 Hz
    std::string output;
    bool json = false;
};

/// Library parameter name -> CLI flag, to name the flag in error messages.
struct FlagName
{
    const char* parameter;
    const char* flag;
};

constexpr FlagName kFlags[] = {
    {"comHeight", "--com-height"},
    {"gravity", "--gravity"},
    {"singleSupport", "--single-support"},
    {"doubleSupport", "--double-support"},
    {"startDuration", "--start-time"},
    {"stopDuration", "--stop-time"},
    {"settleDuration", "--settle-time"},
    {"positionWeight", "--weights"},
    {"speedWeight", "--weights"},
    {"stepHeight", "--step-height"},
    {"foot.length", "--foot-length"},
    {"foot.width", "--foot-width"},
    {"zmpTravel", "--zmp-travel"},
    {"leg.length", "--leg-length"},
    {"leg.ankleHeight", "--ankle-height"},
    {"leg.hipHalfWidth", "--hip-width"},
    {"minFootSeparation", "--min-foot-separation"},
    {"stepTime", "--step-time"},
    {"stepLength", "--step-length"},
    {"zmpLateral", "--zmp-lateral"},
    {"terms", "--terms"},
    {"sigmaD", "--sigma-d"},
    {"footSeparation", "--foot-spacing"},
    {"turnPerStep", "--turn-deg"},
    {"rate", "--rate"},
    {"forward", "--throw-forward"},
};

bool startsWith(const std::string& text, const std::string& prefix)
{
    return text.compare(0, prefix.size(), prefix) == 0;
}

/// Rethrow a walking-library error as InputError naming the flag or the plan field.
[[noreturn]] void rethrow(const tw::WalkingInputError& e, const WalkOptions& o)
{
    const std::string what = e.what();
    if (!o.plan.empty() && (startsWith(what, "steps") || startsWith(what, "stance")))
    {
        throw InputError("--plan " + o.plan + ": " + what);
    }
    if (startsWith(what, "steps[") || startsWith(what, "stance"))
    {
        throw InputError("--steps/--step-length/--turn-deg/--foot-spacing: " + what);
    }
    if (startsWith(what, "steps "))
    {
        throw InputError("--steps: " + what);
    }
    for (const FlagName& f : kFlags)
    {
        const std::string p = f.parameter;
        if (startsWith(what, p + " ") || startsWith(what, p + ":") || startsWith(what, p + "."))
        {
            throw InputError(std::string(f.flag) + ": " + what);
        }
    }
    if (startsWith(what, "positionWeight + speedWeight"))
    {
        throw InputError("--weights: " + what);
    }
    throw InputError(what);
}

/// The --plan file (parser in input_files.cpp, shared with the fuzz target).
tw::FootstepPlan readPlan(const std::string& path, double footSpacing)
{
    return parseWalkPlan(readTextFile(path, "--plan"), path, footSpacing);
}

json footJson(const tw::Footstep& f)
{
    return {{"x", f.x}, {"y", f.y}, {"yaw", f.yaw}, {"side", tw::toString(f.side)}};
}

void appendNumber(std::string& out, double value)
{
    char buffer[32];
    const int n = std::snprintf(buffer, sizeof(buffer), "%.10g", value);
    out.append(buffer, static_cast<std::size_t>(n));
}

std::string toCsv(const tw::WalkingReference& ref)
{
    std::string out;
    out.reserve(64 + ref.samples.size() * 240);
    out += "t,com_x,com_y,com_z,com_vx,com_vy,com_vz,zmp_x,zmp_y,dcm_x,dcm_y,"
           "lfoot_x,lfoot_y,lfoot_z,lfoot_yaw,rfoot_x,rfoot_y,rfoot_z,rfoot_yaw,phase\n";
    for (const tw::WalkingSample& s : ref.samples)
    {
        const double values[] = {s.t,           s.com.x(),     s.com.y(),     s.com.z(),     s.comVelocity.x(),
                                 s.comVelocity.y(), s.comVelocity.z(), s.zmp.x(), s.zmp.y(),     s.dcm.x(),
                                 s.dcm.y(),     s.left.x,      s.left.y,      s.left.z,      s.left.yaw,
                                 s.right.x,     s.right.y,     s.right.z,     s.right.yaw};
        for (double v : values)
        {
            appendNumber(out, v);
            out += ',';
        }
        out += tw::toString(s.phase);
        out += '\n';
    }
    return out;
}

double wrapAngle(double a)
{
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a < 0.0)
    {
        a += 2.0 * kPi;
    }
    return a - kPi;
}

void runWalk(const WalkOptions& o, const CLI::App& sub)
{
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const bool fourier = o.generator == "fourier";
    if (!fourier && o.generator != "lipm")
    {
        throw InputError("--generator must be lipm or fourier (got \"" + o.generator + "\")");
    }
    auto given = [&](const char* flag) { return sub.count(flag) > 0; };
    auto pick = [&](const char* flag, double value, double fourierDefault)
    { return (fourier && !given(flag)) ? fourierDefault : value; };

    tw::WalkingPattern pattern;
    std::string footholdMode;
    try
    {
        if (fourier)
        {
            for (const char* flag : {"--plan", "--turn-deg", "--throw-step", "--footholds", "--weights",
                                     "--single-support", "--double-support", "--start-time", "--stop-time",
                                     "--settle-time", "--first"})
            {
                if (given(flag))
                {
                    throw InputError(std::string(flag) +
                                     " is a --generator lipm option (the fourier generator walks straight with "
                                     "--steps, --step-length, --step-time)");
                }
            }
            tw::FourierWalkOptions f;
            f.steps = o.steps;
            f.footSeparation = pick("--foot-spacing", o.footSpacing, 0.08);
            f.stepHeight = o.stepHeight;
            f.foot.length = pick("--foot-length", o.footLength, 0.25);
            f.foot.width = pick("--foot-width", o.footWidth, 0.12);
            f.exact = o.exact;
            f.leg.length = pick("--leg-length", o.legLength, 0.0);
            f.leg.ankleHeight = o.ankleHeight;
            f.leg.hipHalfWidth = 0.5 * o.hipWidth;
            f.zmp.stepTime = o.stepTime;
            f.zmp.stepLength = pick("--step-length", o.stepLength, 0.105);
            f.zmp.zmpTravel = pick("--zmp-travel", o.zmpTravel, 0.03);
            f.zmp.zmpLateral = o.zmpLateral;
            f.zmp.comHeight = pick("--com-height", o.comHeight, 0.7);
            f.zmp.gravity = o.gravity;
            f.zmp.terms = o.terms;
            f.zmp.sigmaD = o.sigmaD;
            if (o.sigma == "none")
            {
                f.zmp.sigma = tw::SigmaMode::None;
            }
            else if (o.sigma == "lanczos")
            {
                f.zmp.sigma = tw::SigmaMode::Lanczos;
            }
            else if (o.sigma == "fixed")
            {
                f.zmp.sigma = tw::SigmaMode::Fixed;
            }
            else
            {
                throw InputError("--sigma must be none, lanczos or fixed (got \"" + o.sigma + "\")");
            }
            pattern = tw::generateFourierWalk(f);
        }
        else
        {
            for (const char* flag : {"--terms", "--sigma", "--sigma-d", "--step-time", "--zmp-lateral", "--exact"})
            {
                if (given(flag))
                {
                    throw InputError(std::string(flag) + " is a --generator fourier option");
                }
            }
            tw::LipmWalkOptions l;
            l.comHeight = o.comHeight;
            l.gravity = o.gravity;
            l.singleSupport = o.singleSupport;
            l.doubleSupport = o.doubleSupport;
            l.startDuration = o.startTime;
            l.stopDuration = o.stopTime;
            l.settleDuration = o.settleTime;
            const std::vector<double> w = parseNumberList(o.weights, 2, "--weights");
            l.positionWeight = w[0];
            l.speedWeight = w[1];
            l.stepHeight = o.stepHeight;
            l.foot.length = o.footLength;
            l.foot.width = o.footWidth;
            l.zmpTravel = o.zmpTravel;
            l.leg.length = o.legLength;
            l.leg.ankleHeight = o.ankleHeight;
            l.leg.hipHalfWidth = 0.5 * o.hipWidth;
            l.minFootSeparation = o.minFootSeparation;
            footholdMode = o.footholds.empty() ? (o.plan.empty() && !o.throwStep ? "law" : "plan") : o.footholds;
            if (footholdMode != "law" && footholdMode != "plan")
            {
                throw InputError("--footholds must be law or plan (got \"" + footholdMode + "\")");
            }
            l.footholds = footholdMode == "law" ? tw::FootholdMode::Law : tw::FootholdMode::Plan;
            if (l.footholds == tw::FootholdMode::Law && given("--zmp-travel"))
            {
                throw InputError("--zmp-travel needs --footholds plan (the eq. 42 law keeps the ZMP at the sole "
                                 "centre)");
            }
            tw::FootstepPlan plan;
            if (!o.plan.empty())
            {
                for (const char* flag : {"--steps", "--step-length", "--turn-deg", "--throw-step", "--first"})
                {
                    if (given(flag))
                    {
                        throw InputError(std::string(flag) + " cannot be combined with --plan (the file gives the "
                                                             "steps)");
                    }
                }
                plan = readPlan(o.plan, o.footSpacing);
            }
            else if (o.throwStep)
            {
                plan = tw::makeThrowingStepPlan(o.footSpacing, o.throwForward, parseSide(o.firstSide, "--first"));
            }
            else
            {
                plan = tw::makeTurningPlan(o.steps, o.stepLength, o.footSpacing, o.turnDeg * kPi / 180.0,
                                           parseSide(o.firstSide, "--first"));
            }
            pattern = tw::LipmWalkGenerator(l).generate(plan);
        }
    }
    catch (const tw::WalkingInputError& e)
    {
        rethrow(e, o);
    }
    const auto t1 = Clock::now();
    tw::WalkingReference ref;
    try
    {
        ref = pattern.sample(o.rate);
    }
    catch (const tw::WalkingInputError& e)
    {
        rethrow(e, o);
    }
    const auto t2 = Clock::now();
    if (!o.output.empty())
    {
        try
        {
            writeFileAtomic(o.output, toCsv(ref));
        }
        catch (const InputError& e)
        {
            throw InputError(std::string("-o/--output: ") + e.what());
        }
    }
    const auto t3 = Clock::now();

    double marginTime = 0.0;
    const double margin = tw::WalkingPattern::minimumZmpMargin(pattern, ref, &marginTime);
    const tw::FootstepPlan& f = pattern.footholds();
    json steps = json::array();
    for (const tw::Footstep& s : f.steps)
    {
        steps.push_back(footJson(s));
    }
    json phases = json::array();
    for (const tw::PhaseInterval& p : pattern.phases())
    {
        phases.push_back({{"phase", tw::toString(p.phase)}, {"begin", p.begin}, {"end", p.end}});
    }
    const std::vector<int> overlaps = tw::overlappingLandings(f, pattern.foot());
    double maxSpeed = 0.0;
    for (const tw::WalkingSample& s : ref.samples)
    {
        maxSpeed = std::max(maxSpeed, s.comVelocity.norm());
    }
    const tw::WalkingSample& last = ref.samples.back();
    auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    json out = {
        {"generator", o.generator},
        {"samples", ref.samples.size()},
        {"duration", ref.duration},
        {"rate_hz", ref.rate},
        {"com_height", ref.comHeight},
        {"foot", {{"length", pattern.foot().length}, {"width", pattern.foot().width}}},
        {"footsteps", steps},
        {"stance", {{"left", footJson(f.stanceLeft)}, {"right", footJson(f.stanceRight)}}},
        {"phases", phases},
        {"zmp_min_margin", margin},
        {"zmp_min_margin_time", marginTime},
        {"zmp_inside_support_polygon", margin > 0.0},
        {"sole_overlaps", overlaps},
        {"max_com_speed", maxSpeed},
        {"final_com", {last.com.x(), last.com.y(), last.com.z()}},
        {"final_com_speed", last.comVelocity.norm()},
        {"file", o.output.empty() ? json(nullptr) : json(o.output)},
        {"timing_ms", {{"generate", ms(t1 - t0)}, {"sample", ms(t2 - t1)}, {"write", ms(t3 - t2)}}},
    };
    if (!fourier)
    {
        out["footholds"] = footholdMode;
        // A walk whose headings add up to whole turns should come back to its stance (Kajita §4.3; with the law
        // the start transient leaves a few mm, docs/walking-math.md §2.4).
        const tw::Footstep& lastStep = f.steps.back();
        const tw::Footstep& start = f.stance(lastStep.side);
        const double turns = (lastStep.yaw - start.yaw) / (2.0 * kPi);
        if (std::abs(turns) > 0.5 && std::abs(turns - std::round(turns)) < 1e-9)
        {
            const double positionError = (lastStep.position() - start.position()).norm();
            const double headingError = std::abs(wrapAngle(lastStep.yaw - start.yaw));
            out["closure"] = {{"turns", std::round(turns)},
                              {"foot", tw::toString(lastStep.side)},
                              {"position_error", positionError},
                              {"heading_error", headingError},
                              {"tolerance", 0.02},
                              {"closed", positionError <= 0.02 && headingError <= 1e-9}};
        }
    }
    if (!overlaps.empty())
    {
        std::cerr << "warning: " << overlaps.size() << " landing(s) put a sole over the supporting sole (first: steps["
                  << overlaps.front() << "]); the 3D-LIPM treats the feet as points -- widen --foot-spacing or "
                  << "turn less per step for a real robot\n";
    }
    if (o.json)
    {
        printJson(out);
    }
    else
    {
        std::cout << "walk (" << o.generator << (fourier ? "" : ", footholds " + footholdMode) << "): "
                  << f.steps.size() << " steps, " << ref.samples.size() << " samples over " << ref.duration
                  << " s at " << ref.rate << " Hz" << (o.output.empty() ? "" : " -> " + o.output) << "\n";
        std::cout << "  ZMP margin to the support polygon: min " << margin << " m (t = " << marginTime << " s)\n";
        if (out.contains("closure"))
        {
            std::cout << "  circle closure: " << out["closure"]["position_error"].get<double>() << " m, "
                      << (out["closure"]["closed"].get<bool>() ? "closed" : "NOT closed") << "\n";
        }
    }
    if (!(margin > 0.0))
    {
        throw InfeasibleError("the ZMP reference leaves the support polygon by " + std::to_string(-margin) +
                              " m at t = " + std::to_string(marginTime) + " s");
    }
}

}  // namespace

void registerWalkCommand(CLI::App& app)
{
    auto options = std::make_shared<WalkOptions>();
    CLI::App* sub = app.add_subcommand(
        "walk", "walking reference (CSV: t, CoM x y z and velocity, ZMP, DCM, left/right foot x y z yaw, phase)");
    WalkOptions& o = *options;
    sub->add_option("--generator", o.generator,
                    "lipm = Kajita 3D-LIPM foot placement (default), fourier = Erbatur-Kurt natural-ZMP series");
    sub->add_option("--plan", o.plan,
                    "footstep plan JSON {\"stance\": {\"left\": {x,y,yaw}, \"right\": {...}}, \"steps\": "
                    "[{\"x\",\"y\",\"yaw\",\"side\"}, ...]} (lipm; footholds kept exactly unless --footholds law)");
    sub->add_option("--steps", o.steps, "number of steps (landings)")->capture_default_str();
    sub->add_option("--step-length", o.stepLength, "step length B [m] (lipm 0.15, fourier 0.105)");
    sub->add_option("--turn-deg", o.turnDeg, "heading change per step [deg] (lipm; 18 with --steps 20 = circle)")
        ->capture_default_str();
    sub->add_option("--first", o.firstSide, "foot that steps first: left or right (lipm)")->capture_default_str();
    sub->add_flag("--throw-step", o.throwStep, "the throwing step: one step of --throw-forward with --first (lipm)");
    sub->add_option("--throw-forward", o.throwForward, "throwing step length [m]")->capture_default_str();
    sub->add_option("--footholds", o.footholds,
                    "lipm: law = Kajita eq. 42 places the landings (default for generated walks), plan = keep the "
                    "given footholds (default for --plan and --throw-step)");
    sub->add_option("--foot-spacing", o.footSpacing, "lateral distance of the foot centres [m] (lipm 0.12, fourier 0.08)");
    sub->add_option("--com-height", o.comHeight, "CoM height z_c [m] (lipm 0.542, fourier 0.7)");
    sub->add_option("--gravity", o.gravity, "gravity [m/s^2]")->capture_default_str();
    sub->add_option("--single-support", o.singleSupport, "single support T_s [s] (lipm)")->capture_default_str();
    sub->add_option("--double-support", o.doubleSupport, "double support T_dbl [s] (lipm)")->capture_default_str();
    sub->add_option("--start-time", o.startTime, "start from rest [s] (lipm)")->capture_default_str();
    sub->add_option("--stop-time", o.stopTime, "stop to rest at the capture point [s] (lipm)")->capture_default_str();
    sub->add_option("--settle-time", o.settleTime, "final shift to the midpoint of the feet [s] (lipm)")
        ->capture_default_str();
    sub->add_option("--weights", o.weights, "eq. 42 weights a,b (lipm)")->capture_default_str();
    sub->add_option("--step-height", o.stepHeight, "swing-foot apex [m]")->capture_default_str();
    sub->add_option("--foot-length", o.footLength, "sole length [m] (lipm 0.21, fourier 0.25)");
    sub->add_option("--foot-width", o.footWidth, "sole width [m] (lipm 0.10, fourier 0.12)");
    sub->add_option("--zmp-travel", o.zmpTravel,
                    "half heel-to-toe ZMP travel b [m] (fourier 0.03; lipm with --footholds plan 0)");
    sub->add_option("--leg-length", o.legLength, "hip-to-ankle reach for the reach check [m], 0 = off (lipm 0.6, fourier 0)");
    sub->add_option("--ankle-height", o.ankleHeight, "ankle above the sole [m]")->capture_default_str();
    sub->add_option("--hip-width", o.hipWidth, "distance between the hip joints [m]")->capture_default_str();
    sub->add_option("--min-foot-separation", o.minFootSeparation,
                    "a landing must be this far on its side of the support foot [m]")
        ->capture_default_str();
    sub->add_option("--step-time", o.stepTime, "step period T0 [s] (fourier)")->capture_default_str();
    sub->add_option("--zmp-lateral", o.zmpLateral, "lateral ZMP amplitude A [m] (fourier)")->capture_default_str();
    sub->add_option("--terms", o.terms, "Fourier harmonics N (fourier)")->capture_default_str();
    sub->add_option("--sigma", o.sigma, "coefficient smoothing: none, lanczos or fixed (fourier)")->capture_default_str();
    sub->add_option("--sigma-d", o.sigmaD, "d of sinc(n pi/d): double support 2 T0/d (fourier)")->capture_default_str();
    sub->add_flag("--exact", o.exact, "use the exact periodic closed forms instead of the series (fourier)");
    sub->add_option("--rate", o.rate, "samples per second [Hz]")->capture_default_str();
    sub->add_option("-o,--output", o.output, "CSV file to write (atomically)");
    sub->add_flag("--json", o.json, "print a JSON summary on stdout");
    sub->callback([options, sub]() { runWalk(*options, *sub); });
}

}  // namespace throwkit::cli
