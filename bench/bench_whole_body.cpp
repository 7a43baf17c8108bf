// End-to-end whole-body throw planning with cached maps (issue 7: aim <= 1 s): one seed per repetition (seeds
// 1..20), so the median aggregate is the median over seeds. Infeasible seeds count too (counter `failed`).
//   WholeBodyPlan/lean    planWholeBodyThrow, 3.0 m/s at 45 deg (right_arm_waist map; lean/rise defaults)
//   WholeBodyPlan/step    the same with the forward step, 3.0 m/s
//   WholeBodyPlan/step_3.5  the step at 3.5 m/s, near its 3.56 m/s ceiling (many seeds infeasible)
//   WholeBodyPlan/stance  planStanceThrow from the whole_body_stance map (1M samples), 2.8 m/s
#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/cache.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

using namespace throwkit;

namespace
{
struct Fixture
{
    robots::Model model = robots::loadModel(robots::defaultRobotPath());
    collision::CollisionModel cm{model};
    srm::SparseReachableMap arm, stance;
    Fixture()
    {
        planners::setOmplLogLevel(planners::OmplLogLevel::Warn);
        const std::string dir = std::string(THROWKIT_BINARY_DIR) + "/bench/srm_cache";
        srm::BuildOptions o;
        o.group = "right_arm_waist";
        o.ee = "ball";
        o.samples = 1000000;
        arm = srm::findOrBuild(model, o, dir);
        o.group = srm::kStanceGroup;
        stance = srm::findOrBuild(model, o, dir);
    }
};

const Fixture& fixture()
{
    static const Fixture f;
    return f;
}

enum class Mode
{
    Lean,
    Step,
    Stance
};

void planSeeds(benchmark::State& state, Mode mode, double speed, std::uint64_t& seed)
{
    const Fixture& f = fixture();
    planners::ThrowRequest r;
    r.speed = speed;
    r.elevation = 45 * M_PI / 180;
    planners::WholeBodyOptions o;
    o.step = mode == Mode::Step;
    double failed = 0, checks = 0, n = 0;
    for (auto _ : state)
    {
        r.seed = seed++;
        try
        {
            const planners::WholeBodyPlan p = mode == Mode::Stance
                                                  ? planners::planStanceThrow(f.model, f.cm, f.stance, r, o)
                                                  : planners::planWholeBodyThrow(f.model, f.cm, f.arm, r, o);
            checks += p.plan.timingMs.at("whole_body_checks");
            n += 1;
        }
        catch (const InfeasibleError&)
        {
            failed += 1;
        }
    }
    state.counters["failed"] = failed;
    state.counters["checks_ms"] = n > 0 ? checks / n : 0;
}

void WholeBody_lean(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, Mode::Lean, 3.0, seed);
}
void WholeBody_step(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, Mode::Step, 3.0, seed);
}
void WholeBody_step35(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, Mode::Step, 3.5, seed);
}
void WholeBody_stance(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, Mode::Stance, 2.8, seed);
}
}  // namespace

BENCHMARK(WholeBody_lean)->Name("WholeBodyPlan/lean")->Iterations(1)->Repetitions(20)->Unit(benchmark::kMillisecond);
BENCHMARK(WholeBody_step)->Name("WholeBodyPlan/step")->Iterations(1)->Repetitions(20)->Unit(benchmark::kMillisecond);
BENCHMARK(WholeBody_step35)
    ->Name("WholeBodyPlan/step_3.5")
    ->Iterations(1)
    ->Repetitions(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(WholeBody_stance)
    ->Name("WholeBodyPlan/stance")
    ->Iterations(1)
    ->Repetitions(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
