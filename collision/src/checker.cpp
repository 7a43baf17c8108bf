// The collision model (built once) and the queries: fast path (bounding volumes, then FCL) and the plain
// FCL reference.
#include "internal.hpp"

#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd.h>

#include <throwkit/robots/errors.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace throwkit::collision
{

const char* toString(Verdict v)
{
    switch (v)
    {
        case Verdict::Free: return "free";
        case Verdict::SelfCollision: return "self_collision";
        case Verdict::GroundCollision: return "ground_collision";
        case Verdict::WorldCollision: return "world_collision";
    }
    return "unknown";
}

namespace
{

using Impl = CollisionModel::Impl;
using DImpl = CollisionData::Impl;

/// Links connected to `link` through fixed joints (both directions), `link` included.
std::vector<int> fixedCluster(const robots::Model& model, int link)
{
    std::vector<int> out{link};
    for (size_t i = 0; i < out.size(); ++i)
    {
        const int l = out[i];
        const auto& L = model.links[static_cast<size_t>(l)];
        auto add = [&](int n) {
            if (std::find(out.begin(), out.end(), n) == out.end())
                out.push_back(n);
        };
        if (L.parent >= 0 && !model.joints[static_cast<size_t>(l)].moves())
            add(L.parent);
        for (int c : L.children)
            if (!model.joints[static_cast<size_t>(c)].moves())
                add(c);
    }
    return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Building the model

CollisionModel::CollisionModel(const robots::Model& model, const CheckerOptions& options)
    : impl_(std::make_unique<Impl>())
{
    Impl& m = *impl_;
    if (!(options.scale > 0) || !std::isfinite(options.scale))
        throw InputError("collision scale must be a positive number, got " + std::to_string(options.scale));
    if (!(options.padding >= 0) || !std::isfinite(options.padding))
        throw InputError("collision padding must be >= 0 m, got " + std::to_string(options.padding));
    if (options.groundMode == GroundMode::Fixed && std::isinf(options.groundHeight))
        throw InputError("ground height must be finite");
    m.model = model;
    m.options = options;
    m.nLinks = static_cast<int>(model.links.size());

    // Shapes, link by link.
    m.linkGeom.resize(static_cast<size_t>(m.nLinks));
    for (int l = 0; l < m.nLinks; ++l)
    {
        LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
        lg.first = static_cast<int>(m.shapes.size());
        const auto& elems = model.links[static_cast<size_t>(l)].collisions;
        for (size_t e = 0; e < elems.size(); ++e)
            m.shapes.push_back(makeShape(model, l, static_cast<int>(e), options));
        lg.count = static_cast<int>(m.shapes.size()) - lg.first;
        if (lg.count == 0)
            continue;
        m.geomLinks.push_back(l);
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            const Shape& sh = m.shapes[static_cast<size_t>(s)];
            lo = lo.cwiseMin(sh.sphereCenter - Eigen::Vector3d::Constant(sh.sphereRadius));
            hi = hi.cwiseMax(sh.sphereCenter + Eigen::Vector3d::Constant(sh.sphereRadius));
        }
        lg.center = 0.5 * (lo + hi);
        lg.radius = 0.0;
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            const Shape& sh = m.shapes[static_cast<size_t>(s)];
            lg.radius = std::max(lg.radius, (sh.sphereCenter - lg.center).norm() + sh.sphereRadius);
        }
        lg.radius += kCullSlack;
        Eigen::Vector3d blo = Eigen::Vector3d::Constant(INFINITY), bhi = -blo;
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            const Shape& sh = m.shapes[static_cast<size_t>(s)];
            for (int c = 0; c < 8; ++c)
            {
                const Eigen::Vector3d corner(c & 1 ? sh.obbHalf.x() : -sh.obbHalf.x(),
                                             c & 2 ? sh.obbHalf.y() : -sh.obbHalf.y(),
                                             c & 4 ? sh.obbHalf.z() : -sh.obbHalf.z());
                const Eigen::Vector3d p = sh.local.act(sh.obbCenter + corner);
                blo = blo.cwiseMin(p);
                bhi = bhi.cwiseMax(p);
            }
        }
        lg.boxCenter = 0.5 * (blo + bhi);
        lg.boxHalf = 0.5 * (bhi - blo) + Eigen::Vector3d::Constant(kCullSlack);
    }

    // Bodies: links, ground, world boxes.
    for (const auto& L : model.links)
        m.names.push_back(L.name);
    if (options.ground)
    {
        m.groundBody = m.nLinks;
        m.names.push_back("ground");
    }
    m.firstWorld = static_cast<int>(m.names.size());
    for (const auto& box : options.worldBoxes)
    {
        if (!(box.size.minCoeff() > 0) || !box.size.allFinite())
            throw InputError("world box '" + box.name + "': every extent must be a positive number of metres");
        WorldGeom w;
        w.geom = std::make_shared<fcl::Boxd>(box.size);
        w.geom->computeLocalAABB();
        w.rotation = box.pose.rotation;
        w.center = box.pose.translation;
        w.tf.linear() = box.pose.rotation;
        w.tf.translation() = box.pose.translation;
        w.half = 0.5 * box.size + Eigen::Vector3d::Constant(kCullSlack);
        m.world.push_back(w);
        m.names.push_back(box.name.empty() ? "world_box_" + std::to_string(m.world.size() - 1) : box.name);
    }
    m.nBodies = static_cast<int>(m.names.size());
    m.words = (m.nBodies + 63) / 64;
    m.adjacentBits.assign(static_cast<size_t>(m.nBodies * m.words), 0);
    m.enabledBits.assign(static_cast<size_t>(m.nBodies * m.words), 0);

    // Adjacency (MoveIt's setup assistant): parent-child, and every pair of links with geometry that meets
    // through links without geometry.
    auto hasGeom = [&](int l) { return m.linkGeom[static_cast<size_t>(l)].count > 0; };
    for (int l = 1; l < m.nLinks; ++l)
    {
        const int p = model.links[static_cast<size_t>(l)].parent;
        if (p >= 0)
            Impl::setBit(m.adjacentBits, m.words, l, p);
    }
    {
        std::vector<char> seen(static_cast<size_t>(m.nLinks), 0);
        for (int start = 0; start < m.nLinks; ++start)
        {
            if (hasGeom(start) || seen[static_cast<size_t>(start)])
                continue;
            // Flood the component of geometry-less links; collect the links with geometry on its border.
            std::vector<int> stack{start}, border;
            seen[static_cast<size_t>(start)] = 1;
            while (!stack.empty())
            {
                const int l = stack.back();
                stack.pop_back();
                std::vector<int> nbrs = model.links[static_cast<size_t>(l)].children;
                if (model.links[static_cast<size_t>(l)].parent >= 0)
                    nbrs.push_back(model.links[static_cast<size_t>(l)].parent);
                for (int n : nbrs)
                {
                    if (hasGeom(n))
                    {
                        if (std::find(border.begin(), border.end(), n) == border.end())
                            border.push_back(n);
                    }
                    else if (!seen[static_cast<size_t>(n)])
                    {
                        seen[static_cast<size_t>(n)] = 1;
                        stack.push_back(n);
                    }
                }
            }
            for (size_t i = 0; i < border.size(); ++i)
                for (size_t j = i + 1; j < border.size(); ++j)
                    Impl::setBit(m.adjacentBits, m.words, border[i], border[j]);
        }
    }

    // SRDF disabled pairs.
    std::vector<std::uint64_t> disabled(static_cast<size_t>(m.nBodies * m.words), 0);
    if (options.useSrdf)
    {
        for (const auto& [a, b] : model.disabledCollisions)
        {
            const int ia = model.linkIndex(a), ib = model.linkIndex(b);
            for (const auto& [name, idx] : {std::pair<std::string, int>{a, ia}, {b, ib}})
                if (idx < 0)
                    throw InputError("SRDF" + (model.srdfPath.empty() ? std::string() : " '" + model.srdfPath + "'") +
                                     ": disable_collisions names link '" + name + "', which is not in the URDF");
            if (ia != ib)
                Impl::setBit(disabled, m.words, ia, ib);
        }
    }

    // Ground-contact links.
    std::vector<char> isContact(static_cast<size_t>(m.nLinks), 0);
    robots::Data home(model);
    robots::forwardKinematics(model, home, model.homeConfiguration());
    auto shapeLowest = [&](int s) {
        const Shape& sh = m.shapes[static_cast<size_t>(s)];
        const auto& L = home.linkPose[static_cast<size_t>(sh.link)];
        const Eigen::Matrix3d R = L.rotation * sh.local.rotation;
        const Eigen::Vector3d t = L.rotation * sh.local.translation + L.translation;
        return lowestZ(sh, R, t, true);
    };
    if (!options.groundContactLinks.empty())
    {
        for (const auto& name : options.groundContactLinks)
        {
            const int l = model.linkIndex(name);
            if (l < 0)
                throw InputError("ground contact link '" + name + "' is not a link of the model");
            isContact[static_cast<size_t>(l)] = 1;
        }
    }
    else if (!m.geomLinks.empty())
    {
        std::vector<double> low(static_cast<size_t>(m.nLinks), INFINITY);
        double zmin = INFINITY;
        for (int l : m.geomLinks)
        {
            const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
            for (int s = lg.first; s < lg.first + lg.count; ++s)
                low[static_cast<size_t>(l)] = std::min(low[static_cast<size_t>(l)], shapeLowest(s));
            zmin = std::min(zmin, low[static_cast<size_t>(l)]);
        }
        // A robot standing on its base (a fixed-base arm: the root's geometry reaches within 5 cm of the lowest
        // point at home) touches the ground with the root and the links fixed to it; a legged robot with the
        // lowest links (the feet, within 1 mm) and the links fixed to them.
        const std::vector<int> rootCluster = fixedCluster(model, 0);
        double rootLow = INFINITY;
        for (int c : rootCluster)
            rootLow = std::min(rootLow, low[static_cast<size_t>(c)]);
        if (rootLow <= zmin + 0.05)
        {
            for (int c : rootCluster)
                isContact[static_cast<size_t>(c)] = 1;
        }
        else
        {
            for (int l : m.geomLinks)
                if (low[static_cast<size_t>(l)] <= zmin + 1e-3)
                    for (int c : fixedCluster(model, l))
                        isContact[static_cast<size_t>(c)] = 1;
        }
    }
    m.homeGround = INFINITY;
    for (int l = 0; l < m.nLinks; ++l)
    {
        if (!isContact[static_cast<size_t>(l)])
            continue;
        m.contactLinks.push_back(l);
        const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            m.contactShapes.push_back(s);
            m.homeGround = std::min(m.homeGround, shapeLowest(s));
        }
    }
    if (!std::isfinite(m.homeGround))
        m.homeGround = 0.0;
    if (options.ground && m.options.groundMode == GroundMode::FollowSoles && m.contactShapes.empty())
        throw InputError("the ground follows the soles, but no ground-contact link has collision geometry");
    if (m.options.groundMode == GroundMode::Fixed && std::isnan(m.options.groundHeight))
        m.options.groundHeight = m.homeGround;

    // Enabled pairs.
    for (size_t i = 0; i < m.geomLinks.size(); ++i)
        for (size_t j = i + 1; j < m.geomLinks.size(); ++j)
        {
            const int a = m.geomLinks[i], b = m.geomLinks[j];
            if (m.bit(m.adjacentBits, a, b) || m.bit(disabled, a, b))
                continue;
            m.selfPairs.push_back({a, b});
        }
    if (options.ground)
    {
        m.halfspace = std::make_shared<fcl::Halfspaced>(Eigen::Vector3d::UnitZ(), 0.0);
        for (int l : m.geomLinks)
            if (!isContact[static_cast<size_t>(l)])
                m.groundLinks.push_back(l);
    }
    for (int w = 0; w < static_cast<int>(m.world.size()); ++w)
        for (int l : m.geomLinks)
            m.worldPairs.push_back({l, m.firstWorld + w});
    std::sort(m.worldPairs.begin(), m.worldPairs.end());
    m.enabledPairs = m.selfPairs;
    for (int l : m.groundLinks)
        m.enabledPairs.push_back({l, m.groundBody});
    m.enabledPairs.insert(m.enabledPairs.end(), m.worldPairs.begin(), m.worldPairs.end());
    std::sort(m.enabledPairs.begin(), m.enabledPairs.end());
    for (const auto& p : m.enabledPairs)
        Impl::setBit(m.enabledBits, m.words, p.a, p.b);

    // Broadphase rows over the links with geometry.
    m.nGeom = static_cast<int>(m.geomLinks.size());
    m.geomWords = std::max(1, (m.nGeom + 63) / 64);
    m.geomIndex.assign(static_cast<size_t>(m.nLinks), -1);
    for (int i = 0; i < m.nGeom; ++i)
        m.geomIndex[static_cast<size_t>(m.geomLinks[static_cast<size_t>(i)])] = i;
    m.rowBits.assign(static_cast<size_t>(m.nGeom * m.geomWords), 0);
    m.geomRadius.assign(static_cast<size_t>(m.geomWords * 64), 0.0);
    for (int i = 0; i < m.nGeom; ++i)
        m.geomRadius[static_cast<size_t>(i)] = m.linkGeom[static_cast<size_t>(m.geomLinks[static_cast<size_t>(i)])].radius;
    m.groundBits.assign(static_cast<size_t>(m.geomWords), 0);
    for (int l : m.groundLinks)
    {
        const int i = m.geomIndex[static_cast<size_t>(l)];
        m.groundBits[static_cast<size_t>(i >> 6)] |= std::uint64_t(1) << (i & 63);
    }
    for (const auto& p : m.selfPairs)
    {
        const int i = m.geomIndex[static_cast<size_t>(p.a)], j = m.geomIndex[static_cast<size_t>(p.b)];
        m.rowBits[static_cast<size_t>(i * m.geomWords + (j >> 6))] |= std::uint64_t(1) << (j & 63);
        m.maxCandidates += static_cast<size_t>(m.linkGeom[static_cast<size_t>(p.a)].count) *
                           static_cast<size_t>(m.linkGeom[static_cast<size_t>(p.b)].count);
    }
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

