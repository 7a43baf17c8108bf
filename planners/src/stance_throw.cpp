// Whole-body throws from a stance-constrained map (srm::kStanceGroup, "whole_body_stance"): the release pose is
// drawn from the map (eq. 4, release-anchored as the arm planner), the release line must stay within d of the map
// (eq. 6, the map's points are world points of the standing robot), and the line is tracked with the torso lean
// (pelvis pitch about the hip line, i.e. both hip pitch joints) as one more degree of freedom beside the arm and
// waist, the legs solved at every sample so both soles stay on their standing poses.
#include <throwkit/planners/whole_body.hpp>

#include <throwkit/ik/capacity.hpp>
#include <throwkit/robots/leg_ik.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/srm/builder.hpp>
#include <throwkit/srm/hash.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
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

std::string fmt(double v, int precision = 2)
{
    std::ostringstream s;
    s.precision(precision);
    s << std::fixed << v;
    return s.str();
}

double blend(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10 - 15 * u + 6 * u * u);
}

}  // namespace

StanceMapLayout stanceMapLayout(const robots::Model& model, const srm::SparseReachableMap& map,
                                const std::string& ee)
{
    const srm::MapInfo& I = map.info();
    const std::string name = "--srm: the map '" + map.path() + "'";
    if (I.group != srm::kStanceGroup)
        throw InputError(name + " was built for group '" + I.group + "', not '" + srm::kStanceGroup + "'");
    if (!ee.empty() && I.ee != ee)
        throw InputError(name + " was built for ee '" + I.ee + "', not '" + ee + "'");
    if (I.robotHash != model.contentHash)
        throw InputError(name + " was built for another robot model (hash " + I.robotHash + ", this model " +
                         model.contentHash + ")");
    const size_t n = I.joints.size();
    if (I.frame != "world" || n < 15 || I.joints[n - 2].name != "base_pitch" || I.joints[n - 1].name != "base_z")
        throw InputError(name + " is not a stance map (frame '" + I.frame +
                         "', its last columns must be base_pitch and base_z)");
    const robots::WholeBodyIk wb(model);
    StanceMapLayout L;
    const size_t nArm = n - 14;
    for (size_t k = 0; k < nArm; ++k)
    {
        const int qi = model.qIndex(I.joints[k].name);
        if (qi < 0)
            throw InputError(name + ": column '" + I.joints[k].name + "' is not an actuated joint of the model");
        L.arm.push_back(qi);
    }
    size_t c = nArm;
    for (int side = 0; side < 2; ++side)
        for (int qi : wb.leg(side).qIndices())
        {
            if (I.joints[c].name != model.qName(qi))
                throw InputError(name + ": column " + std::to_string(c) + " is '" + I.joints[c].name +
                                 "', the stance solves '" + model.qName(qi) + "' there (another leg order)");
            L.legs.push_back(qi);
            ++c;
        }
    L.pitchColumn = static_cast<int>(n - 2);
    L.zColumn = static_cast<int>(n - 1);
    L.pitchLower = I.joints[n - 2].lower;
    L.pitchUpper = I.joints[n - 2].upper;
    L.frame = srm::stanceFrame(model);
    return L;
}

void stancePose(const srm::SparseReachableMap& map, const StanceMapLayout& L, std::uint32_t pose,
                Eigen::VectorXd& q, robots::Transform& base)
{
    const float* v = map.jointValues(pose);
    size_t c = 0;
    for (int qi : L.arm)
        q[qi] = static_cast<double>(v[c++]);
    for (int qi : L.legs)
        q[qi] = static_cast<double>(v[c++]);
    base = L.frame.pelvisAt(static_cast<double>(v[L.pitchColumn]), static_cast<double>(v[L.zColumn]));
}

