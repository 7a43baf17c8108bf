// throwkit::walking -- the walking reference a whole-body planner consumes: sampled CoM, ZMP, DCM, feet, phase.
#pragma once

#include <throwkit/walking/footstep.hpp>

#include <Eigen/Core>

#include <vector>

namespace throwkit::walking
{

/// Pose and velocity of one foot (sole centre, world frame).
struct FootState
{
    double x = 0.0, y = 0.0, z = 0.0;     ///< [m]
    double yaw = 0.0;                     ///< [rad]
    double vx = 0.0, vy = 0.0, vz = 0.0;  ///< [m/s]
    double yawRate = 0.0;                 ///< [rad/s]
    bool inContact = true;                ///< flat on the ground (not swinging)
};

/// The reference at one instant.
struct WalkingSample
{
    double t = 0.0;                                          ///< [s]
    Eigen::Vector3d com = Eigen::Vector3d::Zero();           ///< CoM (x, y, z_c) [m]
    Eigen::Vector3d comVelocity = Eigen::Vector3d::Zero();   ///< [m/s]
    Eigen::Vector3d comAcceleration = Eigen::Vector3d::Zero();  ///< [m/s^2]
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();           ///< ZMP reference p = c - (z_c/g) c'' [m]
    Eigen::Vector2d dcm = Eigen::Vector2d::Zero();           ///< capture point xi = c + T_c c' [m]
    FootState left;
    FootState right;
    ContactPhase phase = ContactPhase::Double;

    const FootState& foot(Side side) const { return side == Side::Left ? left : right; }
};

/// One contiguous contact phase. For single supports `step` is the index (into WalkingReference::footholds.steps)
/// of the landing the swing foot is travelling to; -1 for double supports.
struct PhaseInterval
{
    ContactPhase phase = ContactPhase::Double;
    double begin = 0.0;  ///< [s]
    double end = 0.0;    ///< [s]
    int step = -1;
};

/// A sampled walking reference.
struct WalkingReference
{
    double rate = 0.0;      ///< samples per second [Hz]
    double duration = 0.0;  ///< [s]; samples run from t = 0 to the last multiple of 1/rate <= duration
    double comHeight = 0.0; ///< z_c [m]
    std::vector<WalkingSample> samples;
    FootstepPlan footholds;              ///< initial stance and every landing actually used
    std::vector<PhaseInterval> phases;   ///< covering [0, duration]
};

}  // namespace throwkit::walking
