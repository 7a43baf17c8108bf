// SparseReachableMap: loading (mmap + verify) and the queries (Lofaro et al. 2012, eqs. 4 and 6).
#include "format.hpp"

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/model.hpp>
#include <throwkit/srm/map.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace throwkit::srm
{

namespace
{
/// The poses of one cell: [first, first + count); count 0 = no such cell.
struct CellSpan
{
    std::uint32_t first;
    std::uint32_t count;
};
}  // namespace

struct SparseReachableMap::Impl
{
    std::vector<unsigned char> owned;
    void* mapped = nullptr;
    std::size_t size = 0, mappedBytes = 0;
    std::string path;
    detail::View view;
    std::uint64_t mask = 0;
    double d = 1.0, invD = 1.0;
    std::int64_t cellLo[3] = {0, 0, 0}, cellHi[3] = {-1, -1, -1};  ///< cell-coordinate box of the map
    /// Dense index over the map's cell box (built at load when the box is small: 4 bytes per box cell), so a
    /// cell and its z-neighbours are one cache line instead of random hash probes; empty = use the hash table.
    std::vector<CellSpan> grid;
    std::int64_t strideX = 0, strideY = 0;
    /// Coarse level over the dense grid: blocks of kBlock^3 cells, each with its count of occupied cells, so
    /// a query far from the map skips empty space a block at a time.
    static constexpr std::int64_t kBlock = 4;
    std::vector<std::uint32_t> blocks;
    std::int64_t blockN[3] = {0, 0, 0};

    ~Impl()
    {
        if (mapped != nullptr)
            ::munmap(mapped, mappedBytes);
    }

    CellSpan find(std::int64_t ix, std::int64_t iy, std::int64_t iz) const
    {
        if (!grid.empty())
        {
            if (ix < cellLo[0] || ix > cellHi[0] || iy < cellLo[1] || iy > cellHi[1] || iz < cellLo[2] ||
                iz > cellHi[2])
                return {0, 0};
            return grid[static_cast<std::size_t>((ix - cellLo[0]) * strideX + (iy - cellLo[1]) * strideY +
                                                 (iz - cellLo[2]))];
        }
        std::uint64_t key;
        if (!detail::packCell(ix, iy, iz, key))
            return {0, 0};
        std::uint64_t s = mix64(key) & mask;
        for (;;)
        {
            const std::uint32_t c = view.slots[s];
            if (c == detail::kEmptySlot)
                return {0, 0};
            if (view.cells[c].key == key)
                return {view.cells[c].first, view.cells[c].count};
            s = (s + 1) & mask;
        }
    }

    /// Squared distance from x to the box of cell (ix, iy, iz).
    double boxDistance2(const double x[3], std::int64_t ix, std::int64_t iy, std::int64_t iz) const
    {
        const std::int64_t c[3] = {ix, iy, iz};
        double s = 0.0;
        for (int a = 0; a < 3; ++a)
        {
            const double lo = static_cast<double>(c[a]) * d, hi = lo + d;
            const double e = x[a] < lo ? lo - x[a] : (x[a] > hi ? x[a] - hi : 0.0);
            s += e * e;
        }
        return s;
    }

    void scanCell(CellSpan r, const double x[3], double& best2, std::uint32_t& best) const
    {
        const float* p = view.positions + 3 * static_cast<std::size_t>(r.first);
        for (std::uint32_t k = 0; k < r.count; ++k, p += 3)
        {
            const double dx = p[0] - x[0], dy = p[1] - x[1], dz = p[2] - x[2];
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < best2)
            {
                best2 = d2;
                best = r.first + k;
            }
        }
    }

    /// Exact nearest search: rings r = 0, 1, ... of cells at Chebyshev distance r from x's cell. A point in
    /// ring r is at least (r - 1) d + margin away (margin: x to its own cell's nearest face), so the search
    /// stops once the best is closer than that. Within a ring the candidate cells (box distance < best) are
    /// gathered first and their points prefetched, so the cache misses overlap. With stopBelow2 > 0 it returns
    /// as soon as a point closer than sqrt(stopBelow2) is found.
    void search(const double x[3], double& best2, std::uint32_t& best, double stopBelow2) const
    {
        std::int64_t c[3];
        double margin = d;
        for (int a = 0; a < 3; ++a)
        {
            c[a] = cellCoord(x[a]);
            const double f = x[a] - static_cast<double>(c[a]) * d;
            margin = std::min(margin, std::min(f, d - f));
        }
        margin = std::max(margin, 0.0);
        std::int64_t r0 = 0, rmax = 0;
        for (int a = 0; a < 3; ++a)
        {
            r0 = std::max(r0, std::max(cellLo[a] - c[a], c[a] - cellHi[a]));
            rmax = std::max(rmax, std::max(c[a] - cellLo[a], cellHi[a] - c[a]));
        }
        constexpr int kBatch = 32;
        CellSpan batch[kBatch];
        double batchD2[kBatch];
        int nb = 0;
        auto flush = [&]() {
            for (int k = 0; k < nb; ++k)
                __builtin_prefetch(view.positions + 3 * static_cast<std::size_t>(batch[k].first));
            for (int k = 0; k < nb; ++k)
                if (batchD2[k] < best2)
                {
                    scanCell(batch[k], x, best2, best);
                    if (best2 < stopBelow2)
                        break;
                }
            nb = 0;
        };
        const double cells = static_cast<double>(view.layout.cells);
        for (std::int64_t r = r0; r <= rmax; ++r)
        {
            if (r > 0)
            {
                const double bound = static_cast<double>(r - 1) * d + margin;
                if (bound * bound >= best2)
                    return;
            }
            if (r > 2 && !blocks.empty())
            {
                searchBlocks(x, best2, best, stopBelow2);
                return;
            }
            std::int64_t lo[3], hi[3];
            double volume = 1.0;
            for (int a = 0; a < 3; ++a)
            {
                lo[a] = std::max(c[a] - r, cellLo[a]);
                hi[a] = std::min(c[a] + r, cellHi[a]);
                volume *= static_cast<double>(hi[a] - lo[a] + 1);
            }
            if (volume > 4.0 * cells)
            {
                // The ring is bigger than the map: scan every cell instead (exact as well).
                for (std::uint64_t k = 0; k < view.layout.cells; ++k)
                {
                    std::int64_t cc[3];
                    detail::unpackCell(view.cells[k].key, cc);
                    if (boxDistance2(x, cc[0], cc[1], cc[2]) < best2)
                    {
                        scanCell({view.cells[k].first, view.cells[k].count}, x, best2, best);
                        if (best2 < stopBelow2)
                            return;
                    }
                }
                return;
            }
            for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix)
                for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy)
                {
                    const bool side = r == 0 || std::abs(ix - c[0]) == r || std::abs(iy - c[1]) == r;
                    const std::int64_t step = side ? 1 : 2 * r;
                    for (std::int64_t iz = side ? lo[2] : c[2] - r; iz <= hi[2]; iz += step)
                    {
                        if (iz < lo[2])
                            continue;
                        const double bd = boxDistance2(x, ix, iy, iz);
                        if (bd >= best2)
                            continue;
                        const CellSpan span = find(ix, iy, iz);
                        if (span.count == 0)
                            continue;
                        batch[nb] = span;
                        batchD2[nb] = bd;
                        if (++nb == kBatch)
                        {
                            flush();
                            if (best2 < stopBelow2)
                                return;
                        }
                    }
                }
            flush();
            if (best2 < stopBelow2)
                return;
        }
    }

    /// The block level of search() (exact as well): block rings R = 0, 1, ... around x's block (in block
    /// coordinates relative to the map's cell box); a block is searched when it holds cells and its box is
    /// closer than the best; its cells are then pruned one by one as in search().
    void searchBlocks(const double x[3], double& best2, std::uint32_t& best, double stopBelow2) const
    {
        const double bd = static_cast<double>(kBlock) * d;
        std::int64_t b[3];
        double margin = bd;
        double origin[3];
        for (int a = 0; a < 3; ++a)
        {
            origin[a] = static_cast<double>(cellLo[a]) * d;
            const double f = std::floor((x[a] - origin[a]) / bd);
            b[a] = static_cast<std::int64_t>(std::clamp(f, -4.0e15, 4.0e15));
            const double off = x[a] - origin[a] - static_cast<double>(b[a]) * bd;
            margin = std::min(margin, std::min(off, bd - off));
        }
        margin = std::max(margin, 0.0);
        std::int64_t rmax = 0;
        for (int a = 0; a < 3; ++a)
            rmax = std::max(rmax, std::max(b[a], blockN[a] - 1 - b[a]));
        for (std::int64_t R = 0; R <= rmax; ++R)
        {
            if (R > 0)
            {
                const double bound = static_cast<double>(R - 1) * bd + margin;
                if (bound * bound >= best2)
                    return;
            }
            std::int64_t lo[3], hi[3];
            for (int a = 0; a < 3; ++a)
            {
                lo[a] = std::max<std::int64_t>(b[a] - R, 0);
                hi[a] = std::min<std::int64_t>(b[a] + R, blockN[a] - 1);
            }
            for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
                for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
                {
                    const bool side = R == 0 || std::abs(i - b[0]) == R || std::abs(j - b[1]) == R;
                    const std::int64_t step = side ? 1 : 2 * R;
                    for (std::int64_t k = side ? lo[2] : b[2] - R; k <= hi[2]; k += step)
                    {
                        if (k < lo[2])
                            continue;
                        if (blocks[static_cast<std::size_t>((i * blockN[1] + j) * blockN[2] + k)] == 0)
                            continue;
                        // Box distance of the block.
                        const std::int64_t blk[3] = {i, j, k};
                        double s2 = 0.0;
                        for (int a = 0; a < 3; ++a)
                        {
                            const double l = origin[a] + static_cast<double>(blk[a]) * bd, h = l + bd;
                            const double e = x[a] < l ? l - x[a] : (x[a] > h ? x[a] - h : 0.0);
                            s2 += e * e;
                        }
                        if (s2 >= best2)
                            continue;
                        for (std::int64_t ci = 0; ci < kBlock; ++ci)
                            for (std::int64_t cj = 0; cj < kBlock; ++cj)
                                for (std::int64_t ck = 0; ck < kBlock; ++ck)
                                {
                                    const std::int64_t ix = cellLo[0] + i * kBlock + ci,
                                                       iy = cellLo[1] + j * kBlock + cj,
                                                       iz = cellLo[2] + k * kBlock + ck;
                                    if (boxDistance2(x, ix, iy, iz) >= best2)
                                        continue;
                                    const CellSpan span = find(ix, iy, iz);
                                    if (span.count == 0)
                                        continue;
                                    scanCell(span, x, best2, best);
                                    if (best2 < stopBelow2)
                                        return;
                                }
                    }
                }
        }
    }

    void setup()
    {
        mask = view.layout.slots - 1;
        d = view.info.resolution;
        invD = 1.0 / d;
        for (std::uint64_t c = 0; c < view.layout.cells; ++c)
        {
            std::int64_t cc[3];
            detail::unpackCell(view.cells[c].key, cc);
            for (int a = 0; a < 3; ++a)
            {
                cellLo[a] = c == 0 ? cc[a] : std::min(cellLo[a], cc[a]);
                cellHi[a] = c == 0 ? cc[a] : std::max(cellHi[a], cc[a]);
            }
        }
        const std::uint64_t cells = view.layout.cells;
        if (cells == 0)
            return;
        double box = 1.0;
        for (int a = 0; a < 3; ++a)
            box *= static_cast<double>(cellHi[a] - cellLo[a] + 1);
        if (box <= static_cast<double>(std::uint64_t(1) << 24) && box <= 64.0 * static_cast<double>(cells) + 4096.0)
        {
            strideY = cellHi[2] - cellLo[2] + 1;
            strideX = strideY * (cellHi[1] - cellLo[1] + 1);
            grid.assign(static_cast<std::size_t>(box), CellSpan{0, 0});
            for (std::uint64_t c = 0; c < cells; ++c)
            {
                std::int64_t cc[3];
                detail::unpackCell(view.cells[c].key, cc);
                grid[static_cast<std::size_t>((cc[0] - cellLo[0]) * strideX + (cc[1] - cellLo[1]) * strideY +
                                              (cc[2] - cellLo[2]))] = {view.cells[c].first, view.cells[c].count};
            }
            for (int a = 0; a < 3; ++a)
                blockN[a] = (cellHi[a] - cellLo[a]) / kBlock + 1;
            blocks.assign(static_cast<std::size_t>(blockN[0] * blockN[1] * blockN[2]), 0);
            for (std::uint64_t c = 0; c < cells; ++c)
            {
                std::int64_t cc[3];
                detail::unpackCell(view.cells[c].key, cc);
                ++blocks[static_cast<std::size_t>(((cc[0] - cellLo[0]) / kBlock * blockN[1] + (cc[1] - cellLo[1]) / kBlock) *
                                                      blockN[2] +
                                                  (cc[2] - cellLo[2]) / kBlock)];
            }
        }
    }

    std::int64_t cellCoord(double v) const
    {
        const double f = std::floor(v * invD);
        return static_cast<std::int64_t>(std::clamp(f, -4.0e15, 4.0e15));
    }
};

