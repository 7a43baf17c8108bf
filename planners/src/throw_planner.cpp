#include <throwkit/planners/throw_planner.hpp>
#include <throwkit/planners/whole_body.hpp>

#include <throwkit/ik/capacity.hpp>
#include <throwkit/robots/dynamics.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/hash.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <sstream>

namespace throwkit::planners
{
namespace
{

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string fmt(double v, int precision = 3)
{
    std::ostringstream s;
    s.precision(precision);
    s << std::fixed << v;
    return s.str();
}

}  // namespace

robots::Transform standingBase(const robots::Model& model)
{
    robots::Transform base;
    const int l = model.linkIndex("left_sole"), r = model.linkIndex("right_sole");
    if (l < 0 || r < 0)
        return base;
    robots::Data d(model);
    robots::forwardKinematics(model, d, model.homeConfiguration());
    const Eigen::Vector3d mid =
        0.5 * (d.linkPose[static_cast<size_t>(l)].translation + d.linkPose[static_cast<size_t>(r)].translation);
    base.translation = -mid;
    return base;
}

Eigen::Vector3d ballVelocity(const robots::Model& model, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& q, const robots::Transform& base, int eeLink, int i)
{
    return ballVelocity(model, times, q, std::vector<robots::Transform>(q.size(), base), eeLink, i);
}

PlanChecks computeChecks(const robots::Model& model, const collision::CollisionModel& cm,
                         const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                         const robots::Transform& base, int eeLink, double ballMass, int carryUntil,
                         std::vector<SampleDynamics>* samples)
{
    // The floating-base checks with a constant base: for a biped both feet are down (the ZMP is the fixed-pelvis
    // one; the leg torques come from the double-support split, robots/README.md).
    return computeWholeBodyChecks(model, cm, times, q, std::vector<robots::Transform>(q.size(), base),
                                  std::vector<robots::Contacts>(q.size()), eeLink, ballMass, carryUntil, nullptr,
                                  nullptr, samples);
}

Eigen::Vector3d ballVelocity(const robots::Model& model, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& q, const std::vector<robots::Transform>& bases,
                             int eeLink, int i)
{
    const int n = static_cast<int>(q.size());
    const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
    if (a == b)
        return Eigen::Vector3d::Zero();
    robots::Data d(model);
    robots::forwardKinematics(model, d, q[static_cast<size_t>(a)], bases[static_cast<size_t>(a)]);
    const Eigen::Vector3d pa = d.linkPose[static_cast<size_t>(eeLink)].translation;
    robots::forwardKinematics(model, d, q[static_cast<size_t>(b)], bases[static_cast<size_t>(b)]);
    const Eigen::Vector3d pb = d.linkPose[static_cast<size_t>(eeLink)].translation;
    return (pb - pa) / (times[static_cast<size_t>(b)] - times[static_cast<size_t>(a)]);
}

void evaluateRelease(const robots::Model& model, ThrowPlan& plan, int ee, int releaseSample, const BallModel& ball,
                     double wristBoost, const Eigen::Vector3d* target)
{
    const std::vector<robots::Transform> bases =
        plan.bases.empty() ? std::vector<robots::Transform>(plan.q.size(), plan.base) : plan.bases;
    robots::Data d2(model);
    robots::forwardKinematics(model, d2, plan.q[static_cast<size_t>(releaseSample)],
                              bases[static_cast<size_t>(releaseSample)]);
    plan.release.sample = releaseSample;
    plan.release.time = plan.times[static_cast<size_t>(releaseSample)];
    plan.release.position = d2.linkPose[static_cast<size_t>(ee)].translation;
    plan.release.velocity = ballVelocity(model, plan.times, plan.q, bases, ee, releaseSample);
    plan.release.speed = plan.release.velocity.norm();
    plan.release.elevation = std::atan2(plan.release.velocity.z(), plan.release.velocity.head<2>().norm());
    plan.release.azimuth = std::atan2(plan.release.velocity.y(), plan.release.velocity.x());
    plan.boostedVelocity = plan.release.velocity;
    if (wristBoost > 0 && plan.release.speed > 0)
        plan.boostedVelocity += wristBoost * plan.release.velocity.normalized();
    plan.ballSpeed.clear();
    for (size_t i = 0; i < plan.q.size(); ++i)
        plan.ballSpeed.push_back(
            ballVelocity(model, plan.times, plan.q, bases, ee, static_cast<int>(i)).norm());
    // Flight from the exported release state, down to the target height (or the ground).
    const double targetZ = target ? target->z() : 0.0;
    plan.flight = fly(plan.release.position, plan.boostedVelocity, targetZ, ball);
    {
        // The plate: kPlateDistance along the throw's azimuth (or at the target). The ball crosses it when its
        // path reaches that horizontal distance above the ground, within the plate's half-width.
        const Eigen::Vector2d dir2 = plan.boostedVelocity.head<2>().normalized();
        const Eigen::Vector2d plate = target ? Eigen::Vector2d(target->head<2>())
                                             : Eigen::Vector2d(plan.release.position.head<2>() + kPlateDistance * dir2);
        plan.plateDistance = (plate - plan.release.position.head<2>()).norm();
        const Flight toGround = fly(plan.release.position, plan.boostedVelocity, 0.0, ball);
        const Eigen::Vector2d path = toGround.landing.head<2>() - plan.release.position.head<2>();
        const Eigen::Vector2d toPlate = plate - plan.release.position.head<2>();
        const double along = toPlate.dot(path.normalized());
        const double lateral = std::fabs(toPlate.x() * path.normalized().y() - toPlate.y() * path.normalized().x());
        plan.crossesPlate = toGround.reached && path.norm() >= along && lateral <= kPlateHalfWidth;
    }
}

ThrowPlan planThrow(const robots::Model& model, const collision::CollisionModel& cm, const srm::SparseReachableMap& map,
                    const ThrowRequest& req)
{
    const auto tStart = Clock::now();
    ThrowPlan plan;
    plan.seed = req.seed;

    // ---- validate ---------------------------------------------------------------------------------------
    const robots::Group* group = model.group(req.group);
    if (!group)
        throw InputError("--group: unknown planning group '" + req.group + "'");
    const int ee = model.linkIndex(req.ee);
    if (ee < 0)
        throw InputError("--ee: unknown link '" + req.ee + "'");
    if (map.info().group != req.group || map.info().ee != req.ee)
        throw InputError("--srm: the map '" + map.path() + "' was built for group '" + map.info().group + "' and ee '" +
                         map.info().ee + "', not '" + req.group + "' / '" + req.ee + "'");
    if (map.info().robotHash != model.contentHash)
        throw InputError("--srm: the map '" + map.path() + "' was built for another robot model (hash " +
                         map.info().robotHash + ", this model " + model.contentHash + ")");
    if (map.empty())
        throw InfeasibleError("the map '" + map.path() + "' holds no poses");
    if (!req.hasTarget && !(req.speed > 0 && std::isfinite(req.speed)))
        throw InputError("--speed: give a positive release speed in m/s (or --target x,y,z)");
    if (!std::isfinite(req.elevation) || !std::isfinite(req.azimuth))
        throw InputError("--elevation-deg / --azimuth-deg: not finite");
    if (std::fabs(req.elevation) >= M_PI / 2)
        throw InputError("--elevation-deg: must lie strictly between -90 and 90 degrees");
    if (!(req.rateHz > 0) || std::fabs(1.0 / req.rateHz - req.profile.controlPeriod) > 1e-12)
        throw InputError("--rate / --period: the throw is sampled at the control period, which must equal 1/rate");
    std::vector<int> groupQ;  // in map joint order
    for (const auto& j : map.info().joints)
    {
        const int k = model.qIndex(j.name);
        if (k < 0)
            throw InputError("--srm: map joint '" + j.name + "' is not an actuated joint of the model");
        groupQ.push_back(k);
    }
    for (int k : groupQ)
        plan.groupJoints.push_back(model.qName(k));

    plan.base = standingBase(model);
    const Eigen::VectorXd home = model.homeConfiguration();
    const double d = std::isnan(req.mapDistance) ? map.resolution() : req.mapDistance;
    const double dt = req.profile.controlPeriod;
    const Eigen::Vector3d toRoot = -plan.base.translation;  // root = world - base translation (no base rotation)

    // Release direction and speed. Target mode: the release point decides both; solved per draw.
    const double g = req.ball.gravity;
    (void)g;
    BallModel vacuum = req.ball;
    vacuum.drag = false;
    // `exact` = false: the vacuum closed form, a cheap first guess used to reject lines that leave the map.
    auto velocityFor = [&](const Eigen::Vector3d& releaseWorld, double& speed, Eigen::Vector3d& dir,
                           bool exact = true) {
        const BallModel& ball = exact ? req.ball : vacuum;
        if (!req.hasTarget)
        {
            speed = req.speed;
            dir = releaseDirection(req.elevation, req.azimuth);
            return true;
        }
        const Eigen::Vector3d delta = req.target - releaseWorld;
        if (delta.head<2>().norm() < 0.05)
            return false;
        const double az = std::atan2(delta.y(), delta.x());
        double e = req.elevation;
        if (req.minimumSpeedElevation)
            e = minimumSpeedElevation(releaseWorld, req.target, ball, &speed);
        else
            speed = releaseSpeedFor(releaseWorld, req.target, e, ball);
        if (!std::isfinite(speed))
            return false;
        speed = std::max(0.0, speed - req.wristBoost);
        dir = releaseDirection(e, az);
        return speed > 0;
    };
    if (req.hasTarget)
    {
        // A target behind the robot (the throwing arm faces +x) is refused outright.
        if (req.target.x() < 0.0)
            throw InfeasibleError("the target (" + fmt(req.target.x()) + ", " + fmt(req.target.y()) + ", " +
                                  fmt(req.target.z()) + ") is behind the robot (x < 0); turn the robot to face it");
    }

    // ---- SRM start and Jacobian-transpose tracking (eqs. 4-6) ------------------------------------------
    const auto tSearch = Clock::now();
    ik::TrackerOptions ikOptions = req.ik;
    if (ikOptions.jointWeights.size() == 0)
    {
        // Spread the motion over the joints in proportion to their speed limits (w_k = vmax_k^2).
        ikOptions.jointWeights.resize(static_cast<Eigen::Index>(groupQ.size()));
        for (size_t k = 0; k < groupQ.size(); ++k)
            ikOptions.jointWeights[static_cast<Eigen::Index>(k)] =
                std::pow(std::max(1e-3, model.velocityLimits[groupQ[k]]), 2);
    }
    ik::PositionTracker tracker(model, groupQ, ee, Eigen::Vector3d::Zero(), ikOptions);
    robots::Data kin(model), kinChain(model);
    collision::CollisionData cd(cm);
    srm::CounterRng rng(req.seed, 0x7401);
    int failLine = 0, failTrack = 0, failCollision = 0, failLimits = 0, failSpeed = 0, failCapacity = 0;
    double neededSpeed = req.hasTarget ? std::numeric_limits<double>::quiet_NaN() : req.speed;
    double bestRatio = std::numeric_limits<double>::infinity();
    std::string bestReason;
    bool accepted = false;
    std::vector<Eigen::VectorXd> throwQ;
    std::vector<double> throwT;
    int releaseIndex = 0, holdStartIndex = 0, holdEndIndex = 0;
    double ikMs = 0;
    std::vector<Eigen::Vector3d> line;
    Eigen::VectorXd stepLo(static_cast<Eigen::Index>(groupQ.size())), stepHi(static_cast<Eigen::Index>(groupQ.size()));
    Eigen::VectorXd vmaxGroup(static_cast<Eigen::Index>(groupQ.size()));
    for (size_t k = 0; k < groupQ.size(); ++k)
        vmaxGroup[static_cast<Eigen::Index>(k)] = model.velocityLimits[groupQ[k]];
    const robots::JointSubset subset(model, groupQ);
    ik::CapacityAscent ascent(model, subset, ee);
    Eigen::MatrixXd Jfull(6, static_cast<Eigen::Index>(groupQ.size()));
    double bestCapacity = 0;  // fastest map pose drawn, along its own release direction [m/s]
    Eigen::VectorXd q = home, anchorQ = home;
    double ascentMs = 0;
    std::vector<Eigen::VectorXd> qs;
    std::vector<double> tLine, tq;
    std::unique_ptr<ReleaseProfile> profile;  // kept across draws: in speed mode every draw has the same one
    for (plan.draws = 1; plan.draws <= req.maxDraws && !accepted; ++plan.draws)
    {
        const std::uint32_t idx = map.randomPose(rng);
        const Eigen::Vector3d P = map.position(idx);  // root frame
        double speed = 0;
        Eigen::Vector3d u;
        Eigen::Vector3d pr;  // release point, root frame
        if (req.anchor == LineAnchor::Release)
        {
            // The drawn pose is the release: its point fixes the release velocity (target mode) and its joints
            // must be able to move the ball that fast along u at all (the exact speed capacity, a cheap test
            // before any tracking).
            pr = P;
            if (!velocityFor(pr + plan.base.translation, speed, u, true))
            {
                ++failSpeed;
                continue;
            }
            neededSpeed = speed;
            const float* stored = map.jointValues(idx);
            for (size_t k = 0; k < groupQ.size(); ++k)
                q[groupQ[k]] = static_cast<double>(stored[k]);
            robots::forwardKinematics(model, kinChain, q);
            robots::computeJacobian(model, kinChain, ee, subset, Jfull);
            double cap = req.velocityMargin * ik::speedCapacity(Jfull.topRows<3>(), vmaxGroup, u);
            if (cap < req.capacityPrefilter * speed)
            {
                ++failCapacity;
                bestCapacity = std::max(bestCapacity, cap);
                continue;
            }
            if (!profile || profile->speed() != speed)
                profile = std::make_unique<ReleaseProfile>(speed, req.profile);
        }
        else
        {
            // The paper's order: L_d(0) is the drawn point and the release lies down the line from it.
            // Release speed for this start (target mode: fixed point on the release point, which the speed moves).
            Eigen::Vector3d releaseWorld = P + plan.base.translation;
            bool ok = velocityFor(releaseWorld, speed, u, false);
            if (ok)
                neededSpeed = speed;
            for (int it = 0; ok && it < 5; ++it)
            {
                profile = std::make_unique<ReleaseProfile>(speed, req.profile);
                const Eigen::Vector3d p = P - profile->at(0).position * u;
                releaseWorld = p + plan.base.translation;
                if (req.hasTarget && it == 0)
                {
                    // Cheap rejection with the vacuum guess before paying for the flight with drag.
                    const Eigen::Vector3d far = p + (profile->length() + profile->at(0).position) * u;
                    if (!map.withinDistance(far, d) || !map.withinDistance(p, d))
                    {
                        ok = false;
                        ++failLine;
                        --failSpeed;  // counted below as a line that left the map, not as a ballistic failure
                        break;
                    }
                }
                double s2 = speed;
                Eigen::Vector3d u2;
                ok = velocityFor(releaseWorld, s2, u2, true);
                if (!ok || (std::fabs(s2 - speed) < 1e-6 * speed && (u2 - u).norm() < 1e-9))
                    break;
                speed = s2;
                u = u2;
            }
            if (!ok || !profile)
            {
                ++failSpeed;
                continue;
            }
            neededSpeed = speed;
            pr = P - profile->at(0).position * u;
        }
        // Sample times on the control period with the release instant exactly on a sample.
        const double tr = profile->releaseTime();
        const int ir = static_cast<int>(std::ceil(tr / dt - 1e-9));
        const int nAfter = static_cast<int>(std::ceil((profile->duration() - tr) / dt - 1e-9));
        line.clear();
        tLine.clear();
        for (int i = 0; i <= ir + nAfter; ++i)
        {
            const double t = tr + (i - ir) * dt;
            tLine.push_back(t);
            line.push_back(pr + profile->at(t).position * u);
        }
        // Eq. 6: every point of the line within d of the map (the ends first: they fail most often).
        bool inMap = map.withinDistance(line.back(), d) && map.withinDistance(line.front(), d);
        for (size_t i = 0; inMap && i < line.size(); ++i)
            inMap = map.withinDistance(line[i], d);
        if (!inMap)
        {
            ++failLine;
            continue;
        }
        if (req.anchor == LineAnchor::Release)
        {
            // Self-motion at the release point towards the fastest posture (the map holds a few of the
            // redundant arm's postures per cell; the fastest is rarely among them). After the cheap eq. 6 test,
            // which depends on the release point only.
            const auto tAscent = Clock::now();
            const double cap = req.velocityMargin * ascent.ascend(kinChain, u, q, req.anchorAscent);
            ascentMs += msSince(tAscent);
            bestCapacity = std::max(bestCapacity, cap);
            if (cap < req.capacityFactor * speed)
            {
                ++failCapacity;
                continue;
            }
            anchorQ = q;
        }
        // Eq. 5: Jacobian-transpose tracking from the stored pose, outwards from the anchor sample in both
        // directions of time (only forwards when the anchor is L_d(0)). Each step stays within the joints'
        // speed limits of its neighbour in time, which is symmetric, so tracking backwards is as valid.
        const auto tIk = Clock::now();
        const int anchor = req.anchor == LineAnchor::Release ? ir : 0;
        if (req.anchor == LineAnchor::Release)
            q = anchorQ;
        else
        {
            q = home;
            const float* stored = map.jointValues(idx);
            for (size_t k = 0; k < groupQ.size(); ++k)
                q[groupQ[k]] = static_cast<double>(stored[k]);
        }
        qs.resize(line.size(), home);  // sized once: tracking writes every entry it reads
        double maxErr = 0, maxHoldErr = 0;
        bool tracked = true, free = true;
        const double holdA = profile->holdStart() - 1e-9, holdB = profile->holdEnd() + 1e-9;
        auto trackTo = [&](int i, const Eigen::VectorXd* neighbour) {
            ik::TrackResult res;
            if (req.velocityBounded && neighbour)
            {
                for (size_t c = 0; c < groupQ.size(); ++c)
                {
                    const double dqMax = req.velocityMargin * model.velocityLimits[groupQ[c]] * dt;
                    stepLo[static_cast<Eigen::Index>(c)] = (*neighbour)[groupQ[c]] - dqMax;
                    stepHi[static_cast<Eigen::Index>(c)] = (*neighbour)[groupQ[c]] + dqMax;
                }
                res = tracker.solveBounded(kinChain, q, line[static_cast<size_t>(i)], stepLo, stepHi);
            }
            else
                res = tracker.solve(kinChain, q, line[static_cast<size_t>(i)]);
            const double ti = tLine[static_cast<size_t>(i)];
            const bool inHold = ti >= holdA && ti <= holdB;
            maxErr = std::max(maxErr, res.error);
            if (inHold)
                maxHoldErr = std::max(maxHoldErr, res.error);
            if (res.error > (inHold ? req.holdTolerance : req.lineTolerance))
            {
                tracked = false;
                return false;
            }
            robots::forwardKinematics(model, kin, q);
            if (collision::check(cm, cd, kin) != collision::Verdict::Free)
            {
                free = false;
                return false;
            }
            qs[static_cast<size_t>(i)] = q;
            return true;
        };
        bool ok = trackTo(anchor, nullptr);
        for (int i = anchor + 1; ok && i < static_cast<int>(line.size()); ++i)
            ok = trackTo(i, &qs[static_cast<size_t>(i - 1)]);
        if (ok && anchor > 0)
        {
            q = qs[static_cast<size_t>(anchor)];
            for (int i = anchor - 1; ok && i >= 0; --i)
                ok = trackTo(i, &qs[static_cast<size_t>(i + 1)]);
        }
        ikMs += msSince(tIk);
        if (!tracked)
        {
            ++failTrack;
            continue;
        }
        if (!free)
        {
            ++failCollision;
            continue;
        }
        // Velocity, torque and balance along the tracked line (the exported checks recompute them all).
        tq.resize(qs.size());
        for (size_t i = 0; i < qs.size(); ++i)
            tq[i] = static_cast<double>(i) * dt;
        const PlanChecks lc = computeChecks(model, cm, tq, qs, plan.base, ee, req.carryBall ? req.ball.mass : 0.0, ir);
        double ratio = std::max(lc.maxVelocityRatio, lc.maxTorqueRatio);
        std::string why = lc.maxVelocityRatio >= lc.maxTorqueRatio ? "velocity of " + lc.maxVelocityJoint
                                                                    : "torque of " + lc.maxTorqueJoint;
        if (req.balanceCheck && std::isfinite(lc.zmpMinMargin) && lc.zmpMinMargin < 0)
        {
            // Express a ZMP excursion as a ratio too: 1 + how far outside, relative to a 0.1 m foot half-length.
            const double zr = 1.0 - lc.zmpMinMargin / 0.1;
            if (zr > ratio)
            {
                ratio = zr;
                why = "balance (ZMP " + fmt(-lc.zmpMinMargin * 1000, 0) + " mm outside the support polygon)";
            }
        }
        if (ratio > 1.0)
        {
            ++failLimits;
            if (ratio < bestRatio)
            {
                bestRatio = ratio;
                bestReason = why;
            }
            continue;
        }
        accepted = true;
        plan.startPose = idx;
        plan.lineLength = (line.back() - line.front()).norm();
        plan.maxTrackingError = maxErr;
        plan.maxHoldTrackingError = maxHoldErr;
        plan.requestedVelocity = speed * u;
        throwQ = qs;
        throwT = tLine;
        releaseIndex = ir;
        holdStartIndex = static_cast<int>(std::ceil((profile->holdStart() - tLine.front()) / dt - 1e-9));
        holdEndIndex = static_cast<int>(std::floor((profile->holdEnd() - tLine.front()) / dt + 1e-9));
    }
    --plan.draws;
    plan.timingMs["srm_start_and_ik"] = msSince(tSearch);
    plan.timingMs["ik"] = ikMs;
    plan.timingMs["posture"] = ascentMs;
    if (!accepted)
    {
        std::ostringstream why;
        why << "no throw found in " << req.maxDraws << " draws of "
            << (req.anchor == LineAnchor::Release ? "release poses" : "L_d(0)") << " from the map: " << failLine
            << " lines left the map (eq. 6, d = " << fmt(d) << " m), " << failTrack << " could not be tracked within "
            << fmt(req.holdTolerance * 1000, 1) << " mm, " << failCollision << " collided, " << failLimits
            << " exceeded a joint limit";
        if (failCapacity)
            why << ", " << failCapacity << " release poses could not move the ball that fast within the joint speed"
                << " limits (x " << fmt(req.velocityMargin, 2) << ")";
        if (failSpeed)
            why << ", " << failSpeed << " had no ballistic solution";
        if (req.hasTarget && std::isfinite(neededSpeed))
            why << "; the target needs about " << fmt(neededSpeed, 2) << " m/s from the hand";
        if (std::isfinite(bestRatio))
            why << "; best found: peak " << bestReason << " at " << fmt(bestRatio, 2)
                << " x its limit, so about " << fmt(neededSpeed / bestRatio, 2)
                << " m/s would fit along that line";
        if (req.anchor == LineAnchor::Release && !req.hasTarget)
        {
            // The map's fastest pose in the requested direction bounds what any line could reach.
            const Eigen::Vector3d u = releaseDirection(req.elevation, req.azimuth);
            double top = 0;
            for (std::uint32_t i = 0; i < map.numPoses(); ++i)
            {
                const float* stored = map.jointValues(i);
                for (size_t k = 0; k < groupQ.size(); ++k)
                    q[groupQ[k]] = static_cast<double>(stored[k]);
                robots::forwardKinematics(model, kinChain, q);
                robots::computeJacobian(model, kinChain, ee, subset, Jfull);
                top = std::max(top, ik::speedCapacity(Jfull.topRows<3>(), vmaxGroup, u));
            }
            why << "; the fastest map pose moves the ball at " << fmt(top, 2) << " m/s in that direction with"
                << " every joint at its speed limit (" << fmt(req.velocityMargin * top, 2) << " m/s at the "
                << fmt(req.velocityMargin, 2) << " margin)";
            // The fast postures are stretched ones at the edge of the workspace, where the whole line does not
            // fit. What bounds this request is the fastest posture among the draws whose line does fit (eq. 6):
            // replay the same draws (same stream), keep those, and raise the best few as the planner would.
            srm::CounterRng replay(req.seed, 0x7401);
            const ReleaseProfile fullProfile(req.speed, req.profile);
            std::vector<std::pair<double, std::uint32_t>> fitting;
            for (int k = 0; k < req.maxDraws; ++k)
            {
                const std::uint32_t idx = map.randomPose(replay);
                const Eigen::Vector3d P = map.position(idx);
                bool inMap = true;
                for (double t = 0; inMap && t <= fullProfile.duration() + 1e-12; t += dt)
                    inMap = map.withinDistance(P + fullProfile.at(t).position * u, d);
                if (!inMap)
                    continue;
                const float* stored = map.jointValues(idx);
                for (size_t c = 0; c < groupQ.size(); ++c)
                    q[groupQ[c]] = static_cast<double>(stored[c]);
                robots::forwardKinematics(model, kinChain, q);
                robots::computeJacobian(model, kinChain, ee, subset, Jfull);
                fitting.emplace_back(ik::speedCapacity(Jfull.topRows<3>(), vmaxGroup, u), idx);
            }
            std::sort(fitting.begin(), fitting.end(), std::greater<>());
            fitting.erase(std::unique(fitting.begin(), fitting.end()), fitting.end());
            if (fitting.empty())
                why << "; no drawn release pose has its whole line within the map";
            else
            {
                double raised = 0;
                for (size_t k = 0; k < std::min<size_t>(8, fitting.size()); ++k)
                {
                    const float* stored = map.jointValues(fitting[k].second);
                    for (size_t c = 0; c < groupQ.size(); ++c)
                        q[groupQ[c]] = static_cast<double>(stored[c]);
                    raised = std::max(raised, ascent.ascend(kinChain, u, q, req.anchorAscent));
                }
                why << "; of the " << fitting.size() << " drawn release poses whose line stays in the map, the"
                    << " fastest moves the ball at " << fmt(req.velocityMargin * fitting.front().first, 2)
                    << " m/s at that margin, " << fmt(req.velocityMargin * raised, 2)
                    << " m/s after the posture ascent";
            }
        }
        else if (bestCapacity > 0)
            why << "; the fastest release pose drawn reaches " << fmt(bestCapacity, 2) << " m/s along its direction";
        throw InfeasibleError(why.str());
    }

    // ---- setup and return phases (OMPL), one time line ----------------------------------------------------
    const auto tSetup = Clock::now();
    JointLimits limits;
    const int ng = static_cast<int>(groupQ.size());
    limits.velocity.resize(ng);
    limits.acceleration = Eigen::VectorXd::Constant(ng, req.setupAcceleration);
    limits.jerk = Eigen::VectorXd::Constant(ng, req.setupJerk);
    Eigen::VectorXd homeG(ng), firstG(ng), lastG(ng);
    for (int k = 0; k < ng; ++k)
    {
        limits.velocity[k] = req.setupVelocityScale * model.velocityLimits[groupQ[static_cast<size_t>(k)]];
        homeG[k] = home[groupQ[static_cast<size_t>(k)]];
        firstG[k] = throwQ.front()[groupQ[static_cast<size_t>(k)]];
        lastG[k] = throwQ.back()[groupQ[static_cast<size_t>(k)]];
    }
    ConnectOptions co = req.connect;
    co.seed = req.seed;
    const ConnectResult setup = connect(model, cm, groupQ, home, homeG, firstG, co);
    co.seed = req.seed + 1;
    const ConnectResult back = connect(model, cm, groupQ, home, lastG, homeG, co);
    plan.setupWaypoints = static_cast<int>(setup.waypoints.size());
    plan.returnWaypoints = static_cast<int>(back.waypoints.size());
    plan.setupDirect = setup.direct;
    plan.returnDirect = back.direct;
    plan.timingMs["ompl"] = msSince(tSetup);

    const auto tTiming = Clock::now();
    const PathTiming setupTiming(setup.waypoints, limits), backTiming(back.waypoints, limits);
    auto withGroup = [&](const Eigen::VectorXd& gv) {
        Eigen::VectorXd q = home;
        for (int k = 0; k < ng; ++k)
            q[groupQ[static_cast<size_t>(k)]] = gv[k];
        return q;
    };
    const double period = 1.0 / req.rateHz;
    // Setup: samples 0 .. K-1 before the throw; its end (at rest) coincides with the throw's first pose.
    const int K = static_cast<int>(std::ceil(setupTiming.duration() / period - 1e-9));
    for (int i = 0; i < K; ++i)
    {
        plan.times.push_back(i * period);
        plan.q.push_back(withGroup(setupTiming.at(i * period)));
    }
    plan.throwStart = K;
    for (size_t i = 0; i < throwQ.size(); ++i)
    {
        plan.times.push_back((K + static_cast<int>(i)) * period);
        plan.q.push_back(throwQ[i]);
    }
    plan.throwEnd = static_cast<int>(plan.q.size()) - 1;
    const int R = static_cast<int>(std::ceil(backTiming.duration() / period - 1e-9));
    for (int i = 1; i <= R; ++i)
    {
        plan.times.push_back((plan.throwEnd + i) * period);
        plan.q.push_back(withGroup(backTiming.at(i * period)));
    }
    plan.holdStart = plan.throwStart + holdStartIndex;
    plan.holdEnd = plan.throwStart + holdEndIndex;
    plan.timingMs["timing"] = msSince(tTiming);

    // ---- checks and the release, from the exported samples -------------------------------------------------
    const auto tChecks = Clock::now();
    const int releaseSample = plan.throwStart + releaseIndex;
    plan.checks = computeChecks(model, cm, plan.times, plan.q, plan.base, ee, req.carryBall ? req.ball.mass : 0.0,
                                releaseSample);
    evaluateRelease(model, plan, ee, releaseSample, req.ball, req.wristBoost, req.hasTarget ? &req.target : nullptr);
    plan.timingMs["checks"] = msSince(tChecks);
    plan.timingMs["total"] = msSince(tStart);
    return plan;
}

}  // namespace throwkit::planners
