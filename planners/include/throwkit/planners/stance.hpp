// throwkit::planners -- stances for whole-body throws: the standing stance of the model and the stepping stance
// (a forward step planned by the walking module), sampled as feet in contact, sole poses and a pelvis reference
// whose whole-body CoM follows the walking module's CoM reference.
#pragma once

#include <throwkit/robots/leg_ik.hpp>
#include <throwkit/robots/balance.hpp>
#include <throwkit/robots/model.hpp>
#include <throwkit/walking/footstep.hpp>
#include <throwkit/walking/pattern.hpp>

#include <Eigen/Core>

#include <vector>

namespace throwkit::planners
{

/// The model standing in configuration q (legs as in q, pelvis level): soles flat on z = 0, their midpoint at the
/// world origin (docs/interfaces.md: "origin on the ground between the feet of the default stance").
struct StandingStance
{
    robots::Transform pelvis;                ///< world pose of the root
    robots::Transform leftSole, rightSole;   ///< world poses of the sole frames
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< whole-body CoM [m]
    double footSeparation = 0.0;             ///< distance between the sole centres [m]
    double soleLength = 0.0, soleWidth = 0.0;  ///< extent of one sole polygon along its x and y [m]
};

/// \param[in] q full configuration (dim nq). \throws InputError when the model has no left_sole/right_sole.
StandingStance standingStance(const robots::Model& model, const Eigen::VectorXd& q);

/// A forward step for the throw (seed 002 Fig. 12: "stepped forward 10cm with the left [foot]").
struct StepOptions
{
    double length = 0.10;                    ///< [m], seed 002 Fig. 12
    walking::Side side = walking::Side::Left;
    double singleSupport = 0.4;              ///< T_s [s] (walking defaults: Kajita 2001 Fig. 5)
    double doubleSupport = 0.1;              ///< T_dbl [s] (idem)
    double startDuration = 1.0;              ///< weight shift before the step [s] (walking default)
    double stopDuration = 0.5;               ///< [s] (walking default)
    double settleDuration = 1.0;             ///< [s] (walking default)
    double stepHeight = 0.02;                ///< swing apex [m] (Erbatur & Kurt Table II, walking default)
    double rateHz = 200.0;                   ///< Hubo-Ach loop rate (hubo-facts §2.1)
    int comIterations = 40;                  ///< at most this many fixed-point iterations matching the CoM (stops at 1e-12 m)
};

/// One sample of a stance: what the whole-body planner holds fixed or follows.
struct StanceSample
{
    double t = 0.0;                          ///< [s]
    robots::Contacts contacts;               ///< feet on the ground
    robots::Transform leftSole, rightSole;   ///< world poses of the sole frames (the swing foot's reference too)
    robots::Transform pelvis;                ///< world pose of the root
    Eigen::Vector3d comReference = Eigen::Vector3d::Zero();  ///< from the walking module (height = z_c)
    Eigen::Vector3d comAcceleration = Eigen::Vector3d::Zero();
    Eigen::Vector2d zmpReference = Eigen::Vector2d::Zero();  ///< LIPM ZMP of the reference
};

struct SteppingStance
{
    std::vector<StanceSample> samples;       ///< at rateHz, t = i / rateHz
    std::vector<Eigen::VectorXd> q;          ///< configuration per sample: the given upper body, legs solved
    walking::WalkingPattern pattern;         ///< the walking module's plan
    StandingStance standing;                 ///< where it starts
    double comHeight = 0.0;                  ///< z_c used for the LIPM [m] (the standing CoM height)
    double singleSupportBegin = 0.0, singleSupportEnd = 0.0;  ///< [s]
};

/// Plan a stepping stance: the walking module's throwing step (walking::generateThrowingStep, fixed foothold) with
/// the model's own numbers (z_c = the standing CoM height, sole size from the foot boxes, foot separation and leg
/// length from the model), then per sample the pelvis position such that the whole-body CoM of the configuration
/// (upper body as in q, legs solved by WholeBodyIk) equals the CoM reference; pelvis orientation level.
/// \param[in] q upper-body joint values (full dim nq; legs at their standing values).
/// \throws InputError for bad options (naming them); InfeasibleError when a leg cannot reach.
SteppingStance planSteppingStance(const robots::Model& model, const robots::WholeBodyIk& ik, const Eigen::VectorXd& q,
                                  const StepOptions& options);

/// Root motion (world frame) at every sample of a sampled pose sequence, by central differences (one-sided at the
/// ends): velocity, angular velocity (from R_{i+1} R_{i-1}^T), and their derivatives the same way.
std::vector<robots::BaseMotion> baseMotionFromSamples(const std::vector<double>& times,
                                                      const std::vector<robots::Transform>& poses);

}  // namespace throwkit::planners
