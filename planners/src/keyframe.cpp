#include <throwkit/planners/keyframe.hpp>

#include <throwkit/planners/whole_body.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace throwkit::planners
{
namespace
{

constexpr double kMaxDuration = 600.0;  ///< [s] longest key-frame motion accepted (120,000 samples at 200 Hz)

std::string fmt(double v)
{
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

/// d-th derivative of sum_k c_k tau^k (k = 0..4).
double polyDerivative(const double* c, int stride, double tau, int d)
{
    double out = 0.0, p = 1.0;
    for (int k = d; k <= 4; ++k)
    {
        double f = 1.0;
        for (int m = 0; m < d; ++m)
            f *= k - m;
        out += f * c[k * stride] * p;
        p *= tau;
    }
    return out;
}

/// Row of the linear map c -> d-th derivative at tau, written into A(row, col0 .. col0 + 4) with a sign.
void derivativeRow(Eigen::MatrixXd& A, int row, int col0, double tau, int d, double sign)
{
    double p = 1.0;
    for (int k = d; k <= 4; ++k)
    {
        double f = 1.0;
        for (int m = 0; m < d; ++m)
            f *= k - m;
        A(row, col0 + k) += sign * f * p;
        p *= tau;
    }
}

/// Actuated joints on the paths from the root to the soles (all false for a model without left_sole/right_sole).
std::vector<bool> legJoints(const robots::Model& model)
{
    std::vector<bool> leg(static_cast<size_t>(model.nq), false);
    for (const char* sole : {"left_sole", "right_sole"})
        for (int l = model.linkIndex(sole); l > 0; l = model.links[static_cast<size_t>(l)].parent)
        {
            const int k = model.joints[static_cast<size_t>(l)].qIndex;
            if (k >= 0)
                leg[static_cast<size_t>(k)] = true;
        }
    return leg;
}

}  // namespace

std::vector<double> keyframeStepOffsets(const StepOptions& o)
{
    std::vector<double> out;
    const double step = 0.025;  // 5 periods of the 200 Hz loop
    for (int k = static_cast<int>(std::floor(-o.singleSupport / step + 1e-9)); k * step <= 0.5 + 1e-9; ++k)
        out.push_back(k * step);
    return out;
}

QuarticSpline::QuarticSpline(const std::vector<double>& times, const Eigen::MatrixXd& values,
                             const std::vector<bool>& rest)
    : times_(times), values_(values)
{
    const int N = static_cast<int>(times.size()) - 1;
    if (N < 2)
        throw InputError("the quartic key-frame interpolation needs at least 3 key frames (got " +
                         std::to_string(times.size()) + ")");
    if (values.rows() != N + 1)
        throw InputError("the key-frame values have " + std::to_string(values.rows()) + " rows for " +
                         std::to_string(N + 1) + " key times");
    for (int i = 0; i <= N; ++i)
    {
        if (!std::isfinite(times[static_cast<size_t>(i)]))
            throw InputError("key time " + std::to_string(i) + " is not finite");
        if (i > 0 && !(times[static_cast<size_t>(i)] > times[static_cast<size_t>(i - 1)]))
            throw InputError("key times must increase strictly: time " + std::to_string(i) + " (" +
                             fmt(times[static_cast<size_t>(i)]) + " s) is not after time " + std::to_string(i - 1) +
                             " (" + fmt(times[static_cast<size_t>(i - 1)]) + " s)");
        if (!values.row(i).allFinite())
            throw InputError("key frame " + std::to_string(i) + " holds a value that is not finite");
    }
    if (!rest.empty() && static_cast<int>(rest.size()) != N + 1)
        throw InputError("the key-frame rest flags have " + std::to_string(rest.size()) + " entries for " +
                         std::to_string(N + 1) + " key times");
    std::vector<int> restKnots;
    for (int i = 1; i < N && !rest.empty(); ++i)
        if (rest[static_cast<size_t>(i)])
            restKnots.push_back(i);
    if (static_cast<int>(restKnots.size()) > N - 2)
        throw InputError("at most " + std::to_string(N - 2) + " of the " + std::to_string(N - 1) +
                         " inner key frames can rest with " + std::to_string(N + 1) +
                         " key frames (each rest fixes one more coefficient of the quartics)");
    // KKT system of  min 1/2 x^T H x  s.t.  A x = b  (x = the 5N coefficients; see the header).
    const int n = 5 * N, m = 4 * N + 2 + static_cast<int>(restKnots.size());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n), A = Eigen::MatrixXd::Zero(m, n);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, values.cols());
    int row = 0;
    for (int s = 0; s < N; ++s)
    {
        const double h = times[static_cast<size_t>(s + 1)] - times[static_cast<size_t>(s)];
        // int_0^h (6 c3 + 24 c4 tau)^2 dtau = 36 h c3^2 + 144 h^2 c3 c4 + 192 h^3 c4^2; H is its Hessian.
        H(5 * s + 3, 5 * s + 3) = 72 * h;
        H(5 * s + 3, 5 * s + 4) = H(5 * s + 4, 5 * s + 3) = 144 * h * h;
        H(5 * s + 4, 5 * s + 4) = 384 * h * h * h;
        derivativeRow(A, row, 5 * s, 0.0, 0, 1.0);
        b.row(row++) = values.row(s);
        derivativeRow(A, row, 5 * s, h, 0, 1.0);
        b.row(row++) = values.row(s + 1);
        if (s + 1 < N)
            for (int d = 1; d <= 2; ++d)  // C1, C2 at the knot between s and s + 1
            {
                derivativeRow(A, row, 5 * s, h, d, 1.0);
                derivativeRow(A, row, 5 * (s + 1), 0.0, d, -1.0);
                ++row;
            }
    }
    const double hLast = times[static_cast<size_t>(N)] - times[static_cast<size_t>(N - 1)];
    for (int d = 1; d <= 2; ++d)  // rest at both ends
    {
        derivativeRow(A, row++, 0, 0.0, d, 1.0);
        derivativeRow(A, row++, 5 * (N - 1), hLast, d, 1.0);
    }
    for (int i : restKnots)  // zero velocity at the start of segment i (C1 makes the end of i - 1 agree)
        derivativeRow(A, row++, 5 * i, 0.0, 1, 1.0);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = H;
    K.topRightCorner(n, m) = A.transpose();
    K.bottomLeftCorner(m, n) = A;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + m, values.cols());
    rhs.bottomRows(m) = b;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    coeffs_ = lu.solve(rhs).topRows(n);
}

