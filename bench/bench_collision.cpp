// Self-collision speed on the Hubo KHR-4 (primitive shells, shipped SRDF, ground on), with plain FCL (the peer)
// in the same binary:
//   SelfCollision/{throwkit,fcl_allpairs}        boolean whole-body check (self + ground), random whole-body
//                                               poses; fcl_allpairs = fcl::collide on every enabled pair in
//                                               order, no pre-test, stopping at the first contact
//   SelfCollisionFree/{throwkit,fcl_allpairs}    the same on collision-free random poses only (the worst case
//                                               for early exit: every pair must be cleared; what the SRM keeps)
//   SelfCollisionArm/{throwkit,fcl_allpairs}     SRM-style poses: right_arm_waist random, the rest at home
//   FkThenCheckArm/{throwkit,fcl_allpairs}       the SRM builder's inner loop: FK of the whole body into one Data,
//                                               then the check (the link poses are in cache, as in real use)
//   FkArm/throwkit                               that FK alone, to subtract
//   CollidingPairs/{throwkit,fcl_allpairs}       every colliding pair (no early exit)
//   MinDistance/{throwkit,fcl_allpairs}          minimum signed distance (fcl::distance on every pair)
// Forward kinematics is done beforehand (1024 poses cycled, so branch prediction cannot learn one pose); the time
// is the collision query alone. Besides Google Benchmark's mean over the cycle, each case reports the median and
// the 90th percentile of the per-pose time (counters median_ns, p90_ns: each pose timed over 16 repetitions).
#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>

using namespace throwkit;

namespace
{

enum class PoseSet
{
    WholeBody,
    Free,
    Arm,
};

struct Fixture
{
    robots::Model model;
    std::unique_ptr<collision::CollisionModel> cm;
    std::vector<robots::Data> wholeBody, free, arm;
    std::vector<Eigen::VectorXd> armQ;

    Fixture()
    {
        model = robots::loadModel(robots::defaultRobotPath());
        cm = std::make_unique<collision::CollisionModel>(model);
        collision::CollisionData cd(*cm);
        std::mt19937_64 rng(1);
        auto uniform = [&](int k) {
            return std::uniform_real_distribution<double>(model.lowerLimits[k], model.upperLimits[k])(rng);
        };
        while (wholeBody.size() < 1024 || free.size() < 1024)
        {
            Eigen::VectorXd q(model.nq);
            for (int k = 0; k < model.nq; ++k)
                q[k] = uniform(k);
            robots::Data d(model);
            robots::forwardKinematics(model, d, q);
            const bool isFree = collision::check(*cm, cd, d) == collision::Verdict::Free;
            if (wholeBody.size() < 1024)
                wholeBody.push_back(d);
            if (isFree && free.size() < 1024)
                free.push_back(d);
        }
        const auto* group = model.group("right_arm_waist");
        while (arm.size() < 1024)
        {
            Eigen::VectorXd q = model.homeConfiguration();
            for (int k : group->qIndices)
                q[k] = uniform(k);
            robots::Data d(model);
            robots::forwardKinematics(model, d, q);
            arm.push_back(d);
            armQ.push_back(q);
        }
    }
    const std::vector<robots::Data>& poses(PoseSet s) const
    {
        return s == PoseSet::WholeBody ? wholeBody : s == PoseSet::Free ? free : arm;
    }
};

Fixture& fixture()
{
    static Fixture f;
    return f;
}

/// Median and 90th percentile of the per-pose time of `query` [ns].
template <class Query>
void perPoseCounters(benchmark::State& state, const std::vector<robots::Data>& poses, Query query)
{
    std::vector<double> ns;
    ns.reserve(poses.size());
    constexpr int reps = 16;
    for (const auto& p : poses)
    {
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < reps; ++r)
            benchmark::DoNotOptimize(query(p));
        const auto t1 = std::chrono::steady_clock::now();
        ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
    }
    std::sort(ns.begin(), ns.end());
    state.counters["median_ns"] = ns[ns.size() / 2];
    state.counters["p90_ns"] = ns[ns.size() * 9 / 10];
}