LoadExpectations LoadExpectations::forModel(const robots::Model& model, const std::string& group,
                                            const std::string& ee)
{
    LoadExpectations e;
    e.robotHash = model.contentHash;
    e.group = group;
    e.ee = ee;
    return e;
}

namespace
{

void checkExpectations(const MapInfo& info, const LoadExpectations& e, const std::string& label)
{
    if (!e.robotHash.empty() && info.robotHash != e.robotHash)
        throw InputError("SRM file '" + label + "' was built for a different robot model (robot '" + info.robotName +
                         "', hash " + info.robotHash + "; this model's hash is " + e.robotHash +
                         "); rebuild it with `throwkit srm build`");
    if (!e.group.empty() && info.group != e.group)
        throw InputError("SRM file '" + label + "' was built for group '" + info.group + "', not '" + e.group + "'");
    if (!e.ee.empty() && info.ee != e.ee)
        throw InputError("SRM file '" + label + "' was built for end-effector link '" + info.ee + "', not '" + e.ee +
                         "'");
}

}  // namespace

SparseReachableMap::SparseReachableMap() : impl_(std::make_unique<Impl>()) {}
SparseReachableMap::~SparseReachableMap() = default;
SparseReachableMap::SparseReachableMap(SparseReachableMap&&) noexcept = default;
SparseReachableMap& SparseReachableMap::operator=(SparseReachableMap&&) noexcept = default;

