// Whole-body throws: the arm-and-waist plan of planThrow() carried by a leaning (and optionally stepping) pelvis,
// legs solved by the stance, checks on the floating base.
#include <throwkit/planners/whole_body.hpp>

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace throwkit::planners
{
namespace
{

using Clock = std::chrono::steady_clock;

/// Minimum-jerk blend 10u^3 - 15u^4 + 6u^5 on [0, 1], clamped (zero velocity and acceleration at both ends;
/// Flash & Hogan 1985).
double blend(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10 - 15 * u + 6 * u * u);
}

/// Forward pitch of the pelvis over time: upright -> -back (wind-up) over [a, b], -back -> +forward over [b, c]
/// (the release at the middle, where the pitch rate peaks), +forward -> upright over [c, d].
struct Lean
{
    double a = 0, b = 0, c = 0, d = 0, back = 0, forward = 0, rise = 0;
    double at(double t) const
    {
        if (t <= b)
            return b > a ? -back * blend((t - a) / (b - a)) : -back;
        if (t <= c)
            return -back + (forward + back) * blend((t - b) / (c - b));
        return d > c ? forward * (1 - blend((t - c) / (d - c))) : forward;
    }
    /// Pelvis height offset: 0 -> -rise over the wind-up, back to 0 over the lean.
    double height(double t) const
    {
        if (t <= b)
            return b > a ? -rise * blend((t - a) / (b - a)) : -rise;
        return -rise * (1 - blend((t - b) / (c - b)));
    }
};

std::string fmt(double v, int precision = 2)
{
    std::ostringstream s;
    s.precision(precision);
    s << std::fixed << v;
    return s.str();
}

/// Joints on the paths from the root to the soles.
std::vector<bool> legMask(const robots::Model& model, const robots::Feet& feet)
{
    std::vector<bool> leg(static_cast<size_t>(model.nq), false);
    for (int s = 0; s < 2; ++s)
        for (int l = feet.soleLink(s); l > 0; l = model.links[static_cast<size_t>(l)].parent)
        {
            const auto& j = model.joints[static_cast<size_t>(l)];
            if (j.qIndex >= 0)
                leg[static_cast<size_t>(j.qIndex)] = true;
        }
    return leg;
}

}  // namespace

/// The limit a failed check names (the first that fails, in the order of plan.json).
std::string describeFailedCheck(const PlanChecks& c)
{
    if (!c.selfCollisionFree)
        return "self-collision (" + std::to_string(c.collidingSamples) + " samples)";
    if (!c.withinPositionLimits)
        return "position limits";
    if (c.maxVelocityRatio > 1.0)
        return "velocity of " + c.maxVelocityJoint + " (" + fmt(c.maxVelocityRatio) + " x its limit)";
    if (c.maxTorqueRatio > 1.0)
        return "torque of " + c.maxTorqueJoint + " (" + fmt(c.maxTorqueRatio) + " x its limit)";
    if (!(c.zmpMinMargin >= 0.0))
        return "balance (ZMP " + fmt(-c.zmpMinMargin * 1000, 0) + " mm outside the support polygon)";
    if (!(c.comMinMargin >= 0.0))
        return "balance (CoM " + fmt(-c.comMinMargin * 1000, 0) + " mm outside the support polygon)";
    return "";
}

