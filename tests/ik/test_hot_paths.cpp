// The hot paths allocate nothing once their buffers exist (forward kinematics, Jacobians, inverse dynamics,
// collision checks, IK steps, the speed capacity and its ascent, the map's eq. 4/6 queries), and SRM sampling
// allocates a number of times that does not grow with the sample count. Counted by replacing the global
// operator new of this test binary.
#include <throwkit/collision/checker.hpp>
#include <throwkit/ik/capacity.hpp>
#include <throwkit/ik/tracker.hpp>
#include <throwkit/robots/dynamics.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/hash.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

namespace
{
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* countedAlloc(std::size_t size)
{
    if (counting.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size))
        return p;
    throw std::bad_alloc();
}

// Allocations made while `f` runs.
template <class F>
long allocationsOf(F&& f)
{
    allocations = 0;
    counting = true;
    f();
    counting = false;
    return allocations.load();
}
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size); }
void* operator new[](std::size_t size) { return countedAlloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace throwkit;

namespace
{
struct Hubo
{
    robots::Model model = robots::loadModel(robots::defaultRobotPath());
    const robots::Group* group = model.group("right_arm_waist");
    int ball = model.linkIndex("ball");
};
const Hubo& hubo()
{
    static const Hubo h;
    return h;
}
}  // namespace

// The bytes of a one-thread map of `group`, and the allocations its sampling made.
static std::vector<unsigned char> buildCounted(const std::string& group, std::uint64_t samples, long& count)
{
    srm::BuildOptions o;
    o.group = group;
    o.ee = "ball";
    o.samples = samples;
    o.threads = 1;
    srm::SrmBuilder builder(hubo().model, o);
    std::vector<unsigned char> bytes;
    count = allocationsOf([&] { bytes = builder.buildBytes(); });
    return bytes;
}

TEST(HotPaths, CountingWorks)
{
    // The counter itself: a vector that grows must be seen.
    const long n = allocationsOf([] {
        std::vector<int> v;
        for (int i = 0; i < 100; ++i)
            v.push_back(i);
        EXPECT_EQ(v.size(), 100u);
    });
    EXPECT_GT(n, 0);
}

TEST(HotPaths, KinematicsDynamicsAndCollisionDoNotAllocate)
{
    const Hubo& h = hubo();
    ASSERT_NE(h.group, nullptr);
    const robots::Model& model = h.model;
    robots::Data data(model);
    const robots::JointSubset subset(model, h.group->qIndices);
    const robots::Chain chain(model, h.ball);
    Eigen::MatrixXd J(6, subset.size());
    Eigen::VectorXd q = model.homeConfiguration(), v = Eigen::VectorXd::Zero(model.nq),
                    a = Eigen::VectorXd::Zero(model.nq), tau(model.nq);
    const collision::CollisionModel cm(model);
    collision::CollisionData cd(cm);
    std::mt19937_64 rng(3);
    std::vector<Eigen::VectorXd> poses;
    for (int i = 0; i < 200; ++i)
    {
        for (int k = 0; k < model.nq; ++k)
            q[k] = std::uniform_real_distribution<double>(model.lowerLimits[k], model.upperLimits[k])(rng);
        poses.push_back(q);
    }
    int colliding = 0;
    const long n = allocationsOf([&] {
        for (const auto& p : poses)
        {
            robots::forwardKinematics(model, data, chain, p);
            robots::forwardKinematics(model, data, p);
            robots::computeJacobian(model, data, h.ball, subset, J);
            robots::rnea(model, data, v, a, tau);
            colliding += collision::check(cm, cd, data) != collision::Verdict::Free;
        }
    });
    long fk = 0, jac = 0, dyn = 0, col = 0;
    for (const auto& p : poses)
    {
        fk += allocationsOf([&] { robots::forwardKinematics(model, data, chain, p); robots::forwardKinematics(model, data, p); });
        jac += allocationsOf([&] { robots::computeJacobian(model, data, h.ball, subset, J); });
        dyn += allocationsOf([&] { robots::rnea(model, data, v, a, tau); });
        col += allocationsOf([&] { collision::check(cm, cd, data); });
    }
    std::printf("fk %ld jac %ld dyn %ld col %ld\n", fk, jac, dyn, col);
    EXPECT_EQ(n, 0);
    EXPECT_GT(colliding, 0);  // both branches of the checker ran
    EXPECT_LT(colliding, 200);
}

TEST(HotPaths, IkStepsAndSpeedCapacityDoNotAllocate)
{
    const Hubo& h = hubo();
    const robots::Model& model = h.model;
    const std::vector<int>& g = h.group->qIndices;
    robots::Data data(model);
    ik::PositionTracker tracker(model, g, h.ball);
    const robots::JointSubset subset(model, g);
    ik::CapacityAscent ascent(model, subset, h.ball);
    Eigen::VectorXd q = model.homeConfiguration();
    Eigen::VectorXd lo(static_cast<Eigen::Index>(g.size())), hi(static_cast<Eigen::Index>(g.size()));
    Eigen::VectorXd vmax(static_cast<Eigen::Index>(g.size())), qdot(vmax.size()), grad(vmax.size());
    for (size_t c = 0; c < g.size(); ++c)
        vmax[static_cast<Eigen::Index>(c)] = model.velocityLimits[g[c]];
    std::vector<int> rootFirst;
    for (int c = 0; c < static_cast<int>(g.size()); ++c)
        rootFirst.push_back(c);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, static_cast<Eigen::Index>(g.size()));
    const Eigen::Vector3d u = Eigen::Vector3d(1, 0, 1).normalized();
    robots::forwardKinematics(model, data, q);
    const Eigen::Vector3d start = data.linkPose[static_cast<size_t>(h.ball)].translation;
    double capacity = 0;
    const long n = allocationsOf([&] {
        for (int i = 0; i < 20; ++i)
        {
            const Eigen::Vector3d target = start + 0.002 * i * u;
            for (size_t c = 0; c < g.size(); ++c)
            {
                const double dq = 0.95 * model.velocityLimits[g[c]] * 0.005;
                lo[static_cast<Eigen::Index>(c)] = q[g[c]] - dq;
                hi[static_cast<Eigen::Index>(c)] = q[g[c]] + dq;
            }
            tracker.solveBounded(data, q, target, lo, hi);
            tracker.solve(data, q, target);
            robots::computeJacobian(model, data, h.ball, subset, J);
            capacity = ik::speedCapacity(J.topRows<3>(), vmax, u, qdot);
            ik::speedCapacityGradient(J, vmax, u, rootFirst, qdot, grad);
        }
        capacity = ascent.ascend(data, u, q);
    });
    EXPECT_EQ(n, 0);
    EXPECT_GT(capacity, 0.0);
}

