// throwkit::walking -- 3D-LIPM walking pattern generation (Kajita et al. 2001 §4, corrected as in
// docs/walking-math.md §2.3-2.4; fixed footholds by the DCM backward recursion).
#include <throwkit/walking/lipm_walk.hpp>

#include "checks.hpp"
#include "timeline.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace throwkit::walking
{

namespace
{

Eigen::Matrix2d rotation(double yaw)
{
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
}

/// Targets (x_d, v_d) and (y_d, v_yd) at the end of one single support, in that support's frame.
struct StepTargets
{
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// Steady-gait targets (walking-math §2.2) for the nominal step from `support` to `landing`, expressed in the
/// support's frame: sagittal (X, V) for the step length, lateral (+-y_d, +-v_yd) towards the landing side.
StepTargets steadyTargets(const Lipm& lipm, const LipmWalkOptions& o, const Footstep& support,
                          const Footstep& landing, bool mirrorLateral)
{
    const Eigen::Vector2d d = rotation(support.yaw).transpose() * (landing.position() - support.position());
    const SteadyGait gait = steadyGait(lipm, std::abs(d.x()), std::abs(d.y()), o.singleSupport, o.doubleSupport);
    const double sx = d.x() >= 0.0 ? 1.0 : -1.0;
    // The CoM passes on the landing's side of the support foot and leaves it moving towards the landing.
    double sy = landing.side == Side::Left ? 1.0 : -1.0;
    if (mirrorLateral)
    {
        sy = -sy;
    }
    StepTargets t;
    t.position << sx * gait.halfStride, sy * gait.lateralEnd;
    t.velocity << sx * gait.speed, sy * gait.lateralEndSpeed;
    return t;
}

ComState endOf(const SegmentedComTrajectory& helper, const ComSegment& segment)
{
    ComState s;
    helper.evaluateSegment(segment, segment.duration, s);
    return s;
}

ComState restAt(const Eigen::Vector2d& position)
{
    ComState s;
    s.position = position;
    s.zmp = position;
    return s;
}

}  // namespace

LipmWalkGenerator::LipmWalkGenerator(const LipmWalkOptions& options)
    : options_(options),
      lipm_(options.comHeight, options.gravity),
      law_(lipm_, options.singleSupport, options.positionWeight, options.speedWeight)
{
    detail::requireNonNegative("doubleSupport", options.doubleSupport);
    detail::requirePositive("startDuration", options.startDuration);
    detail::requirePositive("stopDuration", options.stopDuration);
    detail::requireNonNegative("settleDuration", options.settleDuration);
    detail::requireNonNegative("stepHeight", options.stepHeight);
    detail::requirePositive("foot.length", options.foot.length);
    detail::requirePositive("foot.width", options.foot.width);
    detail::requireNonNegative("zmpTravel", options.zmpTravel);
    if (options.zmpTravel > 0.5 * options.foot.length)
    {
        throw WalkingInputError("zmpTravel must be <= foot.length/2 = " +
                                detail::formatNumber(0.5 * options.foot.length) + " m (got " +
                                detail::formatNumber(options.zmpTravel) + ")");
    }
    detail::requireFinite("leg.length", options.leg.length);
    detail::requireNonNegative("leg.ankleHeight", options.leg.ankleHeight);
    detail::requireNonNegative("leg.hipHalfWidth", options.leg.hipHalfWidth);
    detail::requireNonNegative("minFootSeparation", options.minFootSeparation);
}

WalkingPattern LipmWalkGenerator::generate(const FootstepPlan& plan) const
{
    validatePlan(plan);
    const LipmWalkOptions& o = options_;
    const std::size_t n = plan.steps.size();
    const double omega = lipm_.omega();
    const double tc = lipm_.timeConstant();
    const Eigen::Vector2d stanceMid = 0.5 * (plan.stanceLeft.position() + plan.stanceRight.position());

    SegmentedComTrajectory helper(omega, {});
    std::vector<ComSegment> segments;
    segments.reserve(2 * n + 3);
    std::vector<double> swingBegin(n, 0.0);

    FootstepPlan footholds;
    footholds.stanceLeft = plan.stanceLeft;
    footholds.stanceRight = plan.stanceRight;
    footholds.steps = plan.steps;  // overwritten by the law's landings in FootholdMode::Law

    double t = o.startDuration;
    ComState first;  // state at the start of the first single support
    ComState last;   // state at the end of the last single support

    if (o.footholds == FootholdMode::Law)
    {
        // ---- Start: the first single support begins on the stance foot with c - T_c c' = stance midpoint
        // ("reverse capture point"), at the speed minimising the eq. 42 cost N of the first step:
        // x_i = zeta + T_c v_i gives x_f = C zeta + T_c e v_i, v_f = (S/T_c) zeta + e v_i with e = C + S
        // (eq. 41), so dN/dv_i = 0 yields v_i = [a T_c (x_d - C zeta) + b (v_d - (S/T_c) zeta)] / (e (a T_c^2 + b)).
        const Footstep& f0 = plan.support(0);
        const Eigen::Matrix2d r0 = rotation(f0.yaw);
        const StepTargets target0 = steadyTargets(lipm_, o, f0, plan.steps[0], false);
        const Eigen::Vector2d zeta = r0.transpose() * (stanceMid - f0.position());
        const double c = std::cosh(o.singleSupport / tc);
        const double s = std::sinh(o.singleSupport / tc);
        const double e = c + s;
        const double a = o.positionWeight;
        const double b = o.speedWeight;
        Eigen::Vector2d vLocal;
        for (int k = 0; k < 2; ++k)
        {
            vLocal[k] = (a * tc * (target0.position[k] - c * zeta[k]) + b * (target0.velocity[k] - s / tc * zeta[k])) /
                        (e * (a * tc * tc + b));
        }
        const Eigen::Vector2d xLocal = zeta + tc * vLocal;
        first.position = f0.position() + r0 * xLocal;
        first.velocity = r0 * vLocal;
        first.zmp = f0.position();
        first.acceleration = omega * omega * (first.position - first.zmp);

        // ---- Steps: single support on F_j with the ZMP at its centre (Kajita eqs. 20-21), the landing F_{j+1}
        // from the corrected eq. 42 in the frame of F_{j+1} and eq. 43 in world coordinates, then the
        // constant-speed double support.
        Eigen::Vector2d c0 = first.position;
        Eigen::Vector2d v0 = first.velocity;
        Footstep support = f0;
        for (std::size_t j = 0; j < n; ++j)
        {
            swingBegin[j] = t;
            const ComSegment ss = SegmentedComTrajectory::lipmSegment(t, o.singleSupport, c0, v0, support.position(),
                                                                      Eigen::Vector2d::Zero());
            segments.push_back(ss);
            t += o.singleSupport;
            const ComState end = endOf(helper, ss);

            // Targets of the next single support (on the landing), from the nominal plan; after the last
            // landing, those of a virtual next step mirroring the last one (the walk "would continue").
            const Footstep& nominal = plan.steps[j];
            StepTargets next;
            if (j + 1 < n)
            {
                next = steadyTargets(lipm_, o, nominal, plan.steps[j + 1], false);
            }
            else
            {
                next = steadyTargets(lipm_, o, plan.support(j), nominal, true);
            }
            const Eigen::Matrix2d r1 = rotation(nominal.yaw);
            const Eigen::Vector2d carried = r1.transpose() * end.velocity;  // v_f^(1) in the new frame
            Eigen::Vector2d xi2;
            for (int k = 0; k < 2; ++k)
            {
                xi2[k] = law_.initialPosition(next.position[k], next.velocity[k], carried[k]);
            }
            // Eq. 43 in world coordinates: landing = (x_f^(1) + v_f^(1) T_dbl) - R x_i^(2).
            const Eigen::Vector2d comAtExchange = end.position + end.velocity * o.doubleSupport;
            Footstep landing = nominal;
            const Eigen::Vector2d p = comAtExchange - r1 * xi2;
            landing.x = p.x();
            landing.y = p.y();
            footholds.steps[j] = landing;

            if (j + 1 < n)
            {
                if (o.doubleSupport > 0.0)
                {
                    // Kajita Fig. 6: D -> D' at constant speed; the ZMP is the CoM (c'' = 0).
                    segments.push_back(SegmentedComTrajectory::lipmSegment(t, o.doubleSupport, end.position,
                                                                           end.velocity, end.position,
                                                                           end.velocity));
                    t += o.doubleSupport;
                }
                c0 = comAtExchange;
                v0 = end.velocity;
                support = landing;
            }
            else
            {
                last = end;
            }
        }
    }
    else
    {
        // ---- Fixed footholds: ZMP on each sole (heel to toe over 2 zmpTravel, Erbatur & Kurt Fig. 3), linear
        // between soles in double support; xi' = (xi - p)/T_c integrated backwards from xi = midpoint of the
        // final feet (bounded solution), the CoM forwards from the reverse-capture start.
        struct ZmpPiece
        {
            double begin;
            double duration;
            Eigen::Vector2d p0;
            Eigen::Vector2d rate;
            Eigen::Vector2d xiBegin;
        };
        std::vector<ZmpPiece> pieces;
        pieces.reserve(2 * n);
        for (std::size_t j = 0; j < n; ++j)
        {
            const Footstep& support = plan.support(j);
            const Eigen::Vector2d axis(std::cos(support.yaw), std::sin(support.yaw));
            const Eigen::Vector2d heel = support.position() - o.zmpTravel * axis;
            const Eigen::Vector2d toe = support.position() + o.zmpTravel * axis;
            swingBegin[j] = t;
            pieces.push_back({t, o.singleSupport, heel, (toe - heel) / o.singleSupport, Eigen::Vector2d::Zero()});
            t += o.singleSupport;
            if (j + 1 < n && o.doubleSupport > 0.0)
            {
                const Footstep& nextSupport = plan.steps[j];
                const Eigen::Vector2d nextAxis(std::cos(nextSupport.yaw), std::sin(nextSupport.yaw));
                const Eigen::Vector2d nextHeel = nextSupport.position() - o.zmpTravel * nextAxis;
                pieces.push_back({t, o.doubleSupport, toe, (nextHeel - toe) / o.doubleSupport,
                                  Eigen::Vector2d::Zero()});
                t += o.doubleSupport;
            }
        }
        const Eigen::Vector2d finalMid = 0.5 * (plan.steps[n - 1].position() + plan.support(n - 1).position());
        // Backward: with eta = xi - p - rate T_c, eta' = eta / T_c, so xi(0) = p0 + rate T_c + eta(T) e^{-T/T_c}.
        Eigen::Vector2d xi = finalMid;
        for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
        {
            const Eigen::Vector2d etaEnd = xi - it->p0 - it->rate * (it->duration + tc);
            it->xiBegin = it->p0 + it->rate * tc + etaEnd * std::exp(-omega * it->duration);
            xi = it->xiBegin;
        }
        // Forward: c' = (xi - c)/T_c is stable; each piece restarts from the backward xi so rounding cannot grow.
        Eigen::Vector2d c = 0.5 * (stanceMid + pieces.front().xiBegin);  // 2c - xi = stance midpoint
        for (std::size_t i = 0; i < pieces.size(); ++i)
        {
            const ZmpPiece& piece = pieces[i];
            const Eigen::Vector2d v = omega * (piece.xiBegin - c);
            const ComSegment seg = SegmentedComTrajectory::lipmSegment(piece.begin, piece.duration, c, v, piece.p0,
                                                                       piece.rate);
            segments.push_back(seg);
            if (i == 0)
            {
                helper.evaluateSegment(seg, 0.0, first);
            }
            const ComState end = endOf(helper, seg);
            c = end.position;
            if (i + 1 == pieces.size())
            {
                last = end;
                last.velocity = omega * (finalMid - c);  // xi = finalMid exactly at the end
                last.acceleration = omega * omega * (c - end.zmp);
            }
        }
    }

    // ---- Start segment: quintic from rest at the stance midpoint (ZMP = CoM) to the first single support.
    segments.insert(segments.begin(),
                    SegmentedComTrajectory::quinticSegment(0.0, o.startDuration, restAt(stanceMid), first));

    // ---- Stop: quintic to rest at the capture point, then (if it is not already there) a rest-to-rest shift to
    // the midpoint of the final feet.
    const Eigen::Vector2d capture = last.position + tc * last.velocity;
    segments.push_back(SegmentedComTrajectory::quinticSegment(t, o.stopDuration, last, restAt(capture)));
    t += o.stopDuration;
    const Eigen::Vector2d finalMid =
        0.5 * (footholds.steps[n - 1].position() + footholds.support(n - 1).position());
    if (o.settleDuration > 0.0 && (finalMid - capture).norm() > 1e-12)
    {
        segments.push_back(
            SegmentedComTrajectory::quinticSegment(t, o.settleDuration, restAt(capture), restAt(finalMid)));
        t += o.settleDuration;
    }

    std::vector<FootInterval> left;
    std::vector<FootInterval> right;
    std::vector<PhaseInterval> phases;
    detail::buildTimelines(footholds, swingBegin, o.singleSupport, t, o.stepHeight, left, right, phases);
    auto com = std::make_shared<SegmentedComTrajectory>(omega, std::move(segments));
    WalkingPattern pattern(std::move(com), o.comHeight, omega, std::move(footholds), std::move(left),
                           std::move(right), std::move(phases), o.foot);
    checkReach(pattern, o.leg, o.minFootSeparation);
    return pattern;
}

WalkingPattern generateThrowingStep(const LipmWalkOptions& options, double footSeparation, double forward,
                                    Side side)
{
    LipmWalkOptions o = options;
    o.footholds = FootholdMode::Plan;
    return LipmWalkGenerator(o).generate(makeThrowingStepPlan(footSeparation, forward, side));
}

void checkReach(const WalkingPattern& pattern, const LegGeometry& leg, double minFootSeparation)
{
    const FootstepPlan& f = pattern.footholds();
    for (std::size_t k = 0; k < f.steps.size(); ++k)
    {
        const Footstep& support = f.support(k);
        const Footstep& landing = f.steps[k];
        const Eigen::Vector2d local = rotation(support.yaw).transpose() * (landing.position() - support.position());
        const double sideways = landing.side == Side::Left ? local.y() : -local.y();
        if (sideways < minFootSeparation)
        {
            throw WalkingInputError("steps[" + std::to_string(k) + "]: the " + toString(landing.side) +
                                    " foot lands " + detail::formatNumber(sideways) + " m on its side of the " +
                                    toString(support.side) + " foot (need >= " +
                                    detail::formatNumber(minFootSeparation) + " m; the feet would cross)");
        }
    }
    if (leg.length <= 0.0)
    {
        return;
    }
    const double drop = pattern.comHeight() - leg.ankleHeight;
    if (drop >= leg.length)
    {
        throw WalkingInputError("leg.length: the hip (at z_c = " + detail::formatNumber(pattern.comHeight()) +
                                " m) is out of reach of an ankle " + detail::formatNumber(leg.ankleHeight) +
                                " m above the sole with a " + detail::formatNumber(leg.length) + " m leg");
    }
    const double reach = std::sqrt(leg.length * leg.length - drop * drop);  // horizontal hip-to-ankle reach
    for (int side = 0; side < 2; ++side)
    {
        const Side s = side == 0 ? Side::Left : Side::Right;
        const double lateral = s == Side::Left ? leg.hipHalfWidth : -leg.hipHalfWidth;
        for (const FootInterval& interval : pattern.footTimeline(s))
        {
            if (interval.swing)
            {
                continue;
            }
            const Footstep& foot = interval.to;
            const Eigen::Vector2d hipOffset = rotation(foot.yaw) * Eigen::Vector2d(0.0, lateral);
            constexpr int kChecks = 16;
            for (int i = 0; i <= kChecks; ++i)
            {
                const double time = interval.begin + (interval.end - interval.begin) * i / kChecks;
                ComState c;
                pattern.com().evaluate(time, c);
                const double distance = (c.position + hipOffset - foot.position()).norm();
                if (distance > reach + 1e-12)
                {
                    const std::string which =
                        interval.step < 0 ? std::string("stance.") + toString(s) : "steps[" + std::to_string(interval.step) + "]";
                    throw WalkingInputError(which + ": the " + toString(s) + " foot at (" +
                                            detail::formatNumber(foot.x) + ", " + detail::formatNumber(foot.y) +
                                            ") is " + detail::formatNumber(distance) + " m from its hip at t = " +
                                            detail::formatNumber(time) + " s, beyond the leg reach of " +
                                            detail::formatNumber(reach) + " m (leg " +
                                            detail::formatNumber(leg.length) + " m, hip " +
                                            detail::formatNumber(drop) + " m above the ankle)");
                }
            }
        }
    }
}

}  // namespace throwkit::walking
