// throwkit::robots -- the immutable kinematic/inertial model of a robot (Pinocchio's Model/Data split).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace throwkit::robots
{

/// A rigid transform kept as a rotation matrix and a translation (cheaper to compose than Eigen::Isometry3d,
/// which carries a 4x4 matrix).
struct Transform
{
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    /// Compose: (this * other) maps a point p of other's child frame to this' parent frame.
    Transform operator*(const Transform& other) const
    {
        Transform out;
        out.rotation.noalias() = rotation * other.rotation;
        out.translation.noalias() = rotation * other.translation;
        out.translation += translation;
        return out;
    }
    Eigen::Vector3d act(const Eigen::Vector3d& p) const { return rotation * p + translation; }
    Transform inverse() const
    {
        Transform out;
        out.rotation = rotation.transpose();
        out.translation = -(out.rotation * translation);
        return out;
    }
    static Transform fromPositionQuaternion(const Eigen::Vector3d& p, const Eigen::Quaterniond& q)
    {
        Transform out;
        out.rotation = q.normalized().toRotationMatrix();
        out.translation = p;
        return out;
    }
};

enum class JointType : std::uint8_t
{
    Fixed,
    Revolute,
    Continuous,
    Prismatic,
};

const char* toString(JointType type);

/// How a joint's axis is stored; the axis-aligned cases take a cheaper FK path.
enum class AxisKind : std::uint8_t
{
    X,
    Y,
    Z,
    General,
};

/// One collision element of a link, as read from the URDF (geometry in the link frame).
struct CollisionGeometry
{
    enum class Shape : std::uint8_t
    {
        Box,
        Cylinder,
        Sphere,
        Mesh,
    };
    Shape shape = Shape::Box;
    Transform origin;                          ///< element frame in the link frame
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full extents x,y,z [m]
    double radius = 0.0;                       ///< cylinder and sphere [m]
    double length = 0.0;                       ///< cylinder, along its local z [m]
    std::string meshUri;                       ///< mesh: the filename as written in the URDF
    std::string meshFile;                      ///< mesh: resolved path, empty when it could not be found
    Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
};

/// A body of the tree. Links are stored in topological order: parents before children, root at index 0.
struct Link
{
    std::string name;
    int parent = -1;  ///< index of the parent link, -1 for the root
    int joint = -1;   ///< index of the joint connecting it to its parent (== its own index for non-root links)
    double mass = 0.0;                                      ///< [kg]
    Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< centre of mass in the link frame [m]
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< rotational inertia about the com, link axes [kg m^2]
    std::vector<CollisionGeometry> collisions;
    std::vector<int> children;
};

/// The joint between link `child` and its parent. Joint i is the parent joint of link i (joint 0 is unused:
/// the root has none), so the joint and link arrays share one index.
struct Joint
{
    std::string name;  ///< empty for the root's placeholder
    JointType type = JointType::Fixed;
    int parentLink = -1;
    int childLink = -1;
    Transform origin;                                ///< joint frame in the parent link frame at q = 0
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< unit axis in the joint (= child) frame
    AxisKind axisKind = AxisKind::Z;
    bool originRotationIsIdentity = true;
    double lower = 0.0, upper = 0.0;  ///< position limits [rad or m]; continuous joints: -inf, +inf
    double velocity = 0.0;            ///< velocity limit [rad/s or m/s] (0 = not given)
    double effort = 0.0;              ///< effort limit [N m or N] (0 = not given)
    /// Index into the configuration vector q, or -1 for fixed joints. A mimic joint carries the index of the
    /// joint it mimics, and its value is multiplier * q[index] + offset.
    int qIndex = -1;
    bool mimic = false;
    double multiplier = 1.0, offset = 0.0;
    bool moves() const { return type != JointType::Fixed; }
};

/// A named set of actuated joints (SRDF group), in the order of the configuration vector.
struct Group
{
    std::string name;
    std::vector<int> qIndices;   ///< indices into q
    std::vector<std::string> links;  ///< SRDF <link> members and chain links (informational)
    std::string tipLink;         ///< tip of the last <chain>, when the group has one
};

/// An immutable robot model built from URDF (+ SRDF). Threads share a Model; each uses its own Data.
class Model
{
public:
    std::string name;
    std::string sourcePath;  ///< URDF file it was read from (empty for in-memory strings)
    std::string srdfPath;
    std::vector<Link> links;    ///< topological order, root first
    std::vector<Joint> joints;  ///< joints[i] connects links[i] to its parent; joints[0] unused
    /// The configuration vector: one entry per actuated, non-mimic joint, in topological order.
    int nq = 0;
    std::vector<int> qJoint;            ///< qJoint[k] = joint index of configuration entry k
    Eigen::VectorXd lowerLimits, upperLimits, velocityLimits, effortLimits;  ///< size nq
    std::vector<Group> groups;
    std::map<std::string, Eigen::VectorXd> namedStates;  ///< SRDF group_state values, full q (others at 0)
    std::vector<std::pair<std::string, std::string>> disabledCollisions;  ///< SRDF pairs (as written)
    std::vector<std::string> disabledReasons;  ///< reason attribute of each SRDF pair
    double totalMass = 0.0;
    /// Content hash of the model (URDF + SRDF bytes and the resolved mesh names); identifies maps built for it.
    std::string contentHash;

    int linkIndex(const std::string& linkName) const;   ///< -1 when absent
    int jointIndex(const std::string& jointName) const;  ///< -1 when absent
    int qIndex(const std::string& jointName) const;      ///< -1 when absent, fixed or mimic
    const Group* group(const std::string& groupName) const;
    /// Name of configuration entry k.
    const std::string& qName(int k) const { return joints[qJoint[k]].name; }
    /// The SRDF `home` state if present, else zeros clamped into the limits.
    Eigen::VectorXd homeConfiguration() const;
    /// A valid configuration of zeros (clamped into the limits where 0 is outside them).
    Eigen::VectorXd neutralConfiguration() const;

    /// Rebuild the name look-up tables after links/joints were filled in (called by the loaders).
    void rebuildIndex();

private:
    std::map<std::string, int> linkByName_, jointByName_;
};

/// Per-thread workspace filled by the algorithms. Sized once for a Model: no allocation per call.
class Data
{
public:
    explicit Data(const Model& model);
    std::vector<Transform> linkPose;         ///< world pose of every link frame
    Eigen::VectorXd jointValue;              ///< effective joint value per joint (mimic applied), size joints
    Eigen::VectorXd sinBuf, cosBuf, scratch; ///< scratch for the batched trigonometry
    std::vector<Eigen::Vector3d> subtreeMassMoment;  ///< sum m*com_world over each subtree
    std::vector<double> subtreeMass;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    /// Recursive Newton-Euler workspace (world frame): angular velocity and acceleration, linear acceleration
    /// of each link origin, and the force / moment (about the link origin) each link's joint transmits.
    std::vector<Eigen::Vector3d> omega, alpha, accel, force, moment;
};

}  // namespace throwkit::robots
