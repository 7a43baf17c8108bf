// throwkit::srm -- the sparse reachable map (SRM): an immutable, memory-mapped hash grid of reachable
// end-effector positions with the joint poses that reach them.
//
// Lofaro, Ellenberg, Oh, Oh, "Humanoid throwing: design of collision-free trajectories with sparse reachable
// maps", IROS 2012 (and the Humanoids 2012 first-pitch paper, seed 002): a throw's release segment starts at a
// stored point, L_d(0) in SRM (eq. 4), whose joint solution is therefore known; the Jacobian-transpose IK
// (eq. 5) follows the segment from there, and every later point x must satisfy min |x - SRM| < d (eq. 6).
// randomPose() is the eq. 4 draw, nearest() / withinDistance() the eq. 6 test.
//
// File format, version 1 (little-endian; every section starts at a multiple of 64 bytes; see format.cpp):
//   [0,8)    magic "TKSRM\r\n\x1a"           [8,12)  u32 format version (1)     [12,16) u32 joints n
//   [16,24)  u64 JSON header bytes H          [24,32) u64 cells C                [32,40) u64 poses P
//   [40,48)  u64 hash slots S (power of two)  [48,64) zero
//   [64, 64+H) JSON header: robot name and content hash, group, joints (names, limits), ee link, frame,
//            resolution d, per_cell K, samples, seed, sample_range, shard, fixed joints, collision options,
//            rng, keep rule, kept, cells, bounds, tool version.
//   cells    C x {u64 key, u32 first pose, u32 count}, sorted by key (key = packed floor(p/d), 21 bits/axis)
//   slots    S x u32: open-addressing table (linear probing on mix64(key)) of cell indices, 0xffffffff = empty
//   positions P x 3 f32 [m]; quaternions P x 4 f32 (w,x,y,z); joints P x n f32 [rad or m];
//   sample indices P x u64 (what the keep rule and `srm merge` compare)
//   checksum u64: XXH64 (seed 0) of every byte before it.
// Poses are grouped by cell in key order and, within a cell, in increasing sample index.
#pragma once

#include <throwkit/srm/hash.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace throwkit::robots
{
class Model;
}

namespace throwkit::srm
{

/// The SRM file format version this library writes and reads.
constexpr std::uint32_t kFormatVersion = 1;

/// One stored pose: the end-effector pose of a collision-free configuration and the configuration itself.
struct StoredPose
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< end-effector origin in the root-link frame [m]
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< end-effector orientation (root frame)
    Eigen::VectorXd joints;  ///< values of the group's joints, in MapInfo::joints order [rad or m]
    std::uint64_t sample = 0;  ///< index of the sample that produced it (its joints depend on (seed, sample))
};

/// A joint of the map's group with the limits it was sampled within.
struct MapJoint
{
    std::string name;
    double lower = 0.0, upper = 0.0;  ///< sampling range [rad or m] (continuous joints: [-pi, pi])
};

/// The header of a map file (the JSON header, decoded).
struct MapInfo
{
    std::uint32_t version = kFormatVersion;
    std::string toolVersion;
    std::string robotName, robotHash;  ///< robots::Model::name and ::contentHash of the model it was built for
    std::string group, ee, frame;      ///< planning group, end-effector link, frame of positions (root link)
    std::vector<MapJoint> joints;      ///< the group's joints (the stored joint columns)
    double resolution = 0.0;           ///< cell edge d [m]
    std::uint32_t perCell = 0;         ///< K: at most this many poses per cell
    std::uint64_t samples = 0;         ///< total sample count of the build (all shards)
    std::uint64_t seed = 0;
    std::uint64_t rangeBegin = 0, rangeEnd = 0;  ///< sample indices this file covers, [begin, end)
    std::uint32_t shardIndex = 0, shardCount = 1;  ///< shard i of N (a complete map: 0 of 1)
    std::uint64_t kept = 0, cells = 0;
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero(), boundsMax = Eigen::Vector3d::Zero();  ///< of stored points [m]
    std::string json;  ///< the header exactly as stored (build options, fixed joints, collision options, ...)

    bool complete() const { return rangeBegin == 0 && rangeEnd == samples; }
};

/// What a map must match when it is loaded for a particular model and group (empty fields are not checked).
struct LoadExpectations
{
    std::string robotHash;
    std::string group;
    std::string ee;
    /// Convenience: expectations for `model` and `group`.
    static LoadExpectations forModel(const robots::Model& model, const std::string& group, const std::string& ee = "");
};

/// How load() brings a file into memory. Both verify the whole file (checksum, index) before returning.
enum class LoadMode : std::uint8_t
{
    Map,   ///< mmap the file read-only (zero-copy; processes share the page cache). The default.
    Read,  ///< read it into private memory advised for transparent huge pages (on VMs where 4 KiB page walks
           ///< are expensive this verifies about twice as fast; immune to the file being truncated later)
};

