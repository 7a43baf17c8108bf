// throwkit CLI -- what every throw command writes: plan.json's common fields, trajectory.csv, trajectory.traj,
// samples.csv, skeleton.csv and the figures (scripts/plot_throw.py). Shared by `throw plan` and `throw keyframe`.
#pragma once

#include <throwkit/collision/checker.hpp>
#include <throwkit/planners/ballistics.hpp>
#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/robots/model.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace throwkit::cli
{

/// [x, y, z]
nlohmann::json vec(const Eigen::Vector3d& v);
/// The number, or null when it is not finite (JSON has no NaN or infinity).
nlohmann::json num(double v);

/// The fields of plan.json every throw shares (robot, request, release, ball, trajectory, checks, timing_ms,
/// seed); `request` is the command's echo of its inputs. The caller adds its own fields (tracking, ...).
nlohmann::json throwPlanJson(const robots::Model& model, const planners::ThrowPlan& plan, const nlohmann::json& request,
                             double rateHz, bool drag);

/// Print the one-line summary of the checks on stdout ("checks: collision-free yes, ...").
void printChecks(const planners::PlanChecks& c);

/// Print where the ball lands and, when `dir` is not empty, the files written there.
void printLanding(const planners::ThrowPlan& plan, const std::string& dir);

/// trajectory.csv (interfaces.md): t, the root's world pose, every actuated joint.
std::string trajectoryCsv(const robots::Model& model, const planners::ThrowPlan& plan);

/// The 40-column hubo-read-trajectory file, or empty when the model lacks one of the Hubo joints.
std::string trajectoryTraj(const robots::Model& model, const planners::ThrowPlan& plan);

/// samples.csv: per sample t, the ball frame's world position and speed, CoM, ZMP, their margins to the
/// support polygon, whether the hand still carries the ball, the support polygon ("x y;x y;..."), then
/// v_<joint> and tau_<joint> of every actuated joint (computeChecks()'s values; a biped's leg torques under the contact split).
std::string samplesCsv(const robots::Model& model, const planners::ThrowPlan& plan,
                       const std::vector<planners::SampleDynamics>& dyn, int eeLink);

/// skeleton.csv: per sample t and the world x, y, z of the stick-figure links (skeletonLinks()).
std::string skeletonCsv(const robots::Model& model, const planners::ThrowPlan& plan,
                        const std::vector<int>& links);

/// The links of the stick figure (Hubo: pelvis, torso, neck, shoulders, elbows, wrists, palms, ball, hips,
/// knees, ankles, soles; another model: every link) and its bones (each link to its nearest drawn ancestor).
std::vector<int> skeletonLinks(const robots::Model& model);

/// Write plan.json, trajectory.csv, trajectory.traj, samples.csv, skeleton.csv, flight.csv and the figures
/// into `dir`, each file through a temporary file and a rename; adds plan.json's "exports" field (file names,
/// skeleton bones, effort limits) to `planJson`. \throws InputError when the folder cannot be created.
void writeThrowOutputs(const std::string& dir, const robots::Model& model, const collision::CollisionModel& cm,
                       const planners::ThrowPlan& plan, nlohmann::json& planJson, int eeLink,
                       const planners::BallModel& ball, bool carryBall);

}  // namespace throwkit::cli