const robots::Model& CollisionModel::model() const { return impl_->model; }
const CheckerOptions& CollisionModel::options() const { return impl_->options; }
int CollisionModel::numBodies() const { return impl_->nBodies; }
int CollisionModel::numLinks() const { return impl_->nLinks; }
const std::string& CollisionModel::bodyName(int body) const { return impl_->names.at(static_cast<size_t>(body)); }
int CollisionModel::bodyIndex(const std::string& name) const
{
    for (int i = 0; i < impl_->nBodies; ++i)
        if (impl_->names[static_cast<size_t>(i)] == name)
            return i;
    return -1;
}
int CollisionModel::groundBody() const { return impl_->groundBody; }
double CollisionModel::groundHeight() const
{
    return impl_->options.groundMode == GroundMode::Fixed ? impl_->options.groundHeight : impl_->homeGround;
}
double CollisionModel::groundHeightAt(const robots::Data& kin) const
{
    const Impl& m = *impl_;
    if (m.options.groundMode == GroundMode::Fixed)
        return m.options.groundHeight;
    double h = INFINITY;
    for (int s : m.contactShapes)
    {
        const Shape& sh = m.shapes[static_cast<size_t>(s)];
        const auto& L = kin.linkPose[static_cast<size_t>(sh.link)];
        const Eigen::Matrix3d R = L.rotation * sh.local.rotation;
        const Eigen::Vector3d t = L.rotation * sh.local.translation + L.translation;
        h = std::min(h, lowestZ(sh, R, t, true));
    }
    return h;
}
const std::vector<int>& CollisionModel::groundContactLinks() const { return impl_->contactLinks; }
bool CollisionModel::hasGeometry(int body) const
{
    if (body < 0 || body >= impl_->nBodies)
        return false;
    return body >= impl_->nLinks || impl_->linkGeom[static_cast<size_t>(body)].count > 0;
}
bool CollisionModel::isAdjacent(int a, int b) const
{
    if (a < 0 || b < 0 || a >= impl_->nBodies || b >= impl_->nBodies)
        return false;
    return impl_->bit(impl_->adjacentBits, a, b);
}
bool CollisionModel::isEnabled(int a, int b) const
{
    if (a < 0 || b < 0 || a >= impl_->nBodies || b >= impl_->nBodies || a == b)
        return false;
    return impl_->bit(impl_->enabledBits, a, b);
}
const std::vector<BodyPair>& CollisionModel::enabledPairs() const { return impl_->enabledPairs; }
int CollisionModel::numShapes() const { return static_cast<int>(impl_->shapes.size()); }

