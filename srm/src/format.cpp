// SRM file version 1: serialization (assemble) and verification (verify). Layout in map.hpp.
#include "format.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/srm/builder.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace throwkit::srm::detail
{
namespace
{

template <typename T>
void put(std::vector<unsigned char>& out, std::uint64_t offset, const T& value)
{
    std::memcpy(out.data() + offset, &value, sizeof(T));
}

template <typename T>
T get(const unsigned char* data, std::uint64_t offset)
{
    T v;
    std::memcpy(&v, data + offset, sizeof(T));
    return v;
}

[[noreturn]] void fail(const std::string& label, const std::string& why)
{
    throw InputError("SRM file '" + label + "': " + why);
}

nlohmann::json vec3(const Eigen::Vector3d& v)
{
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace

std::vector<unsigned char> assemble(const nlohmann::json& build, const Extent& extent, std::uint32_t perCell,
                                    std::uint32_t joints, std::vector<Record>& records)
{
    std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
        return a.key < b.key || (a.key == b.key && a.sample < b.sample);
    });
    // The keep rule: the first K of each key run.
    std::vector<CellRecord> cells;
    std::vector<const Record*> kept;
    kept.reserve(records.size());
    for (std::size_t i = 0; i < records.size();)
    {
        std::size_t j = i;
        while (j < records.size() && records[j].key == records[i].key)
            ++j;
        const std::size_t take = std::min<std::size_t>(j - i, perCell);
        cells.push_back({records[i].key, static_cast<std::uint32_t>(kept.size()), static_cast<std::uint32_t>(take)});
        for (std::size_t k = 0; k < take; ++k)
        {
            if (k > 0 && records[i + k].sample == records[i + k - 1].sample)
                throw InputError("SRM assembly: sample " + std::to_string(records[i + k].sample) +
                                 " appears twice (overlapping shards?)");
            kept.push_back(&records[i + k]);
        }
        i = j;
    }
    if (kept.size() > std::numeric_limits<std::uint32_t>::max() - 1)
        throw InputError("SRM assembly: more than 2^32 poses; use a coarser resolution or a smaller K");

    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < kept.size(); ++k)
    {
        const Eigen::Vector3d p(kept[k]->position[0], kept[k]->position[1], kept[k]->position[2]);
        if (k == 0)
            lo = hi = p;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    nlohmann::json header;
    header["format"] = "throwkit-srm";
    header["version"] = kFormatVersion;
    header["tool_version"] = toolVersion();
    header["build"] = build;
    header["sample_range"] = {extent.begin, extent.end};
    header["shard"] = {extent.shardIndex, extent.shardCount};
    header["kept"] = static_cast<std::uint64_t>(kept.size());
    header["cells"] = static_cast<std::uint64_t>(cells.size());
    header["bounds"] = kept.empty() ? nlohmann::json(nullptr) : nlohmann::json{{"min", vec3(lo)}, {"max", vec3(hi)}};
    const std::string text = header.dump();

    Layout L;
    L.headerBytes = text.size();
    L.cells = cells.size();
    L.poses = kept.size();
    L.slots = slotCount(cells.size());
    L.joints = joints;
    L.compute();
    std::vector<unsigned char> out(static_cast<std::size_t>(L.total), 0);
    std::memcpy(out.data(), kMagic, 8);
    put<std::uint32_t>(out, 8, kFormatVersion);
    put<std::uint32_t>(out, 12, joints);
    put<std::uint64_t>(out, 16, L.headerBytes);
    put<std::uint64_t>(out, 24, L.cells);
    put<std::uint64_t>(out, 32, L.poses);
    put<std::uint64_t>(out, 40, L.slots);
    std::memcpy(out.data() + kPrefixBytes, text.data(), text.size());
    if (!cells.empty())
        std::memcpy(out.data() + L.cellsOff, cells.data(), cells.size() * sizeof(CellRecord));
    std::vector<std::uint32_t> slots(static_cast<std::size_t>(L.slots), kEmptySlot);
    const std::uint64_t mask = L.slots - 1;
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
        std::uint64_t s = mix64(cells[c].key) & mask;
        while (slots[s] != kEmptySlot)
            s = (s + 1) & mask;
        slots[s] = static_cast<std::uint32_t>(c);
    }
    std::memcpy(out.data() + L.slotsOff, slots.data(), slots.size() * 4);
    auto* pos = reinterpret_cast<float*>(out.data() + L.posOff);
    auto* quat = reinterpret_cast<float*>(out.data() + L.quatOff);
    auto* jv = reinterpret_cast<float*>(out.data() + L.jointsOff);
    auto* smp = reinterpret_cast<std::uint64_t*>(out.data() + L.sampleOff);
    for (std::size_t k = 0; k < kept.size(); ++k)
    {
        std::memcpy(pos + 3 * k, kept[k]->position, 12);
        std::memcpy(quat + 4 * k, kept[k]->quaternion, 16);
        if (joints > 0)
            std::memcpy(jv + static_cast<std::size_t>(joints) * k, kept[k]->joints, 4ULL * joints);
        smp[k] = kept[k]->sample;
    }
    put<std::uint64_t>(out, L.checksumOff, xxh64(out.data(), static_cast<std::size_t>(L.checksumOff)));
    return out;
}