TEST(HotPaths, MapQueriesDoNotAllocateAndSamplingAllocationsDoNotGrowWithSamples)
{
    long small = 0, large = 0;
    buildCounted("right_arm", 20000, small);
    const srm::SparseReachableMap map = srm::SparseReachableMap::fromBytes(buildCounted("right_arm", 80000, large));
    // 60,000 more samples: a per-sample allocation would add 60,000; growth by doubling adds a handful.
    EXPECT_LT(large - small, 200) << small << " vs " << large;
    srm::CounterRng rng(1, 2);
    int within = 0;
    const long n = allocationsOf([&] {
        for (int i = 0; i < 1000; ++i)
        {
            const std::uint32_t idx = map.randomPose(rng);
            within += map.withinDistance(map.position(idx) + Eigen::Vector3d(0.01, 0, 0), 0.02);
        }
    });
    EXPECT_EQ(n, 0);
    EXPECT_GT(within, 0);
}

TEST(HotPaths, StanceMapSamplingAllocationsDoNotGrowWithSamples)
{
    // srm::kStanceGroup: per sample both legs solved, full FK with the root pose, collision and CoM (issue 7).
    long small = 0, large = 0;
    const auto keptSmall = srm::SparseReachableMap::fromBytes(buildCounted(srm::kStanceGroup, 10000, small)).numPoses();
    const auto keptLarge = srm::SparseReachableMap::fromBytes(buildCounted(srm::kStanceGroup, 40000, large)).numPoses();
    EXPECT_GT(keptLarge, keptSmall);
    // 30,000 more samples: a per-sample allocation would add 30,000; growth by doubling adds a handful.
    EXPECT_LT(large - small, 200) << small << " vs " << large;
}