namespace
{

/// Tracks the ball along world points with the arm group's joints and the torso lean (pelvis pitch about the hip
/// line, height fixed): weighted damped least squares (W = diag(vmax^2), the arm planner's weighting) with every
/// degree of freedom held in a box by saturation in the null space (Flacco, De Luca and Khatib, ICRA 2012), the
/// rule ik::PositionTracker::solveBounded uses. Buffers are sized once; solve() does not allocate.
class LeanTracker
{
public:
    LeanTracker(const robots::Model& model, const std::vector<int>& arm, int ee, const srm::StanceFrame& frame,
                double vmaxPitch)
        : model_(model), arm_(arm), ee_(ee), frame_(frame), chain_(model, ee), subset_(model, arm),
          m_(static_cast<int>(arm.size()) + 1), J6_(6, static_cast<Eigen::Index>(arm.size())), J_(3, m_), w_(m_),
          step_(m_), x_(m_), lo_(m_), hi_(m_), free_(static_cast<size_t>(m_))
    {
        for (size_t k = 0; k < arm.size(); ++k)
            w_[static_cast<Eigen::Index>(k)] = std::pow(std::max(1e-3, model.velocityLimits[arm[k]]), 2);
        w_[m_ - 1] = vmaxPitch * vmaxPitch;
    }
    int dofs() const { return m_; }

    /// Ball position and 3 x m Jacobian (arm joints, then pitch), world frame.
    Eigen::Vector3d jacobian(robots::Data& d, const Eigen::VectorXd& q, double pitch, double z)
    {
        const robots::Transform pelvis = frame_.pelvisAt(pitch, z);
        const Eigen::Vector3d p = robots::forwardKinematics(model_, d, chain_, q, pelvis).translation;
        robots::computeJacobian(model_, d, ee_, subset_, J6_);
        J_.leftCols(m_ - 1) = J6_.topRows<3>();
        J_.col(m_ - 1) = Eigen::Vector3d::UnitY().cross(p - pelvis.act(frame_.hip));
        return p;
    }
    const Eigen::MatrixXd& J() const { return J_; }

