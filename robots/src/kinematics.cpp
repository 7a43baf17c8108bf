// Forward kinematics, Jacobians and centre of mass on the flat topological link array.
//
// Speed notes: libm sincos is about a quarter of a typical FK (docs/srm-paper-and-peers.md, peer figures), so
// the angles of a call are first turned into sines and cosines in one branch-free, vectorizable loop; then each
// joint composes with its parent using the cheapest path its axis allows (an axis-aligned rotation touches two
// columns of the rotation matrix). Nothing allocates: every buffer lives in Data.
#include <throwkit/robots/kinematics.hpp>

#include <cmath>

namespace throwkit::robots
{
namespace
{

// sin and cos of x, fdlibm's kernels (__kernel_sin / __kernel_cos, |r| <= pi/4, error < 1 ulp) after a
// three-part Cody-Waite reduction by pi/2 (fdlibm e_rem_pio2 constants). Exact to ~1e-16 for |x| < 1e5;
// larger angles take libm.
inline void sincosKernel(double x, double& s, double& c)
{
    constexpr double twoOverPi = 6.36619772367581382433e-01;
    constexpr double pio2_1 = 1.57079632673412561417e+00;
    constexpr double pio2_2 = 6.07710050630396597660e-11;
    constexpr double pio2_3 = 2.02226624871116645580e-21;
    constexpr double roundMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    const double j = (x * twoOverPi + roundMagic) - roundMagic;
    const double r = ((x - j * pio2_1) - j * pio2_2) - j * pio2_3;
    const double z = r * r;
    const double sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    const double cr = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    const int n = static_cast<int>(j) & 3;
    const double ss = (n & 1) ? cr : sr;
    const double cc = (n & 1) ? sr : cr;
    s = (n & 2) ? -ss : ss;
    c = ((n + 1) & 2) ? -cc : cc;
}

inline void sincosAccurate(double x, double& s, double& c)
{
    if (std::fabs(x) < 1e5)
        sincosKernel(x, s, c);
    else
    {
        s = std::sin(x);
        c = std::cos(x);
    }
}

/// Pose of child link i from its parent's pose, with the joint at value v (sin s, cos c).
inline void composeJoint(const Joint& j, const Transform& parent, double v, double s, double c, Transform& out)
{
    // Frame of the joint at q = 0: parent * origin.
    out.translation.noalias() = parent.rotation * j.origin.translation;
    out.translation += parent.translation;
    if (j.originRotationIsIdentity)
        out.rotation = parent.rotation;
    else
        out.rotation.noalias() = parent.rotation * j.origin.rotation;
    if (j.type == JointType::Fixed)
        return;
    if (j.type == JointType::Prismatic)
    {
        out.translation.noalias() += v * (out.rotation * j.axis);
        return;
    }
    Eigen::Matrix3d& R = out.rotation;
    switch (j.axisKind)
    {
        case AxisKind::X: {
            // R * Rx(v): columns 1 and 2 rotate.
            const Eigen::Vector3d c1 = R.col(1), c2 = R.col(2);
            R.col(1) = c * c1 + s * c2;
            R.col(2) = c * c2 - s * c1;
            break;
        }
        case AxisKind::Y: {
            const Eigen::Vector3d c0 = R.col(0), c2 = R.col(2);
            R.col(0) = c * c0 - s * c2;
            R.col(2) = s * c0 + c * c2;
            break;
        }
        case AxisKind::Z: {
            const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1);
            R.col(0) = c * c0 + s * c1;
            R.col(1) = c * c1 - s * c0;
            break;
        }
        case AxisKind::General: {
            // Rodrigues: Ra = c I + s [a]x + (1 - c) a a^T.
            const Eigen::Vector3d& a = j.axis;
            Eigen::Matrix3d Ra;
            const double t = 1.0 - c;
            Ra << c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
                t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x(),
                t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z();
            const Eigen::Matrix3d R0 = R;
            R.noalias() = R0 * Ra;
            break;
        }
    }
}

inline double jointValueOf(const Joint& j, const Eigen::Ref<const Eigen::VectorXd>& q)
{
    if (j.qIndex < 0)
        return 0.0;
    const double v = q[j.qIndex];
    return j.mimic ? j.multiplier * v + j.offset : v;
}

}  // namespace

Chain::Chain(const Model& model, int tipLink) : tip_(tipLink)
{
    for (int l = tipLink; l > 0; l = model.links[static_cast<size_t>(l)].parent)
        links_.insert(links_.begin(), l);
}

JointSubset::JointSubset(const Model& model, const std::vector<int>& qIndices)
    : qIndices_(qIndices), columnOfQ_(static_cast<size_t>(model.nq), -1)
{
    for (size_t c = 0; c < qIndices_.size(); ++c)
        columnOfQ_[static_cast<size_t>(qIndices_[c])] = static_cast<int>(c);
}

JointSubset JointSubset::all(const Model& model)
{
    std::vector<int> idx(static_cast<size_t>(model.nq));
    for (int k = 0; k < model.nq; ++k)
        idx[static_cast<size_t>(k)] = k;
    return JointSubset(model, idx);
}

