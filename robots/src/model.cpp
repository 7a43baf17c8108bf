#include <throwkit/robots/model.hpp>

#include <algorithm>
#include <limits>

namespace throwkit::robots
{

const char* toString(JointType type)
{
    switch (type)
    {
        case JointType::Fixed: return "fixed";
        case JointType::Revolute: return "revolute";
        case JointType::Continuous: return "continuous";
        case JointType::Prismatic: return "prismatic";
    }
    return "unknown";
}

void Model::rebuildIndex()
{
    linkByName_.clear();
    jointByName_.clear();
    for (size_t i = 0; i < links.size(); ++i)
        linkByName_[links[i].name] = static_cast<int>(i);
    for (size_t i = 1; i < joints.size(); ++i)
        jointByName_[joints[i].name] = static_cast<int>(i);
}

int Model::linkIndex(const std::string& linkName) const
{
    auto it = linkByName_.find(linkName);
    return it == linkByName_.end() ? -1 : it->second;
}

int Model::jointIndex(const std::string& jointName) const
{
    auto it = jointByName_.find(jointName);
    return it == jointByName_.end() ? -1 : it->second;
}

int Model::qIndex(const std::string& jointName) const
{
    const int j = jointIndex(jointName);
    if (j < 0 || !joints[j].moves() || joints[j].mimic)
        return -1;
    return joints[j].qIndex;
}

const Group* Model::group(const std::string& groupName) const
{
    for (const auto& g : groups)
        if (g.name == groupName)
            return &g;
    return nullptr;
}

Eigen::VectorXd Model::neutralConfiguration() const
{
    Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
    for (int k = 0; k < nq; ++k)
        q[k] = std::clamp(0.0, lowerLimits[k], upperLimits[k]);
    return q;
}

Eigen::VectorXd Model::homeConfiguration() const
{
    auto it = namedStates.find("home");
    return it == namedStates.end() ? neutralConfiguration() : it->second;
}

Data::Data(const Model& model)
    : linkPose(model.links.size()),
      jointValue(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.joints.size()))),
      sinBuf(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.joints.size()))),
      cosBuf(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(model.joints.size()))),
      scratch(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.joints.size()))),
      subtreeMassMoment(model.links.size(), Eigen::Vector3d::Zero()),
      subtreeMass(model.links.size(), 0.0),
      omega(model.links.size()),
      alpha(model.links.size()),
      accel(model.links.size()),
      force(model.links.size()),
      moment(model.links.size())
{
}

}  // namespace throwkit::robots