    /// Move q (arm entries) and pitch towards `target`, each degree of freedom within [lo, hi] (dim m).
    double solve(robots::Data& d, Eigen::VectorXd& q, double& pitch, double z, const Eigen::Vector3d& target,
                 const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int iterations = 40, double tol = 1e-6)
    {
        double err = std::numeric_limits<double>::infinity();
        for (int it = 0; it <= iterations; ++it)
        {
            const Eigen::Vector3d p = jacobian(d, q, pitch, z);
            const Eigen::Vector3d e = target - p;
            err = e.norm();
            if (err < tol || it == iterations)
                break;
            for (int k = 0; k + 1 < m_; ++k)
                x_[k] = q[arm_[static_cast<size_t>(k)]];
            x_[m_ - 1] = pitch;
            std::fill(free_.begin(), free_.end(), 1);
            step_.setZero();
            for (int pass = 0; pass <= m_; ++pass)
            {
                Eigen::Matrix3d A = 1e-8 * Eigen::Matrix3d::Identity();
                Eigen::Vector3d rhs = e;
                for (int k = 0; k < m_; ++k)
                {
                    if (free_[static_cast<size_t>(k)])
                        A.noalias() += w_[k] * J_.col(k) * J_.col(k).transpose();
                    else
                        rhs -= J_.col(k) * step_[k];
                }
                const Eigen::Vector3d y = A.ldlt().solve(rhs);
                for (int k = 0; k < m_; ++k)
                    if (free_[static_cast<size_t>(k)])
                        step_[k] = w_[k] * J_.col(k).dot(y);
                int worst = -1;
                double over = 0;
                for (int k = 0; k < m_; ++k)
                {
                    if (!free_[static_cast<size_t>(k)])
                        continue;
                    const double v = x_[k] + step_[k];
                    const double o = std::max(lo[k] - v, v - hi[k]);
                    if (o > over)
                    {
                        over = o;
                        worst = k;
                    }
                }
                if (worst < 0)
                    break;
                free_[static_cast<size_t>(worst)] = 0;
                step_[worst] = std::clamp(x_[worst] + step_[worst], lo[worst], hi[worst]) - x_[worst];
            }
            for (int k = 0; k < m_; ++k)
                x_[k] = std::clamp(x_[k] + step_[k], lo[k], hi[k]);
            for (int k = 0; k + 1 < m_; ++k)
                q[arm_[static_cast<size_t>(k)]] = x_[k];
            pitch = x_[m_ - 1];
        }
        return err;
    }

private:
    const robots::Model& model_;
    std::vector<int> arm_;
    int ee_;
    srm::StanceFrame frame_;
    robots::Chain chain_;
    robots::JointSubset subset_;
    int m_;
    Eigen::MatrixXd J6_, J_;
    Eigen::VectorXd w_, step_, x_, lo_, hi_;
    std::vector<char> free_;
};

WholeBodyPlan planStanceOnce(const robots::Model& model, const collision::CollisionModel& cm,
                             const srm::SparseReachableMap& map, const ThrowRequest& req, const WholeBodyOptions& o)
{
    const auto tStart = Clock::now();
    if (!req.hasTarget && (!(req.speed > 0) || !std::isfinite(req.speed)))
        throw InputError("--speed: give a positive release speed in m/s (or --target x,y,z)");
    if (req.hasTarget && !req.target.allFinite())
        throw InputError("--target: not finite");
    if (req.hasTarget && req.target.x() < 0.0)
        throw InfeasibleError("the target (" + fmt(req.target.x()) + ", " + fmt(req.target.y()) + ", " +
                              fmt(req.target.z()) + ") is behind the robot (x < 0); turn the robot to face it");
    if (!std::isfinite(req.elevation) || !std::isfinite(req.azimuth) || std::fabs(req.elevation) >= M_PI / 2)
        throw InputError("--elevation-deg / --azimuth-deg: finite, elevation strictly between -90 and 90 degrees");
    if (!(req.rateHz > 0) || std::fabs(1.0 / req.rateHz - req.profile.controlPeriod) > 1e-12)
        throw InputError("--rate: the throw is sampled at the control period, which must equal 1/rate");
    const int ee = model.linkIndex(req.ee);
    if (ee < 0)
        throw InputError("--ee: unknown link '" + req.ee + "'");
    const StanceMapLayout L = stanceMapLayout(model, map, req.ee);
    if (map.empty())
        throw InfeasibleError("the map '" + map.path() + "' holds no poses");
    const robots::WholeBodyIk wb(model);
    const srm::StanceFrame& F = L.frame;
    const Eigen::VectorXd home = model.homeConfiguration();
    const int hipPitchL = wb.leg(0).qIndices()[2], hipPitchR = wb.leg(1).qIndices()[2];
    const double vmaxPitch = std::min(model.velocityLimits[hipPitchL], model.velocityLimits[hipPitchR]);
    const int nArm = static_cast<int>(L.arm.size());
    LeanTracker tracker(model, L.arm, ee, F, vmaxPitch);
    const int m = tracker.dofs();
    Eigen::VectorXd vmax(m), jointLo(m), jointHi(m), lo(m), hi(m);
    for (int k = 0; k < nArm; ++k)
    {
        const int qi = L.arm[static_cast<size_t>(k)];
        vmax[k] = model.velocityLimits[qi];
        jointLo[k] = model.lowerLimits[qi];
        jointHi[k] = model.upperLimits[qi];
    }
    Eigen::VectorXd qdot(m);
    jointLo[m - 1] = L.pitchLower;
    jointHi[m - 1] = L.pitchUpper;

    const double d = std::isnan(req.mapDistance) ? map.resolution() : req.mapDistance;
    const double dt = req.profile.controlPeriod;
    // Speed mode: one release velocity and one line profile for every draw. Target mode (as the arm planner):
    // the drawn pose is the release point, so the release solver gives each draw its own exact velocity.
    Eigen::Vector3d u = releaseDirection(req.elevation, req.azimuth);
    double speed = req.speed;
    std::unique_ptr<ReleaseProfile> profile;
    double tr = 0, holdA = 0, holdB = 0;
    int ir = 0, nLine = 0;
    std::vector<Eigen::Vector3d> line;
    std::vector<double> tLine, tq;
    double neededSpeed = std::numeric_limits<double>::quiet_NaN();
    int failBallistic = 0;
    auto setSpeed = [&](double v) {
        if (profile && v == speed)
            return;
        speed = v;
        profile = std::make_unique<ReleaseProfile>(speed, req.profile);
        tr = profile->releaseTime();
        ir = static_cast<int>(std::ceil(tr / dt - 1e-9));
        nLine = ir + static_cast<int>(std::ceil((profile->duration() - tr) / dt - 1e-9)) + 1;
        line.resize(static_cast<size_t>(nLine));
        tLine.resize(static_cast<size_t>(nLine));
        tq.resize(static_cast<size_t>(nLine));
        for (int i = 0; i < nLine; ++i)
        {
            tLine[static_cast<size_t>(i)] = tr + (i - ir) * dt;
            tq[static_cast<size_t>(i)] = i * dt;
        }
        holdA = profile->holdStart() - 1e-9;
        holdB = profile->holdEnd() + 1e-9;
        // The lean's rate at release: at most the hip pitch limit and stanceLeanAcceleration V / a_ball.
        vmax[m - 1] = std::max(1e-9, std::min(vmaxPitch, o.stanceLeanAcceleration * speed /
                                                             std::max(1e-9, req.profile.maxAcceleration)));
    };
    if (!req.hasTarget)
        setSpeed(req.speed);

    robots::Data kin(model), chainData(model);
    collision::CollisionData cd(cm);
    srm::CounterRng rng(req.seed, 0x7402);
    std::vector<Eigen::VectorXd> qs;
    std::vector<double> pitches;
    std::vector<robots::Transform> lineBases;
    std::vector<robots::Contacts> lineContacts;
    int failLine = 0, failTrack = 0, failCollision = 0, failLegs = 0, failLimits = 0, failCapacity = 0;
    double bestRatio = std::numeric_limits<double>::infinity(), bestCapacity = 0;
    std::string bestReason;
    bool accepted = false;
    int draws = 0;
    std::uint32_t startPose = 0;
    double z0 = 0, maxErr = 0, maxHoldErr = 0;
    Eigen::VectorXd q = home;
    robots::Transform base;
    const robots::JointSubset armSubset(model, L.arm);
    ik::CapacityAscent ascent(model, armSubset, ee);  // sized once: no allocation per draw
    double ascentMs = 0;
    for (draws = 1; draws <= req.maxDraws && !accepted; ++draws)
    {
        const std::uint32_t idx = map.randomPose(rng);
        const Eigen::Vector3d pr = map.position(idx);
        q = home;
        stancePose(map, L, idx, q, base);
        double pitch = static_cast<double>(map.jointValues(idx)[L.pitchColumn]);
        const double z = static_cast<double>(map.jointValues(idx)[L.zColumn]);
        if (req.hasTarget)
        {
            const Eigen::Vector3d delta = req.target - pr;
            double v = std::numeric_limits<double>::quiet_NaN(), e = req.elevation;
            if (delta.head<2>().norm() >= 0.05)
            {
                if (req.minimumSpeedElevation)
                    e = minimumSpeedElevation(pr, req.target, req.ball, &v);
                else
                    v = releaseSpeedFor(pr, req.target, e, req.ball);
            }
            v -= req.wristBoost;
            if (!std::isfinite(v) || !(v > 0))
            {
                ++failBallistic;
                continue;
            }
            neededSpeed = v;
            u = releaseDirection(e, std::atan2(delta.y(), delta.x()));
            setSpeed(v);
        }
        if (qs.size() != static_cast<size_t>(nLine))  // buffers kept across draws (resized when the speed changes)
        {
            qs.assign(static_cast<size_t>(nLine), home);
            pitches.assign(static_cast<size_t>(nLine), 0.0);
            lineBases.resize(static_cast<size_t>(nLine));
            lineContacts.assign(static_cast<size_t>(nLine), robots::Contacts{});
        }
        // Speed capacity of the drawn pose with the lean: can it move the ball at the release speed at all?
        tracker.jacobian(chainData, q, pitch, z);
        double capRaw = ik::speedCapacity(tracker.J(), vmax, u, qdot);
        bestCapacity = std::max(bestCapacity, req.velocityMargin * capRaw);
        if (req.velocityMargin * capRaw < req.capacityPrefilter * speed)
        {
            ++failCapacity;
            continue;
        }
        // Eq. 6: the line within d of the map (ends first).
        for (int i = 0; i < nLine; ++i)
            line[static_cast<size_t>(i)] = pr + profile->at(tLine[static_cast<size_t>(i)]).position * u;
        bool inMap = map.withinDistance(line.back(), d) && map.withinDistance(line.front(), d);
        for (int i = 0; inMap && i < nLine; ++i)
            inMap = map.withinDistance(line[static_cast<size_t>(i)], d);
        if (!inMap)
        {
            ++failLine;
            continue;
        }
        // Self-motion of the arm at the release point towards its fastest posture (as the arm planner; the
        // pelvis held, so the point stays put in the world too), then the capacity with the lean.
        {
            const Eigen::Vector3d uRoot = base.rotation.transpose() * u;
            const auto tAscent = Clock::now();
            ascent.ascend(chainData, uRoot, q, req.anchorAscent);
            ascentMs += msSince(tAscent);
            tracker.jacobian(chainData, q, pitch, z);
            capRaw = ik::speedCapacity(tracker.J(), vmax, u, qdot);
            bestCapacity = std::max(bestCapacity, req.velocityMargin * capRaw);
            if (req.velocityMargin * capRaw < req.capacityFactor * speed)
            {
                ++failCapacity;
                continue;
            }
        }
        // Eq. 5 with the lean: from the release sample forwards, then backwards, every step within the speed
        // limits of its neighbour in time; legs solved and the whole body checked for collision at each sample.
        bool ok = true;
        int why = 0;  // 1 track, 2 legs, 3 collision
        maxErr = maxHoldErr = 0;
        // The lean is planned, not left to the tracker: its rate follows the ball's speed profile,
        // pitch(t) = pitch_r + (omega / V) s(t) (s the line position from the release point), so it rests at both
        // ends of the line and peaks at omega through the hold; omega is the lean's share of the capacity optimum
        // scaled to the speed, limited so the lean's acceleration (omega / V times the ball's) stays within
        // stanceLeanAcceleration (the torso is most of the mass: its angular acceleration moves the ZMP) and the
        // lean within the map's range. The arm tracks the line around it, each step within its speed limits.
        double omega = qdot[m - 1] * speed / std::max(capRaw, 1e-9);
        omega = std::clamp(omega, -vmax[m - 1], vmax[m - 1]);
        for (int i = 0; i < nLine; ++i)
        {
            const double pi = pitch + omega / speed * profile->at(tLine[static_cast<size_t>(i)]).position;
            if (pi < jointLo[m - 1] || pi > jointHi[m - 1])
                omega = 0;  // the lean would leave the map's range: the arm alone
        }
        const double pitchRelease = pitch;
        auto trackTo = [&](int i, int neighbour) {
            if (neighbour < 0)
            {
                lo = jointLo;
                hi = jointHi;
            }
            else
            {
                const Eigen::VectorXd& qn = qs[static_cast<size_t>(neighbour)];
                for (int k = 0; k < nArm; ++k)
                {
                    const double x = qn[L.arm[static_cast<size_t>(k)]];
                    const double dq = req.velocityMargin * vmax[k] * dt;
                    lo[k] = std::max(jointLo[k], x - dq);
                    hi[k] = std::min(jointHi[k], x + dq);
                }
            }
            lo[m - 1] = hi[m - 1] = pitch =
                pitchRelease + omega / speed * profile->at(tLine[static_cast<size_t>(i)]).position;
            const double err = tracker.solve(chainData, q, pitch, z, line[static_cast<size_t>(i)], lo, hi);
            const double ti = tLine[static_cast<size_t>(i)];
            const bool inHold = ti >= holdA && ti <= holdB;
            maxErr = std::max(maxErr, err);
            if (inHold)
                maxHoldErr = std::max(maxHoldErr, err);
            if (err > (inHold ? req.holdTolerance : req.lineTolerance))
            {
                why = 1;
                return false;
            }
            const robots::Transform pelvis = F.pelvisAt(pitch, z);
            try
            {
                wb.solve(pelvis, F.leftSole, F.rightSole, q, kin);
            }
            catch (const InfeasibleError&)
            {
                why = 2;
                return false;
            }
            robots::forwardKinematics(model, kin, q, pelvis);
            if (collision::check(cm, cd, kin) != collision::Verdict::Free)
            {
                why = 3;
                return false;
            }
            qs[static_cast<size_t>(i)] = q;
            pitches[static_cast<size_t>(i)] = pitch;
            lineBases[static_cast<size_t>(i)] = pelvis;
            return true;
        };
        ok = trackTo(ir, -1);
        for (int i = ir + 1; ok && i < nLine; ++i)
            ok = trackTo(i, i - 1);
        if (ok && ir > 0)
        {
            q = qs[static_cast<size_t>(ir)];
            for (int i = ir - 1; ok && i >= 0; --i)
                ok = trackTo(i, i + 1);
        }
        if (!ok)
        {
            ++(why == 1 ? failTrack : why == 2 ? failLegs : failCollision);
            continue;
        }
        // Velocity, torque and balance along the tracked line (floating base, both feet down).
        const PlanChecks lc = computeWholeBodyChecks(model, cm, tq, qs, lineBases, lineContacts, ee,
                                                     req.carryBall ? req.ball.mass : 0.0, ir);
        double ratio = std::max(lc.maxVelocityRatio, lc.maxTorqueRatio);
        std::string reason = lc.maxVelocityRatio >= lc.maxTorqueRatio ? "velocity of " + lc.maxVelocityJoint
                                                                       : "torque of " + lc.maxTorqueJoint;
        if (!(lc.zmpMinMargin >= 0) || !(lc.comMinMargin >= 0))
        {
            const double margin = std::min(lc.zmpMinMargin, lc.comMinMargin);
            const double zr = std::isfinite(margin) ? 1.0 - margin / 0.1 : std::numeric_limits<double>::infinity();
            if (zr > ratio)
            {
                ratio = zr;
                reason = "balance (" + std::string(lc.zmpMinMargin <= lc.comMinMargin ? "ZMP " : "CoM ") +
                         fmt(-margin * 1000, 0) + " mm outside the support polygon)";
            }
        }
        if (ratio > 1.0)
        {
            ++failLimits;
            if (ratio < bestRatio)
            {
                bestRatio = ratio;
                bestReason = reason;
            }
            continue;
        }
        accepted = true;
        startPose = idx;
        z0 = z;
    }
    --draws;
    const double searchMs = msSince(tStart);
    if (!accepted)
    {
        std::ostringstream why;
        why << "no whole-body stance throw found in " << req.maxDraws << " draws of release poses from the map: "
            << failCapacity << " release poses could not move the ball that fast with the lean (x "
            << fmt(req.velocityMargin, 2) << " of the speed limits), " << failLine
            << " lines left the map (eq. 6, d = " << fmt(d, 3) << " m), " << failTrack << " could not be tracked, "
            << failLegs << " lost the feet (leg IK), " << failCollision << " collided, " << failLimits
            << " exceeded a limit";
        if (std::isfinite(bestRatio))
            why << "; best found: peak " << bestReason << " at " << fmt(bestRatio) << " x its limit, so about "
                << fmt(speed / bestRatio) << " m/s would fit along that line";
        if (failBallistic)
            why << ", " << failBallistic << " release points had no ballistic solution to the target";
        if (req.hasTarget && std::isfinite(neededSpeed))
            why << "; the target needs about " << fmt(neededSpeed) << " m/s from the hand";
        why << "; the fastest release pose drawn reaches " << fmt(bestCapacity) << " m/s along the release";
        throw InfeasibleError(why.str());
    }

    // ---- setup and return: OMPL for the arm (legs and base at home), the lean and crouch blended over the same
    // time (minimum jerk), the legs solved at every sample -----------------------------------------------------
    const auto tSetup = Clock::now();
    JointLimits limits;
    limits.velocity.resize(nArm);
    limits.acceleration = Eigen::VectorXd::Constant(nArm, req.setupAcceleration);
    limits.jerk = Eigen::VectorXd::Constant(nArm, req.setupJerk);
    Eigen::VectorXd homeG(nArm), firstG(nArm), lastG(nArm);
    for (int k = 0; k < nArm; ++k)
    {
        const int qi = L.arm[static_cast<size_t>(k)];
        limits.velocity[k] = req.setupVelocityScale * model.velocityLimits[qi];
        homeG[k] = home[qi];
        firstG[k] = qs.front()[qi];
        lastG[k] = qs.back()[qi];
    }
    ConnectOptions co = req.connect;
    co.seed = req.seed;
    const ConnectResult setup = connect(model, cm, L.arm, home, homeG, firstG, co);
    co.seed = req.seed + 1;
    const ConnectResult back = connect(model, cm, L.arm, home, lastG, homeG, co);
    const PathTiming setupTiming(setup.waypoints, limits), backTiming(back.waypoints, limits);
    // Minimum-jerk base blend: peak rate 1.875 delta / T within setupVelocityScale of the hip pitch limit and
    // 0.2 m/s for the height.
    auto baseTime = [&](double dPitch, double dz) {
        return std::max(1.875 * std::fabs(dPitch) / (req.setupVelocityScale * vmaxPitch), 1.875 * std::fabs(dz) / 0.2);
    };
    const double T1 = std::max({setupTiming.duration(), baseTime(pitches.front(), z0), dt});
    const double T2 = std::max({backTiming.duration(), baseTime(pitches.back(), z0), dt});
    WholeBodyPlan wp;
    ThrowPlan& p = wp.plan;
    p.seed = req.seed;
    for (int qi : L.arm)
        p.groupJoints.push_back(model.qName(qi));
    auto addSample = [&](const Eigen::VectorXd& armG, double pitch, double z) {
        Eigen::VectorXd qi = home;
        for (int k = 0; k < nArm; ++k)
            qi[L.arm[static_cast<size_t>(k)]] = armG[k];
        const robots::Transform pelvis = F.pelvisAt(pitch, z);
        try
        {
            wb.solve(pelvis, F.leftSole, F.rightSole, qi, kin);
        }
        catch (const InfeasibleError& e)
        {
            throw InfeasibleError(std::string("whole-body stance throw: the legs cannot hold the stance during the "
                                              "setup or return: ") + e.what());
        }
        p.times.push_back(static_cast<double>(p.q.size()) * dt);
        p.q.push_back(qi);
        p.bases.push_back(pelvis);
    };
    const int K1 = static_cast<int>(std::ceil(T1 / dt - 1e-9));
    for (int i = 0; i < K1; ++i)
    {
        const double t = i * dt, s = blend(t / T1);
        addSample(setupTiming.at(t * setupTiming.duration() / T1), s * pitches.front(), s * z0);
    }
    p.throwStart = static_cast<int>(p.q.size());
    for (int i = 0; i < nLine; ++i)
    {
        p.times.push_back(static_cast<double>(p.q.size()) * dt);
        p.q.push_back(qs[static_cast<size_t>(i)]);
        p.bases.push_back(lineBases[static_cast<size_t>(i)]);
    }
    p.throwEnd = static_cast<int>(p.q.size()) - 1;
    const int K2 = static_cast<int>(std::ceil(T2 / dt - 1e-9));
    for (int i = 1; i <= K2; ++i)
    {
        const double t = i * dt, s = blend(t / T2);
        addSample(backTiming.at(t * backTiming.duration() / T2), (1 - s) * pitches.back(), (1 - s) * z0);
    }
    p.holdStart = p.throwStart + static_cast<int>(std::ceil((profile->holdStart() - tLine.front()) / dt - 1e-9));
    p.holdEnd = p.throwStart + static_cast<int>(std::floor((profile->holdEnd() - tLine.front()) / dt + 1e-9));
    p.base = p.bases.front();
    wp.contacts.assign(p.q.size(), robots::Contacts{});
    p.contacts = wp.contacts;
    p.setupWaypoints = static_cast<int>(setup.waypoints.size());
    p.returnWaypoints = static_cast<int>(back.waypoints.size());
    p.setupDirect = setup.direct;
    p.returnDirect = back.direct;
    p.draws = draws;
    p.startPose = startPose;
    p.lineLength = (line.back() - line.front()).norm();
    p.maxTrackingError = maxErr;
    p.maxHoldTrackingError = maxHoldErr;
    p.requestedVelocity = speed * u;
    p.timingMs["srm_start_and_ik"] = searchMs;
    p.timingMs["posture"] = ascentMs;
    p.timingMs["ompl"] = msSince(tSetup);

    // ---- checks and the release, from the exported samples --------------------------------------------------
    const auto tChecks = Clock::now();
    const int release = p.throwStart + ir;
    p.checks = computeWholeBodyChecks(model, cm, p.times, p.q, p.bases, wp.contacts, ee,
                                      req.carryBall ? req.ball.mass : 0.0, release, &wp.maxLegTorqueRatio,
                                      &wp.maxLegTorqueJoint);
    evaluateRelease(model, p, ee, release, req.ball, req.wristBoost, req.hasTarget ? &req.target : nullptr);
    // The lean's share of the release velocity: the ball velocity minus what the arm joints alone give.
    {
        const Eigen::Vector3d Vw = p.release.velocity;
        std::vector<robots::Transform> fixedBase(p.q.size(), p.bases[static_cast<size_t>(release)]);
        wp.baseContribution = Vw - ballVelocity(model, p.times, p.q, fixedBase, ee, release);
        wp.armRequest = p.bases[static_cast<size_t>(release)].rotation.transpose() * (Vw - wp.baseContribution);
    }
    wp.velocityIterations = 0;
    p.timingMs["whole_body_checks"] = msSince(tChecks);
    p.timingMs["total"] = msSince(tStart);
    if (o.requireChecks && !p.checks.allPassed())
        throw InfeasibleError("whole-body stance throw at " + fmt(speed) + " m/s: " + describeFailedCheck(p.checks));
    return wp;
}

}  // namespace

WholeBodyPlan planStanceThrow(const robots::Model& model, const collision::CollisionModel& cm,
                              const srm::SparseReachableMap& map, const ThrowRequest& req, const WholeBodyOptions& o)
{
    // Target mode is exact per draw here (the release point is the drawn map point): replans only.
    return detail::planWithReplans(req, o, [&](const ThrowRequest& r) { return planStanceOnce(model, cm, map, r, o); });
}

}  // namespace throwkit::planners
