#include <throwkit/ik/capacity.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/Cholesky>

#include <algorithm>

#include <cmath>
#include <limits>

namespace throwkit::ik
{
namespace
{

// Dual value at lambda, scaled so that u . lambda = 1; +inf when lambda is orthogonal to u.
template <class A>
double dualValue(const A& a, int n, const Eigen::Vector3d& u, const Eigen::Vector3d& lambda)
{
    const double ul = u.dot(lambda);
    if (std::fabs(ul) < 1e-12 * lambda.norm())
        return std::numeric_limits<double>::infinity();
    double s = 0;
    for (int k = 0; k < n; ++k)
        s += std::fabs(a(k).dot(lambda));
    return s / std::fabs(ul);
}

}  // namespace

double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u,
                     Eigen::Ref<Eigen::VectorXd> qdot)
{
    const int n = static_cast<int>(J.cols());
    auto a = [&](int k) -> Eigen::Vector3d { return vmax[k] * J.col(k); };
    double best = std::numeric_limits<double>::infinity();
    int bi = -1, bj = -1;
    Eigen::Vector3d bestLambda = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
        {
            const Eigen::Vector3d l = a(i).cross(a(j));
            if (l.squaredNorm() < 1e-24)
                continue;
            const double v = dualValue(a, n, u, l);
            if (v < best)
            {
                best = v;
                bi = i;
                bj = j;
                bestLambda = l / u.dot(l);
            }
        }
    if (bi < 0)
    {
        // Every pair parallel (rank <= 1): the point moves along one line at most.
        Eigen::Vector3d dir = Eigen::Vector3d::Zero();
        for (int k = 0; k < n; ++k)
            if (a(k).squaredNorm() > dir.squaredNorm())
                dir = a(k);
        best = dir.squaredNorm() > 0 ? dualValue(a, n, u, dir) : 0.0;
        if (std::isinf(best) || (dir.normalized().cross(u)).norm() > 1e-9)
            best = 0.0;
        if (qdot.size() == n)
        {
            qdot.setZero();
            if (best > 0)
                for (int k = 0; k < n; ++k)
                    qdot[k] = vmax[k] * (a(k).dot(u) >= 0 ? 1.0 : -1.0);
        }
        return best;
    }
    if (!std::isfinite(best))
        best = 0.0;
    if (qdot.size() == n)
    {
        // Primal solution by complementary slackness: every joint off the two kinks runs at its limit with the
        // sign of a_k . lambda; the two kink joints take what remains of c u (a 3 x 2 least-squares solve, exact
        // at the optimum).
        Eigen::Vector3d rest = best * u;
        for (int k = 0; k < n; ++k)
        {
            if (k == bi || k == bj)
                continue;
            const double s = a(k).dot(bestLambda);
            qdot[k] = std::fabs(s) < 1e-12 ? 0.0 : (s > 0 ? vmax[k] : -vmax[k]);
            rest -= J.col(k) * qdot[k];
        }
        Eigen::Matrix<double, 3, 2> B;
        B.col(0) = J.col(bi);
        B.col(1) = J.col(bj);
        const Eigen::Matrix2d BtB = B.transpose() * B;  // invertible: a_i x a_j != 0
        const Eigen::Vector2d x = BtB.inverse() * (B.transpose() * rest);
        qdot[bi] = x[0];
        qdot[bj] = x[1];
    }
    return best;
}

double speedCapacity(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J,
                     const Eigen::Ref<const Eigen::VectorXd>& vmax, const Eigen::Vector3d& u)
{
    Eigen::VectorXd none;
    return speedCapacity(J, vmax, u, none);
}

}  // namespace throwkit::ik

namespace throwkit::ik
{

double ascendSpeedCapacity(const robots::Model& model, robots::Data& data, const robots::JointSubset& subset,
                           int link, const Eigen::Vector3d& u, Eigen::VectorXd& q,
                           const CapacityAscentOptions& options)
{
    const int n = subset.size();
    const auto& idx = subset.qIndices();
    Eigen::VectorXd vmax(n), grad(n), step(n);
    for (int c = 0; c < n; ++c)
        vmax[c] = model.velocityLimits[idx[static_cast<size_t>(c)]];
    Eigen::MatrixXd J(6, n);
    const robots::Chain chain(model, link);
    auto evaluate = [&]() {
        robots::forwardKinematics(model, data, chain, q);
        robots::computeJacobian(model, data, link, subset, J);
        return speedCapacity(J.topRows<3>(), vmax, u);
    };
    robots::forwardKinematics(model, data, chain, q);
    const Eigen::Vector3d x0 = data.linkPose[static_cast<size_t>(link)].translation;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J3(3, n);
    double c0 = evaluate();  // capacity at q; J holds its Jacobian
    double best = c0;
    Eigen::VectorXd bestQ = q;
    for (int it = 0; it < options.iterations; ++it)
    {
        J3 = J.topRows<3>();
        for (int c = 0; c < n; ++c)
        {
            const int k = idx[static_cast<size_t>(c)];
            const double h = q[k] + options.gradientStep > model.upperLimits[k] ? -options.gradientStep
                                                                                  : options.gradientStep;
            q[k] += h;
            grad[c] = (evaluate() - c0) / h;
            q[k] -= h;
        }
        // Null-space projection N = I - J^+ J of the gradient.
        const Eigen::Matrix3d JJt = J3 * J3.transpose() + 1e-10 * Eigen::Matrix3d::Identity();
        step = grad - J3.transpose() * JJt.ldlt().solve(J3 * grad);
        const double m = step.cwiseAbs().maxCoeff();
        if (!(m > 1e-12))
            break;
        step *= options.step / m;
        for (int c = 0; c < n; ++c)
        {
            const int k = idx[static_cast<size_t>(c)];
            q[k] = std::clamp(q[k] + step[c], model.lowerLimits[k], model.upperLimits[k]);
        }
        for (int r = 0; r < options.corrections; ++r)
        {
            robots::forwardKinematics(model, data, chain, q);
            robots::computeJacobian(model, data, link, subset, J);
            const Eigen::Vector3d e = x0 - data.linkPose[static_cast<size_t>(link)].translation;
            J3 = J.topRows<3>();
            const Eigen::Matrix3d A = J3 * J3.transpose() + 1e-8 * Eigen::Matrix3d::Identity();
            step = J3.transpose() * A.ldlt().solve(e);
            for (int c = 0; c < n; ++c)
            {
                const int k = idx[static_cast<size_t>(c)];
                q[k] = std::clamp(q[k] + step[c], model.lowerLimits[k], model.upperLimits[k]);
            }
        }
        c0 = evaluate();  // also FK of q, for the drift
        const double drift = (data.linkPose[static_cast<size_t>(link)].translation - x0).norm();
        if (drift >= 1e-6)
            break;  // the correction could not hold the point (a limit or a singularity): keep the best so far
        if (c0 > best)
        {
            best = c0;
            bestQ = q;
        }
    }
    q = bestQ;
    robots::forwardKinematics(model, data, chain, q);
    return best;
}

}  // namespace throwkit::ik