SparseReachableMap SparseReachableMap::load(const std::string& path, const LoadExpectations& expect, LoadMode mode)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw InputError("cannot read SRM file '" + path + "': " + std::strerror(errno));
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    {
        ::close(fd);
        throw InputError("cannot read SRM file '" + path + "': not a regular file");
    }
    SparseReachableMap map;
    Impl& I = *map.impl_;
    I.path = path;
    I.size = static_cast<std::size_t>(st.st_size);
    const unsigned char* data = nullptr;
    if (I.size > 0 && mode == LoadMode::Read)
    {
        constexpr std::size_t huge = std::size_t(2) << 20;
        I.mappedBytes = (I.size + huge - 1) & ~(huge - 1);
        void* p = ::mmap(nullptr, I.mappedBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED)
        {
            ::close(fd);
            throw InputError("cannot load SRM file '" + path + "': out of memory");
        }
        I.mapped = p;
        ::madvise(p, I.mappedBytes, MADV_HUGEPAGE);
        std::size_t done = 0;
        while (done < I.size)
        {
            const ssize_t r = ::pread(fd, static_cast<char*>(p) + done, I.size - done, static_cast<off_t>(done));
            if (r < 0 && errno == EINTR)
                continue;
            if (r <= 0)
            {
                const std::string why = r < 0 ? std::strerror(errno) : "the file shrank while reading";
                ::close(fd);
                throw InputError("cannot read SRM file '" + path + "': " + why);
            }
            done += static_cast<std::size_t>(r);
        }
        ::mprotect(p, I.mappedBytes, PROT_READ);
        data = static_cast<const unsigned char*>(p);
    }
    else if (I.size > 0)
    {
        I.mappedBytes = I.size;
        void* p = ::mmap(nullptr, I.size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p == MAP_FAILED)
        {
            const std::string why = std::strerror(errno);
            ::close(fd);
            throw InputError("cannot map SRM file '" + path + "': " + why);
        }
        I.mapped = p;
        data = static_cast<const unsigned char*>(p);
    }
    ::close(fd);
    static const unsigned char none = 0;
    I.view = detail::verify(data != nullptr ? data : &none, I.size, path);
    checkExpectations(I.view.info, expect, path);
    I.setup();
    return map;
}

