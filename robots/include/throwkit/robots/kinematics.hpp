// throwkit::robots -- forward kinematics, geometric Jacobians, centre of mass.
#pragma once

#include <throwkit/robots/model.hpp>

#include <vector>

namespace throwkit::robots
{

/// The path of links from the root to one link, for chain-only FK (built once, reused per call).
class Chain
{
public:
    Chain() = default;
    Chain(const Model& model, int tipLink);
    int tip() const { return tip_; }
    const std::vector<int>& links() const { return links_; }  ///< root excluded, root-to-tip order
private:
    int tip_ = 0;
    std::vector<int> links_;
};

/// A subset of the configuration vector as Jacobian columns (e.g. a planning group), built once.
class JointSubset
{
public:
    JointSubset() = default;
    JointSubset(const Model& model, const std::vector<int>& qIndices);
    static JointSubset all(const Model& model);
    int size() const { return static_cast<int>(qIndices_.size()); }
    const std::vector<int>& qIndices() const { return qIndices_; }
    /// column of configuration entry k, or -1 when k is not in the subset
    int column(int k) const { return columnOfQ_[static_cast<size_t>(k)]; }
private:
    std::vector<int> qIndices_;
    std::vector<int> columnOfQ_;
};

/// World pose of every link for configuration q (dim model.nq); results in data.linkPose.
/// \param[in] base world pose of the root link.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Transform& base = Transform());

/// World poses of the links of one chain only (data.linkPose of other links is left untouched).
/// \return the world pose of the chain's tip.
const Transform& forwardKinematics(const Model& model, Data& data, const Chain& chain,
                                   const Eigen::Ref<const Eigen::VectorXd>& q, const Transform& base = Transform());

/// Geometric Jacobian (6 x subset.size(), world frame, linear rows first) of a point fixed to `link`
/// at `pointInLink` (link frame). Requires data.linkPose of the link and its ancestors (run FK first).
/// A mimic joint adds multiplier times its column to the column of the joint it follows.
void computeJacobian(const Model& model, const Data& data, int link, const JointSubset& subset,
                     Eigen::Ref<Eigen::MatrixXd> J, const Eigen::Vector3d& pointInLink = Eigen::Vector3d::Zero());

/// Centre of mass of the whole model in world coordinates (run FK first); also fills data.subtreeMass(Moment).
const Eigen::Vector3d& centerOfMass(const Model& model, Data& data);

/// Jacobian of the centre of mass (3 x subset.size(), world frame). Requires centerOfMass() on this data.
void computeCenterOfMassJacobian(const Model& model, const Data& data, const JointSubset& subset,
                                 Eigen::Ref<Eigen::MatrixXd> Jcom);

/// The effective value of every joint (mimic applied) into data.jointValue.
void computeJointValues(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace throwkit::robots
