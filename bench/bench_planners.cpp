// End-to-end throw planning with a cached map: ThrowPlan/throwkit plans 3.0 m/s at 45 degrees for seed
// 1, 2, 3, ... (one seed per iteration; infeasible seeds count as iterations too, counter `failed`).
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
        srm::BuildOptions o;
        o.group = "right_arm_waist";
        o.ee = "ball";
        o.samples = 1000000;
        map = srm::findOrBuild(model, o, std::string(THROWKIT_BINARY_DIR) + "/bench/srm_cache");
    }
};

void ThrowPlan_throwkit(benchmark::State& state)
{
    static const Fixture f;
    planners::ThrowRequest r;
    r.speed = 3.0;
    r.elevation = 45 * M_PI / 180;
    std::uint64_t seed = 1;
    double failed = 0, srmIk = 0, ompl = 0, checks = 0, n = 0;
    for (auto _ : state)
    {
        r.seed = seed++;
        try
        {
            const planners::ThrowPlan p = planners::planThrow(f.model, f.cm, f.map, r);
            srmIk += p.timingMs.at("srm_start_and_ik");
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
    state.counters["ompl_ms"] = n > 0 ? ompl / n : 0;
    state.counters["checks_ms"] = n > 0 ? checks / n : 0;
}
}  // namespace

BENCHMARK(ThrowPlan_throwkit)->Name("ThrowPlan/throwkit")->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