// ---------------------------------------------------------------------------------------------------------
// Per-thread data

CollisionData::CollisionData(const CollisionModel& cm) : impl_(std::make_unique<Impl>())
{
    const auto& m = cm.impl();
    Impl& d = *impl_;
    d.cm = &m;
    d.linkCenter.assign(static_cast<size_t>(m.nLinks), Eigen::Vector3d::Zero());
    // Padding entries sit far away (and their row bits are 0).
    d.cx.assign(static_cast<size_t>(m.geomWords * 64), 1e30);
    d.cy.assign(static_cast<size_t>(m.geomWords * 64), 1e30);
    d.cz.assign(static_cast<size_t>(m.geomWords * 64), 1e30);
    d.candidates.reserve(m.maxCandidates);
    d.shapeTf.assign(m.shapes.size(), fcl::Transform3d::Identity());
    d.shapeCenter.assign(m.shapes.size(), Eigen::Vector3d::Zero());
    d.shapeStamp.assign(m.shapes.size(), 0);
    d.request = fcl::CollisionRequestd(1, false);
    d.contactRequest = fcl::CollisionRequestd(64, true);
    d.distanceRequest = fcl::DistanceRequestd(true, true);
    d.order.reserve(m.selfPairs.size() + m.worldPairs.size());
    d.scratchPairs.reserve(m.enabledPairs.size());
    d.result.clear();
}
CollisionData::~CollisionData() = default;
CollisionData::CollisionData(CollisionData&&) noexcept = default;
CollisionData& CollisionData::operator=(CollisionData&&) noexcept = default;
int CollisionData::narrowPhaseCalls() const { return impl_->narrow; }

// ---------------------------------------------------------------------------------------------------------
// Queries

namespace
{

/// Start a query: new stamp (invalidates the lazily computed shape poses), link bounding spheres.
inline void beginQuery(const Impl& m, DImpl& d, const robots::Data& kin)
{
    if (++d.stamp == 0)
    {
        std::fill(d.shapeStamp.begin(), d.shapeStamp.end(), 0u);
        d.stamp = 1;
    }
    d.narrow = 0;
    for (int i = 0; i < m.nGeom; ++i)
    {
        const int l = m.geomLinks[static_cast<size_t>(i)];
        const auto& L = kin.linkPose[static_cast<size_t>(l)];
        Eigen::Vector3d& c = d.linkCenter[static_cast<size_t>(l)];
        c.noalias() = L.rotation * m.linkGeom[static_cast<size_t>(l)].center;
        c += L.translation;
        d.cx[static_cast<size_t>(i)] = c.x();
        d.cy[static_cast<size_t>(i)] = c.y();
        d.cz[static_cast<size_t>(i)] = c.z();
    }
}

/// Bits of `enabled` (one 64-bit word of broadphase row i, entries base..base+63) whose link bounding spheres
/// overlap the sphere of geometry index i. AVX-512: eight pairs per compare.
inline std::uint64_t overlapBits(const Impl& m, const DImpl& d, int i, int base, std::uint64_t enabled)
{
    const double xi = d.cx[static_cast<size_t>(i)], yi = d.cy[static_cast<size_t>(i)], zi = d.cz[static_cast<size_t>(i)];
    const double ri = m.geomRadius[static_cast<size_t>(i)];
    std::uint64_t out = 0;
#if defined(__AVX512F__)
    const __m512d X = _mm512_set1_pd(xi), Y = _mm512_set1_pd(yi), Z = _mm512_set1_pd(zi), R = _mm512_set1_pd(ri);
    for (int k = 0; k < 8; ++k)
    {
        if (((enabled >> (8 * k)) & 0xFF) == 0)
            continue;
        const size_t j = static_cast<size_t>(base + 8 * k);
        const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(&d.cx[j]), X);
        const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(&d.cy[j]), Y);
        const __m512d dz = _mm512_sub_pd(_mm512_loadu_pd(&d.cz[j]), Z);
        const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
        const __m512d rr = _mm512_add_pd(_mm512_loadu_pd(&m.geomRadius[j]), R);
        const __mmask8 hit = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(rr, rr), _CMP_LE_OQ);
        out |= static_cast<std::uint64_t>(hit) << (8 * k);
    }
    return out & enabled;
