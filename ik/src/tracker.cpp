#include <throwkit/ik/tracker.hpp>

#include <throwkit/robots/errors.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace throwkit::ik
{

PositionTracker::PositionTracker(const robots::Model& model, const std::vector<int>& group, int link,
                                 const Eigen::Vector3d& pointInLink, const TrackerOptions& options)
    : model_(model), subset_(model, group), chain_(model, link), link_(link), point_(pointInLink), options_(options)
{
    if (group.empty())
        throw InputError("ik: the planning group has no actuated joints");
    const int n = subset_.size();
    const int rows = options_.orientationWeight > 0 ? 6 : 3;
    J_.resize(6, n);
    Jw_.resize(rows, n);
    e_.resize(rows);
    dq_.resize(n);
    JJte_.resize(rows);
    JJt_.resize(rows, rows);
    if (options_.jointWeights.size() == 0)
        options_.jointWeights = Eigen::VectorXd::Ones(n);
    if (options_.jointWeights.size() != n || (options_.jointWeights.array() <= 0).any())
        throw InputError("ik: joint weights must be positive, one per group joint");
    WJt_.resize(n, rows);
    // Preallocate by factorising the identity: assigning a sized LLT(rows) would copy its uninitialised
    // ComputationInfo (Eigen 3.4 leaves it unset until compute), which UBSan reports as an invalid enum load.
    llt_.compute(Eigen::MatrixXd::Identity(rows, rows));
    lo_.resize(n);
    hi_.resize(n);
    step_.resize(n);
    rhs_.resize(3);
    saturated_.resize(static_cast<size_t>(n));
}

TrackResult PositionTracker::solveBounded(robots::Data& data, Eigen::VectorXd& q, const Eigen::Vector3d& target,
                                          const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
{
    TrackResult r;
    const int n = subset_.size();
    const auto& idx = subset_.qIndices();
    const Eigen::VectorXd& w = options_.jointWeights;
    for (r.iterations = 0;; ++r.iterations)
    {
        const robots::Transform& T = robots::forwardKinematics(model_, data, chain_, q);
        const Eigen::Vector3d e = target - T.act(point_);
        r.error = e.norm();
        if (r.error <= options_.tolerance)
        {
            r.converged = true;
            break;
        }
        if (r.iterations >= options_.maxIterations)
            break;
        robots::computeJacobian(model_, data, link_, subset_, J_, point_);
        for (int c = 0; c < n; ++c)
        {
            const int k = idx[static_cast<size_t>(c)];
            lo_[c] = std::max(lower[c], model_.lowerLimits[k]) - q[k];
            hi_[c] = std::min(upper[c], model_.upperLimits[k]) - q[k];
            saturated_[static_cast<size_t>(c)] = 0;
        }
        step_.setZero();
        bool feasible = false;
        for (int round = 0; round <= n && !feasible; ++round)
        {
            // Weighted least squares over the joints not yet saturated, for what the saturated ones leave.
            rhs_ = e;
            JJt_.topLeftCorner<3, 3>().setZero();
            for (int c = 0; c < n; ++c)
            {
                if (saturated_[static_cast<size_t>(c)])
                    rhs_ -= J_.col(c).head<3>() * step_[c];
                else
                    JJt_.topLeftCorner<3, 3>() += w[c] * J_.col(c).head<3>() * J_.col(c).head<3>().transpose();
            }
            JJt_.topLeftCorner<3, 3>().diagonal().array() += options_.damping * options_.damping;
            const Eigen::Vector3d lambda = JJt_.topLeftCorner<3, 3>().ldlt().solve(rhs_);
            int worst = -1;
            double worstRatio = 1.0;
            for (int c = 0; c < n; ++c)
            {
                if (saturated_[static_cast<size_t>(c)])
                    continue;
                step_[c] = w[c] * J_.col(c).head<3>().dot(lambda);
                const double bound = step_[c] > 0 ? hi_[c] : lo_[c];
                const double ratio = bound == 0 ? (step_[c] == 0 ? 0 : INFINITY) : step_[c] / bound;
                if (ratio > worstRatio)
                {
                    worstRatio = ratio;
                    worst = c;
                }
            }
            if (worst < 0)
                feasible = true;
            else
            {
                saturated_[static_cast<size_t>(worst)] = 1;
                step_[worst] = step_[worst] > 0 ? hi_[worst] : lo_[worst];
            }
        }
        if (!feasible)
        {
            // Every joint saturated: keep the bounded step (the task is only partly met this iteration).
            for (int c = 0; c < n; ++c)
                step_[c] = std::clamp(step_[c], lo_[c], hi_[c]);
        }
        const double maxStep = step_.cwiseAbs().maxCoeff();
        if (!(maxStep > 1e-15))
            break;
        for (int c = 0; c < n; ++c)
            q[idx[static_cast<size_t>(c)]] += step_[c];
    }
    return r;
}

TrackResult PositionTracker::solve(robots::Data& data, Eigen::VectorXd& q, const Eigen::Vector3d& target)
{
    TrackResult r;
    const bool orient = options_.orientationWeight > 0;
    const int n = subset_.size();
    const auto& idx = subset_.qIndices();
    for (r.iterations = 0;; ++r.iterations)
    {
        const robots::Transform& T = robots::forwardKinematics(model_, data, chain_, q);
        const Eigen::Vector3d p = T.act(point_);
        e_.head<3>() = target - p;
        r.error = e_.head<3>().norm();
        if (r.error <= options_.tolerance)
        {
            r.converged = true;
            break;
        }
        if (r.iterations >= options_.maxIterations)
            break;
        robots::computeJacobian(model_, data, link_, subset_, J_, point_);
        Jw_.topRows<3>() = J_.topRows<3>();
        if (orient)
        {
            if (!hasReference_)
                setReferenceOrientation(T.rotation);
            const Eigen::AngleAxisd aa(referenceRotation_ * T.rotation.transpose());
            e_.tail<3>() = options_.orientationWeight * aa.angle() * aa.axis();
            Jw_.bottomRows<3>() = options_.orientationWeight * J_.bottomRows<3>();
        }
        WJt_ = options_.jointWeights.asDiagonal() * Jw_.transpose();
        if (options_.method == Method::JacobianTranspose)
        {
            dq_.noalias() = WJt_ * e_;
            double k = options_.gain;
            if (k <= 0)
            {
                JJte_.noalias() = Jw_ * dq_;
                const double den = JJte_.squaredNorm();
                k = den > 0 ? e_.dot(JJte_) / den : 0.0;
            }
            dq_ *= k;
        }
        else
        {
            JJt_.noalias() = Jw_ * WJt_;
            JJt_.diagonal().array() += options_.damping * options_.damping;
            llt_.compute(JJt_);
            JJte_ = llt_.solve(e_);
            dq_.noalias() = WJt_ * JJte_;
        }
        const double step = dq_.cwiseAbs().maxCoeff();
        if (step > options_.maxStep)
            dq_ *= options_.maxStep / step;
        if (!(step > 1e-15))
            break;  // stationary: singular or at a limit
        for (int c = 0; c < n; ++c)
        {
            const int k = idx[static_cast<size_t>(c)];
            double v = q[k] + dq_[c];
            if (options_.enforceLimits)
                v = std::clamp(v, model_.lowerLimits[k], model_.upperLimits[k]);
            q[k] = v;
        }
    }
    return r;
}

}  // namespace throwkit::ik