Eigen::VectorXd QuarticSpline::evaluateOnSegment(int segment, double t, int derivative) const
{
    const double tau = t - times_[static_cast<size_t>(segment)];
    Eigen::VectorXd out(channels());
    for (int c = 0; c < channels(); ++c)
        out[c] = polyDerivative(&coeffs_(5 * segment, c), 1, tau, derivative);
    return out;
}

Eigen::VectorXd QuarticSpline::evaluate(double t, int derivative) const
{
    if (t <= times_.front() || t >= times_.back())
    {
        if (derivative > 0)
            return Eigen::VectorXd::Zero(channels());
        return values_.row(t <= times_.front() ? 0 : values_.rows() - 1).transpose();
    }
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const int s = static_cast<int>(it - times_.begin()) - 1;
    return evaluateOnSegment(s, t, derivative);
}

double QuarticSpline::maxAbsJerk(int channel) const
{
    double best = 0.0;
    for (int s = 0; s < segments(); ++s)
        for (double t : {times_[static_cast<size_t>(s)], times_[static_cast<size_t>(s + 1)]})
            best = std::max(best, std::fabs(evaluateOnSegment(s, t, 3)[channel]));
    return best;
}

Eigen::Matrix<double, 5, 1> QuarticSpline::coefficients(int segment, int channel) const
{
    return coeffs_.block<5, 1>(5 * segment, channel);
}

