// The independent peer for kinematics tests: a KDL tree built straight from urdfdom's parse (not from our
// loader), the way kdl_parser does it (its Debian CMake package is unusable here, see README).
#pragma once

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <stdexcept>
#include <string>

namespace throwkit::test
{

inline KDL::Frame toKdl(const urdf::Pose& p)
{
    return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

inline KDL::Joint toKdlJoint(const urdf::Joint& j)
{
    const KDL::Frame f = toKdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = f.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    switch (j.type)
    {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: return KDL::Joint(j.name, f.p, axis, KDL::Joint::RotAxis);
        case urdf::Joint::PRISMATIC: return KDL::Joint(j.name, f.p, axis, KDL::Joint::TransAxis);
        default: return KDL::Joint(j.name, KDL::Joint::None);
    }
}

inline void addChildren(KDL::Tree& tree, const urdf::LinkConstSharedPtr& link)
{
    for (const auto& child : link->child_links)
    {
        const auto& j = *child->parent_joint;
        KDL::Segment seg(child->name, toKdlJoint(j), toKdl(j.parent_to_joint_origin_transform));
        if (!tree.addSegment(seg, link->name))
            throw std::runtime_error("KDL could not add segment " + child->name);
        addChildren(tree, child);
    }
}

/// KDL tree of a URDF string.
inline KDL::Tree kdlTreeFromUrdf(const std::string& xml, urdf::ModelInterfaceSharedPtr* out = nullptr)
{
    auto model = urdf::parseURDF(xml);
    if (!model)
        throw std::runtime_error("urdfdom could not parse the test URDF");
    KDL::Tree tree(model->getRoot()->name);
    addChildren(tree, model->getRoot());
    if (out)
        *out = model;
    return tree;
}

}  // namespace throwkit::test