void computeJointValues(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q)
{
    const size_t n = model.joints.size();
    for (size_t i = 1; i < n; ++i)
        data.jointValue[static_cast<Eigen::Index>(i)] = jointValueOf(model.joints[i], q);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Transform& base)
{
    const Eigen::Index n = static_cast<Eigen::Index>(model.joints.size());
    computeJointValues(model, data, q);
    double* v = data.jointValue.data();
    double* sb = data.sinBuf.data();
    double* cb = data.cosBuf.data();
    bool small = true;
    for (Eigen::Index i = 1; i < n; ++i)
        small &= std::fabs(v[i]) < 1e5;
    if (small)
        for (Eigen::Index i = 1; i < n; ++i)
            sincosKernel(v[i], sb[i], cb[i]);
    else
        for (Eigen::Index i = 1; i < n; ++i)
            sincosAccurate(v[i], sb[i], cb[i]);
    data.linkPose[0] = base;
    for (Eigen::Index i = 1; i < n; ++i)
    {
        const Joint& j = model.joints[static_cast<size_t>(i)];
        composeJoint(j, data.linkPose[static_cast<size_t>(j.parentLink)], v[i], sb[i], cb[i],
                     data.linkPose[static_cast<size_t>(i)]);
    }
}

const Transform& forwardKinematics(const Model& model, Data& data, const Chain& chain,
                                   const Eigen::Ref<const Eigen::VectorXd>& q, const Transform& base)
{
    const auto& links = chain.links();
    const size_t m = links.size();
    // The chain's values go to the front of the scratch buffers so the trig loop is contiguous.
    double* v = data.scratch.data();
    double* sb = data.sinBuf.data();
    double* cb = data.cosBuf.data();
    for (size_t k = 0; k < m; ++k)
        v[k] = jointValueOf(model.joints[static_cast<size_t>(links[k])], q);
    for (size_t k = 0; k < m; ++k)
        sincosAccurate(v[k], sb[k], cb[k]);
    data.linkPose[0] = base;
    for (size_t k = 0; k < m; ++k)
    {
        const int i = links[k];
        const Joint& j = model.joints[static_cast<size_t>(i)];
        composeJoint(j, data.linkPose[static_cast<size_t>(j.parentLink)], v[k], sb[k], cb[k],
                     data.linkPose[static_cast<size_t>(i)]);
    }
    return data.linkPose[static_cast<size_t>(chain.tip())];
}

void computeJacobian(const Model& model, const Data& data, int link, const JointSubset& subset,
                     Eigen::Ref<Eigen::MatrixXd> J, const Eigen::Vector3d& pointInLink)
{
    J.setZero();
    const Transform& T = data.linkPose[static_cast<size_t>(link)];
    const Eigen::Vector3d p = T.rotation * pointInLink + T.translation;
    for (int i = link; i > 0; i = model.links[static_cast<size_t>(i)].parent)
    {
        const Joint& j = model.joints[static_cast<size_t>(i)];
        if (j.qIndex < 0)
            continue;
        const int col = subset.column(j.qIndex);
        if (col < 0)
            continue;
        const Transform& Tj = data.linkPose[static_cast<size_t>(i)];
        const Eigen::Vector3d a = Tj.rotation * j.axis;
        const double m = j.mimic ? j.multiplier : 1.0;
        if (j.type == JointType::Prismatic)
            J.col(col).head<3>() += m * a;
        else
        {
            J.col(col).head<3>() += m * a.cross(p - Tj.translation);
            J.col(col).tail<3>() += m * a;
        }
    }
}

const Eigen::Vector3d& centerOfMass(const Model& model, Data& data)
{
    const size_t n = model.links.size();
    for (size_t i = 0; i < n; ++i)
    {
        const Link& l = model.links[i];
        const Transform& T = data.linkPose[i];
        data.subtreeMass[i] = l.mass;
        data.subtreeMassMoment[i] = l.mass * (T.rotation * l.com + T.translation);
    }
    for (size_t i = n - 1; i > 0; --i)
    {
        const size_t p = static_cast<size_t>(model.links[i].parent);
        data.subtreeMass[p] += data.subtreeMass[i];
        data.subtreeMassMoment[p] += data.subtreeMassMoment[i];
    }
    data.com = data.subtreeMass[0] > 0 ? Eigen::Vector3d(data.subtreeMassMoment[0] / data.subtreeMass[0])
                                       : Eigen::Vector3d(data.linkPose[0].translation);
    return data.com;
}

void computeCenterOfMassJacobian(const Model& model, const Data& data, const JointSubset& subset,
                                 Eigen::Ref<Eigen::MatrixXd> Jcom)
{
    Jcom.setZero();
    const double M = data.subtreeMass[0];
    if (M <= 0)
        return;
    for (size_t i = 1; i < model.joints.size(); ++i)
    {
        const Joint& j = model.joints[i];
        if (j.qIndex < 0)
            continue;
        const int col = subset.column(j.qIndex);
        if (col < 0)
            continue;
        const Transform& Tj = data.linkPose[i];
        const Eigen::Vector3d a = Tj.rotation * j.axis;
        const double m = j.mimic ? j.multiplier : 1.0;
        // d(com)/dq = a x (sum m (c - p_j)) / M over the joint's subtree (revolute); a * m_sub / M (prismatic).
        if (j.type == JointType::Prismatic)
            Jcom.col(col) += m * a * (data.subtreeMass[i] / M);
        else
            Jcom.col(col) +=
                m * a.cross(data.subtreeMassMoment[i] - data.subtreeMass[i] * Tj.translation) / M;
    }
}

}  // namespace throwkit::robots