#else
    for (std::uint64_t bits = enabled; bits; bits &= bits - 1)
    {
        const int b = __builtin_ctzll(bits);
        const size_t j = static_cast<size_t>(base + b);
        const double dx = d.cx[j] - xi, dy = d.cy[j] - yi, dz = d.cz[j] - zi, rr = m.geomRadius[j] + ri;
        if (dx * dx + dy * dy + dz * dz <= rr * rr)
            out |= std::uint64_t(1) << b;
    }
    return out;
#endif
}

/// Bits of `enabled` (ground-checked links base..base+63) whose link bounding spheres reach below height h.
inline std::uint64_t belowBits(const Impl& m, const DImpl& d, int base, std::uint64_t enabled, double h)
{
    std::uint64_t out = 0;
#if defined(__AVX512F__)
    const __m512d H = _mm512_set1_pd(h);
    for (int k = 0; k < 8; ++k)
    {
        if (((enabled >> (8 * k)) & 0xFF) == 0)
            continue;
        const size_t j = static_cast<size_t>(base + 8 * k);
        const __m512d low = _mm512_sub_pd(_mm512_loadu_pd(&d.cz[j]), _mm512_loadu_pd(&m.geomRadius[j]));
        out |= static_cast<std::uint64_t>(_mm512_cmp_pd_mask(low, H, _CMP_LE_OQ)) << (8 * k);
    }
    return out & enabled;
#else
    for (std::uint64_t bits = enabled; bits; bits &= bits - 1)
    {
        const int b = __builtin_ctzll(bits);
        const size_t j = static_cast<size_t>(base + b);
        if (d.cz[j] - m.geomRadius[j] <= h)
            out |= std::uint64_t(1) << b;
    }
    return out;
#endif
}

/// Visit the ground-checked links whose bounding sphere reaches below h, in link order; stop when f is true.
template <class F>
inline bool forEachGroundCandidate(const Impl& m, const DImpl& d, double h, F&& f)
{
    for (int w = 0; w < m.geomWords; ++w)
        for (std::uint64_t bits = belowBits(m, d, 64 * w, m.groundBits[static_cast<size_t>(w)], h); bits;
             bits &= bits - 1)
            if (f(m.geomLinks[static_cast<size_t>(64 * w + __builtin_ctzll(bits))]))
                return true;
    return false;
}

/// Visit the enabled self pairs whose link spheres overlap, in sorted (a, b) order; stop when f returns true.
template <class F>
inline bool forEachSelfCandidate(const Impl& m, const DImpl& d, F&& f)
{
    for (int i = 0; i < m.nGeom; ++i)
        for (int w = (i + 1) >> 6; w < m.geomWords; ++w)
        {
            const std::uint64_t enabled = m.rowBits[static_cast<size_t>(i * m.geomWords + w)];
            if (!enabled)
                continue;
            for (std::uint64_t bits = overlapBits(m, d, i, 64 * w, enabled); bits; bits &= bits - 1)
            {
                const int j = 64 * w + __builtin_ctzll(bits);
                if (f(m.geomLinks[static_cast<size_t>(i)], m.geomLinks[static_cast<size_t>(j)]))
                    return true;
            }
        }
    return false;
}

/// World pose of shape s (the same arithmetic for the fast and the plain path, so FCL sees identical input).
inline void ensureShape(const Impl& m, DImpl& d, const robots::Data& kin, int s)
{
    if (d.shapeStamp[static_cast<size_t>(s)] == d.stamp)
        return;
    const Shape& sh = m.shapes[static_cast<size_t>(s)];
    const auto& L = kin.linkPose[static_cast<size_t>(sh.link)];
    fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(s)];
    if (sh.permuted)
        for (int j = 0; j < 3; ++j)
            tf.linear().col(j) = sh.sign[j] * L.rotation.col(sh.perm[j]);
    else
        tf.linear().noalias() = L.rotation * sh.local.rotation;
    tf.translation().noalias() = L.rotation * sh.local.translation;
    tf.translation() += L.translation;
    d.shapeCenter[static_cast<size_t>(s)].noalias() = L.rotation * sh.sphereCenter;
    d.shapeCenter[static_cast<size_t>(s)] += L.translation;
    d.shapeStamp[static_cast<size_t>(s)] = d.stamp;
}

inline void ensureLinkShapes(const Impl& m, DImpl& d, const robots::Data& kin, int l)
{
    const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
    for (int s = lg.first; s < lg.first + lg.count; ++s)
        ensureShape(m, d, kin, s);
}

/// Separating-axis test of two oriented boxes (Gottschalk 1996; Ericson, Real-Time Collision Detection 4.4.1).
/// Returns false only when a separating axis exists. The epsilon on |R| keeps it conservative for parallel edges.
inline bool obbOverlap(const Eigen::Matrix3d& Ra, const Eigen::Vector3d& ca, const Eigen::Vector3d& ea,
                       const Eigen::Matrix3d& Rb, const Eigen::Vector3d& cb, const Eigen::Vector3d& eb)
{
    const Eigen::Matrix3d R = Ra.transpose() * Rb;
    const Eigen::Vector3d t = Ra.transpose() * (cb - ca);
    const Eigen::Matrix3d A = R.cwiseAbs().array() + 1e-9;
    for (int i = 0; i < 3; ++i)
        if (std::fabs(t[i]) > ea[i] + eb.dot(A.row(i)))
            return false;
    for (int j = 0; j < 3; ++j)
        if (std::fabs(t.dot(R.col(j))) > ea.dot(A.col(j)) + eb[j])
            return false;
    // a_i x b_j
    if (std::fabs(t[2] * R(1, 0) - t[1] * R(2, 0)) > ea[1] * A(2, 0) + ea[2] * A(1, 0) + eb[1] * A(0, 2) + eb[2] * A(0, 1))
        return false;
    if (std::fabs(t[2] * R(1, 1) - t[1] * R(2, 1)) > ea[1] * A(2, 1) + ea[2] * A(1, 1) + eb[0] * A(0, 2) + eb[2] * A(0, 0))
        return false;
    if (std::fabs(t[2] * R(1, 2) - t[1] * R(2, 2)) > ea[1] * A(2, 2) + ea[2] * A(1, 2) + eb[0] * A(0, 1) + eb[1] * A(0, 0))
        return false;
    if (std::fabs(t[0] * R(2, 0) - t[2] * R(0, 0)) > ea[0] * A(2, 0) + ea[2] * A(0, 0) + eb[1] * A(1, 2) + eb[2] * A(1, 1))
        return false;
    if (std::fabs(t[0] * R(2, 1) - t[2] * R(0, 1)) > ea[0] * A(2, 1) + ea[2] * A(0, 1) + eb[0] * A(1, 2) + eb[2] * A(1, 0))
        return false;
    if (std::fabs(t[0] * R(2, 2) - t[2] * R(0, 2)) > ea[0] * A(2, 2) + ea[2] * A(0, 2) + eb[0] * A(1, 1) + eb[1] * A(1, 0))
        return false;
    if (std::fabs(t[1] * R(0, 0) - t[0] * R(1, 0)) > ea[0] * A(1, 0) + ea[1] * A(0, 0) + eb[1] * A(2, 2) + eb[2] * A(2, 1))
        return false;
    if (std::fabs(t[1] * R(0, 1) - t[0] * R(1, 1)) > ea[0] * A(1, 1) + ea[1] * A(0, 1) + eb[0] * A(2, 2) + eb[2] * A(2, 0))
        return false;
    if (std::fabs(t[1] * R(0, 2) - t[0] * R(1, 2)) > ea[0] * A(1, 2) + ea[1] * A(0, 2) + eb[0] * A(2, 1) + eb[1] * A(2, 0))
        return false;
    return true;
}