PlanChecks computeWholeBodyChecks(const robots::Model& model, const collision::CollisionModel& cm,
                                  const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                                  const std::vector<robots::Transform>& bases,
                                  const std::vector<robots::Contacts>& contacts, int eeLink, double ballMass,
                                  int carryUntil, double* legTorqueRatio, std::string* legTorqueJoint,
                                  std::vector<SampleDynamics>* samples)
{
    if (samples)
        samples->clear();
    PlanChecks c;
    c.selfCollisionFree = true;
    c.withinPositionLimits = true;
    c.zmpMinMargin = std::numeric_limits<double>::infinity();
    c.comMinMargin = std::numeric_limits<double>::infinity();
    // A model without soles (an arm on a fixed base) gets the joint torques of the root-held model and no balance.
    const bool biped = model.linkIndex("left_sole") > 0 && model.linkIndex("right_sole") > 0;
    const robots::Feet feet = biped ? robots::Feet(model) : robots::Feet();
    const std::vector<bool> leg = biped ? legMask(model, feet) : std::vector<bool>(static_cast<size_t>(model.nq), false);
    for (int k = 0; k < model.nq; ++k)
        if (model.effortLimits[k] > 0)
            c.torqueJoints.push_back(model.qName(k));
    std::unique_ptr<robots::ContactDynamics> dyn;
    if (biped)
        dyn = std::make_unique<robots::ContactDynamics>(model, feet);
    robots::BalanceState bs;
    robots::Data kin(model);
    collision::CollisionData cd(cm);
    const std::vector<robots::BaseMotion> bm = baseMotionFromSamples(times, bases);
    const int n = static_cast<int>(q.size());
    Eigen::VectorXd v(model.nq), a(model.nq), tau(model.nq);
    double legRatio = 0;
    std::string legJoint;
    std::vector<robots::PointMass> carried;
    auto keepPeak = [&](double r, int k, double& peak, std::string& joint) {
        if (r > peak)
        {
            peak = r;
            joint = model.qName(k);
        }
    };
    for (int i = 0; i < n; ++i)
    {
        const Eigen::VectorXd& qi = q[static_cast<size_t>(i)];
        for (int k = 0; k < model.nq; ++k)
            if (qi[k] < model.lowerLimits[k] - 1e-9 || qi[k] > model.upperLimits[k] + 1e-9)
                c.withinPositionLimits = false;
        robots::forwardKinematics(model, kin, qi, bases[static_cast<size_t>(i)]);
        if (collision::check(cm, cd, kin) != collision::Verdict::Free)
        {
            c.selfCollisionFree = false;
            ++c.collidingSamples;
        }
        // Central differences (one-sided velocity and zero acceleration at the ends, where the motion rests).
        const int ia = std::max(0, i - 1), ib = std::min(n - 1, i + 1);
        const double ta = times[static_cast<size_t>(ia)], tb = times[static_cast<size_t>(ib)];
        const double ti = times[static_cast<size_t>(i)];
        v = (q[static_cast<size_t>(ib)] - q[static_cast<size_t>(ia)]) / (tb - ta);
        if (i > 0 && i < n - 1)
            a = 2.0 * ((q[static_cast<size_t>(ib)] - qi) / (tb - ti) - (qi - q[static_cast<size_t>(ia)]) / (ti - ta)) /
                (tb - ta);
        else
            a.setZero();
        for (int k = 0; k < model.nq; ++k)
            if (model.velocityLimits[k] > 0)
                keepPeak(std::fabs(v[k]) / model.velocityLimits[k], k, c.maxVelocityRatio, c.maxVelocityJoint);
        carried.clear();
        if (i <= carryUntil && ballMass > 0)
            carried.push_back({eeLink, Eigen::Vector3d::Zero(), ballMass});
        if (!biped)
            robots::rneaFloating(model, kin, bm[static_cast<size_t>(i)], v, a, tau, Eigen::Vector3d(0, 0, -9.81), carried);
        else
        {
            try
            {
                dyn->compute(kin, bm[static_cast<size_t>(i)], v, a, contacts[static_cast<size_t>(i)], tau, bs, carried);
            }
            catch (const InputError&)
            {
                // The motion would need the ground to pull (f_z <= 0): no ZMP exists, balance is lost.
                c.zmpMinMargin = -std::numeric_limits<double>::infinity();
                if (samples)
                {
                    SampleDynamics& sd = samples->emplace_back();
                    sd.velocity = v;
                    sd.torque = Eigen::VectorXd::Constant(model.nq, std::numeric_limits<double>::quiet_NaN());
                    sd.com = robots::centerOfMass(model, kin, carried);
                    sd.zmp = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
                    sd.zmpMargin = -std::numeric_limits<double>::infinity();
                    sd.comMargin = std::numeric_limits<double>::quiet_NaN();
                }
                continue;
            }
        }
        for (int k = 0; k < model.nq; ++k)
            if (model.effortLimits[k] > 0)
            {
                const double r = std::fabs(tau[k]) / model.effortLimits[k];
                keepPeak(r, k, c.maxTorqueRatio, c.maxTorqueJoint);
                if (leg[static_cast<size_t>(k)])
                    keepPeak(r, k, legRatio, legJoint);
            }
        if (biped)
        {
            c.zmpMinMargin = std::min(c.zmpMinMargin, bs.zmpMargin);
            c.comMinMargin = std::min(c.comMinMargin, bs.comMargin);
        }
        if (samples)
        {
            SampleDynamics& sd = samples->emplace_back();
            sd.velocity = v;
            sd.torque = tau;
            if (biped)
            {
                sd.com = bs.com;
                sd.zmp = bs.zmp;
                sd.zmpMargin = bs.zmpMargin;
                sd.comMargin = bs.comMargin;
                sd.support = bs.polygon;
            }
            else
            {
                sd.com = robots::centerOfMass(model, kin, carried);
                sd.zmpMargin = sd.comMargin = std::numeric_limits<double>::quiet_NaN();
            }
        }
    }
    if (!biped)
    {
        c.zmpMinMargin = std::numeric_limits<double>::quiet_NaN();
        c.comMinMargin = std::numeric_limits<double>::quiet_NaN();
    }
    if (legTorqueRatio)
        *legTorqueRatio = legRatio;
    if (legTorqueJoint)
        *legTorqueJoint = legJoint;
    return c;
}

