// Sparse reachable map speed on the Hubo KHR-4 (issue 4 aims: build >= 500,000 samples/s, load <= 50 ms,
// nearest query <= 1 us), run as
//   build/bench/bench_srm --benchmark_counters_tabular=true
// Cases:
//   BuildRightArmWaist/throwkit/<samples>   build right_arm_waist, ee ball, collision filtering on, 2 threads;
//                                           samples/s (items_per_second), the fraction that needed the full FK
//                                           and collision check (checked), and kept poses
//   BuildRightArmWaistCheckEvery/throwkit   the same with every sample collision-checked (the raw per-sample cost)
//   Load10M/throwkit                        mmap + verify (checksum, index) of a 10-million-sample map; bytes
//   Load10MRead/throwkit                    the same read into huge-page memory (LoadMode::Read)
//   Nearest/throwkit                        exact nearest stored pose to points drawn near the map's points
//   NearestUniform/throwkit                 ... to points uniform in the map's bounding box
//   WithinDistance/throwkit                 the eq. 6 test min |x - SRM| < d with d = the resolution
// The 10-million-sample map is built once into build/bench/srm_cache (the SRM cache) and reused.
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/cache.hpp>
#include <throwkit/srm/map.hpp>

#include <benchmark/benchmark.h>

#include <memory>

using namespace throwkit;

namespace
{

const robots::Model& hubo()
{
    static const robots::Model m = robots::loadModel(robots::defaultRobotPath());
    return m;
}

srm::BuildOptions huboOptions(std::uint64_t samples)
{
    srm::BuildOptions o;
    o.group = "right_arm_waist";
    o.ee = "ball";
    o.samples = samples;
    o.threads = 2;
    return o;
}

const srm::SparseReachableMap& map10M(std::string* path = nullptr)
{
    static std::string file;
    static const srm::SparseReachableMap m = [] {
        srm::CacheReport rep;
        auto map = srm::findOrBuild(hubo(), huboOptions(10000000), std::string(THROWKIT_BINARY_DIR) +
                                    "/bench/srm_cache", &rep);
        file = rep.path;
        return map;
    }();
    if (path != nullptr)
        *path = file;
    return m;
}

void build(benchmark::State& state, bool checkEvery)
{
    srm::BuildOptions o = huboOptions(static_cast<std::uint64_t>(state.range(0)));
    o.checkEverySample = checkEvery;
    srm::BuildStats stats;
    for (auto _ : state)
    {
        srm::SrmBuilder builder(hubo(), o);
        auto bytes = builder.buildBytes(&stats);
        benchmark::DoNotOptimize(bytes.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
    state.counters["checked"] = static_cast<double>(stats.checked) / static_cast<double>(stats.samples);
    state.counters["rejected"] =
        static_cast<double>(stats.selfCollision + stats.groundCollision + stats.worldCollision) /
        std::max<double>(1.0, static_cast<double>(stats.checked));
    state.counters["kept"] = static_cast<double>(stats.kept);
    state.counters["cells"] = static_cast<double>(stats.cells);
}

void BuildRightArmWaist(benchmark::State& state)
{
    build(state, false);
}

void BuildRightArmWaistCheckEvery(benchmark::State& state)
{
    build(state, true);
}

void load10M(benchmark::State& state, srm::LoadMode mode)
{
    std::string path;
    const auto& ref = map10M(&path);
    for (auto _ : state)
    {
        auto m = srm::SparseReachableMap::load(path, {}, mode);
        benchmark::DoNotOptimize(m.numPoses());
    }
    state.counters["bytes"] = static_cast<double>(ref.fileSize());
    state.counters["poses"] = static_cast<double>(ref.numPoses());
    state.counters["cells"] = static_cast<double>(ref.numCells());
}

void Load10M(benchmark::State& state)
{
    load10M(state, srm::LoadMode::Map);
}

void Load10MRead(benchmark::State& state)
{
    load10M(state, srm::LoadMode::Read);
}

std::vector<Eigen::Vector3d> queryPoints(bool nearPoints)
{
    const auto& m = map10M();
    std::vector<Eigen::Vector3d> pts;
    srm::CounterRng rng(17);
    const Eigen::AlignedBox3d box = m.bounds();
    for (int k = 0; k < 4096; ++k)
    {
        if (nearPoints)
        {
            const Eigen::Vector3d jitter(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
            pts.push_back(m.position(m.randomPose(rng)) + 0.04 * jitter);
        }
        else
        {
            const Eigen::Vector3d u(rng.uniform(), rng.uniform(), rng.uniform());
            pts.push_back(box.min() + u.cwiseProduct(box.sizes()));
        }
    }
    return pts;
}

void nearest(benchmark::State& state, bool nearPoints)
{
    const auto& m = map10M();
    const auto pts = queryPoints(nearPoints);
    std::size_t k = 0;
    srm::Neighbor n;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(m.nearest(pts[k], n));
        benchmark::DoNotOptimize(n.distance);
        k = (k + 1) & 4095;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void Nearest(benchmark::State& state)
{
    nearest(state, true);
}

void NearestUniform(benchmark::State& state)
{
    nearest(state, false);
}

void WithinDistance(benchmark::State& state)
{
    const auto& m = map10M();
    const auto pts = queryPoints(true);
    std::size_t k = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(m.withinDistance(pts[k], m.resolution()));
        k = (k + 1) & 4095;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BuildRightArmWaist)->Name("BuildRightArmWaist/throwkit")->Arg(1000000)->Arg(10000000)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BuildRightArmWaistCheckEvery)->Name("BuildRightArmWaistCheckEvery/throwkit")->Arg(200000)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Load10M)->Name("Load10M/throwkit")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Load10MRead)->Name("Load10MRead/throwkit")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Nearest)->Name("Nearest/throwkit")->Unit(benchmark::kNanosecond);
BENCHMARK(NearestUniform)->Name("NearestUniform/throwkit")->Unit(benchmark::kNanosecond);
BENCHMARK(WithinDistance)->Name("WithinDistance/throwkit")->Unit(benchmark::kNanosecond);

BENCHMARK_MAIN();