/// Second broadphase stage: the link-frame boxes of two links (poses from FK only).
inline bool linkBoxesOverlap(const Impl& m, const robots::Data& kin, int a, int b)
{
    const LinkGeom& ga = m.linkGeom[static_cast<size_t>(a)];
    const LinkGeom& gb = m.linkGeom[static_cast<size_t>(b)];
    const auto& La = kin.linkPose[static_cast<size_t>(a)];
    const auto& Lb = kin.linkPose[static_cast<size_t>(b)];
    return obbOverlap(La.rotation, La.act(ga.boxCenter), ga.boxHalf, Lb.rotation, Lb.act(gb.boxCenter), gb.boxHalf);
}

/// Squared distance between segments p1-q1 and p2-q2 (Ericson 5.1.9).
inline double segmentDistance2(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& q2)
{
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    constexpr double eps = 1e-18;
    if (a <= eps && e <= eps)
        return r.squaredNorm();
    if (a <= eps)
        t = std::clamp(f / e, 0.0, 1.0);
    else
    {
        const double c = d1.dot(r);
        if (e <= eps)
            s = std::clamp(-c / a, 0.0, 1.0);
        else
        {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0)
            {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            }
            else if (t > 1)
            {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

/// Conservative pre-test of two shapes (poses ensured): false only when they certainly do not touch.
inline bool shapesMayTouch(const Impl& m, const DImpl& d, int sa, int sb)
{
    const Shape& A = m.shapes[static_cast<size_t>(sa)];
    const Shape& B = m.shapes[static_cast<size_t>(sb)];
    const double rr = A.sphereRadius + B.sphereRadius;
    if ((d.shapeCenter[static_cast<size_t>(sa)] - d.shapeCenter[static_cast<size_t>(sb)]).squaredNorm() > rr * rr)
        return false;
    const fcl::Transform3d& ta = d.shapeTf[static_cast<size_t>(sa)];
    const fcl::Transform3d& tb = d.shapeTf[static_cast<size_t>(sb)];
    if (A.capsule && B.capsule)
    {
        const Eigen::Vector3d ha = A.capsuleHalf * ta.linear().col(2), hb = B.capsuleHalf * tb.linear().col(2);
        const double rc = A.capsuleRadius + B.capsuleRadius;
        if (segmentDistance2(ta.translation() - ha, ta.translation() + ha, tb.translation() - hb,
                             tb.translation() + hb) > rc * rc)
            return false;
        if (A.kind == Shape::Kind::Sphere || B.kind == Shape::Kind::Sphere)
            return true;  // the capsule is tight around a sphere; the boxes below would not cull more
    }
    const Eigen::Vector3d ca = ta.linear() * A.obbCenter + ta.translation();
    const Eigen::Vector3d cb = tb.linear() * B.obbCenter + tb.translation();
    return obbOverlap(ta.linear(), ca, A.obbHalf, tb.linear(), cb, B.obbHalf);
}

/// Certain contact (poses ensured): the inner capsules overlap by more than kCertainMargin.
inline bool certainTouch(const Impl& m, const DImpl& d, int sa, int sb)
{
    const Shape& A = m.shapes[static_cast<size_t>(sa)];
    const Shape& B = m.shapes[static_cast<size_t>(sb)];
    if (!A.hasInner || !B.hasInner)
        return false;
    const double rc = A.innerRadius + B.innerRadius - kCertainMargin;
    if (rc <= 0)
        return false;
    const fcl::Transform3d& ta = d.shapeTf[static_cast<size_t>(sa)];
    const fcl::Transform3d& tb = d.shapeTf[static_cast<size_t>(sb)];
    const Eigen::Vector3d ha = A.innerHalf * ta.linear().col(A.innerAxis), hb = B.innerHalf * tb.linear().col(B.innerAxis);
    return segmentDistance2(ta.translation() - ha, ta.translation() + ha, tb.translation() - hb,
                            tb.translation() + hb) < rc * rc;
}

inline bool fclCollide(DImpl& d, const fcl::CollisionGeometryd* a, const fcl::Transform3d& ta,
                       const fcl::CollisionGeometryd* b, const fcl::Transform3d& tb)
{
    ++d.narrow;
    d.result.clear();
    return fcl::collide(a, ta, b, tb, d.request, d.result) > 0;
}

/// A box or cylinder as libccd's object, on the caller's stack (FCL's own conversion and support functions).
struct CcdShape
{
    fcl::detail::ccd_box_t box;
    fcl::detail::ccd_cyl_t cyl;
    void* object = nullptr;
    ccd_support_fn support = nullptr;
    CcdShape(const Shape& s, const fcl::Transform3d& tf)
    {
        if (s.kind == Shape::Kind::Box)
        {
            fcl::detail::boxToGJK(static_cast<const fcl::Boxd&>(*s.geom), tf, &box);
            object = &box;
            support = &fcl::detail::supportBox;
        }
        else
        {
            fcl::detail::cylToGJK(static_cast<const fcl::Cylinderd&>(*s.geom), tf, &cyl);
            object = &cyl;
            support = &fcl::detail::supportCyl;
        }
    }
};

/// Exact narrow phase of two shapes (poses ensured), deciding what fcl::collide() decides without its heap use:
/// - box-box: the separating-axis test over the 15 axes (Gottschalk, Lin and Manocha, SIGGRAPH 1996), which
///   decides what FCL's boxBox2 (after ODE's dBoxBox) decides; boxBox2 fills a contact list on the heap even when
///   no contact is requested;
/// - cylinder-cylinder and box-cylinder: the libccd MPR test FCL's GJKSolver_libccd runs for them
///   (ShapeIntersectLibccdImpl, FCL 0.7), with the same support functions, iteration cap (500) and tolerance
///   (the request's gjk_tolerance), on stack objects instead of the two FCL allocates per call;
/// - every other pair (spheres, meshes): fcl::collide().
/// The agreement tests hold this path equal to plain FCL on random poses.
inline bool shapesCollide(const Impl& m, DImpl& d, int sa, int sb)
{
    const Shape& A = m.shapes[static_cast<size_t>(sa)];
    const Shape& B = m.shapes[static_cast<size_t>(sb)];
    const fcl::Transform3d& ta = d.shapeTf[static_cast<size_t>(sa)];
    const fcl::Transform3d& tb = d.shapeTf[static_cast<size_t>(sb)];
    using Kind = Shape::Kind;
    if (A.kind == Kind::Box && B.kind == Kind::Box)
    {
        ++d.narrow;
        return obbOverlap(ta.linear(), ta.translation(), A.half, tb.linear(), tb.translation(), B.half);
    }
    const bool convexA = A.kind == Kind::Box || A.kind == Kind::Cylinder;
    const bool convexB = B.kind == Kind::Box || B.kind == Kind::Cylinder;
    if (convexA && convexB)
    {
        ++d.narrow;
        const CcdShape ca(A, ta), cb(B, tb);
        return fcl::detail::GJKCollide<double>(ca.object, ca.support, &fcl::detail::centerShape, cb.object,
                                               cb.support, &fcl::detail::centerShape, 500, d.request.gjk_tolerance,
                                               nullptr, nullptr, nullptr);
    }
    return fclCollide(d, A.geom.get(), ta, B.geom.get(), tb);
}

/// Ground height for this pose (FollowSoles: lowest raw point of the contact links).
inline double groundAt(const Impl& m, DImpl& d, const robots::Data& kin)
{
    if (m.options.groundMode == GroundMode::Fixed)
        return m.options.groundHeight;
    double h = INFINITY;
    for (int s : m.contactShapes)
    {
        ensureShape(m, d, kin, s);
        const fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(s)];
        h = std::min(h, lowestZ(m.shapes[static_cast<size_t>(s)], tf.linear(), tf.translation(), true));
    }
    return h;
}

inline fcl::Transform3d groundTf(double h)
{
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = Eigen::Vector3d(0, 0, h);
    return tf;
}

// --- fast path pieces -------------------------------------------------------------------------------------

/// Shape pairs of one link pair whose spheres overlapped: true on a contact (certain or FCL's).
inline bool linkPairCollides(const Impl& m, DImpl& d, const robots::Data& kin, int a, int b)
{
    if (!linkBoxesOverlap(m, kin, a, b))
        return false;
    const LinkGeom& ga = m.linkGeom[static_cast<size_t>(a)];
    const LinkGeom& gb = m.linkGeom[static_cast<size_t>(b)];
    ensureLinkShapes(m, d, kin, a);
    ensureLinkShapes(m, d, kin, b);
    for (int sa = ga.first; sa < ga.first + ga.count; ++sa)
        for (int sb = gb.first; sb < gb.first + gb.count; ++sb)
            if (shapesMayTouch(m, d, sa, sb) && (certainTouch(m, d, sa, sb) || shapesCollide(m, d, sa, sb)))
                return true;
    return false;
}

/// Boolean self check: cheap tests over every candidate first (a certain contact exits at once), FCL last.
bool selfCollisionFast(const Impl& m, DImpl& d, const robots::Data& kin)
{
    d.candidates.clear();
    const bool certain = forEachSelfCandidate(m, d, [&](int a, int b) {
        if (!linkBoxesOverlap(m, kin, a, b))
            return false;
        const LinkGeom& ga = m.linkGeom[static_cast<size_t>(a)];
        const LinkGeom& gb = m.linkGeom[static_cast<size_t>(b)];
        ensureLinkShapes(m, d, kin, a);
        ensureLinkShapes(m, d, kin, b);
        for (int sa = ga.first; sa < ga.first + ga.count; ++sa)
            for (int sb = gb.first; sb < gb.first + gb.count; ++sb)
                if (shapesMayTouch(m, d, sa, sb))
                {
                    if (certainTouch(m, d, sa, sb))
                        return true;
                    d.candidates.push_back({sa, sb, a, b});
                }
        return false;
    });
    if (certain)
        return true;
    for (const auto& c : d.candidates)
        if (shapesCollide(m, d, c.sa, c.sb))
            return true;
    return false;
}

bool groundLinkFast(const Impl& m, DImpl& d, const robots::Data& kin, int l, double h, const fcl::Transform3d& gtf)
{
    if (d.linkCenter[static_cast<size_t>(l)].z() - m.linkGeom[static_cast<size_t>(l)].radius > h)
        return false;
    const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
    for (int s = lg.first; s < lg.first + lg.count; ++s)
    {
        ensureShape(m, d, kin, s);
        const Shape& sh = m.shapes[static_cast<size_t>(s)];
        const fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(s)];
        if (d.shapeCenter[static_cast<size_t>(s)].z() - sh.sphereRadius > h)
            continue;
        const double low = lowestZ(sh, tf.linear(), tf.translation(), false);
        if (low > h + kCullSlack)
            continue;
        if (low < h - kCertainMargin || fclCollide(d, sh.geom.get(), tf, m.halfspace.get(), gtf))
            return true;
    }
    return false;
}

/// Distance from point p to a world box, minus nothing (0 inside).
inline double pointBoxDistance(const WorldGeom& w, const Eigen::Vector3d& p)
{
    const Eigen::Vector3d q = w.rotation.transpose() * (p - w.center);
    return (q.cwiseAbs() - w.half).cwiseMax(0.0).norm();
}

bool worldPairFast(const Impl& m, DImpl& d, const robots::Data& kin, const BodyPair& p)
{
    const WorldGeom& w = m.world[static_cast<size_t>(p.b - m.firstWorld)];
    if (pointBoxDistance(w, d.linkCenter[static_cast<size_t>(p.a)]) > m.linkGeom[static_cast<size_t>(p.a)].radius)
        return false;
    const LinkGeom& lg = m.linkGeom[static_cast<size_t>(p.a)];
    for (int s = lg.first; s < lg.first + lg.count; ++s)
    {
        ensureShape(m, d, kin, s);
        const Shape& sh = m.shapes[static_cast<size_t>(s)];
        if (pointBoxDistance(w, d.shapeCenter[static_cast<size_t>(s)]) > sh.sphereRadius)
            continue;
        const fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(s)];
        if (!obbOverlap(tf.linear(), tf.linear() * sh.obbCenter + tf.translation(), sh.obbHalf, w.rotation, w.center,
                        w.half))
            continue;
        if (fclCollide(d, sh.geom.get(), tf, w.geom.get(), w.tf))
            return true;
    }
    return false;
}

