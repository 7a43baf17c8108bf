// throwkit::walking -- 3D-LIPM walking: Kajita's foot placement in rotated frames, or fixed planned footholds.
#pragma once

#include <throwkit/walking/foot_placement.hpp>
#include <throwkit/walking/footstep.hpp>
#include <throwkit/walking/lipm.hpp>
#include <throwkit/walking/pattern.hpp>
#include <throwkit/walking/support_polygon.hpp>

namespace throwkit::walking
{

/// Where the landings come from.
enum class FootholdMode : unsigned char
{
    /// Kajita eq. 42/43: the plan gives the frames (headings) and the nominal step vectors, whose steady-gait
    /// targets (docs/walking-math.md §2.2) the law steers to; the landings are the law's output.
    Law,
    /// The plan's footholds are kept exactly; the CoM is the bounded LIPM solution for a continuous piecewise
    /// linear ZMP through them (DCM backward recursion).
    Plan,
};

/// Leg model for the reach check: the hip joint at the CoM height z_c, +-hipHalfWidth sideways of the CoM (in
/// the foot's frame), the ankle `ankleHeight` above the sole; a foot in contact must be within `length` of its
/// hip. The defaults are Kajita 2001 Table 1 (thigh 0.3 + shank 0.3, ankle-sole 0.11, pelvis width 0.12).
struct LegGeometry
{
    double length = 0.6;         ///< hip-to-ankle reach [m]; <= 0 disables the check
    double ankleHeight = 0.11;   ///< [m]
    double hipHalfWidth = 0.06;  ///< [m]
};

/// Options of LipmWalkGenerator. Defaults: the Kajita 2001 robot and timing (seed 001 §5 and Fig. 5), the
/// PythonRobotics bipedal_planner weights (a = 10, b = 1; docs/walking-math.md Part 1), Erbatur & Kurt's step
/// height (seed 000 Table II).
struct LipmWalkOptions
{
    double comHeight = 0.542;      ///< z_c [m] (Kajita §5: CoM 0.542 m above the floor)
    double gravity = kDefaultGravity;
    double singleSupport = 0.4;    ///< T_s [s] (Kajita Fig. 5 caption)
    double doubleSupport = 0.1;    ///< T_dbl [s] (Kajita Fig. 5 caption)
    /// Start: double support from rest over the stance midpoint to the first single support [s]. A design
    /// choice (not from the papers); tests check the ZMP stays in the polygon with it.
    double startDuration = 1.0;
    /// Stop: double support from the last landing to rest at the capture point [s] (design choice, as above).
    double stopDuration = 0.5;
    /// Settle: rest-to-rest shift from the capture point to the midpoint of the final feet [s] (design choice).
    double settleDuration = 1.0;
    double positionWeight = 10.0;  ///< a of eq. 42
    double speedWeight = 1.0;      ///< b of eq. 42
    FootholdMode footholds = FootholdMode::Law;
    double stepHeight = 0.02;      ///< swing apex [m] (Erbatur & Kurt Table II)
    FootGeometry foot{0.21, 0.10}; ///< sole [m] (Kajita §5)
    /// Half the heel-to-toe ZMP travel under each sole in FootholdMode::Plan [m] (Erbatur & Kurt's b, seed 000
    /// Fig. 3); 0 keeps the ZMP at the sole centre like Kajita. Ignored by FootholdMode::Law (point ZMP).
    double zmpTravel = 0.0;
    LegGeometry leg;
    /// A landing must be at least this far on its own side of the supporting foot, measured along the support
    /// foot's y axis [m]; 0 only forbids crossing the feet.
    double minFootSeparation = 0.0;
};

/// Walking pattern generator on the 3D-LIPM.
///
/// Timeline: start (double support, quintic CoM from rest), then per step a single support of T_s (the ZMP on
/// the supporting foot, the other foot swinging to its landing) and a double support of T_dbl, and after the
/// last landing a stop to rest (quintic to the capture point, then a rest-to-rest shift to the midpoint of the
/// final feet). With FootholdMode::Law the single supports are Kajita's point-ZMP hyperbolas and the double
/// supports his constant-speed segments (the ZMP then coincides with the CoM, so it jumps at each exchange).
/// With FootholdMode::Plan the ZMP is continuous and piecewise linear.
///
/// @par External documentation
/// Kajita et al. 2001 (seed 001) §4.2-4.3: eqs. 41-43 with the corrections of docs/walking-math.md §2.3, and the
/// walking direction by rotating the frame step to step (§2.4: pi/10 per step closes a circle in 20 steps).
/// The start is the time reverse of a capture stop: the first single support starts where the "reverse capture
/// point" c - T_c c' is the stance midpoint; with the law, the start speed minimises the eq. 42 cost of the first
/// step under that constraint. The fixed-foothold mode integrates xi' = (xi - p)/T_c backwards (the unstable
/// half of walking-math §2.1) so nothing diverges.
class LipmWalkGenerator
{
public:
    /// \throws WalkingInputError naming the option that is out of range.
    explicit LipmWalkGenerator(const LipmWalkOptions& options);

    /// Build the pattern for a plan (the plan's stance is the initial stance; its steps are nominal for
    /// FootholdMode::Law and exact for FootholdMode::Plan).
    /// \throws WalkingInputError naming `steps[k]` for a step beyond the leg's reach or crossing the feet, or a
    /// malformed plan.
    WalkingPattern generate(const FootstepPlan& plan) const;

    const LipmWalkOptions& options() const { return options_; }
    const Lipm& lipm() const { return lipm_; }
    const FootPlacementLaw& law() const { return law_; }

private:
    LipmWalkOptions options_;
    Lipm lipm_;
    FootPlacementLaw law_;
};

/// The throwing step of the 2012 first pitch as a walking pattern, with the foothold kept exactly
/// (FootholdMode::Plan whatever options.footholds says): feet at (0, +-w/2), weight shift, single support on the
/// other foot while `side` steps `forward` metres, then rest between the feet.
/// \param[in] options generator options. \param[in] footSeparation w [m]. \param[in] forward [m] (0.10, seed 002
/// Fig. 12). \param[in] side the stepping foot (the left, for a right-handed throw).
WalkingPattern generateThrowingStep(const LipmWalkOptions& options, double footSeparation, double forward = 0.10,
                                    Side side = Side::Left);

/// Check that every foot in contact stays within the leg's reach and that landings do not cross the feet.
/// \throws WalkingInputError naming `steps[k]`.
void checkReach(const WalkingPattern& pattern, const LegGeometry& leg, double minFootSeparation);

}  // namespace throwkit::walking
