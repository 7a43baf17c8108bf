#include <throwkit/robots/balance.hpp>

#include <throwkit/robots/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace throwkit::robots
{
namespace
{
double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

Eigen::Vector2d zeroMomentPoint(const Wrench& w, double h)
{
    const double fz = w[2];
    if (!(fz > 0.0))
        return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    return Eigen::Vector2d((h * w[0] - w[4]) / fz, (w[3] + h * w[1]) / fz);
}

Eigen::Vector3d centerOfMass(const Model& model, Data& data, const std::vector<PointMass>& carried)
{
    Eigen::Vector3d moment = model.totalMass * robots::centerOfMass(model, data);
    double mass = model.totalMass;
    for (const PointMass& pm : carried)
    {
        moment += pm.mass * data.linkPose[static_cast<size_t>(pm.link)].act(pm.point);
        mass += pm.mass;
    }
    return moment / mass;
}

void convexHull(std::vector<Eigen::Vector2d>& pts)
{
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    const size_t n = pts.size();
    if (n < 3)
        return;
    // Lower hull in place over the sorted points is not possible (the upper hull re-reads them), so build the
    // hull behind the input: the chain needs at most 2n slots.
    pts.resize(3 * n);
    Eigen::Vector2d* in = pts.data();
    Eigen::Vector2d* h = pts.data() + n;
    size_t k = 0;
    for (size_t i = 0; i < n; ++i)
    {
        while (k >= 2 && cross2(h[k - 2], h[k - 1], in[i]) <= 0)
            --k;
        h[k++] = in[i];
    }
    for (size_t i = n - 1, t = k + 1; i > 0; --i)
    {
        while (k >= t && cross2(h[k - 2], h[k - 1], in[i - 1]) <= 0)
            --k;
        h[k++] = in[i - 1];
    }
    const size_t m = k - 1;
    for (size_t i = 0; i < m; ++i)
        in[i] = h[i];
    pts.resize(m);
}

double signedDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
    if (poly.size() < 3 || !p.allFinite())
        return -std::numeric_limits<double>::infinity();
    bool inside = true;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < poly.size(); ++i)
    {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
        const Eigen::Vector2d e = b - a;
        if (cross2(a, b, p) < 0)
            inside = false;
        const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * e - p).norm());
    }
    return inside ? best : -best;
}

Feet::Feet(const Model& model, const std::string& leftSole, const std::string& rightSole)
{
    const std::array<const std::string*, 2> names{{&leftSole, &rightSole}};
    for (size_t s = 0; s < 2; ++s)
    {
        const int sole = model.linkIndex(*names[s]);
        if (sole <= 0)
            throw InputError("robot model: no sole link '" + *names[s] + "' (a whole-body model needs both soles)");
        sole_[s] = sole;
        // The sole frame in the frame of the first moving ancestor (fixed joints compose).
        Transform soleInFoot;
        int foot = sole;
        while (foot > 0 && !model.joints[static_cast<size_t>(foot)].moves())
        {
            soleInFoot = model.joints[static_cast<size_t>(foot)].origin * soleInFoot;
            foot = model.links[static_cast<size_t>(foot)].parent;
        }
        foot_[s] = foot;
        const Transform footInSole = soleInFoot.inverse();
        for (const auto& g : model.links[static_cast<size_t>(foot)].collisions)
        {
            if (g.shape != CollisionGeometry::Shape::Box)
                continue;
            const Transform T = footInSole * g.origin;
            for (int c = 0; c < 8; ++c)
            {
                const Eigen::Vector3d corner(((c & 1) ? 0.5 : -0.5) * g.size.x(), ((c & 2) ? 0.5 : -0.5) * g.size.y(),
                                             ((c & 4) ? 0.5 : -0.5) * g.size.z());
                const Eigen::Vector3d p = T.act(corner);
                if (std::fabs(p.z()) < 2e-3)
                    corners_[s].push_back(p);
            }
        }
        if (corners_[s].size() < 3)
            throw InputError("robot model: link '" + model.links[static_cast<size_t>(foot)].name +
                             "' has no collision box whose bottom face lies on the plane of '" + *names[s] + "'");
    }
}

void Feet::solePolygon(const Data& data, int side, std::vector<Eigen::Vector2d>& polygon) const
{
    polygon.clear();
    const Transform& T = data.linkPose[static_cast<size_t>(sole_[static_cast<size_t>(side)])];
    for (const Eigen::Vector3d& c : corners_[static_cast<size_t>(side)])
        polygon.push_back(T.act(c).head<2>());
    convexHull(polygon);
}