SparseReachableMap SparseReachableMap::fromBytes(std::vector<unsigned char> bytes, const std::string& label,
                                                 const LoadExpectations& expect)
{
    SparseReachableMap map;
    Impl& I = *map.impl_;
    I.owned = std::move(bytes);
    I.size = I.owned.size();
    static const unsigned char none = 0;
    I.view = detail::verify(I.owned.empty() ? &none : I.owned.data(), I.size, label);
    checkExpectations(I.view.info, expect, label);
    I.setup();
    return map;
}

const MapInfo& SparseReachableMap::info() const { return impl_->view.info; }
const std::string& SparseReachableMap::path() const { return impl_->path; }
std::size_t SparseReachableMap::fileSize() const { return impl_->size; }
std::uint32_t SparseReachableMap::numPoses() const { return static_cast<std::uint32_t>(impl_->view.layout.poses); }
std::uint32_t SparseReachableMap::numCells() const { return static_cast<std::uint32_t>(impl_->view.layout.cells); }
int SparseReachableMap::numJoints() const { return static_cast<int>(impl_->view.layout.joints); }
double SparseReachableMap::resolution() const { return impl_->view.info.resolution; }

Eigen::Vector3d SparseReachableMap::position(std::uint32_t i) const
{
    const float* p = impl_->view.positions + 3 * static_cast<std::size_t>(i);
    return {p[0], p[1], p[2]};
}

