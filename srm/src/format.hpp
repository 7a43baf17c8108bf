// throwkit::srm (internal) -- byte layout of the SRM file (version 1) and the assembly of a map from records,
// shared by the builder and `srm merge` so both write exactly the same bytes.
#pragma once

#include <throwkit/srm/map.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace throwkit::srm::detail
{

constexpr unsigned char kMagic[8] = {'T', 'K', 'S', 'R', 'M', '\r', '\n', 0x1a};
constexpr std::size_t kPrefixBytes = 64;
constexpr std::uint32_t kEmptySlot = 0xffffffffu;
constexpr int kCellBits = 21;
constexpr std::int64_t kCellOffset = std::int64_t(1) << (kCellBits - 1);  ///< valid cells: [-2^20, 2^20)
constexpr std::uint64_t kCellMask = (std::uint64_t(1) << kCellBits) - 1;

inline std::uint64_t align64(std::uint64_t x)
{
    return (x + 63) & ~std::uint64_t(63);
}

/// One cell record of the file.
struct CellRecord
{
    std::uint64_t key;
    std::uint32_t first;
    std::uint32_t count;
};
static_assert(sizeof(CellRecord) == 16, "cell record layout");

/// Offsets of the sections for given counts.
struct Layout
{
    std::uint64_t headerBytes = 0, cells = 0, poses = 0, slots = 0;
    std::uint32_t joints = 0;
    std::uint64_t cellsOff = 0, slotsOff = 0, posOff = 0, quatOff = 0, jointsOff = 0, sampleOff = 0,
                  checksumOff = 0, total = 0;
    void compute()
    {
        cellsOff = align64(kPrefixBytes + headerBytes);
        slotsOff = align64(cellsOff + 16 * cells);
        posOff = align64(slotsOff + 4 * slots);
        quatOff = align64(posOff + 12 * poses);
        jointsOff = align64(quatOff + 16 * poses);
        sampleOff = align64(jointsOff + 4ULL * joints * poses);
        checksumOff = sampleOff + 8 * poses;
        total = checksumOff + 8;
    }
};

/// Hash-table slot count for C cells: the smallest power of two >= 2C (at least 16), so probes stay short and
/// the table always has an empty slot.
inline std::uint64_t slotCount(std::uint64_t cells)
{
    std::uint64_t s = 16;
    while (s < 2 * cells)
        s <<= 1;
    return s;
}

inline bool packCell(std::int64_t ix, std::int64_t iy, std::int64_t iz, std::uint64_t& key)
{
    if (ix < -kCellOffset || ix >= kCellOffset || iy < -kCellOffset || iy >= kCellOffset || iz < -kCellOffset ||
        iz >= kCellOffset)
        return false;
    key = (static_cast<std::uint64_t>(ix + kCellOffset) << (2 * kCellBits)) |
          (static_cast<std::uint64_t>(iy + kCellOffset) << kCellBits) | static_cast<std::uint64_t>(iz + kCellOffset);
    return true;
}

inline void unpackCell(std::uint64_t key, std::int64_t c[3])
{
    c[0] = static_cast<std::int64_t>((key >> (2 * kCellBits)) & kCellMask) - kCellOffset;
    c[1] = static_cast<std::int64_t>((key >> kCellBits) & kCellMask) - kCellOffset;
    c[2] = static_cast<std::int64_t>(key & kCellMask) - kCellOffset;
}

/// A candidate pose (pointers into the builder's or a shard's storage).
struct Record
{
    std::uint64_t key;
    std::uint64_t sample;
    const float* position;    ///< 3
    const float* quaternion;  ///< 4 (w, x, y, z)
    const float* joints;      ///< n
};

/// The header fields that vary between shards of one build.
struct Extent
{
    std::uint64_t begin = 0, end = 0;
    std::uint32_t shardIndex = 0, shardCount = 1;
};

/// Keep the K records of lowest sample index per cell (the keep rule), lay them out by cell key and sample
/// index, and serialize the file with its header: {"format", "version", "tool_version", "build": build,
/// "sample_range", "shard", "kept", "cells", "bounds"}. Sorts `records` in place.
std::vector<unsigned char> assemble(const nlohmann::json& build, const Extent& extent, std::uint32_t perCell,
                                    std::uint32_t joints, std::vector<Record>& records);

/// The verified sections of a file in memory.
struct View
{
    Layout layout;
    const CellRecord* cells = nullptr;
    const std::uint32_t* slots = nullptr;
    const float* positions = nullptr;
    const float* quaternions = nullptr;
    const float* joints = nullptr;
    const std::uint64_t* samples = nullptr;
    nlohmann::json header;
    MapInfo info;
};

/// Check magic, version, size, checksum, header and index of `size` bytes at `data`.
/// \throws InputError "<label>: <cause>".
View verify(const unsigned char* data, std::size_t size, const std::string& label);

}  // namespace throwkit::srm::detail

namespace throwkit::srm::detail
{
/// Append a loaded map's poses as records (with their stored cell keys); pointers stay valid while it lives.
void appendRecords(const SparseReachableMap& map, std::vector<Record>& out);
}  // namespace throwkit::srm::detail