// --- plain pieces ------------------------------------------------------------------------------------------

void ensureAllShapes(const Impl& m, DImpl& d, const robots::Data& kin)
{
    for (int s = 0; s < static_cast<int>(m.shapes.size()); ++s)
        ensureShape(m, d, kin, s);
}

bool selfPairPlain(const Impl& m, DImpl& d, const BodyPair& p)
{
    const LinkGeom& ga = m.linkGeom[static_cast<size_t>(p.a)];
    const LinkGeom& gb = m.linkGeom[static_cast<size_t>(p.b)];
    bool hit = false;
    for (int sa = ga.first; sa < ga.first + ga.count && !hit; ++sa)
        for (int sb = gb.first; sb < gb.first + gb.count && !hit; ++sb)
            hit = fclCollide(d, m.shapes[static_cast<size_t>(sa)].geom.get(), d.shapeTf[static_cast<size_t>(sa)],
                             m.shapes[static_cast<size_t>(sb)].geom.get(), d.shapeTf[static_cast<size_t>(sb)]);
    return hit;
}

bool groundLinkPlain(const Impl& m, DImpl& d, int l, const fcl::Transform3d& gtf)
{
    const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
    for (int s = lg.first; s < lg.first + lg.count; ++s)
        if (fclCollide(d, m.shapes[static_cast<size_t>(s)].geom.get(), d.shapeTf[static_cast<size_t>(s)],
                       m.halfspace.get(), gtf))
            return true;
    return false;
}

