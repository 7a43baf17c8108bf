// throwkit::srm -- building sparse reachable maps by joint-space sampling (Lofaro et al., IROS 2012, sect. III-C:
// "random sampling in joint space and forward kinematics", self-colliding poses dropped), merging shards.
//
// Decisions (issue 4):
// - Sample i's joints are SplitMix64 words 1..n of streamSeed(seed, i) (hash.hpp), mapped uniformly into the
//   group's limits [lower, upper] (continuous joints: [-pi, pi]) and rounded to float, the stored precision, so
//   the stored joints are exactly the ones that were checked. Other joints stay at BuildOptions::fixedJoints
//   (default: the SRDF `home` state).
// - Keep rule: each cell (edge d) keeps the K collision-free samples with the LOWEST SAMPLE INDICES. It does not
//   depend on thread order, a shard keeps a superset of its slice's share, and the map of the first N samples
//   is a subset of the map of N' > N samples with the same seed (so bigger builds only add poses).
// - Consequence used for speed: a sample whose cell already holds K free samples of lower index (in the same
//   worker) can never be kept, so after the cheap chain FK it skips the full FK and the collision check. The
//   map is unchanged by this; the per-cause rejection counts then cover the checked samples only (and depend on
//   the thread count). BuildOptions::checkEverySample turns the skip off for exact counts.
// - Positions are the chain FK of the ee link with the root link at the origin (MapInfo::frame); the full FK
//   (every link) feeds the collision check.
// - Defaults d = 2 cm, K = 8 (below). Poses are stored as float32 (positions within 1e-7 m of the FK of the
//   stored joints), 36 + 4n bytes each; the default Hubo right_arm_waist map of 10^6 samples is ~32 MB.
// - Per-thread robots::Data and collision::CollisionData; the sampling loop allocates nothing per sample (the
//   per-worker cell table and pose log grow by doubling / in 16k-pose blocks).
#pragma once

#include <throwkit/srm/map.hpp>

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/files.hpp>
#include <throwkit/robots/model.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace throwkit::srm
{

/// Default cell edge d [m]: 2 cm, a third of the 57 mm ball, below the scale of the release-segment steps
/// (V_d T_r = 4.9 m/s * 0.01 s = 4.9 cm in the paper) so eq. 6 stays meaningful, coarse enough that a million
/// samples fill the Hubo arm's workspace (about 10^5 cells).
constexpr double kDefaultResolution = 0.02;
/// Default K: poses kept per cell (joint-space variety for the L_d(0) draw and IK starts).
constexpr std::uint32_t kDefaultPerCell = 8;
constexpr std::uint64_t kDefaultSamples = 1000000;

/// Everything that defines a map (all of it is in the cache key), plus how to compute it (threads, progress).
struct BuildOptions
{
    std::string group;                         ///< SRDF planning group whose joints are sampled
    std::string ee;                            ///< end-effector link whose origin is stored
    std::uint64_t samples = kDefaultSamples;   ///< total samples over all shards (> 0)
    double resolution = kDefaultResolution;    ///< cell edge d [m] (> 0)
    std::uint32_t perCell = kDefaultPerCell;   ///< K (> 0)
    std::uint64_t seed = 0;
    /// Full configuration (size model.nq) giving the values of the joints outside the group; empty = the
    /// model's homeConfiguration(). Group entries are ignored.
    Eigen::VectorXd fixedJoints;
    bool collisionFilter = true;               ///< drop self-/ground-/world-colliding samples (the SRM's rule)
    collision::CheckerOptions collision;       ///< checker options (padding, scale, ground, world boxes)
    std::uint32_t shardIndex = 0, shardCount = 1;  ///< build slice i of N of the sample range
    bool checkEverySample = false;             ///< no skip of samples in full cells (exact rejection counts)

    // Not part of the map:
    unsigned threads = 0;                      ///< worker threads (0 = all cores)
    /// Called from the calling thread about 10 times a second: (samples done, samples of this build).
    std::function<void(std::uint64_t, std::uint64_t)> progress;
};

/// Counts of a build.
struct BuildStats
{
    std::uint64_t samples = 0;           ///< samples of this build (its shard's slice)
    std::uint64_t checked = 0;           ///< samples that went through full FK and the collision check
    std::uint64_t skipped = 0;           ///< samples in cells already full (cannot change the map)
    std::uint64_t free = 0;              ///< checked samples free of collision
    std::uint64_t selfCollision = 0, groundCollision = 0, worldCollision = 0;
    std::uint64_t outOfGrid = 0;         ///< ee beyond the +-2^20-cell grid (only with absurd d)
    std::uint64_t kept = 0, cells = 0;
    double seconds = 0.0;                ///< wall time of the sampling and the write [s]
    unsigned threads = 0;
};

/// The sample range [begin, end) of shard i of N of `samples`: [floor(i S / N), floor((i+1) S / N)).
void shardRange(std::uint64_t samples, std::uint32_t shardIndex, std::uint32_t shardCount, std::uint64_t& begin,
                std::uint64_t& end);

/// Builds SRM files: the sparse reachable map of Lofaro et al. (IROS 2012, sect. III-C), from which the throw
/// planner draws L_d(0) (eq. 4) and against which it tests every later release point (eq. 6). Construction
/// validates the options against the model and sets up collision checking; build() samples and writes.
class SrmBuilder
{
public:
    /// \throws InputError for an unknown group or ee link, an ee the group does not move, a group without
    ///         joints, resolution <= 0 (or not finite), samples == 0, K == 0, shard i >= N, N == 0, or a
    ///         fixedJoints vector of the wrong size; collision::CollisionModel's errors pass through.
    SrmBuilder(const robots::Model& model, BuildOptions options);
    ~SrmBuilder();

    /// Sample, filter, keep K per cell, and write the file atomically (temporary file + rename; on failure no
    /// file is left behind). \throws InputError when the file cannot be written.
    BuildStats build(const std::string& path);
    /// Sample and return the file's bytes (tests, benchmarks).
    std::vector<unsigned char> buildBytes(BuildStats* stats = nullptr);

    const BuildOptions& options() const { return options_; }
    /// The canonical JSON of every input that changes the map (the cache key is its XXH64).
    std::string keyJson() const;
    /// Hex XXH64 of keyJson().
    std::string cacheKey() const;
    /// The group's joint indices into q, in stored order.
    const std::vector<int>& groupJoints() const { return groupQ_; }

private:
    struct State;
    const robots::Model& model_;
    BuildOptions options_;
    std::vector<int> groupQ_;
    std::unique_ptr<State> state_;
};

/// Merge shard files of one build (same robot, group, ee, d, K, samples, seed, fixed joints and collision
/// options) whose sample ranges tile [0, samples) exactly, into the file the single build writes, byte for
/// byte. \throws InputError naming the offending file (different build, overlap, gap, unreadable).
/// \return the merged map's info.
MapInfo mergeShards(const std::vector<std::string>& inputs, const std::string& output);

/// The crash-safe writer the maps use (temporary file, fsync, rename; robots/files.hpp).
using robots::writeFileAtomic;

/// Delete the temporary files writeFileAtomic() left in `dir` when its process died before the rename (a
/// SIGKILL mid-write); files of writers still at work are kept (they hold a lock). Returns how many it removed.
std::size_t removeStaleTempFiles(const std::string& dir);

/// This library's version string (stored in the header as tool_version).
const char* toolVersion();

}  // namespace throwkit::srm
