// Stance-map sampling (srm::kStanceGroup: legs solved, full FK with the root pose, collision, CoM per sample)
// allocates a number of times that does not grow with the sample count. Counted by replacing the global operator
// new of this test binary (as tests/ik/test_hot_paths.cpp does for the other hot paths).
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/builder.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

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
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size); }
void* operator new[](std::size_t size) { return countedAlloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace throwkit;

TEST(StanceHotPath, SamplingAllocationsDoNotGrowWithSamples)
{
    const robots::Model model = robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    auto count = [&](std::uint64_t samples, std::uint64_t& kept) {
        srm::BuildOptions o;
        o.group = srm::kStanceGroup;
        o.ee = "ball";
        o.samples = samples;
        o.threads = 1;
        srm::SrmBuilder builder(model, o);
        srm::BuildStats stats;
        allocations = 0;
        counting = true;
        const std::vector<unsigned char> bytes = builder.buildBytes(&stats);
        counting = false;
        kept = stats.kept;
        return allocations.load();
    };
    std::uint64_t keptSmall = 0, keptLarge = 0;
    const long small = count(10000, keptSmall);
    const long large = count(40000, keptLarge);
    EXPECT_GT(keptLarge, keptSmall);
    // 30,000 more samples (each solving both legs and checking the whole body): a per-sample allocation would add
    // 30,000; growth of the cell table and pose log by doubling adds a handful.
    EXPECT_LT(large - small, 200) << small << " vs " << large;
}