Eigen::Quaterniond SparseReachableMap::orientation(std::uint32_t i) const
{
    const float* q = impl_->view.quaternions + 4 * static_cast<std::size_t>(i);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

const float* SparseReachableMap::jointValues(std::uint32_t i) const
{
    return impl_->view.joints + static_cast<std::size_t>(impl_->view.layout.joints) * i;
}

std::uint64_t SparseReachableMap::sampleIndex(std::uint32_t i) const { return impl_->view.samples[i]; }

StoredPose SparseReachableMap::pose(std::uint32_t i) const
{
    StoredPose p;
    p.position = position(i);
    p.orientation = orientation(i);
    const int n = numJoints();
    p.joints.resize(n);
    const float* j = jointValues(i);
    for (int k = 0; k < n; ++k)
        p.joints[k] = j[k];
    p.sample = sampleIndex(i);
    return p;
}

Eigen::Vector3i SparseReachableMap::cellOf(const Eigen::Vector3d& x) const
{
    Eigen::Vector3i c;
    for (int a = 0; a < 3; ++a)
        c[a] = static_cast<int>(std::clamp<std::int64_t>(impl_->cellCoord(x[a]), -(std::int64_t(1) << 30),
                                                         std::int64_t(1) << 30));
    return c;
}

bool SparseReachableMap::cellPoses(const Eigen::Vector3i& c, std::uint32_t& first, std::uint32_t& count) const
{
    const CellSpan r = impl_->find(c.x(), c.y(), c.z());
    if (r.count == 0)
        return false;
    first = r.first;
    count = r.count;
    return true;
}

bool SparseReachableMap::nearest(const Eigen::Vector3d& xv, Neighbor& out, double maxDistance) const
{
    if (impl_->view.layout.poses == 0 || !(maxDistance >= 0.0) || !xv.allFinite())
        return false;
    const double x[3] = {xv.x(), xv.y(), xv.z()};
    double best2 = std::isfinite(maxDistance) ? maxDistance * maxDistance : std::numeric_limits<double>::infinity();
    std::uint32_t best = detail::kEmptySlot;
    impl_->search(x, best2, best, -1.0);
    if (best == detail::kEmptySlot)
        return false;
    out.pose = best;
    out.distance = std::sqrt(best2);
    return true;
}

bool SparseReachableMap::withinDistance(const Eigen::Vector3d& xv, double d) const
{
    if (impl_->view.layout.poses == 0 || !(d > 0.0) || !xv.allFinite())
        return false;
    const double x[3] = {xv.x(), xv.y(), xv.z()};
    double best2 = d * d;
    std::uint32_t best = detail::kEmptySlot;
    // Stops at the first stored point closer than d (eq. 6 needs existence, not the nearest).
    impl_->search(x, best2, best, d * d);
    return best != detail::kEmptySlot && best2 < d * d;
}

void SparseReachableMap::withinRadius(const Eigen::Vector3d& xv, double radius, std::vector<Neighbor>& out) const
{
    out.clear();
    const Impl& I = *impl_;
    if (I.view.layout.poses == 0 || !(radius >= 0.0) || !xv.allFinite())
        return;
    const double x[3] = {xv.x(), xv.y(), xv.z()};
    const double r2 = radius * radius;
    auto scan = [&](CellSpan rec) {
        const float* p = I.view.positions + 3 * static_cast<std::size_t>(rec.first);
        for (std::uint32_t k = 0; k < rec.count; ++k, p += 3)
        {
            const double dx = p[0] - x[0], dy = p[1] - x[1], dz = p[2] - x[2];
            const double d2 = dx * dx + dy * dy + dz * dz;
            if (d2 <= r2)
                out.push_back({rec.first + k, std::sqrt(d2)});
        }
    };
    std::int64_t lo[3], hi[3];
    double volume = 1.0;
    for (int a = 0; a < 3; ++a)
    {
        lo[a] = std::max(I.cellCoord(x[a] - radius), I.cellLo[a]);
        hi[a] = std::min(I.cellCoord(x[a] + radius), I.cellHi[a]);
        if (hi[a] < lo[a])
            return;
        volume *= static_cast<double>(hi[a] - lo[a] + 1);
    }
    if (volume > 4.0 * static_cast<double>(I.view.layout.cells))
    {
        for (std::uint64_t k = 0; k < I.view.layout.cells; ++k)
        {
            std::int64_t cc[3];
            detail::unpackCell(I.view.cells[k].key, cc);
            if (I.boxDistance2(x, cc[0], cc[1], cc[2]) <= r2)
                scan({I.view.cells[k].first, I.view.cells[k].count});
        }
    }
    else
    {
        for (std::int64_t ix = lo[0]; ix <= hi[0]; ++ix)
            for (std::int64_t iy = lo[1]; iy <= hi[1]; ++iy)
                for (std::int64_t iz = lo[2]; iz <= hi[2]; ++iz)
                    if (I.boxDistance2(x, ix, iy, iz) <= r2)
                    {
                        const CellSpan span = I.find(ix, iy, iz);
                        if (span.count > 0)
                            scan(span);
                    }
    }
    std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.pose < b.pose);
    });
}