template <class Query>
void run(benchmark::State& state, PoseSet set, Query query)
{
    const auto& poses = fixture().poses(set);
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(query(poses[i]));
        i = (i + 1) & 1023;
    }
    perPoseCounters(state, poses, query);
}

void registerAll()
{
    struct Set
    {
        const char* name;
        PoseSet set;
    };
    for (const Set s : {Set{"SelfCollision", PoseSet::WholeBody}, Set{"SelfCollisionFree", PoseSet::Free},
                        Set{"SelfCollisionArm", PoseSet::Arm}})
    {
        benchmark::RegisterBenchmark((std::string(s.name) + "/throwkit").c_str(), [s](benchmark::State& st) {
            auto& f = fixture();
            collision::CollisionData cd(*f.cm);
            run(st, s.set, [&](const robots::Data& d) { return collision::check(*f.cm, cd, d); });
        });
        benchmark::RegisterBenchmark((std::string(s.name) + "/fcl_allpairs").c_str(), [s](benchmark::State& st) {
            auto& f = fixture();
            collision::CollisionData cd(*f.cm);
            run(st, s.set, [&](const robots::Data& d) { return collision::checkPlain(*f.cm, cd, d); });
        });
    }
    // FK + check on one Data (hot), as the SRM builder does it.
    auto fkThen = [](benchmark::State& st, int mode) {
        auto& f = fixture();
        collision::CollisionData cd(*f.cm);
        robots::Data kin(f.model);
        size_t i = 0;
        for (auto _ : st)
        {
            robots::forwardKinematics(f.model, kin, f.armQ[i]);
            if (mode == 0)
                benchmark::DoNotOptimize(collision::check(*f.cm, cd, kin));
            else if (mode == 1)
                benchmark::DoNotOptimize(collision::checkPlain(*f.cm, cd, kin));
            else
                benchmark::DoNotOptimize(kin.linkPose.back().translation.x());
            i = (i + 1) & 1023;
        }
    };
    benchmark::RegisterBenchmark("FkThenCheckArm/throwkit", [fkThen](benchmark::State& st) { fkThen(st, 0); });
    benchmark::RegisterBenchmark("FkThenCheckArm/fcl_allpairs", [fkThen](benchmark::State& st) { fkThen(st, 1); });
    benchmark::RegisterBenchmark("FkArm/throwkit", [fkThen](benchmark::State& st) { fkThen(st, 2); });
    benchmark::RegisterBenchmark("CollidingPairs/throwkit", [](benchmark::State& st) {
        auto& f = fixture();
        collision::CollisionData cd(*f.cm);
        std::vector<collision::BodyPair> out;
        out.reserve(f.cm->enabledPairs().size());
        run(st, PoseSet::WholeBody, [&](const robots::Data& d) { return collision::collidingPairs(*f.cm, cd, d, out); });
    });
    benchmark::RegisterBenchmark("CollidingPairs/fcl_allpairs", [](benchmark::State& st) {
        auto& f = fixture();
        collision::CollisionData cd(*f.cm);
        std::vector<collision::BodyPair> out;
        out.reserve(f.cm->enabledPairs().size());
        run(st, PoseSet::WholeBody,
            [&](const robots::Data& d) { return collision::collidingPairsPlain(*f.cm, cd, d, out); });
    });
    benchmark::RegisterBenchmark("MinDistance/throwkit", [](benchmark::State& st) {
        auto& f = fixture();
        collision::CollisionData cd(*f.cm);
        run(st, PoseSet::Free, [&](const robots::Data& d) { return collision::minimumDistance(*f.cm, cd, d).distance; });
    });
    benchmark::RegisterBenchmark("MinDistance/fcl_allpairs", [](benchmark::State& st) {
        auto& f = fixture();
        collision::CollisionData cd(*f.cm);
        run(st, PoseSet::Free,
            [&](const robots::Data& d) { return collision::minimumDistancePlain(*f.cm, cd, d).distance; });
    });
}

}  // namespace

int main(int argc, char** argv)
{
    registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
