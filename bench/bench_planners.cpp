// End-to-end throw planning with a cached map: 3.0 m/s at 45 degrees, one seed per repetition (seeds 1..50), so
// the median aggregate is the median over seeds. ThrowPlan/throwkit draws the release pose (the default anchor);
// ThrowPlan/paper_order draws L_d(0) as Lofaro et al. 2012 did; ThrowPlan/forward_difference_ascent is the default
// with the posture ascent's gradient by forward differences. Infeasible seeds count too (counter `failed`).
#include <throwkit/planners/throw_planner.hpp>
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
    srm::SparseReachableMap map;
    Fixture()
    {
        planners::setOmplLogLevel(planners::OmplLogLevel::Warn);  // OMPL is chatty at its default level
        srm::BuildOptions o;
        o.group = "right_arm_waist";
        o.ee = "ball";
        o.samples = 1000000;
        map = srm::findOrBuild(model, o, std::string(THROWKIT_BINARY_DIR) + "/bench/srm_cache");
    }
};

void planSeeds(benchmark::State& state, planners::LineAnchor anchor, std::uint64_t& seed,
               bool closedFormGradient = true)
{
    static const Fixture f;
    planners::ThrowRequest r;
    r.speed = 3.0;
    r.elevation = 45 * M_PI / 180;
    r.anchor = anchor;
    r.anchorAscent.closedFormGradient = closedFormGradient;
    double failed = 0, srmIk = 0, posture = 0, ompl = 0, checks = 0, n = 0;
    for (auto _ : state)
    {
        r.seed = seed++;
        try
        {
            const planners::ThrowPlan p = planners::planThrow(f.model, f.cm, f.map, r);
            srmIk += p.timingMs.at("srm_start_and_ik");
            posture += p.timingMs.at("posture");
            ompl += p.timingMs.at("ompl");
            checks += p.timingMs.at("checks");
            n += 1;
        }
        catch (const InfeasibleError&)
        {
            failed += 1;
        }
    }
    state.counters["failed"] = failed;
    state.counters["srm_ik_ms"] = n > 0 ? srmIk / n : 0;
    state.counters["posture_ms"] = n > 0 ? posture / n : 0;
    state.counters["ompl_ms"] = n > 0 ? ompl / n : 0;
    state.counters["checks_ms"] = n > 0 ? checks / n : 0;
}

void ThrowPlan_throwkit(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, planners::LineAnchor::Release, seed);
}

void ThrowPlan_paperOrder(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, planners::LineAnchor::Start, seed);
}

// The default planner with the posture ascent's gradient taken by forward differences (n + 1 LPs per step)
// instead of the closed form: the same seeds, for the ratio.
void ThrowPlan_forwardDifferenceAscent(benchmark::State& state)
{
    static std::uint64_t seed = 1;
    planSeeds(state, planners::LineAnchor::Release, seed, false);
}
}  // namespace

BENCHMARK(ThrowPlan_throwkit)
    ->Name("ThrowPlan/throwkit")
    ->Iterations(1)
    ->Repetitions(50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ThrowPlan_paperOrder)
    ->Name("ThrowPlan/paper_order")
    ->Iterations(1)
    ->Repetitions(50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(ThrowPlan_forwardDifferenceAscent)
    ->Name("ThrowPlan/forward_difference_ascent")
    ->Iterations(1)
    ->Repetitions(50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