bool worldPairPlain(const Impl& m, DImpl& d, const BodyPair& p)
{
    const WorldGeom& w = m.world[static_cast<size_t>(p.b - m.firstWorld)];
    const LinkGeom& lg = m.linkGeom[static_cast<size_t>(p.a)];
    for (int s = lg.first; s < lg.first + lg.count; ++s)
        if (fclCollide(d, m.shapes[static_cast<size_t>(s)].geom.get(), d.shapeTf[static_cast<size_t>(s)],
                       w.geom.get(), w.tf))
            return true;
    return false;
}

// --- distances ---------------------------------------------------------------------------------------------

/// FCL signed distance between two shapes (world witness points).
double fclDistance(DImpl& d, const fcl::CollisionGeometryd* a, const fcl::Transform3d& ta,
                   const fcl::CollisionGeometryd* b, const fcl::Transform3d& tb, Eigen::Vector3d& pa,
                   Eigen::Vector3d& pb)
{
    ++d.narrow;
    d.distanceResult.clear();
    try
    {
        fcl::distance(a, ta, b, tb, d.distanceRequest, d.distanceResult);
    }
    catch (const std::exception&)
    {
        // libccd gave up on this configuration; FCL's own GJK/EPA answers instead.
        fcl::DistanceRequestd req = d.distanceRequest;
        req.gjk_solver_type = fcl::GST_INDEP;
        d.distanceResult.clear();
        fcl::distance(a, ta, b, tb, req, d.distanceResult);
    }
    pa = d.distanceResult.nearest_points[0];
    pb = d.distanceResult.nearest_points[1];
    return d.distanceResult.min_distance;
}

struct Best
{
    DistanceResult r;
    int shape = -1;  ///< ground: the shape reaching lowest (points computed at the end)
    void offer(double dist, const BodyPair& p, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb)
    {
        if (dist < r.distance || (dist == r.distance && p < r.pair))
        {
            r.distance = dist;
            r.pair = p;
            r.pointA = pa;
            r.pointB = pb;
            shape = -1;
        }
    }
};

/// Exact ground distances of every ground link (shape poses ensured inside).
void groundDistances(const Impl& m, DImpl& d, const robots::Data& kin, double h, Best& best)
{
    for (int l : m.groundLinks)
    {
        const LinkGeom& lg = m.linkGeom[static_cast<size_t>(l)];
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            ensureShape(m, d, kin, s);
            const fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(s)];
            const double dz = lowestZ(m.shapes[static_cast<size_t>(s)], tf.linear(), tf.translation(), false) - h;
            const BodyPair p{l, m.groundBody};
            if (dz < best.r.distance || (dz == best.r.distance && p < best.r.pair))
            {
                best.r.distance = dz;
                best.r.pair = p;
                best.shape = s;
            }
        }
    }
}

void finishGround(const Impl& m, const DImpl& d, double h, Best& best)
{
    if (best.shape < 0)
        return;
    const fcl::Transform3d& tf = d.shapeTf[static_cast<size_t>(best.shape)];
    best.r.pointA = lowestPoint(m.shapes[static_cast<size_t>(best.shape)], tf.linear(), tf.translation(), false);
    best.r.pointB = Eigen::Vector3d(best.r.pointA.x(), best.r.pointA.y(), h);
}

}  // namespace

Verdict check(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    beginQuery(m, d, kin);
    if (selfCollisionFast(m, d, kin))
        return Verdict::SelfCollision;
    if (m.groundBody >= 0)
    {
        const double h = groundAt(m, d, kin);
        const fcl::Transform3d gtf = groundTf(h);
        if (forEachGroundCandidate(m, d, h, [&](int l) { return groundLinkFast(m, d, kin, l, h, gtf); }))
            return Verdict::GroundCollision;
    }
    for (const BodyPair& p : m.worldPairs)
        if (worldPairFast(m, d, kin, p))
            return Verdict::WorldCollision;
    return Verdict::Free;
}

int collidingPairs(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin, std::vector<BodyPair>& out)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    out.clear();
    beginQuery(m, d, kin);
    forEachSelfCandidate(m, d, [&](int a, int b) {
        if (linkPairCollides(m, d, kin, a, b))
            out.push_back({a, b});
        return false;
    });
    if (m.groundBody >= 0)
    {
        const double h = groundAt(m, d, kin);
        const fcl::Transform3d gtf = groundTf(h);
        forEachGroundCandidate(m, d, h, [&](int l) {
            if (groundLinkFast(m, d, kin, l, h, gtf))
                out.push_back({l, m.groundBody});
            return false;
        });
    }
    for (const BodyPair& p : m.worldPairs)
        if (worldPairFast(m, d, kin, p))
            out.push_back(p);
    std::sort(out.begin(), out.end());
    return static_cast<int>(out.size());
}

int collidingPairsPlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin,
                        std::vector<BodyPair>& out)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    out.clear();
    beginQuery(m, d, kin);
    ensureAllShapes(m, d, kin);
    for (const BodyPair& p : m.selfPairs)
        if (selfPairPlain(m, d, p))
            out.push_back(p);
    if (m.groundBody >= 0)
    {
        const fcl::Transform3d gtf = groundTf(groundAt(m, d, kin));
        for (int l : m.groundLinks)
            if (groundLinkPlain(m, d, l, gtf))
                out.push_back({l, m.groundBody});
    }
    for (const BodyPair& p : m.worldPairs)
        if (worldPairPlain(m, d, p))
            out.push_back(p);
    std::sort(out.begin(), out.end());
    return static_cast<int>(out.size());
}

