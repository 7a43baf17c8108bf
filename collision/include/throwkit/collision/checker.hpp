// throwkit::collision -- self-collision, ground and world checks with FCL (the authority) behind cheap
// bounding-volume pre-tests. Built once from a robots::Model (+ SRDF allowed-collision matrix); queried on a
// per-thread CollisionData after forward kinematics.
//
// How a check runs (fast path, check() / collidingPairs()):
//   1. one bounding sphere per link, moved by FK (a 3x3 product per link);
//   2. every enabled pair of the allowed-collision matrix (a precomputed, sorted list; the matrix itself is a
//      bitset) is culled by its two link spheres;
//   3. the survivors are culled per collision element by the element's bounding sphere, its oriented box
//      (separating-axis test) and, for cylinders and spheres, its enclosing capsule;
//   4. only what is left reaches FCL's narrow phase (fcl::collide), which decides.
// Every pre-test is conservative (its volume contains the element, grown by kCullSlack), so the verdict and the
// pair set are exactly those of plain FCL over every enabled pair (collidingPairsPlain); the tests check this on
// random poses of the Hubo and the UR5.
#pragma once

#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/model.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace throwkit::collision
{

/// Margin added to every bounding volume of the pre-tests [m], so that FCL's own tolerances (GJK/MPR stop at
/// 1e-6) can never make FCL report a contact the pre-test has already ruled out.
constexpr double kCullSlack = 1e-5;

/// A fixed box in the world (e.g. a throwing platform). It is checked against every link with geometry,
/// including the feet: a platform the robot stands on must have its top at or below the soles.
struct WorldBox
{
    std::string name;
    robots::Transform pose;                          ///< box centre and axes in the world
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full extents [m]
};

/// Where the ground half-space is.
enum class GroundMode : std::uint8_t
{
    /// The horizontal plane through the lowest point of the ground-contact links in the pose being checked: the
    /// robot stands on its lowest sole. With the legs at home and FK's default base this is the home-stance
    /// sole height; it stays right when a whole-body planner moves the base (feet kept on the floor) or bends
    /// the knees with the root fixed (a squat brings the floor up to the soles).
    FollowSoles,
    /// A fixed plane z = groundHeight in the world frame of the poses checked (FK's default base: the root
    /// frame); groundHeight NaN = the lowest sole in the SRDF home stance with the root at the origin.
    Fixed,
};

struct CheckerOptions
{
    double padding = 0.0;  ///< grow every robot shape by this margin [m] (spheres/cylinders: radius, boxes: extents)
    double scale = 1.0;    ///< scale every robot shape about its own centre (the SRM paper padded shells by 5%: 1.05)
    bool ground = true;    ///< check links against the ground half-space
    GroundMode groundMode = GroundMode::FollowSoles;
    /// Fixed mode: ground height [m] in the world frame of the poses checked; NaN = the lowest sole (lowest
    /// collision point of the feet) in the SRDF home stance, i.e. the soles touch the ground at home.
    double groundHeight = std::numeric_limits<double>::quiet_NaN();
    /// Links allowed to touch the ground. Default: when the root's geometry reaches within 5 cm of the lowest
    /// point of the robot at home, the root and the links fixed to it (a fixed-base arm stands on its base);
    /// otherwise the links whose geometry is lowest at home (within 1 mm: the feet) and the links fixed to them.
    /// Unpadded geometry of these links defines the FollowSoles ground.
    std::vector<std::string> groundContactLinks;
    std::vector<WorldBox> worldBoxes;
    bool useSrdf = true;  ///< apply the model's SRDF disabled pairs; adjacent (parent-child) pairs are always skipped
};

/// What a check found first (SRM statistics count rejections by cause). Self-collision takes precedence over
/// the ground, the ground over world boxes, so the verdict does not depend on the order pairs are visited.
enum class Verdict : std::uint8_t
{
    Free,
    SelfCollision,
    GroundCollision,
    WorldCollision,
};

const char* toString(Verdict v);

/// Body index: robot links 0..nLinks-1 keep their robots::Model link index; then the ground, then world boxes.
struct BodyPair
{
    int a = -1, b = -1;  ///< a < b
    bool operator==(const BodyPair& o) const { return a == o.a && b == o.b; }
    bool operator!=(const BodyPair& o) const { return !(*this == o); }
    bool operator<(const BodyPair& o) const { return a < o.a || (a == o.a && b < o.b); }
};

struct DistanceResult
{
    double distance = std::numeric_limits<double>::infinity();  ///< [m], negative = penetration depth (if known)
    BodyPair pair;
    Eigen::Vector3d pointA = Eigen::Vector3d::Zero(), pointB = Eigen::Vector3d::Zero();  ///< world frame
};

class CollisionData;

/// Immutable collision model: FCL geometry per link, the allowed-collision matrix as a bitset, ground, world.
/// Threads share one CollisionModel; each thread uses its own CollisionData. The model keeps its own copy of
/// the robots::Model, so the one it was built from may go away.
///
/// Meshes (STL, DAE, OBJ, ... through assimp) become FCL BVH models (OBBRSS); padding moves their vertices
/// outward along the vertex normals (exact for primitives, close for meshes), scale acts about the mesh's
/// bounding-box centre.
class CollisionModel
{
public:
    /// \throws InputError for a missing/unreadable mesh (naming it) or an SRDF pair naming an unknown link.
    CollisionModel(const robots::Model& model, const CheckerOptions& options = {});
    ~CollisionModel();
    CollisionModel(CollisionModel&&) noexcept;
    CollisionModel& operator=(CollisionModel&&) noexcept;

    const robots::Model& model() const;
    const CheckerOptions& options() const;
    int numBodies() const;                       ///< links + ground + world boxes
    int numLinks() const;                        ///< robot links (bodies 0..numLinks()-1)
    const std::string& bodyName(int body) const; ///< link name, "ground", or the world box name
    int bodyIndex(const std::string& name) const;  ///< inverse of bodyName; -1 when unknown (not for hot paths)
    int groundBody() const;                      ///< -1 when the ground is off
    /// Fixed mode: the ground height [m]; FollowSoles: the height at home (root at the origin).
    double groundHeight() const;
    /// The ground height [m] the checks use for this pose (FollowSoles: lowest point of the contact links).
    double groundHeightAt(const robots::Data& kin) const;
    const std::vector<int>& groundContactLinks() const;  ///< link indices never checked against the ground
    bool hasGeometry(int body) const;
    /// Parent-child after collapsing links without geometry (as MoveIt's setup assistant does); always skipped.
    bool isAdjacent(int a, int b) const;
    /// Whether the pair is checked at all (not adjacent, not disabled, both have geometry).
    bool isEnabled(int a, int b) const;
    const std::vector<BodyPair>& enabledPairs() const;  ///< sorted
    int numShapes() const;                             ///< collision elements of the robot

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

/// Per-thread workspace (FCL objects, bounding volumes, scratch); no allocation per query.
class CollisionData
{
public:
    explicit CollisionData(const CollisionModel& cm);
    ~CollisionData();
    CollisionData(CollisionData&&) noexcept;
    CollisionData& operator=(CollisionData&&) noexcept;
    struct Impl;
    Impl& impl() { return *impl_; }

    /// Statistics of the last query (for tests and benchmarks): pairs that reached FCL's narrow phase.
    int narrowPhaseCalls() const;

private:
    std::unique_ptr<Impl> impl_;
};

/// Boolean check with early exit through the fast path (bounding volumes, then FCL narrow phase).
/// Requires forwardKinematics on `kin` (every link) first.
Verdict check(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin);
inline bool inCollision(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin)
{
    return check(cm, cd, kin) != Verdict::Free;
}
/// Every colliding enabled pair, sorted; returns their count. `out` is cleared first (keep it around: no
/// allocation once its capacity suffices).
int collidingPairs(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin, std::vector<BodyPair>& out);
/// Minimum signed distance over enabled pairs with the closest pair (negative: the deepest penetration, as
/// FCL's signed distance reports it). Ground pairs are measured exactly (lowest point of the shape).
/// Pairs are visited in order of a bounding-sphere lower bound and skipped once it exceeds the best so far.
DistanceResult minimumDistance(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin);

/// The reference: plain FCL collide() on every enabled pair, no pre-test (tests and benchmarks compare with it).
int collidingPairsPlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin,
                        std::vector<BodyPair>& out);
/// The reference boolean: plain FCL collide() on every enabled pair in order, stopping at the first contact of
/// the highest-precedence kind (self, then ground, then world), no pre-test.
Verdict checkPlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin);
/// The reference distance: FCL distance() on every enabled pair, no pre-test.
DistanceResult minimumDistancePlain(const CollisionModel& cm, CollisionData& cd, const robots::Data& kin);

}  // namespace throwkit::collision
