#include <throwkit/planners/ballistics.hpp>

#include <cmath>
#include <limits>

namespace throwkit::planners
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d acceleration(const Eigen::Vector3d& v, const BallModel& ball, double k)
{
    Eigen::Vector3d a(0, 0, -ball.gravity);
    if (ball.drag)
        a -= k * v.norm() * v;
    return a;
}
}  // namespace

double BallModel::radius() const
{
    return circumference / (2 * kPi);
}

double BallModel::dragFactor() const
{
    const double r = radius();
    return 0.5 * airDensity * dragCoefficient * kPi * r * r / mass;
}

Eigen::Vector3d releaseDirection(double elevation, double azimuth)
{
    return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

Flight fly(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double height, const BallModel& ball,
           double dt, double maxTime, std::vector<Eigen::Vector4d>* path, double pathPeriod)
{
    Flight f;
    const double g = ball.gravity;
    if (path)
        path->clear();
    auto record = [&](double t, const Eigen::Vector3d& p) {
        if (path && (path->empty() || t >= (*path).back()[0] + pathPeriod - 1e-12 || f.reached))
            path->emplace_back(t, p.x(), p.y(), p.z());
    };
    if (!ball.drag)
    {
        // z(t) = z0 + vz t - g t^2 / 2 = height, the later root.
        const double dz = position.z() - height;
        const double disc = velocity.z() * velocity.z() + 2 * g * dz;
        f.apex = position.z() + (velocity.z() > 0 ? velocity.z() * velocity.z() / (2 * g) : 0.0);
        if (disc < 0)
            return f;
        const double t = (velocity.z() + std::sqrt(disc)) / g;
        if (t < 0)
            return f;
        f.reached = true;
        f.time = t;
        f.landing = position + velocity * t + Eigen::Vector3d(0, 0, -0.5 * g * t * t);
        f.velocity = velocity + Eigen::Vector3d(0, 0, -g * t);
        for (double s = 0; path && s < t; s += pathPeriod)
            path->emplace_back(s, (position + velocity * s).x(), (position + velocity * s).y(),
                               position.z() + velocity.z() * s - 0.5 * g * s * s);
        if (path)
            path->emplace_back(t, f.landing.x(), f.landing.y(), f.landing.z());
        return f;
    }
    const double k = ball.dragFactor();
    Eigen::Vector3d p = position, v = velocity;
    f.apex = p.z();
    double t = 0;
    while (t < maxTime)
    {
        record(t, p);
        // Classical RK4 on (p, v).
        const Eigen::Vector3d a1 = acceleration(v, ball, k);
        const Eigen::Vector3d v2 = v + 0.5 * dt * a1, a2 = acceleration(v2, ball, k);
        const Eigen::Vector3d v3 = v + 0.5 * dt * a2, a3 = acceleration(v3, ball, k);
        const Eigen::Vector3d v4 = v + dt * a3, a4 = acceleration(v4, ball, k);
        const Eigen::Vector3d pn = p + dt / 6 * (v + 2 * v2 + 2 * v3 + v4);
        const Eigen::Vector3d vn = v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        f.apex = std::max(f.apex, pn.z());
        if (vn.z() < 0 && pn.z() <= height && p.z() > height)
        {
            // Cubic Hermite in z over the step; bisection for the crossing, then interpolate p and v.
            auto hz = [&](double s) {
                const double s2 = s * s, s3 = s2 * s;
                return (2 * s3 - 3 * s2 + 1) * p.z() + (s3 - 2 * s2 + s) * dt * v.z() + (-2 * s3 + 3 * s2) * pn.z() +
                       (s3 - s2) * dt * vn.z();
            };
            double lo = 0, hi = 1;
            for (int it = 0; it < 60; ++it)
            {
                const double mid = 0.5 * (lo + hi);
                (hz(mid) > height ? lo : hi) = mid;
            }
            const double s = 0.5 * (lo + hi), s2 = s * s, s3 = s2 * s;
            f.landing = (2 * s3 - 3 * s2 + 1) * p + (s3 - 2 * s2 + s) * dt * v + (-2 * s3 + 3 * s2) * pn +
                        (s3 - s2) * dt * vn;
            f.landing.z() = height;
            f.velocity = v + s * (vn - v);
            f.time = t + s * dt;
            f.reached = true;
            record(f.time, f.landing);
            return f;
        }
        if (vn.z() < 0 && pn.z() < height && p.z() <= height)
            return f;  // released below the height and never rose above it
        p = pn;
        v = vn;
        t += dt;
    }
    return f;
}

double releaseSpeedFor(const Eigen::Vector3d& release, const Eigen::Vector3d& target, double elevation,
                       const BallModel& ball)
{
    const Eigen::Vector2d d = (target - release).head<2>();
    const double R = d.norm();
    const double h = target.z() - release.z();
    const double c = std::cos(elevation);
    const double denom = 2 * c * c * (R * std::tan(elevation) - h);
    if (!(denom > 0) || R <= 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double vacuum = std::sqrt(ball.gravity * R * R / denom);
    if (!ball.drag)
        return vacuum;
    const double azimuth = std::atan2(d.y(), d.x());
    const Eigen::Vector3d dir = releaseDirection(elevation, azimuth);
    // Horizontal distance travelled when coming down to the target height grows with speed: bisect.
    auto reach = [&](double v) {
        const Flight f = fly(release, v * dir, target.z(), ball, 2e-3);
        return f.reached ? (f.landing - release).head<2>().norm() : 0.0;
    };
    double lo = vacuum, hi = vacuum * 1.5;
    for (int i = 0; i < 20 && reach(hi) < R; ++i)
        hi *= 1.5;
    if (reach(hi) < R)
        return std::numeric_limits<double>::quiet_NaN();
    for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; ++it)
    {
        const double mid = 0.5 * (lo + hi);
        (reach(mid) < R ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double minimumSpeedElevation(const Eigen::Vector3d& release, const Eigen::Vector3d& target, const BallModel& ball,
                             double* speed)
{
    const double R = (target - release).head<2>().norm();
    const double h = target.z() - release.z();
    if (!ball.drag)
    {
        const double s = std::sqrt(h * h + R * R);
        if (speed)
            *speed = std::sqrt(ball.gravity * (h + s));
        return std::atan2(h + s, R);
    }
    // Golden-section search of the speed over the elevations whose line passes above the target.
    double lo = std::atan2(h, R) + 1e-4, hi = kPi / 2 - 1e-3;
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    auto cost = [&](double e) {
        const double v = releaseSpeedFor(release, target, e, ball);
        return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
    };
    double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
    double fa = cost(a), fb = cost(b);
    for (int it = 0; it < 60; ++it)
    {
        if (fa < fb)
        {
            hi = b;
            b = a;
            fb = fa;
            a = hi - phi * (hi - lo);
            fa = cost(a);
        }
        else
        {
            lo = a;
            a = b;
            fa = fb;
            b = lo + phi * (hi - lo);
            fb = cost(b);
        }
    }
    const double e = 0.5 * (lo + hi);
    if (speed)
        *speed = cost(e);
    return e;
}

}  // namespace throwkit::planners