Verdict checkPlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    beginQuery(m, d, kin);
    ensureAllShapes(m, d, kin);
    for (const BodyPair& p : m.selfPairs)
        if (selfPairPlain(m, d, p))
            return Verdict::SelfCollision;
    if (m.groundBody >= 0)
    {
        const fcl::Transform3d gtf = groundTf(groundAt(m, d, kin));
        for (int l : m.groundLinks)
            if (groundLinkPlain(m, d, l, gtf))
                return Verdict::GroundCollision;
    }
    for (const BodyPair& p : m.worldPairs)
        if (worldPairPlain(m, d, p))
            return Verdict::WorldCollision;
    return Verdict::Free;
}

DistanceResult minimumDistance(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    beginQuery(m, d, kin);
    Best best;
    double h = 0.0;
    if (m.groundBody >= 0)
    {
        h = groundAt(m, d, kin);
        groundDistances(m, d, kin, h, best);
    }
    // Candidates in order of a lower bound on their distance (link spheres).
    const int nSelf = static_cast<int>(m.selfPairs.size());
    d.order.clear();
    for (int i = 0; i < nSelf; ++i)
    {
        const BodyPair& p = m.selfPairs[static_cast<size_t>(i)];
        const double lb = (d.linkCenter[static_cast<size_t>(p.a)] - d.linkCenter[static_cast<size_t>(p.b)]).norm() -
                          m.linkGeom[static_cast<size_t>(p.a)].radius - m.linkGeom[static_cast<size_t>(p.b)].radius;
        d.order.emplace_back(lb, i);
    }
    for (int i = 0; i < static_cast<int>(m.worldPairs.size()); ++i)
    {
        const BodyPair& p = m.worldPairs[static_cast<size_t>(i)];
        const double lb = pointBoxDistance(m.world[static_cast<size_t>(p.b - m.firstWorld)],
                                           d.linkCenter[static_cast<size_t>(p.a)]) -
                          m.linkGeom[static_cast<size_t>(p.a)].radius;
        d.order.emplace_back(lb, nSelf + i);
    }
    std::sort(d.order.begin(), d.order.end());
    Eigen::Vector3d pa, pb;
    for (const auto& [lb, k] : d.order)
    {
        // A pair whose bound exceeds the best (or 0, when the best is a penetration) cannot win.
        if (lb > std::max(best.r.distance, 0.0) + kCullSlack)
            break;
        if (k < nSelf)
        {
            const BodyPair& p = m.selfPairs[static_cast<size_t>(k)];
            ensureLinkShapes(m, d, kin, p.a);
            ensureLinkShapes(m, d, kin, p.b);
            const LinkGeom& ga = m.linkGeom[static_cast<size_t>(p.a)];
            const LinkGeom& gb = m.linkGeom[static_cast<size_t>(p.b)];
            for (int sa = ga.first; sa < ga.first + ga.count; ++sa)
                for (int sb = gb.first; sb < gb.first + gb.count; ++sb)
                {
                    const Shape& A = m.shapes[static_cast<size_t>(sa)];
                    const Shape& B = m.shapes[static_cast<size_t>(sb)];
                    const double slb =
                        (d.shapeCenter[static_cast<size_t>(sa)] - d.shapeCenter[static_cast<size_t>(sb)]).norm() -
                        A.sphereRadius - B.sphereRadius;
                    if (slb > std::max(best.r.distance, 0.0) + kCullSlack)
                        continue;
                    const double dist = fclDistance(d, A.geom.get(), d.shapeTf[static_cast<size_t>(sa)], B.geom.get(),
                                                    d.shapeTf[static_cast<size_t>(sb)], pa, pb);
                    best.offer(dist, p, pa, pb);
                }
        }
        else
        {
            const BodyPair& p = m.worldPairs[static_cast<size_t>(k - nSelf)];
            const WorldGeom& w = m.world[static_cast<size_t>(p.b - m.firstWorld)];
            ensureLinkShapes(m, d, kin, p.a);
            const LinkGeom& lg = m.linkGeom[static_cast<size_t>(p.a)];
            for (int s = lg.first; s < lg.first + lg.count; ++s)
            {
                const Shape& A = m.shapes[static_cast<size_t>(s)];
                const double slb = pointBoxDistance(w, d.shapeCenter[static_cast<size_t>(s)]) - A.sphereRadius;
                if (slb > std::max(best.r.distance, 0.0) + kCullSlack)
                    continue;
                const double dist = fclDistance(d, A.geom.get(), d.shapeTf[static_cast<size_t>(s)], w.geom.get(), w.tf, pa, pb);
                best.offer(dist, p, pa, pb);
            }
        }
    }
    finishGround(m, d, h, best);
    return best.r;
}

DistanceResult minimumDistancePlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin)
{
    const Impl& m = cm.impl();
    DImpl& d = cd.impl();
    beginQuery(m, d, kin);
    ensureAllShapes(m, d, kin);
    Best best;
    double h = 0.0;
    if (m.groundBody >= 0)
    {
        h = groundAt(m, d, kin);
        groundDistances(m, d, kin, h, best);
    }
    Eigen::Vector3d pa, pb;
    for (const BodyPair& p : m.selfPairs)
    {
        const LinkGeom& ga = m.linkGeom[static_cast<size_t>(p.a)];
        const LinkGeom& gb = m.linkGeom[static_cast<size_t>(p.b)];
        for (int sa = ga.first; sa < ga.first + ga.count; ++sa)
            for (int sb = gb.first; sb < gb.first + gb.count; ++sb)
            {
                const double dist =
                    fclDistance(d, m.shapes[static_cast<size_t>(sa)].geom.get(), d.shapeTf[static_cast<size_t>(sa)],
                                m.shapes[static_cast<size_t>(sb)].geom.get(), d.shapeTf[static_cast<size_t>(sb)], pa, pb);
                best.offer(dist, p, pa, pb);
            }
    }
    for (const BodyPair& p : m.worldPairs)
    {
        const WorldGeom& w = m.world[static_cast<size_t>(p.b - m.firstWorld)];
        const LinkGeom& lg = m.linkGeom[static_cast<size_t>(p.a)];
        for (int s = lg.first; s < lg.first + lg.count; ++s)
        {
            const double dist = fclDistance(d, m.shapes[static_cast<size_t>(s)].geom.get(),
                                            d.shapeTf[static_cast<size_t>(s)], w.geom.get(), w.tf, pa, pb);
            best.offer(dist, p, pa, pb);
        }
    }
    finishGround(m, d, h, best);
    return best.r;
}

}  // namespace throwkit::collision
