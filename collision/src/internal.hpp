// throwkit::collision -- internal layout of CollisionModel / CollisionData (not installed).
#pragma once

#include <throwkit/collision/checker.hpp>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/StdVector>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace throwkit::collision
{

/// Overlap of two inner capsules [m] beyond which a contact is certain (far above FCL's 1e-6 tolerances).
constexpr double kCertainMargin = 1e-4;

/// One collision element of a link, ready for FCL and for the pre-tests.
struct Shape
{
    enum class Kind : std::uint8_t
    {
        Box,
        Cylinder,
        Sphere,
        Mesh,
    };
    Kind kind = Kind::Box;
    int link = -1;
    int element = 0;                                   ///< index in links[link].collisions
    robots::Transform local;                           ///< shape frame in the link frame
    /// local.rotation as a signed permutation (URDF origins are mostly axis-aligned): column j of the world
    /// rotation is sign[j] * column perm[j] of the link's rotation, no matrix product needed.
    bool permuted = false;
    std::int8_t perm[3] = {0, 1, 2};
    double sign[3] = {1, 1, 1};
    std::shared_ptr<fcl::CollisionGeometryd> geom;     ///< the checked (padded, scaled) shape
    // Pre-test volumes of the checked shape (all grown by kCullSlack):
    Eigen::Vector3d obbCenter = Eigen::Vector3d::Zero();  ///< oriented box centre in the shape frame
    Eigen::Vector3d obbHalf = Eigen::Vector3d::Zero();    ///< oriented box half extents
    Eigen::Vector3d sphereCenter = Eigen::Vector3d::Zero();  ///< bounding sphere centre in the LINK frame
    double sphereRadius = 0.0;
    bool capsule = false;        ///< cylinder or sphere: contained in the capsule below
    double capsuleHalf = 0.0;    ///< half length of the capsule segment along the shape z axis
    double capsuleRadius = 0.0;
    /// A capsule inside the checked shape (segment along local axis innerAxis, half length innerHalf, radius
    /// innerRadius): when two of them overlap by more than kCertainMargin the shapes certainly collide and FCL
    /// need not be asked. Meshes have none.
    bool hasInner = false;
    int innerAxis = 2;
    double innerHalf = 0.0, innerRadius = 0.0;
    // Exact geometry for the lowest point (ground): the checked shape and the raw (unpadded) one.
    Eigen::Vector3d half = Eigen::Vector3d::Zero(), rawHalf = Eigen::Vector3d::Zero();  ///< box half extents
    double radius = 0.0, rawRadius = 0.0;          ///< cylinder / sphere
    double halfLength = 0.0, rawHalfLength = 0.0;  ///< cylinder
    std::vector<Eigen::Vector3d> vertices, rawVertices;  ///< mesh vertices in the shape frame
};

/// The shapes of one link and the sphere that bounds them all (link frame).
struct LinkGeom
{
    int first = 0, count = 0;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;  ///< grown by kCullSlack
    /// Box aligned with the link frame around all the link's shapes (their oriented boxes), grown by kCullSlack:
    /// a second broadphase stage that needs only the link pose (no per-shape transforms).
    Eigen::Vector3d boxCenter = Eigen::Vector3d::Zero(), boxHalf = Eigen::Vector3d::Zero();
};

/// A world box ready for the pre-tests.
struct WorldGeom
{
    std::shared_ptr<fcl::Boxd> geom;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< grown by kCullSlack
    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

struct CollisionModel::Impl
{
    robots::Model model;
    CheckerOptions options;
    int nLinks = 0, nBodies = 0, groundBody = -1, firstWorld = 0;
    std::vector<std::string> names;
    std::vector<Shape> shapes;       ///< grouped by link, links in index order
    std::vector<LinkGeom> linkGeom;  ///< per link
    std::vector<int> geomLinks;      ///< links with geometry
    std::vector<int> geomIndex;      ///< per link: index in geomLinks, or -1
    int nGeom = 0, geomWords = 0;    ///< links with geometry; 64-bit words per row of rowBits
    /// Broadphase rows: bit j of row i (j > i, geometry indices) = the self pair (geomLinks[i], geomLinks[j]) is
    /// enabled. Rows are padded to geomWords * 64 entries.
    std::vector<std::uint64_t> rowBits;
    std::vector<double> geomRadius;  ///< link bounding sphere radius per geometry index, padded (0)
    size_t maxCandidates = 0;        ///< shape pairs of all enabled self pairs
    std::vector<std::uint64_t> groundBits;  ///< per geometry index: checked against the ground
    int words = 0;                   ///< 64-bit words per bitset row
    std::vector<std::uint64_t> adjacentBits, enabledBits;  ///< nBodies x words
    std::vector<BodyPair> enabledPairs;  ///< sorted, every kind
    std::vector<BodyPair> selfPairs;     ///< link-link, sorted
    std::vector<int> groundLinks;        ///< links checked against the ground
    std::vector<BodyPair> worldPairs;    ///< (link, world body), sorted
    std::vector<int> contactLinks;       ///< ground-contact links
    std::vector<int> contactShapes;      ///< their shapes (define the FollowSoles ground)
    double homeGround = 0.0;             ///< lowest raw point of the contact links at home, root at the origin
    std::shared_ptr<fcl::Halfspaced> halfspace;  ///< z <= 0, moved to the ground height per query
    std::vector<WorldGeom, Eigen::aligned_allocator<WorldGeom>> world;

    bool bit(const std::vector<std::uint64_t>& bits, int a, int b) const
    {
        return (bits[static_cast<size_t>(a * words + (b >> 6))] >> (b & 63)) & 1u;
    }
    static void setBit(std::vector<std::uint64_t>& bits, int words, int a, int b)
    {
        bits[static_cast<size_t>(a * words + (b >> 6))] |= std::uint64_t(1) << (b & 63);
        bits[static_cast<size_t>(b * words + (a >> 6))] |= std::uint64_t(1) << (a & 63);
    }
};

struct CollisionData::Impl
{
    const CollisionModel::Impl* cm = nullptr;
    std::vector<Eigen::Vector3d> linkCenter;  ///< world centre of each link's bounding sphere
    std::vector<double> cx, cy, cz;           ///< the same per geometry index (SoA, padded), for the broadphase
    struct Candidate
    {
        int sa, sb, a, b;
    };
    std::vector<Candidate> candidates;  ///< shape pairs left for FCL (check(): deferred so a certain hit exits first)
    std::vector<fcl::Transform3d, Eigen::aligned_allocator<fcl::Transform3d>> shapeTf;  ///< world pose per shape
    std::vector<Eigen::Vector3d> shapeCenter;  ///< world centre of each shape's bounding sphere
    std::vector<std::uint32_t> shapeStamp;
    std::uint32_t stamp = 0;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::CollisionRequestd contactRequest;
    fcl::DistanceRequestd distanceRequest;
    fcl::DistanceResultd distanceResult;
    std::vector<std::pair<double, int>> order;  ///< distance candidates (lower bound, pair slot)
    std::vector<BodyPair> scratchPairs;
    int narrow = 0;
};

// Geometry helpers shared by the builder and the queries (geometry.cpp).

/// Build the FCL geometry and the pre-test volumes of one URDF collision element.
/// \throws InputError when a mesh is missing or unreadable.
Shape makeShape(const robots::Model& model, int link, int element, const CheckerOptions& options);

/// Lowest world z of a shape placed at (R, t) in the world; `raw` = unpadded geometry.
double lowestZ(const Shape& s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, bool raw);
/// The world point where that lowest z is reached.
Eigen::Vector3d lowestPoint(const Shape& s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, bool raw);

}  // namespace throwkit::collision
