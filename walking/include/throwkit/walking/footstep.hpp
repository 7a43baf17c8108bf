// throwkit::walking -- footsteps, contact phases and footstep plans (given or generated).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace throwkit::walking
{

/// Which foot.
enum class Side : std::uint8_t
{
    Left,
    Right,
};

/// Which feet carry the robot at an instant: both, or only the named one (single support on that foot).
enum class ContactPhase : std::uint8_t
{
    Double,
    Left,   ///< single support on the left foot (the right foot swings)
    Right,  ///< single support on the right foot (the left foot swings)
};

/// "left" / "right".
const char* toString(Side side);
/// "double" / "left" / "right" (the word written in the CSV `phase` column).
const char* toString(ContactPhase phase);
/// The other foot.
inline Side opposite(Side side) { return side == Side::Left ? Side::Right : Side::Left; }
/// Single support on `side`.
inline ContactPhase singleSupportOn(Side side) { return side == Side::Left ? ContactPhase::Left : ContactPhase::Right; }

/// A foot placed flat on the ground: sole centre (x, y) in the world frame [m] and heading yaw [rad]
/// (x forward, y left, z up; docs/interfaces.md).
struct Footstep
{
    double x = 0.0;    ///< [m]
    double y = 0.0;    ///< [m]
    double yaw = 0.0;  ///< [rad], counter-clockwise about +z
    Side side = Side::Left;

    Eigen::Vector2d position() const { return {x, y}; }
};

/// A walk as a sequence of footholds: the initial stance (both feet) and then every landing in order.
/// Step k lifts the foot `steps[k].side` and puts it down at steps[k]; the other foot supports meanwhile.
/// Sides must alternate (every generator here walks with alternating single supports).
struct FootstepPlan
{
    Footstep stanceLeft{0.0, 0.0, 0.0, Side::Left};
    Footstep stanceRight{0.0, 0.0, 0.0, Side::Right};
    std::vector<Footstep> steps;

    /// Initial pose of a foot.
    const Footstep& stance(Side side) const { return side == Side::Left ? stanceLeft : stanceRight; }
    /// Foothold supporting step k (the foot that stays down while steps[k] swings): the previous landing, or the
    /// opposite stance foot for k = 0. \param[in] k 0 <= k < steps.size().
    const Footstep& support(std::size_t k) const;
    /// Where the foot of steps[k] was before it lifted (the landing two steps back, or the stance foot).
    const Footstep& liftOff(std::size_t k) const;
};

/// Checks a plan: finite numbers, sides as labelled, at least one step, alternating sides.
/// \throws WalkingInputError naming the field (e.g. `steps[3].side`).
void validatePlan(const FootstepPlan& plan);

/// Straight walk: the stance feet at (0, +-w/2), then `steps` landings, each s ahead of the previous support
/// (the walk ends in a stride stance; makeTurningPlan with turn = 0).
/// \param[in] steps number of landings, >= 1. \param[in] stepLength s [m], >= 0.
/// \param[in] footSeparation w, lateral distance between the foot centres [m], > 0.
/// \param[in] firstSwing foot that steps first.
/// \throws WalkingInputError naming the parameter.
FootstepPlan makeStraightPlan(int steps, double stepLength, double footSeparation, Side firstSwing = Side::Left);

/// Turning walk: the frame of support j is rotated by j * turn (Kajita 2001 §4.3, "we rotate the reference
/// XY-frame from step to step"), and landing j+1 is placed at support j + R(j * turn) (s, +-w), with heading
/// (j+1) * turn. With turn = 2 pi / steps (pi/10 for 20 steps) the nominal footholds close exactly
/// (docs/walking-math.md §2.4). Positive turn = counter-clockwise (to the left).
/// \param[in] turnPerStep [rad], |turn| <= pi/2.
FootstepPlan makeTurningPlan(int steps, double stepLength, double footSeparation, double turnPerStep,
                             Side firstSwing = Side::Left);

/// The throwing step of the 2012 first pitch (seed 002, Fig. 12: "stepped forward 10cm with the left [foot]"):
/// both feet at (0, +-w/2), then one landing of `side` at `forward` metres ahead of its stance position.
/// \param[in] footSeparation w [m] > 0. \param[in] forward [m] (default 0.10). \param[in] side (default left).
FootstepPlan makeThrowingStepPlan(double footSeparation, double forward = 0.10, Side side = Side::Left);

}  // namespace throwkit::walking