/// Occupancy statistics of a map.
struct Occupancy
{
    std::uint64_t cells = 0, poses = 0;
    std::vector<std::uint64_t> cellsWithCount;  ///< cellsWithCount[c] = cells holding c poses (c = 0..K)
    double meanPerCell = 0.0;
    double fullFraction = 0.0;   ///< fraction of cells holding K poses
    double volume = 0.0;         ///< cells * d^3 [m^3]
};

/// A neighbour found by a query.
struct Neighbor
{
    std::uint32_t pose = 0;  ///< index into the map's poses
    double distance = std::numeric_limits<double>::infinity();  ///< [m]
};

/// The map itself: immutable, cheap to load (the file is memory-mapped and only its checksum and index are
/// verified), safe to query from many threads at once.
///
/// Storage (Lofaro et al. 2012, sect. III-C): a hash grid of cubic cells of edge d (the eq. 6 distance bound)
/// holding up to K poses each. nearest() is exact (not approximate): it searches cells in growing shells until
/// no unsearched cell can hold a closer point.
class SparseReachableMap
{
public:
    SparseReachableMap();
    ~SparseReachableMap();
    SparseReachableMap(SparseReachableMap&&) noexcept;
    SparseReachableMap& operator=(SparseReachableMap&&) noexcept;
    SparseReachableMap(const SparseReachableMap&) = delete;
    SparseReachableMap& operator=(const SparseReachableMap&) = delete;

    /// Memory-map and verify an SRM file.
    /// \throws InputError naming the file and the cause: missing/unreadable, bad magic, unknown version,
    ///         truncated or damaged (size), bad checksum, malformed header, or a mismatch with `expect`.
    static SparseReachableMap load(const std::string& path, const LoadExpectations& expect = {},
                                   LoadMode mode = LoadMode::Map);
    /// Verify and adopt an in-memory copy of a file (`label` names it in messages).
    static SparseReachableMap fromBytes(std::vector<unsigned char> bytes, const std::string& label = "<memory>",
                                        const LoadExpectations& expect = {});

    bool empty() const { return numPoses() == 0; }
    const MapInfo& info() const;
    const std::string& path() const;  ///< file it was loaded from (empty for fromBytes)
    std::size_t fileSize() const;     ///< [bytes]
    std::uint32_t numPoses() const;
    std::uint32_t numCells() const;
    int numJoints() const;
    double resolution() const;

    /// Stored point i (i < numPoses()) [m].
    Eigen::Vector3d position(std::uint32_t i) const;
    Eigen::Quaterniond orientation(std::uint32_t i) const;
    /// Pointer to the numJoints() values of pose i (float, MapInfo::joints order) [rad or m].
    const float* jointValues(std::uint32_t i) const;
    std::uint64_t sampleIndex(std::uint32_t i) const;
    /// Pose i as a self-contained value (allocates its joint vector).
    StoredPose pose(std::uint32_t i) const;

    /// The stored point nearest to x (exact). \param maxDistance stop looking beyond this [m].
    /// \return found = false when the map is empty or nothing lies within maxDistance.
    bool nearest(const Eigen::Vector3d& x, Neighbor& out,
                 double maxDistance = std::numeric_limits<double>::infinity()) const;
    /// Eq. 6 of Lofaro et al. 2012: min over the map of |x - p| < d.
    bool withinDistance(const Eigen::Vector3d& x, double d) const;
    /// Every stored pose within `radius` of x [m], sorted by distance (then pose index); clears `out`.
    void withinRadius(const Eigen::Vector3d& x, double radius, std::vector<Neighbor>& out) const;
    /// A stored pose drawn uniformly from the map (the L_d(0) draw of eq. 4). \pre !empty()
    std::uint32_t randomPose(CounterRng& rng) const;
    /// A stored pose drawn uniformly among those within `radius` of `center`; false when there is none.
    bool randomPoseNear(const Eigen::Vector3d& center, double radius, CounterRng& rng, std::uint32_t& out) const;

    /// Axis-aligned bounds of the stored points [m].
    Eigen::AlignedBox3d bounds() const;
    Occupancy occupancy() const;

    /// Cell of a point: floor(x / d) per axis.
    Eigen::Vector3i cellOf(const Eigen::Vector3d& x) const;
    /// Poses of the cell holding cell coordinates c: [first, first + count); false when the cell is empty.
    bool cellPoses(const Eigen::Vector3i& c, std::uint32_t& first, std::uint32_t& count) const;

    struct Impl;
    const Impl& impl() const { return *impl_; }  ///< internals (the library's own merge code)

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit::srm
