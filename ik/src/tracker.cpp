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
        if (options_.method == Method::JacobianTranspose)
        {
            dq_.noalias() = Jw_.transpose() * e_;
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
            JJt_.noalias() = Jw_ * Jw_.transpose();
            JJt_.diagonal().array() += options_.damping * options_.damping;
            JJte_ = JJt_.llt().solve(e_);
            dq_.noalias() = Jw_.transpose() * JJte_;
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