void Feet::supportPolygon(const Data& data, const Contacts& contacts, std::vector<Eigen::Vector2d>& polygon) const
{
    polygon.clear();
    for (int s = 0; s < 2; ++s)
    {
        if (!(s == 0 ? contacts.left : contacts.right))
            continue;
        const Transform& T = data.linkPose[static_cast<size_t>(sole_[static_cast<size_t>(s)])];
        for (const Eigen::Vector3d& c : corners_[static_cast<size_t>(s)])
            polygon.push_back(T.act(c).head<2>());
    }
    convexHull(polygon);
}

FootWrenches splitContactWrench(const Wrench& w, const Eigen::Vector3d& leftSole, const Eigen::Vector3d& rightSole,
                                const Contacts& contacts, double h)
{
    if (!contacts.any())
        throw InputError("contact split: no foot in contact");
    const Eigen::Vector3d f = w.head<3>();
    if (!(f.z() > 0.0))
        throw InputError("contact split: the contact force does not push up (f_z = " + std::to_string(f.z()) +
                         " N), the feet cannot supply it");
    const Eigen::Vector2d p = zeroMomentPoint(w, h);
    const Eigen::Vector3d P(p.x(), p.y(), h);
    // The wrench about the ZMP: horizontal moment zero by definition, the vertical moment remains.
    const Eigen::Vector3d nP = w.tail<3>() - P.cross(f);
    FootWrenches out;
    const Eigen::Vector2d aL = leftSole.head<2>(), aR = rightSole.head<2>();
    double alpha = contacts.left ? 1.0 : 0.0;
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();  // p - p'
    if (contacts.both())
    {
        const Eigen::Vector2d e = aL - aR;
        alpha = e.squaredNorm() > 0 ? std::clamp((p - aR).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.5;
        shift = p - (alpha * aL + (1 - alpha) * aR);
    }
    else
        shift = p - (contacts.left ? aL : aR);
    out.leftShare = alpha;
    const std::array<double, 2> share{{alpha, 1 - alpha}};
    const std::array<const Eigen::Vector3d*, 2> sole{{&leftSole, &rightSole}};
    for (size_t s = 0; s < 2; ++s)
    {
        out.cop[s] = (s == 0 ? aL : aR) + shift;
        const Eigen::Vector3d fi = share[s] * f;
        const Eigen::Vector3d ni(0, 0, share[s] * nP.z());  // about the centre of pressure
        const Eigen::Vector3d c(out.cop[s].x(), out.cop[s].y(), h);
        out.wrench[s].head<3>() = fi;
        out.wrench[s].tail<3>() = ni + (c - *sole[s]).cross(fi);  // about the sole origin
    }
    return out;
}

ContactDynamics::ContactDynamics(const Model& model, Feet feet)
    : model_(&model), feet_(std::move(feet)), all_(JointSubset::all(model)), J_(6, model.nq)
{
}

void ContactDynamics::compute(Data& data, const BaseMotion& base, const Eigen::Ref<const Eigen::VectorXd>& v,
                              const Eigen::Ref<const Eigen::VectorXd>& a, const Contacts& contacts,
                              Eigen::Ref<Eigen::VectorXd> tau, BalanceState& state,
                              const std::vector<PointMass>& carried, double groundHeight,
                              const Eigen::Vector3d& gravity)
{
    const Model& model = *model_;
    rneaFloating(model, data, base, v, a, tau, gravity, carried, &state.contactWrench);
    state.zmp = zeroMomentPoint(state.contactWrench, groundHeight);
    state.com = centerOfMass(model, data, carried);
    const Eigen::Vector3d& pl = data.linkPose[static_cast<size_t>(feet_.soleLink(0))].translation;
    const Eigen::Vector3d& pr = data.linkPose[static_cast<size_t>(feet_.soleLink(1))].translation;
    state.feet = splitContactWrench(state.contactWrench, pl, pr, contacts, groundHeight);
    for (int s = 0; s < 2; ++s)
    {
        if (!(s == 0 ? contacts.left : contacts.right))
            continue;
        computeJacobian(model, data, feet_.soleLink(s), all_, J_);
        tau.noalias() -= J_.transpose() * state.feet.wrench[static_cast<size_t>(s)];
    }
    feet_.supportPolygon(data, contacts, state.polygon);
    state.zmpMargin = signedDistance(state.polygon, state.zmp);
    state.comMargin = signedDistance(state.polygon, state.com.head<2>());
}

}  // namespace throwkit::robots