std::uint32_t SparseReachableMap::randomPose(CounterRng& rng) const
{
    return static_cast<std::uint32_t>(rng.below(numPoses()));
}

bool SparseReachableMap::randomPoseNear(const Eigen::Vector3d& center, double radius, CounterRng& rng,
                                        std::uint32_t& out) const
{
    std::vector<Neighbor> near;
    withinRadius(center, radius, near);
    if (near.empty())
        return false;
    out = near[static_cast<std::size_t>(rng.below(near.size()))].pose;
    return true;
}

Eigen::AlignedBox3d SparseReachableMap::bounds() const
{
    if (empty())
        return Eigen::AlignedBox3d();
    return Eigen::AlignedBox3d(info().boundsMin, info().boundsMax);
}

Occupancy SparseReachableMap::occupancy() const
{
    Occupancy o;
    const Impl& I = *impl_;
    o.cells = I.view.layout.cells;
    o.poses = I.view.layout.poses;
    o.cellsWithCount.assign(I.view.info.perCell + 1, 0);
    for (std::uint64_t c = 0; c < o.cells; ++c)
        ++o.cellsWithCount[std::min<std::uint32_t>(I.view.cells[c].count, I.view.info.perCell)];
    o.meanPerCell = o.cells > 0 ? static_cast<double>(o.poses) / static_cast<double>(o.cells) : 0.0;
    o.fullFraction = o.cells > 0 ? static_cast<double>(o.cellsWithCount.back()) / static_cast<double>(o.cells) : 0.0;
    o.volume = static_cast<double>(o.cells) * I.d * I.d * I.d;
    return o;
}

}  // namespace throwkit::srm

namespace throwkit::srm::detail
{

void appendRecords(const SparseReachableMap& map, std::vector<Record>& out)
{
    const View& v = map.impl().view;
    const std::size_t n = v.layout.joints;
    for (std::uint64_t c = 0; c < v.layout.cells; ++c)
    {
        const CellRecord& r = v.cells[c];
        for (std::uint32_t k = 0; k < r.count; ++k)
        {
            const std::size_t i = r.first + k;
            out.push_back({r.key, v.samples[i], v.positions + 3 * i, v.quaternions + 4 * i, v.joints + n * i});
        }
    }
}

}  // namespace throwkit::srm::detail
