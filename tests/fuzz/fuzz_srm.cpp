// libFuzzer target: the SRM reader (SparseReachableMap::fromBytes, the code load() runs after reading).
// Each input is tried as given and with its trailing checksum recomputed, so mutations reach the header and
// index checks behind the checksum. A map that loads is queried, to exercise the index it claims to have.
#include <throwkit/robots/errors.hpp>
#include <throwkit/srm/hash.hpp>
#include <throwkit/srm/map.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

namespace
{

constexpr std::size_t kPrefixBytes = 64;  // magic, version and the section counts (srm/src/format.hpp)

void tryLoad(std::vector<unsigned char> bytes)
{
    using throwkit::srm::SparseReachableMap;
    try
    {
        const SparseReachableMap map = SparseReachableMap::fromBytes(std::move(bytes), "fuzz.srm");
        throwkit::srm::Neighbor n;
        for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(0, 0, 0),
                                         Eigen::Vector3d(-5, 7, 1e3)})
        {
            map.nearest(x, n, 0.5);
            std::vector<throwkit::srm::Neighbor> within;
            map.withinRadius(x, 0.05, within);
        }
        if (!map.empty())
        {
            map.pose(map.numPoses() - 1);
            map.occupancy();
        }
    }
    catch (const throwkit::InputError&)
    {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::vector<unsigned char> bytes(data, data + size);
    tryLoad(bytes);
    if (size >= kPrefixBytes + 8)
    {
        const std::uint64_t sum = throwkit::srm::xxh64(bytes.data(), size - 8);
        std::memcpy(bytes.data() + size - 8, &sum, 8);
        tryLoad(std::move(bytes));
    }
    return 0;
}