void validateKeyframes(const robots::Model& model, const KeyframeRequest& r)
{
    const std::string& src = r.source;
    if (r.frames.size() < 3)
        throw InputError(src + ": frames: at least 3 key frames are needed (the quartic interpolation starts and "
                               "ends at rest), got " + std::to_string(r.frames.size()));
    for (size_t i = 0; i < r.frames.size(); ++i)
    {
        const KeyFrame& f = r.frames[i];
        const std::string field = src + ": frames[" + std::to_string(i) + "]" + (f.name.empty() ? "" : " ('" + f.name + "')");
        if (!std::isfinite(f.time))
            throw InputError(field + ".time: not a finite number");
        if (i > 0 && !(f.time > r.frames[i - 1].time))
            throw InputError(field + ".time: " + fmt(f.time) + " s is not after the previous key frame's " +
                             fmt(r.frames[i - 1].time) + " s (times must increase strictly)");
        for (const auto& [name, value] : f.joints)
        {
            const int k = model.qIndex(name);
            if (k < 0)
            {
                const int j = model.jointIndex(name);
                throw InputError(field + ".joints." + name + ": " +
                                 (j < 0 ? "not a joint of the model"
                                        : model.joints[static_cast<size_t>(j)].mimic ? "a mimic joint (set the joint it mimics)"
                                                                                     : "not an actuated joint"));
            }
            if (!std::isfinite(value))
                throw InputError(field + ".joints." + name + ": not a finite number");
            if (value < model.lowerLimits[k] || value > model.upperLimits[k])
                throw InputError(field + ".joints." + name + ": " + fmt(value) + " rad is outside the joint's limits [" +
                                 fmt(model.lowerLimits[k]) + ", " + fmt(model.upperLimits[k]) + "]");
        }
    }
    for (size_t i = 0; i < r.frames.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (!r.frames[i].name.empty() && r.frames[i].name == r.frames[j].name)
                throw InputError(src + ": frames[" + std::to_string(i) + "].name: '" + r.frames[i].name +
                                 "' is used twice");
    const int inner = static_cast<int>(r.frames.size()) - 2;
    const int resting = static_cast<int>(std::count_if(r.frames.begin() + 1, r.frames.end() - 1,
                                                       [](const KeyFrame& f) { return f.rest; }));
    if (resting > inner - 1)
        throw InputError(src + ": frames: " + std::to_string(resting) + " inner key frames rest, at most " +
                         std::to_string(inner - 1) + " can with " + std::to_string(r.frames.size()) +
                         " key frames (add a key frame or drop a rest)");
    const bool byName = !r.releaseFrame.empty(), byTime = !std::isnan(r.releaseTime);
    if (byName == byTime)
        throw InputError(src + ": release: give either a key frame's name or a time (exactly one)");
    if (byName && std::none_of(r.frames.begin(), r.frames.end(),
                               [&](const KeyFrame& f) { return f.name == r.releaseFrame; }))
        throw InputError(src + ": release: no key frame is named '" + r.releaseFrame + "'");
    if (byName && (r.frames.front().name == r.releaseFrame || r.frames.back().name == r.releaseFrame))
        throw InputError(src + ": release: '" + r.releaseFrame +
                         "' is the first or last key frame, where the motion rests; release at an inner one");
    if (r.frames.back().time - r.frames.front().time > kMaxDuration)
        throw InputError(src + ": frames: the key frames span " + fmt(r.frames.back().time - r.frames.front().time) +
                         " s, more than " + fmt(kMaxDuration) + " s");
    if (byTime && !(r.releaseTime > r.frames.front().time && r.releaseTime < r.frames.back().time))
        throw InputError(src + ": release: the time " + fmt(r.releaseTime) + " s is not strictly between the first (" +
                         fmt(r.frames.front().time) + " s) and last (" + fmt(r.frames.back().time) + " s) key frames");
    if (model.linkIndex(r.ee) < 0)
        throw InputError(src + ": ee: unknown link '" + r.ee + "'");
    if (!(r.rateHz > 0) || r.rateHz > 10000)
        throw InputError(src + ": rate_hz: must be in (0, 10000] Hz");
    if (!std::isfinite(r.wristBoost) || r.wristBoost < 0)
        throw InputError(src + ": wrist_boost (or --wrist-boost): must be a finite number >= 0 m/s");
    if (r.step)
    {
        if (!(r.stepOptions.length >= 0.0 && r.stepOptions.length <= 0.5))
            throw InputError("--step-length: " + fmt(r.stepOptions.length) + " m, must be in [0, 0.5]");
        if (!std::isnan(r.stepReleaseOffset) && !(std::fabs(r.stepReleaseOffset) <= 2.0))
            throw InputError("--step-release-offset: " + fmt(r.stepReleaseOffset) +
                             " s, must be a finite number of seconds in [-2, 2] (release time minus the step's landing)");
        const std::vector<bool> leg = legJoints(model);
        for (size_t i = 0; i < r.frames.size(); ++i)
            for (const auto& [name, value] : r.frames[i].joints)
                if (leg[static_cast<size_t>(model.qIndex(name))])
                    throw InputError(src + ": frames[" + std::to_string(i) + "].joints." + name +
                                     ": a leg joint; with --step the legs are solved by the stepping stance, leave "
                                     "them out of the key frames");
    }
}

KeyframePlan planKeyframeThrow(const robots::Model& model, const collision::CollisionModel& cm,
                               const KeyframeRequest& r)
{
    const auto t0 = std::chrono::steady_clock::now();
    validateKeyframes(model, r);
    KeyframePlan out;
    ThrowPlan& plan = out.plan;
    plan.seed = r.seed;
    const Eigen::VectorXd home = model.homeConfiguration();
    const int N = static_cast<int>(r.frames.size());
    std::vector<double> times;
    std::vector<bool> rest;
    Eigen::MatrixXd values(N, model.nq);
    for (int i = 0; i < N; ++i)
    {
        const KeyFrame& f = r.frames[static_cast<size_t>(i)];
        times.push_back(f.time);
        rest.push_back(f.rest);
        Eigen::VectorXd q = home;
        for (const auto& [name, value] : f.joints)
            q[model.qIndex(name)] = value;
        values.row(i) = q.transpose();
    }
    out.spline = QuarticSpline(times, values, rest);
    for (int k = 0; k < model.nq; ++k)
    {
        out.maxAbsJerk.push_back(out.spline.maxAbsJerk(k));
        if ((values.col(k).array() - home[k]).abs().maxCoeff() > 1e-12)
            plan.groupJoints.push_back(model.qName(k));
    }

    // Samples on the control period with the release instant on a sample: trajectory time 0 is the last
    // sample at or before the first key frame (the spline rests there, so the extra lead-in is still).
    double tr = r.releaseTime;
    for (const KeyFrame& f : r.frames)
        if (!r.releaseFrame.empty() && f.name == r.releaseFrame)
            tr = f.time;
    const double dt = 1.0 / r.rateHz;
    const int lead = static_cast<int>(std::ceil((tr - times.front()) / dt - 1e-9));
    out.timeOffset = tr - lead * dt;
    const int n = static_cast<int>(std::ceil((times.back() - out.timeOffset) / dt - 1e-9)) + 1;
    for (int i = 0; i < n; ++i)
    {
        plan.times.push_back(i * dt);
        plan.q.push_back(out.spline.evaluate(out.timeOffset + i * dt));
    }
    for (double t : times)
        out.keySamples.push_back(std::clamp(static_cast<int>(std::lround((t - out.timeOffset) / dt)), 0, n - 1));
    const int releaseSample = lead;
    plan.throwStart = 0;
    plan.throwEnd = n - 1;
    plan.holdStart = plan.holdEnd = releaseSample;

    const int ee = model.linkIndex(r.ee);
    const double ballMass = r.carryBall ? r.ball.mass : 0.0;
    if (!r.step)
    {
        plan.base = standingBase(model);
        plan.checks = computeChecks(model, cm, plan.times, plan.q, plan.base, ee, ballMass, releaseSample);
        evaluateRelease(model, plan, ee, releaseSample, r.ball, r.wristBoost, nullptr);
        plan.timingMs["total"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }

    // ---- with the step: the key-frame upper body over the walking module's stepping stance ----------------
    StepOptions so = r.stepOptions;
    so.rateHz = r.rateHz;  // one stance sample per trajectory sample
    const robots::WholeBodyIk wb(model);
    const SteppingStance stance = planSteppingStance(model, wb, home, so);
    const int nSt = static_cast<int>(stance.samples.size());
    const int landing = static_cast<int>(std::lround(stance.singleSupportEnd * r.rateHz));
    const int liftOff = static_cast<int>(std::lround(stance.singleSupportBegin * r.rateHz));
    const std::vector<Eigen::VectorXd> kfQ = plan.q;
    const int nKf = static_cast<int>(kfQ.size());
    const std::vector<bool> leg = legJoints(model);
    robots::Data d(model);
    const auto t1 = std::chrono::steady_clock::now();

    // The plan whose release (key-frame sample `releaseSample`) falls `offset` seconds after the step's landing.
    // Before its start and after its end each part rests (the spline and the stance both start and end still).
    auto compose = [&](double offset, KeyframePlan& kp) {
        const int kRel = std::clamp(landing + static_cast<int>(std::lround(offset * r.rateHz)), 1, nSt - 2);
        const int preKf = std::max(0, kRel - releaseSample), preSt = std::max(0, releaseSample - kRel);
        const int total = std::max(nKf + preKf, nSt + preSt);
        kp = out;
        ThrowPlan& p = kp.plan;
        p.times.resize(static_cast<size_t>(total));
        p.q.resize(static_cast<size_t>(total));
        p.bases.resize(static_cast<size_t>(total));
        p.contacts.resize(static_cast<size_t>(total));
        Eigen::Vector2d shift = Eigen::Vector2d::Zero();
        Eigen::VectorXd legs = stance.q.front();
        for (int i = 0; i < total; ++i)
        {
            const StanceSample& ss = stance.samples[static_cast<size_t>(std::clamp(i - preSt, 0, nSt - 1))];
            Eigen::VectorXd qi = kfQ[static_cast<size_t>(std::clamp(i - preKf, 0, nKf - 1))];
            for (int k = 0; k < model.nq; ++k)
                if (leg[static_cast<size_t>(k)])
                    qi[k] = legs[k];  // warm start: the previous sample's legs
            robots::Transform pelvis = ss.pelvis;
            try
            {
                // Fixed point on the horizontal pelvis shift that puts the whole-body CoM (the key-frame upper body,
                // legs solved) over the stance's CoM reference, warm-started from the previous sample's shift; the
                // map contracts as in planSteppingStance (the feet are fixed, ~1/3 of the mass is in the legs).
                for (int it = 0; it < 30; ++it)
                {
                    robots::Transform trial = pelvis;
                    trial.translation.head<2>() += shift;
                    wb.solve(trial, ss.leftSole, ss.rightSole, qi, d);
                    robots::forwardKinematics(model, d, qi, trial);
                    const Eigen::Vector2d err = ss.comReference.head<2>() - robots::centerOfMass(model, d).head<2>();
                    shift += err;
                    if (err.norm() < 1e-10)
                        break;
                }
                pelvis.translation.head<2>() += shift;
                wb.solve(pelvis, ss.leftSole, ss.rightSole, qi, d);
            }
            catch (const InfeasibleError& e)
            {
                throw InfeasibleError("key-frame throw with the step: the legs cannot hold the stance at t = " +
                                      fmt(i / r.rateHz) + " s: " + e.what());
            }
            legs = qi;
            p.times[static_cast<size_t>(i)] = i / r.rateHz;
            p.q[static_cast<size_t>(i)] = qi;
            p.bases[static_cast<size_t>(i)] = pelvis;
            p.contacts[static_cast<size_t>(i)] = ss.contacts;
        }
        const int release = releaseSample + preKf;
        p.base = p.bases.front();
        p.throwStart = 0;
        p.throwEnd = total - 1;
        p.holdStart = p.holdEnd = release;
        for (int& k : kp.keySamples)
            k += preKf;
        kp.timeOffset = out.timeOffset - preKf / r.rateHz;
        kp.stepReleaseOffset = (kRel - landing) / r.rateHz;
        kp.stepStart = preSt / r.rateHz;
        kp.liftOff = (liftOff + preSt) / r.rateHz;
        kp.landing = (landing + preSt) / r.rateHz;
        for (int k = 0; k < model.nq; ++k)
            if (leg[static_cast<size_t>(k)] && std::find(p.groupJoints.begin(), p.groupJoints.end(), model.qName(k)) ==
                                                    p.groupJoints.end())
                p.groupJoints.push_back(model.qName(k));
        p.checks = computeWholeBodyChecks(model, cm, p.times, p.q, p.bases, p.contacts, ee, ballMass, release,
                                          &kp.maxLegTorqueRatio, &kp.maxLegTorqueJoint);
        evaluateRelease(model, p, ee, release, r.ball, r.wristBoost, nullptr);
        // The joints' share: the same samples with the root held where it is at the release.
        kp.baseContribution =
            p.release.velocity - ballVelocity(model, p.times, p.q, p.bases[static_cast<size_t>(release)], ee, release);
    };

    KeyframePlan best;
    if (!std::isnan(r.stepReleaseOffset))
        compose(r.stepReleaseOffset, best);
    else
    {
        // The timing of the step: the fastest release among the timings that pass every check, where releases
        // within kSpeedTie of the fastest count as equally fast and the largest ZMP margin among them wins (a
        // thin margin is no reason to pick a timing 1 mm/s faster); when none passes, the timing with the largest
        // ZMP margin (the paper's step broke the ZMP criterion, seed 002 §V).
        constexpr double kSpeedTie = 0.005;  // [m/s], below the 0.01 m/s the plans print
        std::vector<StepTiming> tried;
        std::vector<KeyframePlan> plans;
        for (double offset : keyframeStepOffsets(so))
        {
            KeyframePlan& kp = plans.emplace_back();
            compose(offset, kp);
            const PlanChecks& c = kp.plan.checks;
            StepTiming& st = tried.emplace_back();
            st.releaseOffset = kp.stepReleaseOffset;
            st.speed = kp.plan.release.speed;
            st.zmpMinMargin = c.zmpMinMargin;
            st.comMinMargin = c.comMinMargin;
            st.allPassed = c.allPassed();
            st.failed = describeFailedCheck(c);
        }
        double fastest = -1.0;
        for (const StepTiming& st : tried)
            if (st.allPassed)
                fastest = std::max(fastest, st.speed);
        size_t pick = 0;
        double bestMargin = -std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < tried.size(); ++k)
        {
            const StepTiming& st = tried[k];
            const bool eligible = fastest < 0 || (st.allPassed && st.speed >= fastest - kSpeedTie);
            if (eligible && st.zmpMinMargin > bestMargin)
            {
                bestMargin = st.zmpMinMargin;
                pick = k;
            }
        }
        best = std::move(plans[pick]);
        best.stepSearch = std::move(tried);
    }
    best.plan.timingMs["step"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    best.plan.timingMs["total"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return best;
}

}  // namespace throwkit::planners
