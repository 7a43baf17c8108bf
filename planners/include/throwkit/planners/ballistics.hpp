// throwkit::planners -- ball flight: the release solver (target -> release speed or elevation) and the forward
// flight of a release state, in vacuum and with quadratic air drag.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace throwkit::planners
{

/// A ball and the air it flies through. Defaults: an official baseball (0.145 kg, 0.23 m circumference =
/// MLB rule 3.01: 5 oz, 9-9.25 in) with a drag coefficient of 0.35 (a typical value for a baseball at these
/// speeds) in sea-level air (1.2 kg/m^3), g = 9.81 m/s^2.
struct BallModel
{
    double mass = 0.145;                 ///< [kg]
    double circumference = 0.23;         ///< [m]
    double dragCoefficient = 0.35;       ///< Cd [-]
    double airDensity = 1.2;             ///< rho [kg/m^3]
    double gravity = 9.81;               ///< [m/s^2], along -z
    bool drag = true;                    ///< false: flight in vacuum

    double radius() const;               ///< circumference / (2 pi) [m]
    /// k in a = -k |v| v: 0.5 rho Cd A / m [1/m]
    double dragFactor() const;
};

/// Ball flight until it comes down to a given height.
struct Flight
{
    bool reached = false;          ///< the ball came down through `height` (false: it never rises/falls to it)
    double time = 0.0;             ///< [s] from release to crossing `height` on the way down
    Eigen::Vector3d landing = Eigen::Vector3d::Zero();   ///< where it crosses `height` [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< velocity there [m/s]
    double apex = 0.0;             ///< highest z [m]
};

/// Fly a ball from a release state until it descends through z = `height` (or `maxTime` passes).
/// Vacuum: closed form. Drag: classical RK4 with step `dt`, the crossing found by cubic Hermite interpolation.
/// `path`, when given, receives (t, x, y, z) of the flight every `pathPeriod` seconds and at the crossing.
Flight fly(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double height, const BallModel& ball,
           double dt = 1e-4, double maxTime = 20.0, std::vector<Eigen::Vector4d>* path = nullptr,
           double pathPeriod = 0.01);

/// Release direction from elevation (up from horizontal) and azimuth (about +z from +x) [rad].
Eigen::Vector3d releaseDirection(double elevation, double azimuth);

/// The speed at which a ball released at `release` with the given elevation (towards `target`'s azimuth)
/// passes through `target`. Vacuum: v^2 = g R^2 / (2 cos^2(e) (R tan(e) - h)), h = target z - release z,
/// R = horizontal distance. Drag: solved by bisection on fly(). Returns NaN when no speed reaches it (the
/// line of the elevation passes below the target: R tan(e) <= h).
double releaseSpeedFor(const Eigen::Vector3d& release, const Eigen::Vector3d& target, double elevation,
                       const BallModel& ball);

/// The elevation that needs the least release speed to reach `target`; in vacuum the closed form
/// tan(e*) = (h + sqrt(h^2 + R^2)) / R with v_min^2 = g (h + sqrt(h^2 + R^2)); with drag a golden-section
/// search over releaseSpeedFor(). Returns the elevation [rad]; `speed` receives the speed.
double minimumSpeedElevation(const Eigen::Vector3d& release, const Eigen::Vector3d& target, const BallModel& ball,
                             double* speed = nullptr);

}  // namespace throwkit::planners