View verify(const unsigned char* data, std::size_t size, const std::string& label)
{
    const std::size_t m = std::min<std::size_t>(size, 8);
    if (size == 0)
        fail(label, "the file is empty (truncated)");
    if (std::memcmp(data, kMagic, m) != 0)
        fail(label, "not an SRM file (bad magic; expected \"TKSRM\")");
    if (size < 12)
        fail(label, "truncated (" + std::to_string(size) + " bytes; a map has at least " +
                        std::to_string(kPrefixBytes + 8) + ")");
    const auto version = get<std::uint32_t>(data, 8);
    if (version != kFormatVersion)
        fail(label, "unknown format version " + std::to_string(version) + " (this throwkit reads version " +
                        std::to_string(kFormatVersion) + "; rebuild the map)");
    if (size < kPrefixBytes + 8)
        fail(label, "truncated (" + std::to_string(size) + " bytes; a map has at least " +
                        std::to_string(kPrefixBytes + 8) + ")");
    View v;
    Layout& L = v.layout;
    L.joints = get<std::uint32_t>(data, 12);
    L.headerBytes = get<std::uint64_t>(data, 16);
    L.cells = get<std::uint64_t>(data, 24);
    L.poses = get<std::uint64_t>(data, 32);
    L.slots = get<std::uint64_t>(data, 40);
    // Bound the counts before computing offsets, so nothing overflows.
    const std::uint64_t big = std::uint64_t(1) << 40;
    bool sane = L.headerBytes < big && L.cells < big && L.poses < big && L.slots < big && L.joints < 65536;
    for (int k = 48; k < 64 && sane; ++k)
        sane = data[k] == 0;
    if (sane)
        L.compute();
    if (!sane || L.total != size)
    {
        if (sane && size < L.total)
            fail(label, "truncated (" + std::to_string(size) + " bytes; its header says " +
                            std::to_string(L.total) + ")");
        fail(label, "damaged (" + std::to_string(size) + " bytes do not match the section sizes in its header)");
    }
    const std::uint64_t stored = get<std::uint64_t>(data, L.checksumOff);
    const std::uint64_t actual = xxh64(data, static_cast<std::size_t>(L.checksumOff));
    if (stored != actual)
        fail(label, "bad checksum (the file is damaged; rebuild it)");
    try
    {
        v.header = nlohmann::json::parse(data + kPrefixBytes, data + kPrefixBytes + L.headerBytes);
        const auto& h = v.header;
        const auto& b = h.at("build");
        MapInfo& I = v.info;
        if (h.at("format").get<std::string>() != "throwkit-srm" || h.at("version").get<std::uint32_t>() != version)
            fail(label, "malformed header (format/version fields)");
        I.version = version;
        I.toolVersion = h.at("tool_version").get<std::string>();
        I.robotName = b.at("robot").at("name").get<std::string>();
        I.robotHash = b.at("robot").at("hash").get<std::string>();
        I.group = b.at("group").get<std::string>();
        I.ee = b.at("ee").get<std::string>();
        I.frame = b.at("frame").get<std::string>();
        for (const auto& j : b.at("joints"))
            I.joints.push_back({j.at("name").get<std::string>(), j.at("lower").get<double>(), j.at("upper").get<double>()});
        I.resolution = b.at("resolution").get<double>();
        I.perCell = b.at("per_cell").get<std::uint32_t>();
        I.samples = b.at("samples").get<std::uint64_t>();
        I.seed = b.at("seed").get<std::uint64_t>();
        I.rangeBegin = h.at("sample_range").at(0).get<std::uint64_t>();
        I.rangeEnd = h.at("sample_range").at(1).get<std::uint64_t>();
        I.shardIndex = h.at("shard").at(0).get<std::uint32_t>();
        I.shardCount = h.at("shard").at(1).get<std::uint32_t>();
        I.kept = h.at("kept").get<std::uint64_t>();
        I.cells = h.at("cells").get<std::uint64_t>();
        if (!h.at("bounds").is_null())
            for (int a = 0; a < 3; ++a)
            {
                I.boundsMin[a] = h["bounds"].at("min").at(a).get<double>();
                I.boundsMax[a] = h["bounds"].at("max").at(a).get<double>();
            }
        I.json = std::string(reinterpret_cast<const char*>(data + kPrefixBytes), L.headerBytes);
    }
    catch (const InputError&)
    {
        throw;
    }
    catch (const std::exception& e)
    {
        fail(label, std::string("malformed header: ") + e.what());
    }
    const MapInfo& I = v.info;
    if (I.joints.size() != L.joints || I.kept != L.poses || I.cells != L.cells || L.slots != slotCount(L.cells) ||
        !(I.resolution > 0.0) || !std::isfinite(I.resolution) || I.perCell == 0 || I.rangeBegin > I.rangeEnd ||
        I.rangeEnd > I.samples || I.shardCount == 0 || I.shardIndex >= I.shardCount)
        fail(label, "malformed header (counts disagree with the binary sections)");
    v.cells = reinterpret_cast<const CellRecord*>(data + L.cellsOff);
    v.slots = reinterpret_cast<const std::uint32_t*>(data + L.slotsOff);
    v.positions = reinterpret_cast<const float*>(data + L.posOff);
    v.quaternions = reinterpret_cast<const float*>(data + L.quatOff);
    v.joints = reinterpret_cast<const float*>(data + L.jointsOff);
    v.samples = reinterpret_cast<const std::uint64_t*>(data + L.sampleOff);
    // The index must be consistent, or a query could read out of bounds or probe forever.
    std::uint64_t next = 0;
    for (std::uint64_t c = 0; c < L.cells; ++c)
    {
        const CellRecord& r = v.cells[c];
        if (r.first != next || r.count == 0 || r.count > I.perCell || (c > 0 && v.cells[c - 1].key >= r.key) ||
            (r.key >> (3 * kCellBits)) != 0)
            fail(label, "damaged cell index (cell " + std::to_string(c) + ")");
        next += r.count;
    }
    if (next != L.poses)
        fail(label, "damaged cell index (pose count)");
    const std::uint64_t mask = L.slots - 1;
    std::uint64_t used = 0;
    for (std::uint64_t s = 0; s < L.slots; ++s)
    {
        const std::uint32_t c = v.slots[s];
        if (c == kEmptySlot)
            continue;
        if (c >= L.cells)
            fail(label, "damaged hash table (slot " + std::to_string(s) + ")");
        ++used;
        // Every cell must be reachable from its home slot without crossing an empty slot.
        std::uint64_t h = mix64(v.cells[c].key) & mask;
        while (h != s)
        {
            if (v.slots[h] == kEmptySlot)
                fail(label, "damaged hash table (slot " + std::to_string(s) + ")");
            h = (h + 1) & mask;
        }
    }
    if (used != L.cells)
        fail(label, "damaged hash table (cell count)");
    return v;
}

}  // namespace throwkit::srm::detail
