// Forward kinematics, Jacobians and centre of mass on the flat topological link array.
//
// Speed notes: libm sincos is about a quarter of a typical FK (docs/srm-paper-and-peers.md, peer figures), so
// the angles of a call are first turned into sines and cosines in one branch-free, vectorizable loop; then each
// joint composes with its parent using the cheapest path its axis allows (an axis-aligned rotation touches two
// columns of the rotation matrix). Nothing allocates: every buffer lives in Data.
#include <throwkit/robots/kinematics.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace throwkit::robots
{
static_assert(sizeof(Transform) == 12 * sizeof(double), "Transform must be 9 rotation + 3 translation doubles");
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
/// Written on raw column-major arrays: Eigen's 3-vector expressions leave most of the work unvectorized and
/// copy temporaries, and this runs once per link per FK.
/// P, pt: parent rotation (column-major, P[3*col + row]) and translation; R, t: the child's.
__attribute__((always_inline)) inline void composeJoint(const Joint& j, const double* P, const double* pt, double v,
                                                        double s, double c, double* R, double* t)
{
    const double* o = j.origin.translation.data();
    for (int r = 0; r < 3; ++r)
        t[r] = pt[r] + P[r] * o[0] + P[3 + r] * o[1] + P[6 + r] * o[2];
    double B[9];  // frame of the joint at q = 0: parent * origin
    if (j.originRotationIsIdentity)
        for (int k = 0; k < 9; ++k)
            B[k] = P[k];
    else
    {
        const double* O = j.origin.rotation.data();
        for (int col = 0; col < 3; ++col)
            for (int r = 0; r < 3; ++r)
                B[3 * col + r] = P[r] * O[3 * col] + P[3 + r] * O[3 * col + 1] + P[6 + r] * O[3 * col + 2];
    }
    if (j.type == JointType::Fixed || j.type == JointType::Prismatic)
    {
        for (int k = 0; k < 9; ++k)
            R[k] = B[k];
        if (j.type == JointType::Prismatic)
        {
            const double* a = j.axis.data();
            for (int r = 0; r < 3; ++r)
                t[r] += v * (B[r] * a[0] + B[3 + r] * a[1] + B[6 + r] * a[2]);
        }
        return;
    }
    switch (j.axisKind)
    {
        case AxisKind::X:  // B * Rx(v): columns 1 and 2 rotate
            for (int r = 0; r < 3; ++r)
            {
                R[r] = B[r];
                R[3 + r] = c * B[3 + r] + s * B[6 + r];
                R[6 + r] = c * B[6 + r] - s * B[3 + r];
            }
            break;
        case AxisKind::Y:
            for (int r = 0; r < 3; ++r)
            {
                R[r] = c * B[r] - s * B[6 + r];
                R[3 + r] = B[3 + r];
                R[6 + r] = s * B[r] + c * B[6 + r];
            }
            break;
        case AxisKind::Z:
            for (int r = 0; r < 3; ++r)
            {
                R[r] = c * B[r] + s * B[3 + r];
                R[3 + r] = c * B[3 + r] - s * B[r];
                R[6 + r] = B[6 + r];
            }
            break;
        case AxisKind::General: {
            // Rodrigues: Ra = c I + s [a]x + (1 - c) a a^T (column-major), then R = B * Ra.
            const double* a = j.axis.data();
            const double w = 1.0 - c;
            const double Ra[9] = {c + w * a[0] * a[0],        w * a[0] * a[1] + s * a[2], w * a[0] * a[2] - s * a[1],
                                  w * a[0] * a[1] - s * a[2], c + w * a[1] * a[1],        w * a[1] * a[2] + s * a[0],
                                  w * a[0] * a[2] + s * a[1], w * a[1] * a[2] - s * a[0], c + w * a[2] * a[2]};
            for (int col = 0; col < 3; ++col)
                for (int r = 0; r < 3; ++r)
                    R[3 * col + r] = B[r] * Ra[3 * col] + B[3 + r] * Ra[3 * col + 1] + B[6 + r] * Ra[3 * col + 2];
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
    // The pose just computed stays in locals: in depth-first order it is usually the next link's parent, and
    // reading it back from memory would stall on store forwarding in this latency-bound chain of products.
    double curR[9], curT[3], newR[9], newT[3];
    std::copy(base.rotation.data(), base.rotation.data() + 9, curR);
    std::copy(base.translation.data(), base.translation.data() + 3, curT);
    for (Eigen::Index i = 1; i < n; ++i)
    {
        const Joint& j = model.joints[static_cast<size_t>(i)];
        if (j.parentLink == i - 1)
            composeJoint(j, curR, curT, v[i], sb[i], cb[i], newR, newT);
        else
        {
            const Transform& P = data.linkPose[static_cast<size_t>(j.parentLink)];
            composeJoint(j, P.rotation.data(), P.translation.data(), v[i], sb[i], cb[i], newR, newT);
        }
        Transform& out = data.linkPose[static_cast<size_t>(i)];
        for (int k = 0; k < 9; ++k)
            curR[k] = out.rotation.data()[k] = newR[k];
        for (int k = 0; k < 3; ++k)
            curT[k] = out.translation.data()[k] = newT[k];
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
    bool small = true;
    for (size_t k = 0; k < m; ++k)
    {
        v[k] = jointValueOf(model.joints[static_cast<size_t>(links[k])], q);
        small &= std::fabs(v[k]) < 1e5;
    }
    if (small)
        for (size_t k = 0; k < m; ++k)
            sincosKernel(v[k], sb[k], cb[k]);
    else
        for (size_t k = 0; k < m; ++k)
            sincosAccurate(v[k], sb[k], cb[k]);
    data.linkPose[0] = base;
    // Along a chain each link's parent is the previous one: keep the running pose in locals (see above).
    double curR[9], curT[3], newR[9], newT[3];
    std::copy(base.rotation.data(), base.rotation.data() + 9, curR);
    std::copy(base.translation.data(), base.translation.data() + 3, curT);
    for (size_t k = 0; k < m; ++k)
    {
        const int i = links[k];
        composeJoint(model.joints[static_cast<size_t>(i)], curR, curT, v[k], sb[k], cb[k], newR, newT);
        Transform& out = data.linkPose[static_cast<size_t>(i)];
        for (int r = 0; r < 9; ++r)
            curR[r] = out.rotation.data()[r] = newR[r];
        for (int r = 0; r < 3; ++r)
            curT[r] = out.translation.data()[r] = newT[r];
    }
    return data.linkPose[static_cast<size_t>(chain.tip())];
}

void computeJacobian(const Model& model, const Data& data, int link, const JointSubset& subset,
                     Eigen::Ref<Eigen::MatrixXd> J, const Eigen::Vector3d& pointInLink)
{
    // Raw column writes: the columns are 6 contiguous doubles; Eigen's Ref with a runtime stride and 3-vector
    // temporaries cost more than the arithmetic here.
    double* Jd = J.data();
    const Eigen::Index ld = J.outerStride();
    const Eigen::Index cols = J.cols();
    for (Eigen::Index c = 0; c < cols; ++c)
        for (int r = 0; r < 6; ++r)
            Jd[c * ld + r] = 0.0;
    const Transform& T = data.linkPose[static_cast<size_t>(link)];
    const double* TR = T.rotation.data();
    double p[3];
    for (int r = 0; r < 3; ++r)
        p[r] = T.translation[r] + TR[r] * pointInLink[0] + TR[3 + r] * pointInLink[1] + TR[6 + r] * pointInLink[2];
    for (int i = link; i > 0; i = model.links[static_cast<size_t>(i)].parent)
    {
        const Joint& j = model.joints[static_cast<size_t>(i)];
        if (j.qIndex < 0)
            continue;
        const int col = subset.column(j.qIndex);
        if (col < 0)
            continue;
        const Transform& Tj = data.linkPose[static_cast<size_t>(i)];
        const double* R = Tj.rotation.data();
        double a[3];
        switch (j.axisKind)
        {
            case AxisKind::X: a[0] = R[0], a[1] = R[1], a[2] = R[2]; break;
            case AxisKind::Y: a[0] = R[3], a[1] = R[4], a[2] = R[5]; break;
            case AxisKind::Z: a[0] = R[6], a[1] = R[7], a[2] = R[8]; break;
            case AxisKind::General:
                for (int r = 0; r < 3; ++r)
                    a[r] = R[r] * j.axis[0] + R[3 + r] * j.axis[1] + R[6 + r] * j.axis[2];
                break;
        }
        const double m = j.mimic ? j.multiplier : 1.0;
        double* Jc = Jd + static_cast<Eigen::Index>(col) * ld;
        if (j.type == JointType::Prismatic)
        {
            for (int r = 0; r < 3; ++r)
                Jc[r] += m * a[r];
            continue;
        }
        const double d0 = p[0] - Tj.translation[0], d1 = p[1] - Tj.translation[1], d2 = p[2] - Tj.translation[2];
        Jc[0] += m * (a[1] * d2 - a[2] * d1);
        Jc[1] += m * (a[2] * d0 - a[0] * d2);
        Jc[2] += m * (a[0] * d1 - a[1] * d0);
        Jc[3] += m * a[0];
        Jc[4] += m * a[1];
        Jc[5] += m * a[2];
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