namespace
{
WholeBodyPlan planOnce(const robots::Model& model, const collision::CollisionModel& cm,
                       const srm::SparseReachableMap& map, const ThrowRequest& req, const WholeBodyOptions& o)
{
    const auto t0 = Clock::now();
    if (req.hasTarget)
        throw InputError("--target: planOnce takes a release velocity (target mode: planWithReplansAndTarget)");
    if (!(req.speed > 0) || !std::isfinite(req.speed))
        throw InputError("--speed: give a positive release speed in m/s");
    if (!(o.leanDuration > 0) || !(o.windUpDuration >= 0) || !(o.returnDuration > 0) || !std::isfinite(o.leanForward) ||
        !std::isfinite(o.leanBack))
        throw InputError("whole-body lean: durations must be positive and angles finite");
    const int ee = model.linkIndex(req.ee);
    if (ee < 0)
        throw InputError("--ee: unknown link '" + req.ee + "'");
    const robots::WholeBodyIk wb(model);
    const Eigen::VectorXd home = model.homeConfiguration();
    const StandingStance st = standingStance(model, home);
    const Eigen::Vector3d hip = 0.5 * (wb.leg(0).hipPoint() + wb.leg(1).hipPoint());  // root frame
    SteppingStance stance;
    double stanceRelease = 0;
    if (o.step)
    {
        stance = planSteppingStance(model, wb, home, o.stepOptions);
        if (std::isfinite(o.stepReleaseOffset))
            stanceRelease = std::clamp(stance.singleSupportEnd + o.stepReleaseOffset, 0.0, stance.samples.back().t);
        else
        {
            // The best moment of the step: the largest pelvis velocity along the release direction.
            const Eigen::Vector3d u = releaseDirection(req.elevation, req.azimuth);
            double bestAlong = -std::numeric_limits<double>::infinity();
            for (size_t k = 1; k + 1 < stance.samples.size(); ++k)
            {
                const double along = u.dot(stance.samples[k + 1].pelvis.translation -
                                           stance.samples[k - 1].pelvis.translation) *
                                     (0.5 * o.stepOptions.rateHz);
                if (along > bestAlong)
                {
                    bestAlong = along;
                    stanceRelease = stance.samples[k].t;
                }
            }
        }
    }
    const double dt = 1.0 / req.rateHz;
    const Eigen::Vector3d V = req.speed * releaseDirection(req.elevation, req.azimuth);

    WholeBodyPlan best;
    double bestErr = std::numeric_limits<double>::infinity();
    // What the arm must add, world frame. First guess: V minus the pelvis translation's velocity at the release
    // (exact for a translation: the rise peaks at 1.875 rise / leanDuration, the quintic's peak rate; the step's
    // pelvis velocity from the stance samples); the rotation's share is found by the iterations.
    auto pelvisVelocityAt = [&](double stanceTime) {
        Eigen::Vector3d v(0, 0, 1.875 * o.rise / o.leanDuration);
        if (o.step)
        {
            const size_t k = static_cast<size_t>(std::clamp(std::lround(stanceTime * o.stepOptions.rateHz), 1L,
                                                            static_cast<long>(stance.samples.size()) - 2));
            v += (stance.samples[k + 1].pelvis.translation - stance.samples[k - 1].pelvis.translation) *
                 (0.5 * o.stepOptions.rateHz);
        }
        return v;
    };
    Eigen::Vector3d armWorld = V - pelvisVelocityAt(stanceRelease);
    // Candidate release instants within the step (searched when the offset is not given): the instant of the
    // largest pelvis velocity along the release and offsets from the landing over the late swing and the
    // double support after it.
    const bool searchRelease = o.step && o.stepReleaseSearch && !std::isfinite(o.stepReleaseOffset);
    std::vector<double> candidates;
    std::vector<std::pair<double, double>> releaseSearch;
    if (searchRelease)
    {
        candidates.push_back(stanceRelease);
        for (double off : {-0.15, -0.1, -0.05, 0.0, 0.05, 0.1})
        {
            const double c = std::clamp(stance.singleSupportEnd + off, 0.0, stance.samples.back().t);
            if (std::fabs(c - stanceRelease) > 0.02)
                candidates.push_back(c);
        }
    }
    const double leanAtRelease = 0.5 * (o.leanForward - o.leanBack);
    const Eigen::Matrix3d Rr = Eigen::AngleAxisd(leanAtRelease, Eigen::Vector3d::UnitY()).toRotationMatrix();
    robots::Data d(model);
    // ---- compose an arm plan with the pelvis motion (release at stance time `stanceRelease` of the step) ---
    auto compose = [&](const ThrowPlan& arm, double at, WholeBodyPlan& wp, int& release) {
        const int r0 = arm.release.sample;
        const double tr0 = arm.times[static_cast<size_t>(r0)];
        const double before = std::max(0.5 * o.leanDuration + o.windUpDuration, o.step ? at : 0.0);
        const double after = std::max(0.5 * o.leanDuration + o.returnDuration,
                                      o.step ? stance.samples.back().t - at : 0.0);
        const int pre = std::max(0, static_cast<int>(std::ceil((before - tr0) / dt - 1e-9)));
        const int post =
            std::max(0, static_cast<int>(std::ceil((after - (arm.times.back() - tr0)) / dt - 1e-9)));
        ThrowPlan& p = wp.plan;
        p = arm;
        p.q.clear();
        p.times.clear();
        for (int i = 0; i < pre; ++i)
            p.q.push_back(arm.q.front());
        for (const auto& qi : arm.q)
            p.q.push_back(qi);
        for (int i = 0; i < post; ++i)
            p.q.push_back(arm.q.back());
        const size_t n = p.q.size();
        for (size_t i = 0; i < n; ++i)
            p.times.push_back(static_cast<double>(i) * dt);
        p.throwStart += pre;
        p.throwEnd += pre;
        p.holdStart += pre;
        p.holdEnd += pre;
        release = r0 + pre;
        const double tr = p.times[static_cast<size_t>(release)];
        Lean lean;
        lean.b = tr - 0.5 * o.leanDuration;
        lean.c = tr + 0.5 * o.leanDuration;
        lean.a = std::max(0.0, lean.b - o.windUpDuration);
        lean.d = lean.c + o.returnDuration;
        lean.back = o.leanBack;
        lean.forward = o.leanForward;
        lean.rise = o.rise;
        p.bases.resize(n);
        wp.contacts.resize(n);
        Eigen::Vector2d comShift = Eigen::Vector2d::Zero();
        for (size_t i = 0; i < n; ++i)
        {
            const double t = p.times[i];
            robots::Transform pelvisRef = st.pelvis, L = st.leftSole, R = st.rightSole;
            Eigen::Vector3d comRef = st.com;
            robots::Contacts contacts;
            if (o.step)
            {
                const double s = t - tr + at;
                const size_t k = static_cast<size_t>(
                    std::clamp(std::lround(s * o.stepOptions.rateHz), 0L, static_cast<long>(stance.samples.size()) - 1));
                const StanceSample& ss = stance.samples[k];
                pelvisRef = ss.pelvis;
                L = ss.leftSole;
                R = ss.rightSole;
                comRef = ss.comReference;
                contacts = ss.contacts;
            }
            wp.contacts[i] = contacts;
            robots::Transform pelvis;
            pelvis.rotation = Eigen::AngleAxisd(lean.at(t), Eigen::Vector3d::UnitY()).toRotationMatrix();
            // Pitch about the hip line: the hip point stays where the reference pelvis puts it.
            pelvis.translation = pelvisRef.act(hip) - pelvis.rotation * hip;
            pelvis.translation.z() += lean.height(t);
            Eigen::VectorXd& qi = p.q[i];
            try
            {
                if (o.comHold > 0)
                {
                    // Fixed point on the horizontal pelvis shift that puts the CoM over its reference; warm-started
                    // from the previous sample's shift.
                    Eigen::Vector2d shift = comShift;
                    for (int k = 0; k < 30; ++k)
                    {
                        robots::Transform trial = pelvis;
                        trial.translation.head<2>() += shift;
                        wb.solve(trial, L, R, qi, d);
                        robots::forwardKinematics(model, d, qi, trial);
                        const Eigen::Vector2d err = comRef.head<2>() - robots::centerOfMass(model, d).head<2>();
                        shift += err;
                        if (err.norm() < 1e-10)
                            break;
                    }
                    comShift = shift;
                    pelvis.translation.head<2>() += o.comHold * shift;
                }
                wb.solve(pelvis, L, R, qi, d);
            }
            catch (const InfeasibleError& e)
            {
                throw InfeasibleError(std::string("whole-body throw: the legs cannot hold the stance at t = ") +
                                      fmt(t, 3) + " s: " + e.what());
            }
            p.bases[i] = pelvis;
        }
        p.base = p.bases.front();
        p.contacts = wp.contacts;
    };
    for (int it = 0; it < std::max(1, o.velocityIterations) + (searchRelease ? 1 : 0); ++it)
    {
        // ---- the arm's share, planned on the fixed stance in the pelvis frame ------------------------------
        const Eigen::Vector3d armRoot = Rr.transpose() * armWorld;
        ThrowRequest ra = req;
        ra.balanceCheck = false;  // balance is checked on the whole-body motion below
        ra.speed = armRoot.norm();
        ra.elevation = std::atan2(armRoot.z(), armRoot.head<2>().norm());
        ra.azimuth = std::atan2(armRoot.y(), armRoot.x());
        ThrowPlan arm;
        try
        {
            arm = planThrow(model, cm, map, ra);
        }
        catch (const InfeasibleError& e)
        {
            throw InfeasibleError("whole-body throw: the arm's share (" + fmt(ra.speed) + " m/s of " + fmt(req.speed) +
                                  " m/s) failed: " + e.what());
        }
        // ---- compose with the pelvis motion ----------------------------------------------------------------
        if (it == 0 && searchRelease)
        {
            // The best moment of the step: compose this first arm plan with the step at each candidate instant
            // and keep the one whose whole-body checks leave the largest balance margin (min of the ZMP and CoM
            // margins) among those within the velocity and torque limits and free of collision (the arm plan is
            // then replanned for that instant by the iterations below).
            double bestScore = -std::numeric_limits<double>::infinity();
            double chosen = stanceRelease;
            for (double c : candidates)
            {
                WholeBodyPlan trial;
                int rel = 0;
                try
                {
                    compose(arm, c, trial, rel);
                }
                catch (const InfeasibleError&)
                {
                    continue;
                }
                const PlanChecks ck = computeWholeBodyChecks(model, cm, trial.plan.times, trial.plan.q,
                                                             trial.plan.bases, trial.contacts, ee,
                                                             req.carryBall ? req.ball.mass : 0.0, rel);
                const bool within = ck.selfCollisionFree && ck.withinPositionLimits && ck.maxVelocityRatio <= 1.0 &&
                                    ck.maxTorqueRatio <= 1.0;
                const double score = (within ? 0.0 : -1e3) + std::min(ck.zmpMinMargin, ck.comMinMargin);
                releaseSearch.push_back({c - (o.step ? stance.singleSupportEnd : 0.0), score});
                if (score > bestScore)
                {
                    bestScore = score;
                    chosen = c;
                }
            }
            if (chosen != stanceRelease)
            {
                stanceRelease = chosen;
                armWorld = V - pelvisVelocityAt(stanceRelease);
                continue;  // replan the arm's share for the chosen instant
            }
        }
        WholeBodyPlan wp;
        int release = 0;
        compose(arm, stanceRelease, wp, release);
        ThrowPlan& p = wp.plan;
        // ---- release from the exported samples, with the base poses -----------------------------------------
        const Eigen::Vector3d Vw = ballVelocity(model, p.times, p.q, p.bases, ee, release);
        const Eigen::Vector3d armMeasured = Rr * arm.release.velocity;  // arm.release: standing frame, fixed base
        const Eigen::Vector3d baseContribution = Vw - armMeasured;
        wp.armRequest = armRoot;
        wp.baseContribution = baseContribution;
        wp.velocityIterations = it + 1 - (searchRelease ? 1 : 0);
        wp.releaseSearch = releaseSearch;
        wp.stepReleaseOffset = o.step ? stanceRelease - stance.singleSupportEnd : 0.0;
        const double speedErr = std::fabs(Vw.norm() - V.norm()) / V.norm();
        const double angleErr = std::acos(std::clamp(Vw.normalized().dot(V.normalized()), -1.0, 1.0));
        const double score = speedErr / o.speedTolerance + angleErr / o.directionTolerance;
        if (score < bestErr)
        {
            bestErr = score;
            best = std::move(wp);
            best.plan.requestedVelocity = V;
            best.plan.release.sample = release;
        }
        if (speedErr <= o.speedTolerance && angleErr <= o.directionTolerance)
            break;
        // The arm adds what the base does not: V = base + arm.
        armWorld = V - baseContribution;
    }
    ThrowPlan& p = best.plan;
    const Eigen::Vector3d Vw = ballVelocity(model, p.times, p.q, p.bases, ee, p.release.sample);
    const double speedErr = std::fabs(Vw.norm() - V.norm()) / V.norm();
    const double angleErr = std::acos(std::clamp(Vw.normalized().dot(V.normalized()), -1.0, 1.0));
    if (speedErr > 3 * o.speedTolerance || angleErr > 3 * o.directionTolerance)
        throw InfeasibleError("whole-body throw: the release velocity did not converge (" + fmt(Vw.norm()) +
                              " m/s, " + fmt(angleErr * 180 / M_PI, 1) + " deg off, after " +
                              std::to_string(best.velocityIterations) + " arm plans)");
    const auto tChecks = Clock::now();
    p.checks = computeWholeBodyChecks(model, cm, p.times, p.q, p.bases, best.contacts, ee,
                                      req.carryBall ? req.ball.mass : 0.0, p.release.sample, &best.maxLegTorqueRatio,
                                      &best.maxLegTorqueJoint);
    evaluateRelease(model, p, ee, p.release.sample, req.ball, req.wristBoost, nullptr);
    p.timingMs["whole_body_checks"] = std::chrono::duration<double, std::milli>(Clock::now() - tChecks).count();
    p.timingMs["total"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (o.requireChecks && !p.checks.allPassed())
        throw InfeasibleError("whole-body throw at " + fmt(req.speed) + " m/s: " + describeFailedCheck(p.checks));
    return best;
}
}  // namespace

namespace detail
{
WholeBodyPlan planWithReplans(const ThrowRequest& req, const WholeBodyOptions& o,
                              const std::function<WholeBodyPlan(const ThrowRequest&)>& once)
{
    // Replan with the next seeds when a plan fails (another line, another release posture); the first failure's
    // reason is the one reported.
    std::string firstFailure;
    for (int k = 0; k <= std::max(0, o.replans); ++k)
    {
        ThrowRequest r = req;
        r.seed = req.seed + static_cast<std::uint64_t>(k);
        try
        {
            WholeBodyPlan p = once(r);
            p.plan.seed = r.seed;
            return p;
        }
        catch (const InfeasibleError& e)
        {
            if (firstFailure.empty())
                firstFailure = e.what();
        }
    }
    throw InfeasibleError(firstFailure);
}

WholeBodyPlan planWithReplansAndTarget(const robots::Model& model, const ThrowRequest& req, const WholeBodyOptions& o,
                                       const std::function<WholeBodyPlan(const ThrowRequest&)>& once)
{
    auto withReplans = [&](const ThrowRequest& rq) { return planWithReplans(rq, o, once); };
    if (!req.hasTarget)
        return withReplans(req);

    // ---- target mode: release solver <-> planner fixed point on the release point ----------------------------
    if (!req.target.allFinite())
        throw InputError("--target: not finite");
    const int ee = model.linkIndex(req.ee);
    if (ee < 0)
        throw InputError("--ee: unknown link '" + req.ee + "'");
    auto point = [](const Eigen::Vector3d& x) {
        return "(" + fmt(x.x()) + ", " + fmt(x.y()) + ", " + fmt(x.z()) + ")";
    };
    if (req.target.x() < 0.0)
        throw InfeasibleError("the target " + point(req.target) + " is behind the robot (x < 0); turn the robot to "
                              "face it");
    // First guess: the ball at home in the standing stance.
    Eigen::Vector3d pr;
    {
        robots::Data d(model);
        robots::forwardKinematics(model, d, model.homeConfiguration(), standingBase(model));
        pr = d.linkPose[static_cast<size_t>(ee)].translation;
    }
    // The planner picks its release point among the map's, so the point moves with the requested velocity:
    // iterate, keep the plan whose own release state lands nearest the target, accept it once the miss is within
    // max(3 cm, 1% of the horizontal distance). When three plans with one seed do not settle (the point hops between
    // map poses), the next seeds (+100, +200) restart from the best point so far: at most 9 plans.
    WholeBodyPlan best;
    double bestMiss = std::numeric_limits<double>::infinity(), bestTol = 0, bestSpeed = 0;
    ThrowRequest r = req;
    r.hasTarget = false;
    std::string lastFailure;
    for (int it = 0; it < 9; ++it)
    {
        if (it > 0 && it % 3 == 0)
        {
            r.seed = req.seed + static_cast<std::uint64_t>(100 * (it / 3));
            pr = best.plan.release.position;
        }
        const Eigen::Vector3d delta = req.target - pr;
        if (delta.head<2>().norm() < 0.05)
            throw InfeasibleError("the target " + point(req.target) + " is within 5 cm of the release point " +
                                  point(pr) + " horizontally: no throw needed");
        double speed = std::numeric_limits<double>::quiet_NaN(), e = req.elevation;
        if (req.minimumSpeedElevation)
            e = minimumSpeedElevation(pr, req.target, req.ball, &speed);
        else
            speed = releaseSpeedFor(pr, req.target, e, req.ball);
        if (!std::isfinite(speed))
            throw InfeasibleError("no ballistic solution: at " + fmt(e * 180 / M_PI, 1) +
                                  " deg elevation the ball released at " + point(pr) + " cannot reach the target " +
                                  point(req.target) + " (try --min-speed-elevation or a higher elevation)");
        r.speed = std::max(1e-3, speed - req.wristBoost);
        r.elevation = e;
        r.azimuth = std::atan2(delta.y(), delta.x());
        WholeBodyPlan wp;
        try
        {
            wp = withReplans(r);
        }
        catch (const InfeasibleError& ex)
        {
            lastFailure = "the target " + point(req.target) + " needs " + fmt(r.speed) + " m/s at " +
                          fmt(e * 180 / M_PI, 1) + " deg elevation from " + point(pr) + ": " + ex.what();
            if (std::isfinite(bestMiss))
                continue;  // keep the best plan found so far
            throw InfeasibleError(lastFailure);
        }
        evaluateRelease(model, wp.plan, ee, wp.plan.release.sample, req.ball, req.wristBoost, &req.target);
        const double miss = wp.plan.flight.reached
                                ? (wp.plan.flight.landing.head<2>() - req.target.head<2>()).norm()
                                : std::numeric_limits<double>::infinity();
        const double tol = std::max(0.03, 0.01 * delta.head<2>().norm());
        pr = wp.plan.release.position;
        if (miss < bestMiss)
        {
            bestMiss = miss;
            bestTol = tol;
            bestSpeed = r.speed;
            best = std::move(wp);
        }
        if (bestMiss <= bestTol)
            break;
    }
    if (!(bestMiss <= bestTol))
        throw InfeasibleError("the target " + point(req.target) + ": the release point moves with the speed and no "
                              "plan landed within " + fmt(bestTol * 100, 0) + " cm; best found misses by " +
                              fmt(bestMiss * 100, 0) + " cm at " + fmt(bestSpeed) + " m/s" +
                              (lastFailure.empty() ? "" : " (then: " + lastFailure + ")"));
    return best;
}
}  // namespace detail

WholeBodyPlan planWholeBodyThrow(const robots::Model& model, const collision::CollisionModel& cm,
                                 const srm::SparseReachableMap& map, const ThrowRequest& req,
                                 const WholeBodyOptions& o)
{
    return detail::planWithReplansAndTarget(model, req, o, [&](const ThrowRequest& r) {
        return planOnce(model, cm, map, r, o);
    });
}

}  // namespace throwkit::planners
