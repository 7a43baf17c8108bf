// SrmBuilder: joint-space sampling -> FK -> collision filter -> K poses per cell (Lofaro et al., IROS 2012,
// sect. III-C); shard merging; atomic writes. Decisions in builder.hpp.
#include "format.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/builder.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace throwkit::srm
{
namespace
{

constexpr std::uint64_t kChunk = 1024;  ///< samples a worker takes at a time

/// Per-worker store: an open-addressing table of cells (key and pose count inline, so the full-cell test of a
/// sample costs one cache line) and an append-only log of the poses in fixed-size blocks (no reallocation, no
/// copying as it grows). Since a worker takes its chunks in increasing order, it sees its samples in
/// increasing index, so the first K free samples of a cell are its K lowest: it only ever appends, and a full
/// cell rejects every later sample.
class LocalCells
{
public:
    static constexpr std::uint64_t kNoKey = ~std::uint64_t(0);  ///< packed keys use 63 bits: never a key
    static constexpr std::size_t kBlock = 1u << 14;               ///< poses per log block

    LocalCells(std::uint32_t perCell, std::uint32_t joints) : K_(perCell), n_(joints) { rehash(1u << 16); }

    /// The slot of `key`: its cell, or the empty slot where it would go (key == kNoKey).
    std::size_t find(std::uint64_t key) const
    {
        std::size_t s = static_cast<std::size_t>(mix64(key) & mask_);
        while (slots_[s].key != key && slots_[s].key != kNoKey)
            s = (s + 1) & mask_;
        return s;
    }
    bool full(std::size_t slot) const { return slots_[slot].count >= K_; }

    /// Append a pose to the cell at `slot` (from find(key), no insertion since). Not called on a full cell.
    void add(std::size_t slot, std::uint64_t key, std::uint64_t sample, const float pos[3], const float quat[4],
             const float* joints)
    {
        if (slots_[slot].key == kNoKey)
        {
            slots_[slot].key = key;
            if (2 * ++cells_ > slots_.size())
            {
                rehash(slots_.size() * 2);
                slot = find(key);
            }
        }
        ++slots_[slot].count;
        if (size_ == blocks_.size() * kBlock)
        {
            blocks_.emplace_back(new Entry[kBlock]);
            jointBlocks_.emplace_back(new float[kBlock * std::max<std::size_t>(n_, 1)]);
        }
        Entry& en = blocks_[size_ / kBlock][size_ % kBlock];
        en.key = key;
        en.sample = sample;
        std::memcpy(en.pos, pos, 12);
        std::memcpy(en.quat, quat, 16);
        if (n_ > 0)
            std::memcpy(jointBlocks_[size_ / kBlock].get() + (size_ % kBlock) * n_, joints, 4ULL * n_);
        ++size_;
    }

    void records(std::vector<detail::Record>& out) const
    {
        for (std::size_t e = 0; e < size_; ++e)
        {
            const Entry& en = blocks_[e / kBlock][e % kBlock];
            out.push_back({en.key, en.sample, en.pos, en.quat, jointBlocks_[e / kBlock].get() + (e % kBlock) * n_});
        }
    }
    std::size_t size() const { return size_; }

private:
    struct Slot
    {
        std::uint64_t key;
        std::uint32_t count;
    };
    struct Entry
    {
        std::uint64_t key;
        std::uint64_t sample;
        float pos[3];
        float quat[4];
    };
    void rehash(std::size_t size)
    {
        std::vector<Slot> old(size, Slot{kNoKey, 0});
        old.swap(slots_);
        mask_ = size - 1;
        for (const Slot& o : old)
            if (o.key != kNoKey)
            {
                std::size_t s = static_cast<std::size_t>(mix64(o.key) & mask_);
                while (slots_[s].key != kNoKey)
                    s = (s + 1) & mask_;
                slots_[s] = o;
            }
    }
    std::uint32_t K_, n_;
    std::uint64_t mask_ = 0;
    std::size_t cells_ = 0, size_ = 0;
    std::vector<Slot> slots_;
    std::vector<std::unique_ptr<Entry[]>> blocks_;
    std::vector<std::unique_ptr<float[]>> jointBlocks_;
};

/// A joint value rounded to float and kept inside [lo, hi].
inline float toFloatWithin(double v, double lo, double hi)
{
    float f = static_cast<float>(v);
    if (static_cast<double>(f) > hi)
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    if (static_cast<double>(f) < lo)
        f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

nlohmann::json finiteOrNull(double v)
{
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

const char* toolVersion()
{
    return "throwkit 0.1.0";
}

void shardRange(std::uint64_t samples, std::uint32_t shardIndex, std::uint32_t shardCount, std::uint64_t& begin,
                std::uint64_t& end)
{
    __extension__ typedef unsigned __int128 U128;
    const auto at = [&](std::uint64_t i) { return static_cast<std::uint64_t>((static_cast<U128>(samples) * i) / shardCount); };
    begin = at(shardIndex);
    end = at(static_cast<std::uint64_t>(shardIndex) + 1);
}

struct SrmBuilder::State
{
    std::unique_ptr<collision::CollisionModel> cm;
    int eeLink = -1;
    robots::Chain chain;
    Eigen::VectorXd fixedQ;
    std::vector<double> lower, upper;
    nlohmann::json build;
    std::uint64_t begin = 0, end = 0;
};

SrmBuilder::SrmBuilder(const robots::Model& model, BuildOptions options)
    : model_(model), options_(std::move(options)), state_(std::make_unique<State>())
{
    const BuildOptions& o = options_;
    State& S = *state_;
    const robots::Group* group = model.group(o.group);
    if (group == nullptr)
    {
        std::string names;
        for (const auto& g : model.groups)
            names += (names.empty() ? "" : ", ") + g.name;
        throw InputError("srm build: group '" + o.group + "' is not a planning group of robot '" + model.name +
                         "' (its SRDF groups: " + (names.empty() ? "none" : names) + ")");
    }
    if (group->qIndices.empty())
        throw InputError("srm build: group '" + o.group + "' has no actuated joints to sample");
    groupQ_ = group->qIndices;
    S.eeLink = model.linkIndex(o.ee);
    if (S.eeLink < 0)
        throw InputError("srm build: ee link '" + o.ee + "' is not a link of robot '" + model.name + "'");
    bool moved = false;
    for (int l = S.eeLink; l > 0; l = model.links[static_cast<std::size_t>(l)].parent)
    {
        const int qi = model.joints[static_cast<std::size_t>(l)].qIndex;
        moved |= qi >= 0 && std::find(groupQ_.begin(), groupQ_.end(), qi) != groupQ_.end();
    }
    if (!moved)
        throw InputError("srm build: no joint of group '" + o.group + "' moves ee link '" + o.ee + "'");
    if (!(o.resolution > 0.0) || !std::isfinite(o.resolution))
        throw InputError("srm build: resolution must be a positive length in metres (got " +
                         std::to_string(o.resolution) + ")");
    if (o.samples == 0)
        throw InputError("srm build: samples must be at least 1");
    if (o.perCell == 0)
        throw InputError("srm build: per-cell K must be at least 1");
    if (o.shardCount == 0 || o.shardIndex >= o.shardCount)
        throw InputError("srm build: shard " + std::to_string(o.shardIndex) + "/" + std::to_string(o.shardCount) +
                         " is out of range (need 0 <= i < N)");
    S.fixedQ = o.fixedJoints.size() == 0 ? model.homeConfiguration() : o.fixedJoints;
    if (S.fixedQ.size() != model.nq)
        throw InputError("srm build: fixed joints have " + std::to_string(S.fixedQ.size()) + " values, the model has " +
                         std::to_string(model.nq));
    if (!S.fixedQ.allFinite())
        throw InputError("srm build: fixed joint values must be finite");
    S.chain = robots::Chain(model, S.eeLink);
    shardRange(o.samples, o.shardIndex, o.shardCount, S.begin, S.end);

    nlohmann::json joints = nlohmann::json::array();
    for (int qi : groupQ_)
    {
        double lo = model.lowerLimits[qi], hi = model.upperLimits[qi];
        if (!std::isfinite(lo) || !std::isfinite(hi))
        {
            lo = -M_PI;
            hi = M_PI;
        }
        S.lower.push_back(lo);
        S.upper.push_back(hi);
        joints.push_back({{"name", model.qName(qi)}, {"lower", lo}, {"upper", hi}});
    }
    nlohmann::json fixed = nlohmann::json::object();
    for (int k = 0; k < model.nq; ++k)
        if (std::find(groupQ_.begin(), groupQ_.end(), k) == groupQ_.end())
            fixed[model.qName(k)] = S.fixedQ[k];

    nlohmann::json col = {{"filter", o.collisionFilter}};
    if (o.collisionFilter)
    {
        S.cm = std::make_unique<collision::CollisionModel>(model, o.collision);
        const auto& c = o.collision;
        nlohmann::json boxes = nlohmann::json::array();
        for (const auto& b : c.worldBoxes)
        {
            const Eigen::Quaterniond q(b.pose.rotation);
            boxes.push_back({{"name", b.name},
                             {"position", {b.pose.translation.x(), b.pose.translation.y(), b.pose.translation.z()}},
                             {"quaternion", {q.w(), q.x(), q.y(), q.z()}},
                             {"size", {b.size.x(), b.size.y(), b.size.z()}}});
        }
        col["padding"] = c.padding;
        col["scale"] = c.scale;
        col["ground"] = c.ground;
        col["ground_height"] = c.ground ? finiteOrNull(S.cm->groundHeight()) : nlohmann::json(nullptr);
        col["ground_contact_links"] = c.groundContactLinks;
        col["use_srdf"] = c.useSrdf;
        col["world_boxes"] = boxes;
    }
    S.build = {{"robot", {{"name", model.name}, {"hash", model.contentHash}}},
               {"group", o.group},
               {"ee", o.ee},
               {"frame", model.links.front().name},
               {"joints", joints},
               {"resolution", o.resolution},
               {"per_cell", o.perCell},
               {"samples", o.samples},
               {"seed", o.seed},
               {"fixed_joints", fixed},
               {"collision", col},
               {"rng", "splitmix64-stream(seed,i)-v1"},
               {"keep_rule", "lowest-sample-index"},
               {"precision", "float32"}};
}

SrmBuilder::~SrmBuilder() = default;

std::string SrmBuilder::keyJson() const
{
    const nlohmann::json key = {{"format_version", kFormatVersion},
                                {"build", state_->build},
                                {"shard", {options_.shardIndex, options_.shardCount}}};
    return key.dump();
}

std::string SrmBuilder::cacheKey() const
{
    const std::string k = keyJson();
    char hex[17];
    toHex16(xxh64(k.data(), k.size()), hex);
    return hex;
}

std::vector<unsigned char> SrmBuilder::buildBytes(BuildStats* statsOut)
{
    const auto t0 = std::chrono::steady_clock::now();
    const State& S = *state_;
    const BuildOptions& o = options_;
    const robots::Model& model = model_;
    unsigned threads = o.threads != 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    const std::uint64_t total = S.end - S.begin;
    threads = static_cast<unsigned>(std::min<std::uint64_t>(threads, std::max<std::uint64_t>(1, total / kChunk + 1)));
    const std::uint32_t n = static_cast<std::uint32_t>(groupQ_.size());
    const double d = o.resolution, invD = 1.0 / d;

    struct Worker
    {
        BuildStats stats;
        std::unique_ptr<LocalCells> cells;
    };
    std::vector<Worker> workers(threads);
    std::atomic<std::uint64_t> nextChunk{S.begin};
    std::atomic<std::uint64_t> done{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    std::mutex waitMutex;
    std::condition_variable finished;
    std::atomic<unsigned> running{threads};

    auto work = [&](unsigned w) {
        try
        {
            Worker& me = workers[w];
            me.cells = std::make_unique<LocalCells>(o.perCell, n);
            robots::Data data(model);
            std::unique_ptr<collision::CollisionData> cd;
            if (S.cm)
                cd = std::make_unique<collision::CollisionData>(*S.cm);
            Eigen::VectorXd q = S.fixedQ;
            std::vector<float> jf(n);
            BuildStats& st = me.stats;
            while (!stop.load(std::memory_order_relaxed))
            {
                const std::uint64_t b = nextChunk.fetch_add(kChunk);
                if (b >= S.end)
                    break;
                const std::uint64_t e = std::min(S.end, b + kChunk);
                for (std::uint64_t i = b; i < e; ++i)
                {
                    // Sample i: SplitMix64 words 1..n of streamSeed(seed, i), uniform in the limits, as float.
                    const std::uint64_t base = streamSeed(o.seed, i);
                    for (std::uint32_t k = 0; k < n; ++k)
                    {
                        const double u = unitDouble(mix64(base + (k + 1) * kGolden));
                        const double lo = S.lower[k], hi = S.upper[k];
                        jf[k] = toFloatWithin(lo + (hi - lo) * u, lo, hi);
                        q[groupQ_[k]] = static_cast<double>(jf[k]);
                    }
                    const robots::Transform& tip = robots::forwardKinematics(model, data, S.chain, q);
                    const Eigen::Vector3d p = tip.translation;
                    std::uint64_t key;
                    if (!detail::packCell(static_cast<std::int64_t>(std::floor(p.x() * invD)),
                                          static_cast<std::int64_t>(std::floor(p.y() * invD)),
                                          static_cast<std::int64_t>(std::floor(p.z() * invD)), key) ||
                        !p.allFinite())
                    {
                        ++st.outOfGrid;
                        continue;
                    }
                    const std::size_t slot = me.cells->find(key);
                    if (me.cells->full(slot) && !o.checkEverySample)
                    {
                        ++st.skipped;  // K free samples of lower index already hold this cell
                        continue;
                    }
                    const Eigen::Matrix3d R = tip.rotation;  // the full FK below rewrites `tip`
                    ++st.checked;
                    if (S.cm)
                    {
                        robots::forwardKinematics(model, data, q);
                        const collision::Verdict v = collision::check(*S.cm, *cd, data);
                        if (v != collision::Verdict::Free)
                        {
                            st.selfCollision += v == collision::Verdict::SelfCollision;
                            st.groundCollision += v == collision::Verdict::GroundCollision;
                            st.worldCollision += v == collision::Verdict::WorldCollision;
                            continue;
                        }
                    }
                    ++st.free;
                    if (me.cells->full(slot))
                        continue;  // checkEverySample: counted, not kept
                    Eigen::Quaterniond rq(R);
                    if (rq.w() < 0)
                        rq.coeffs() = -rq.coeffs();
                    const float pf[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(p.z())};
                    const float qf[4] = {static_cast<float>(rq.w()), static_cast<float>(rq.x()),
                                         static_cast<float>(rq.y()), static_cast<float>(rq.z())};
                    me.cells->add(slot, key, i, pf, qf, jf.data());
                }
                done.fetch_add(e - b, std::memory_order_relaxed);
            }
        }
        catch (...)
        {
            std::lock_guard<std::mutex> lock(errorMutex);
            if (!error)
                error = std::current_exception();
            stop = true;
        }
        {
            std::lock_guard<std::mutex> lock(waitMutex);
            --running;
        }
        finished.notify_all();
    };

    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned w = 0; w < threads; ++w)
        pool.emplace_back(work, w);
    {
        std::unique_lock<std::mutex> lock(waitMutex);
        while (running > 0)
        {
            finished.wait_for(lock, std::chrono::milliseconds(100));
            if (o.progress && running > 0)
            {
                lock.unlock();
                o.progress(done.load(), total);
                lock.lock();
            }
        }
    }
    for (auto& t : pool)
        t.join();
    if (error)
        std::rethrow_exception(error);
    if (o.progress)
        o.progress(total, total);

    std::vector<detail::Record> records;
    std::size_t candidates = 0;
    for (const Worker& w : workers)
        candidates += w.cells->size();
    records.reserve(candidates);
    BuildStats stats;
    for (const Worker& w : workers)
    {
        w.cells->records(records);
        stats.checked += w.stats.checked;
        stats.skipped += w.stats.skipped;
        stats.free += w.stats.free;
        stats.selfCollision += w.stats.selfCollision;
        stats.groundCollision += w.stats.groundCollision;
        stats.worldCollision += w.stats.worldCollision;
        stats.outOfGrid += w.stats.outOfGrid;
    }
    detail::Extent ext{S.begin, S.end, o.shardIndex, o.shardCount};
    std::vector<unsigned char> bytes = detail::assemble(S.build, ext, o.perCell, n, records);
    std::uint64_t cells, poses;
    std::memcpy(&cells, bytes.data() + 24, 8);
    std::memcpy(&poses, bytes.data() + 32, 8);
    stats.samples = total;
    stats.kept = poses;
    stats.cells = cells;
    stats.threads = threads;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (statsOut != nullptr)
        *statsOut = stats;
    return bytes;
}

BuildStats SrmBuilder::build(const std::string& path)
{
    const auto t0 = std::chrono::steady_clock::now();
    BuildStats stats;
    const std::vector<unsigned char> bytes = buildBytes(&stats);
    writeFileAtomic(path, bytes.data(), bytes.size());
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

MapInfo mergeShards(const std::vector<std::string>& inputs, const std::string& output)
{
    if (inputs.empty())
        throw InputError("srm merge: no input files");
    std::vector<SparseReachableMap> maps;
    maps.reserve(inputs.size());
    for (const auto& f : inputs)
        maps.push_back(SparseReachableMap::load(f));
    // Same build: identical "build" sections (robot, group, ee, d, K, samples, seed, fixed joints, collision).
    auto buildOf = [](const SparseReachableMap& m) { return nlohmann::json::parse(m.info().json).at("build"); };
    const nlohmann::json build = buildOf(maps[0]);
    const std::string buildText = build.dump();
    std::vector<std::size_t> order(maps.size());
    for (std::size_t k = 0; k < maps.size(); ++k)
    {
        order[k] = k;
        if (buildOf(maps[k]).dump() != buildText)
            throw InputError("srm merge: '" + inputs[k] + "' is not a shard of the same build as '" + inputs[0] +
                             "' (robot, group, ee, resolution, K, samples, seed, fixed joints or collision options "
                             "differ)");
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return maps[a].info().rangeBegin < maps[b].info().rangeBegin;
    });
    const std::uint64_t samples = maps[0].info().samples;
    std::uint64_t next = 0;
    for (std::size_t k : order)
    {
        const MapInfo& I = maps[k].info();
        if (I.rangeBegin < next)
            throw InputError("srm merge: '" + inputs[k] + "' overlaps another shard (samples " +
                             std::to_string(I.rangeBegin) + ".." + std::to_string(I.rangeEnd) + ")");
        if (I.rangeBegin > next)
            throw InputError("srm merge: samples " + std::to_string(next) + ".." + std::to_string(I.rangeBegin) +
                             " are in none of the inputs (a shard is missing)");
        next = I.rangeEnd;
    }
    if (next != samples)
        throw InputError("srm merge: samples " + std::to_string(next) + ".." + std::to_string(samples) +
                         " are in none of the inputs (a shard is missing)");
    // The stored cell keys are authoritative (a float position on a cell face must not move cells).
    std::vector<detail::Record> records;
    const std::uint32_t n = static_cast<std::uint32_t>(maps[0].numJoints());
    for (const auto& m : maps)
        detail::appendRecords(m, records);
    detail::Extent ext{0, samples, 0, 1};
    const std::vector<unsigned char> bytes = detail::assemble(build, ext, maps[0].info().perCell, n, records);
    writeFileAtomic(output, bytes.data(), bytes.size());
    return SparseReachableMap::fromBytes(std::vector<unsigned char>(bytes), output).info();
}

std::size_t removeStaleTempFiles(const std::string& dir)
{
    std::size_t removed = 0;
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec))
    {
        const std::string name = it->path().filename().string();
        // ".<file>.tmp.XXXXXX", as writeFileAtomic names them.
        const std::size_t at = name.rfind(".tmp.");
        if (name.size() < 12 || name[0] != '.' || at == std::string::npos || name.size() - at != 11)
            continue;
        const int fd = ::open(it->path().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0)
            continue;
        // Locked: a writer is still at work. Unlocked: its writer died before the rename.
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::unlink(it->path().c_str()) == 0)
            ++removed;
        ::close(fd);
    }
    return removed;
}

}  // namespace throwkit::srm
