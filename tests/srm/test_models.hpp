// Small robots written in the tests (known answers), shared by the SRM tests.
#pragma once

#include <throwkit/robots/loader.hpp>

#include <string>

namespace throwkit::test
{

/// Planar 2-link arm in the plane z = 1.01 (mid-cell for d = 0.02): shoulder at the origin of that plane,
/// l1 = 0.5, l2 = 0.3, both joints in [-pi, pi]; no collision geometry. Reachable set: the annulus
/// [|l1 - l2|, l1 + l2] = [0.2, 0.8] about the shoulder.
inline const char* planarArmUrdf()
{
    return R"(<robot name="planar2">
  <link name="base"/><link name="upper"/><link name="fore"/><link name="hand"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 1.01"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159265358979" upper="3.14159265358979" velocity="2" effort="5"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159265358979" upper="3.14159265358979" velocity="2" effort="5"/></joint>
  <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/><origin xyz="0.3 0 0"/></joint>
</robot>)";
}

inline const char* planarArmSrdf()
{
    return R"(<robot name="planar2">
  <group name="arm"><joint name="shoulder"/><joint name="elbow"/></group>
  <group name="shoulder_only"><joint name="shoulder"/></group>
  <group name="elbow_only"><joint name="elbow"/></group>
  <group_state name="home" group="arm"><joint name="shoulder" value="0"/><joint name="elbow" value="0.5"/></group_state>
</robot>)";
}

/// The same arm with collision geometry: a 0.44 m box about the shoulder and a 5 cm sphere at the hand, which
/// hits the box when the elbow folds back (|elbow| within about 0.5 rad of pi), so some samples self-collide.
inline const char* planarArmWithGeometryUrdf()
{
    return R"(<robot name="planar2_geom">
  <link name="base"><collision><origin xyz="0 0 1.01"/><geometry><box size="0.44 0.44 0.44"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.3 0.06 0.06"/></geometry></collision></link>
  <link name="fore"/>
  <link name="hand"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 1.01"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159265358979" upper="3.14159265358979" velocity="2" effort="5"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159265358979" upper="3.14159265358979" velocity="2" effort="5"/></joint>
  <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/><origin xyz="0.3 0 0"/></joint>
</robot>)";
}

inline const char* planarArmWithGeometrySrdf()
{
    return R"(<robot name="planar2_geom">
  <group name="arm"><joint name="shoulder"/><joint name="elbow"/></group>
</robot>)";
}

inline robots::Model planarArm()
{
    return robots::loadModelFromStrings(planarArmUrdf(), planarArmSrdf());
}

inline robots::Model planarArmWithGeometry()
{
    return robots::loadModelFromStrings(planarArmWithGeometryUrdf(), planarArmWithGeometrySrdf());
}

}  // namespace throwkit::test
