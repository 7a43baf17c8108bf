// throwkit::walking -- foot soles and support polygons (for the ZMP-inside-the-polygon checks).
#pragma once

#include <throwkit/walking/footstep.hpp>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace throwkit::walking
{

/// A rectangular sole centred on the foot frame.
struct FootGeometry
{
    double length = 0.21;  ///< along the foot's x axis [m] (Kajita 2001 §5: foot 0.21 m x 0.1 m)
    double width = 0.10;   ///< along the foot's y axis [m]
};

/// A convex polygon of at most 8 vertices, counter-clockwise (no heap allocation).
struct SupportPolygon
{
    std::array<Eigen::Vector2d, 8> vertices;
    int size = 0;
};

/// The sole of one foot.
/// \param[in] centre sole centre (x, y) [m]. \param[in] yaw heading [rad]. \param[in] foot sole size.
SupportPolygon footPolygon(const Eigen::Vector2d& centre, double yaw, const FootGeometry& foot);

/// Convex hull of two polygons (the double-support polygon of two soles).
SupportPolygon convexHull(const SupportPolygon& a, const SupportPolygon& b);

/// Signed distance of a point to the polygon boundary [m]: > 0 inside (distance to the nearest edge), < 0
/// outside (minus the distance to the polygon).
double signedDistance(const SupportPolygon& polygon, const Eigen::Vector2d& point);

/// Whether two convex polygons share any point (separating-axis test; touching counts as intersecting).
bool polygonsIntersect(const SupportPolygon& a, const SupportPolygon& b);

/// Indices k of the landings steps[k] whose sole intersects the sole of the supporting foot (the foot that is
/// down when it lands): the feet would collide. Kajita's circle (seed 001 Fig. 7) is an "ideal robot that can
/// step towards any direction"; with its 0.21 x 0.1 m soles 0.12 m apart, an 18 deg turn per step makes the
/// rotated inner heel reach the other sole.
std::vector<int> overlappingLandings(const FootstepPlan& footholds, const FootGeometry& foot);

}  // namespace throwkit::walking
