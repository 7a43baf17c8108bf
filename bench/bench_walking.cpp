// Walking reference generation: 20 steps sampled at 200 Hz (issue 6 target: <= 1 ms).
//   build/bench/bench_walking --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <throwkit/walking/walking.hpp>

#include <benchmark/benchmark.h>

namespace tw = throwkit::walking;

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Kajita 3D-LIPM with the eq. 42 law, 20 steps turning pi/10 (the circle), generated and sampled at 200 Hz.
void Walk20Steps200Hz(benchmark::State& state)
{
    const tw::LipmWalkGenerator generator{tw::LipmWalkOptions{}};
    const tw::FootstepPlan plan = tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0);
    for (auto _ : state)
    {
        const tw::WalkingPattern pattern = generator.generate(plan);
        tw::WalkingReference ref = pattern.sample(200.0);
        benchmark::DoNotOptimize(ref.samples.data());
    }
}

/// The same walk with the planned footholds kept (DCM backward recursion).
void Walk20Steps200HzFixedFootholds(benchmark::State& state)
{
    tw::LipmWalkOptions options;
    options.footholds = tw::FootholdMode::Plan;
    const tw::LipmWalkGenerator generator{options};
    const tw::FootstepPlan plan = tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0);
    for (auto _ : state)
    {
        const tw::WalkingPattern pattern = generator.generate(plan);
        tw::WalkingReference ref = pattern.sample(200.0);
        benchmark::DoNotOptimize(ref.samples.data());
    }
}

/// Only the generation (segments, footholds, reach check), no sampling.
void Walk20StepsGenerateOnly(benchmark::State& state)
{
    const tw::LipmWalkGenerator generator{tw::LipmWalkOptions{}};
    const tw::FootstepPlan plan = tw::makeTurningPlan(20, 0.15, 0.12, kPi / 10.0);
    for (auto _ : state)
    {
        tw::WalkingPattern pattern = generator.generate(plan);
        benchmark::DoNotOptimize(&pattern);
    }
}

/// Erbatur & Kurt natural-ZMP series (N = 101, d = 10), 20 steps of 1.5 s at 200 Hz (6001 samples).
void Fourier20Steps200Hz(benchmark::State& state)
{
    tw::FourierWalkOptions options;
    options.steps = 20;
    for (auto _ : state)
    {
        const tw::WalkingPattern pattern = tw::generateFourierWalk(options);
        tw::WalkingReference ref = pattern.sample(200.0);
        benchmark::DoNotOptimize(ref.samples.data());
    }
}

}  // namespace

BENCHMARK(Walk20Steps200Hz)->Name("Walk20Steps200Hz/throwkit")->Unit(benchmark::kMicrosecond);
BENCHMARK(Walk20Steps200HzFixedFootholds)->Name("Walk20Steps200HzFixedFootholds/throwkit")->Unit(benchmark::kMicrosecond);
BENCHMARK(Walk20StepsGenerateOnly)->Name("Walk20StepsGenerateOnly/throwkit")->Unit(benchmark::kMicrosecond);
BENCHMARK(Fourier20Steps200Hz)->Name("Fourier20Steps200Hz/throwkit")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
