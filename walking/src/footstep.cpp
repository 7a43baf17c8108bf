// throwkit::walking -- footstep plans.
#include <throwkit/walking/footstep.hpp>

#include "checks.hpp"

#include <cmath>
#include <string>

namespace throwkit::walking
{

const char* toString(Side side) { return side == Side::Left ? "left" : "right"; }

const char* toString(ContactPhase phase)
{
    switch (phase)
    {
        case ContactPhase::Left:
            return "left";
        case ContactPhase::Right:
            return "right";
        case ContactPhase::Double:
        default:
            return "double";
    }
}

const Footstep& FootstepPlan::support(std::size_t k) const
{
    if (k == 0)
    {
        return stance(opposite(steps.at(0).side));
    }
    return steps.at(k - 1);
}

const Footstep& FootstepPlan::liftOff(std::size_t k) const
{
    if (k < 2)
    {
        return stance(steps.at(k).side);
    }
    return steps.at(k - 2);
}

namespace
{

void checkFoot(const Footstep& foot, const std::string& name)
{
    detail::requireFinite(name + ".x", foot.x);
    detail::requireFinite(name + ".y", foot.y);
    detail::requireFinite(name + ".yaw", foot.yaw);
}

}  // namespace

void validatePlan(const FootstepPlan& plan)
{
    checkFoot(plan.stanceLeft, "stance.left");
    checkFoot(plan.stanceRight, "stance.right");
    if (plan.stanceLeft.side != Side::Left || plan.stanceRight.side != Side::Right)
    {
        throw WalkingInputError("stance: stance.left must be the left foot and stance.right the right foot");
    }
    if (plan.steps.empty())
    {
        throw WalkingInputError("steps: the plan has no steps (need at least one)");
    }
    for (std::size_t k = 0; k < plan.steps.size(); ++k)
    {
        const std::string name = "steps[" + std::to_string(k) + "]";
        checkFoot(plan.steps[k], name);
        if (k > 0 && plan.steps[k].side == plan.steps[k - 1].side)
        {
            throw WalkingInputError(name + ".side: sides must alternate (steps[" + std::to_string(k - 1) +
                                    "] is also " + toString(plan.steps[k].side) + ")");
        }
    }
}

FootstepPlan makeTurningPlan(int steps, double stepLength, double footSeparation, double turnPerStep,
                             Side firstSwing)
{
    if (steps < 1)
    {
        throw WalkingInputError("steps must be >= 1 (got " + std::to_string(steps) + ")");
    }
    detail::requireNonNegative("stepLength", stepLength);
    detail::requirePositive("footSeparation", footSeparation);
    detail::requireFinite("turnPerStep", turnPerStep);
    if (std::abs(turnPerStep) > 0.5 * detail::kPi)
    {
        throw WalkingInputError("turnPerStep must be within +-pi/2 rad (+-90 deg) per step (got " +
                                detail::formatNumber(turnPerStep) + " rad)");
    }
    FootstepPlan plan;
    plan.stanceLeft = {0.0, 0.5 * footSeparation, 0.0, Side::Left};
    plan.stanceRight = {0.0, -0.5 * footSeparation, 0.0, Side::Right};
    plan.steps.reserve(static_cast<std::size_t>(steps));
    Footstep support = plan.stance(opposite(firstSwing));
    Side swing = firstSwing;
    for (int j = 0; j < steps; ++j)
    {
        // Kajita 2001 §4.3: the frame of support j is rotated by j * turn; the landing sits at (s, +-w) in it.
        const double heading = j * turnPerStep;
        const double lateral = swing == Side::Left ? footSeparation : -footSeparation;
        Footstep next;
        next.x = support.x + std::cos(heading) * stepLength - std::sin(heading) * lateral;
        next.y = support.y + std::sin(heading) * stepLength + std::cos(heading) * lateral;
        next.yaw = (j + 1) * turnPerStep;
        next.side = swing;
        plan.steps.push_back(next);
        support = next;
        swing = opposite(swing);
    }
    return plan;
}

FootstepPlan makeStraightPlan(int steps, double stepLength, double footSeparation, Side firstSwing)
{
    return makeTurningPlan(steps, stepLength, footSeparation, 0.0, firstSwing);
}

FootstepPlan makeThrowingStepPlan(double footSeparation, double forward, Side side)
{
    detail::requirePositive("footSeparation", footSeparation);
    detail::requireFinite("forward", forward);
    FootstepPlan plan;
    plan.stanceLeft = {0.0, 0.5 * footSeparation, 0.0, Side::Left};
    plan.stanceRight = {0.0, -0.5 * footSeparation, 0.0, Side::Right};
    Footstep step = plan.stance(side);
    step.x += forward;  // seed 002 §V: "stepped forward 10cm with the left"
    plan.steps.push_back(step);
    return plan;
}

}  // namespace throwkit::walking
