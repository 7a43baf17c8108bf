// throwkit::walking -- soles and support polygons.
#include <throwkit/walking/support_polygon.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace throwkit::walking
{

SupportPolygon footPolygon(const Eigen::Vector2d& centre, double yaw, const FootGeometry& foot)
{
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    const double hl = 0.5 * foot.length;
    const double hw = 0.5 * foot.width;
    const double corners[4][2] = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};  // counter-clockwise
    SupportPolygon polygon;
    for (const auto& k : corners)
    {
        polygon.vertices[polygon.size++] = centre + Eigen::Vector2d(c * k[0] - s * k[1], s * k[0] + c * k[1]);
    }
    return polygon;
}

namespace
{

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

SupportPolygon convexHull(const SupportPolygon& a, const SupportPolygon& b)
{
    // Andrew's monotone chain on the (at most 8) vertices.
    std::array<Eigen::Vector2d, 8> points;
    int n = 0;
    for (int i = 0; i < a.size && n < 8; ++i)
    {
        points[n++] = a.vertices[i];
    }
    for (int i = 0; i < b.size && n < 8; ++i)
    {
        points[n++] = b.vertices[i];
    }
    // Insertion sort by (x, y): n <= 8.
    for (int i = 1; i < n; ++i)
    {
        const Eigen::Vector2d key = points[i];
        int j = i - 1;
        while (j >= 0 && (points[j].x() > key.x() || (points[j].x() == key.x() && points[j].y() > key.y())))
        {
            points[j + 1] = points[j];
            --j;
        }
        points[j + 1] = key;
    }
    std::array<Eigen::Vector2d, 16> hull;
    int k = 0;
    for (int i = 0; i < n; ++i)
    {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
        {
            --k;
        }
        hull[k++] = points[i];
    }
    for (int i = n - 2, lower = k + 1; i >= 0; --i)
    {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
        {
            --k;
        }
        hull[k++] = points[i];
    }
    SupportPolygon out;
    out.size = std::min(k - 1, 8);
    for (int i = 0; i < out.size; ++i)
    {
        out.vertices[i] = hull[i];
    }
    return out;
}

double signedDistance(const SupportPolygon& polygon, const Eigen::Vector2d& point)
{
    bool inside = polygon.size >= 3;
    double edgeDistance = std::numeric_limits<double>::infinity();  // to the nearest edge line (inside)
    double segmentDistance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < polygon.size; ++i)
    {
        const Eigen::Vector2d& p = polygon.vertices[i];
        const Eigen::Vector2d& q = polygon.vertices[(i + 1) % polygon.size];
        const Eigen::Vector2d edge = q - p;
        const double length = edge.norm();
        if (length <= 0.0)
        {
            continue;
        }
        const Eigen::Vector2d d = point - p;
        const double side = (edge.x() * d.y() - edge.y() * d.x()) / length;  // > 0 left of the edge (inside)
        if (side < 0.0)
        {
            inside = false;
        }
        edgeDistance = std::min(edgeDistance, side);
        const double u = std::clamp(edge.dot(d) / (length * length), 0.0, 1.0);
        segmentDistance = std::min(segmentDistance, (d - u * edge).norm());
    }
    return inside ? edgeDistance : -segmentDistance;
}

bool polygonsIntersect(const SupportPolygon& a, const SupportPolygon& b)
{
    const SupportPolygon* polygons[2] = {&a, &b};
    for (const SupportPolygon* p : polygons)
    {
        for (int i = 0; i < p->size; ++i)
        {
            const Eigen::Vector2d edge = p->vertices[(i + 1) % p->size] - p->vertices[i];
            const Eigen::Vector2d normal(-edge.y(), edge.x());
            double minA = std::numeric_limits<double>::infinity();
            double maxA = -minA;
            double minB = minA;
            double maxB = -minA;
            for (int k = 0; k < a.size; ++k)
            {
                const double d = normal.dot(a.vertices[k]);
                minA = std::min(minA, d);
                maxA = std::max(maxA, d);
            }
            for (int k = 0; k < b.size; ++k)
            {
                const double d = normal.dot(b.vertices[k]);
                minB = std::min(minB, d);
                maxB = std::max(maxB, d);
            }
            if (maxA < minB || maxB < minA)
            {
                return false;  // a separating axis
            }
        }
    }
    return a.size > 0 && b.size > 0;
}

std::vector<int> overlappingLandings(const FootstepPlan& footholds, const FootGeometry& foot)
{
    std::vector<int> out;
    for (std::size_t k = 0; k < footholds.steps.size(); ++k)
    {
        const Footstep& landing = footholds.steps[k];
        const Footstep& support = footholds.support(k);
        if (polygonsIntersect(footPolygon(landing.position(), landing.yaw, foot),
                              footPolygon(support.position(), support.yaw, foot)))
        {
            out.push_back(static_cast<int>(k));
        }
    }
    return out;
}

}  // namespace throwkit::walking
