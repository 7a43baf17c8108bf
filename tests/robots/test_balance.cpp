// Multibody ZMP, CoM projection, support polygon and the double-support contact-force split, against closed forms
// (static pose, LIPM motion, a point mass), symmetry, and an independent static equilibrium of each leg.
#include "biped_urdf.hpp"

#include <throwkit/robots/balance.hpp>
#include <throwkit/robots/dynamics.hpp>
#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace throwkit::robots;

namespace
{
const Model& hubo()
{
    static const Model m = loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    return m;
}

/// Root pose that puts the midpoint of the soles at the world origin for configuration q (level pelvis).
Transform standOn(const Model& m, const Eigen::VectorXd& q)
{
    Data d(m);
    forwardKinematics(m, d, q);
    const Eigen::Vector3d mid = 0.5 * (d.linkPose[static_cast<size_t>(m.linkIndex("left_sole"))].translation +
                                       d.linkPose[static_cast<size_t>(m.linkIndex("right_sole"))].translation);
    Transform T;
    T.translation = -mid;
    return T;
}

/// Home pose with random upper-body joints (legs and fingers at home).
Eigen::VectorXd randomUpperBody(const Model& m, unsigned seed)
{
    std::mt19937 rng(seed);
    Eigen::VectorXd q = m.homeConfiguration();
    for (const char* g : {"right_arm_waist", "left_arm"})
        for (int k : m.group(g)->qIndices)
        {
            std::uniform_real_distribution<double> u(m.lowerLimits[k], m.upperLimits[k]);
            q[k] = u(rng);
        }
    return q;
}

int ballLink() { return hubo().linkIndex("ball"); }
}  // namespace

TEST(Balance, StaticPoseZmpIsTheComProjection)
{
    const Model& m = hubo();
    Data d(m);
    ContactDynamics cd(m, Feet(m));
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nq);
    Eigen::VectorXd tau(m.nq);
    BalanceState st;
    for (unsigned seed = 1; seed <= 10; ++seed)
    {
        const Eigen::VectorXd q = randomUpperBody(m, seed);
        forwardKinematics(m, d, q, standOn(m, q));
        const std::vector<PointMass> ball{{ballLink(), Eigen::Vector3d::Zero(), 0.145}};
        cd.compute(d, BaseMotion{}, z, z, Contacts{}, tau, st, ball);
        EXPECT_LT((st.zmp - st.com.head<2>()).norm(), 1e-12) << seed;
        EXPECT_NEAR(st.contactWrench[2], (m.totalMass + 0.145) * 9.81, 1e-9);
        EXPECT_NEAR(st.zmpMargin, st.comMargin, 1e-12);
    }
}

TEST(Balance, TranslatingLipmMotionGivesTheLipmZmp)
{
    // The whole robot translates rigidly (fixed joints, no rotation) so that its CoM follows the LIPM solutions
    // x(t) = px + X0 cosh(t/Tc), y(t) = py + Y0 sinh(t/Tc) at constant height z_c, Tc = sqrt(z_c/g) (Kajita et
    // al. 2001, eqs. 20-21). No angular momentum changes, so the multibody ZMP must equal the LIPM ZMP
    // p = c - (z_c/g) c'' = (px, py) at every instant.
    const Model& m = hubo();
    Data d(m);
    ContactDynamics cd(m, Feet(m));
    const Eigen::VectorXd q = m.homeConfiguration(), z = Eigen::VectorXd::Zero(m.nq);
    const Transform T0 = standOn(m, q);
    forwardKinematics(m, d, q, T0);
    const Eigen::Vector3d c0 = centerOfMass(m, d, {});
    const double zc = c0.z(), g = 9.81, Tc = std::sqrt(zc / g);
    const double px = 0.03, py = -0.01, X0 = 0.02, Y0 = 0.015;
    Eigen::VectorXd tau(m.nq);
    BalanceState st;
    for (double t : {0.0, 0.1, 0.25, 0.4})
    {
        const Eigen::Vector3d c(px + X0 * std::cosh(t / Tc), py + Y0 * std::sinh(t / Tc), zc);
        const Eigen::Vector3d acc(X0 * std::cosh(t / Tc) / (Tc * Tc), Y0 * std::sinh(t / Tc) / (Tc * Tc), 0);
        Transform T = T0;
        T.translation += c - c0;
        BaseMotion bm;
        bm.linearVelocity = Eigen::Vector3d(X0 * std::sinh(t / Tc) / Tc, Y0 * std::cosh(t / Tc) / Tc, 0);
        bm.linearAcceleration = acc;
        forwardKinematics(m, d, q, T);
        cd.compute(d, bm, z, z, Contacts{}, tau, st);
        const Eigen::Vector2d lipm = c.head<2>() - (zc / g) * acc.head<2>();
        EXPECT_LT((st.zmp - lipm).norm(), 1e-12) << t;
        EXPECT_LT((st.zmp - Eigen::Vector2d(px, py)).norm(), 1e-12) << t;
    }
}

TEST(Balance, PointMassZmpOnARaisedPlaneClosedForm)
{
    // One free body (mass m at its com c): f = m (a - g), n_O = c x f. On the plane z = h the ZMP is
    // c_xy - (c_z - h) a_xy / (a_z + 9.81) (the line of action of f meets the plane).
    const Model m = loadModelFromStrings(
        R"(<robot name="b"><link name="b"><inertial><origin xyz="0.1 -0.2 0.05"/><mass value="3"/>
           <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link></robot>)");
    Data d(m);
    Transform T;
    T.translation = Eigen::Vector3d(0.3, 0.1, 0.8);
    forwardKinematics(m, d, Eigen::VectorXd::Zero(0), T);
    BaseMotion bm;
    bm.linearAcceleration = Eigen::Vector3d(1.5, -0.7, 2.0);
    Eigen::VectorXd tau(0);
    Wrench w;
    rneaFloating(m, d, bm, Eigen::VectorXd::Zero(0), Eigen::VectorXd::Zero(0), tau, Eigen::Vector3d(0, 0, -9.81), {},
                 &w);
    const Eigen::Vector3d c = T.translation + Eigen::Vector3d(0.1, -0.2, 0.05);
    const double h = 0.07;
    const Eigen::Vector2d p = zeroMomentPoint(w, h);
    const Eigen::Vector2d expect = c.head<2>() - (c.z() - h) * bm.linearAcceleration.head<2>() / (2.0 + 9.81);
    EXPECT_LT((p - expect).norm(), 1e-14);
    EXPECT_LT((w.head<3>() - 3.0 * Eigen::Vector3d(1.5, -0.7, 2.0 + 9.81)).norm(), 1e-12);
    // Falling freely: nothing can supply the wrench.
    bm.linearAcceleration = Eigen::Vector3d(0, 0, -9.81);
    rneaFloating(m, d, bm, Eigen::VectorXd::Zero(0), Eigen::VectorXd::Zero(0), tau, Eigen::Vector3d(0, 0, -9.81), {},
                 &w);
    EXPECT_TRUE(std::isnan(zeroMomentPoint(w).x()));
}

TEST(Balance, HuboSupportPolygonIsTheHullOfTheSoles)
{
    const Model& m = hubo();
    Data d(m);
    const Eigen::VectorXd q = m.homeConfiguration();
    forwardKinematics(m, d, q, standOn(m, q));
    const Feet feet(m);
    std::vector<Eigen::Vector2d> poly;
    feet.supportPolygon(d, Contacts{}, poly);
    ASSERT_EQ(poly.size(), 4u);
    // Each sole is the 0.215 x 0.124 m FootBase box (hubo-facts 2.2) centred under its sole frame.
    const double yl = d.linkPose[static_cast<size_t>(feet.soleLink(0))].translation.y();
    const double yr = d.linkPose[static_cast<size_t>(feet.soleLink(1))].translation.y();
    double minX = 1, maxX = -1, minY = 1, maxY = -1;
    for (const auto& p : poly)
    {
        minX = std::min(minX, p.x());
        maxX = std::max(maxX, p.x());
        minY = std::min(minY, p.y());
        maxY = std::max(maxY, p.y());
    }
    EXPECT_NEAR(maxX - minX, 0.215, 1e-9);
    EXPECT_NEAR(maxY - minY, yl - yr + 0.124, 1e-9);
    EXPECT_NEAR(signedDistance(poly, Eigen::Vector2d::Zero()), 0.1075, 1e-9);
    feet.supportPolygon(d, Contacts{true, false}, poly);
    EXPECT_LT(signedDistance(poly, Eigen::Vector2d::Zero()), 0);  // between the feet, outside the left sole
    EXPECT_NEAR(signedDistance(poly, Eigen::Vector2d(0, yl)), 0.062, 1e-9);
}

TEST(Balance, SymmetricStanceEachFootCarriesHalfTheWeight)
{
    const Model m = loadModelFromStrings(throwkit::test::bipedUrdf());
    Data d(m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
    for (const char* s : {"L", "R"})
    {
        q[m.qIndex(std::string(s) + "HP")] = -0.3;
        q[m.qIndex(std::string(s) + "KN")] = 0.6;
        q[m.qIndex(std::string(s) + "AP")] = -0.3;
    }
    q[m.qIndex("ARM")] = -0.8;
    forwardKinematics(m, d, q, standOn(m, q));
    ContactDynamics cd(m, Feet(m));
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nq);
    Eigen::VectorXd tau(m.nq);
    BalanceState st;
    cd.compute(d, BaseMotion{}, z, z, Contacts{}, tau, st);
    const double W = m.totalMass * 9.81;
    EXPECT_NEAR(st.feet.leftShare, 0.5, 1e-12);
    EXPECT_NEAR(st.feet.wrench[0][2], W / 2, 1e-9);
    EXPECT_NEAR(st.feet.wrench[1][2], W / 2, 1e-9);
    // Mirror symmetry of the leg torques: pitch joints equal, roll and yaw joints opposite.
    for (const char* j : {"HP", "KN", "AP"})
        EXPECT_NEAR(tau[m.qIndex(std::string("L") + j)], tau[m.qIndex(std::string("R") + j)], 1e-9) << j;
    for (const char* j : {"HY", "HR", "AR"})
        EXPECT_NEAR(tau[m.qIndex(std::string("L") + j)], -tau[m.qIndex(std::string("R") + j)], 1e-9) << j;
    // The knees carry half the weight above them: KN torque = moment of that load about the knee axis.
    EXPECT_GT(std::fabs(tau[m.qIndex("LKN")]), 1.0);
}

TEST(Balance, LegTorquesMatchAnIndependentStaticEquilibrium)
{
    // Static pose, feet wrenches from the split: each leg joint's torque must balance, about its axis, the weight
    // of the links below it and the ground wrench on its foot (subtree equilibrium, no RNEA or Jacobian used).
    const Model& m = hubo();
    Data d(m);
    const Feet feet(m);
    ContactDynamics cd(m, feet);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nq);
    Eigen::VectorXd tau(m.nq);
    BalanceState st;
    const Eigen::Vector3d g(0, 0, -9.81);
    for (unsigned seed = 21; seed <= 25; ++seed)
    {
        const Eigen::VectorXd q = randomUpperBody(m, seed);
        forwardKinematics(m, d, q, standOn(m, q));
        cd.compute(d, BaseMotion{}, z, z, Contacts{}, tau, st);
        // Sum of the foot wrenches (moved to the world origin) = the total contact wrench.
        Wrench sum = Wrench::Zero();
        for (int s = 0; s < 2; ++s)
        {
            const Eigen::Vector3d p = d.linkPose[static_cast<size_t>(feet.soleLink(s))].translation;
            sum.head<3>() += st.feet.wrench[static_cast<size_t>(s)].head<3>();
            sum.tail<3>() += st.feet.wrench[static_cast<size_t>(s)].tail<3>() +
                             p.cross(Eigen::Vector3d(st.feet.wrench[static_cast<size_t>(s)].head<3>()));
        }
        EXPECT_LT((sum - st.contactWrench).norm(), 1e-9);
        EXPECT_LT((st.feet.leftShare * st.feet.cop[0] + (1 - st.feet.leftShare) * st.feet.cop[1] - st.zmp).norm(),
                  1e-12);
        for (int s = 0; s < 2; ++s)
        {
            const int sole = feet.soleLink(s);
            const Eigen::Vector3d ps = d.linkPose[static_cast<size_t>(sole)].translation;
            const Wrench& wf = st.feet.wrench[static_cast<size_t>(s)];
            for (int l = sole; l > 0; l = m.links[static_cast<size_t>(l)].parent)
            {
                const Joint& j = m.joints[static_cast<size_t>(l)];
                if (j.qIndex < 0)
                    continue;
                const Eigen::Vector3d o = d.linkPose[static_cast<size_t>(l)].translation;
                const Eigen::Vector3d axis = d.linkPose[static_cast<size_t>(l)].rotation * j.axis;
                // Moment about o of everything acting on the subtree below the joint except the joint itself.
                Eigen::Vector3d n = (ps - o).cross(Eigen::Vector3d(wf.head<3>())) + wf.tail<3>();
                std::vector<int> stack{l};
                while (!stack.empty())
                {
                    const int k = stack.back();
                    stack.pop_back();
                    const Link& L = m.links[static_cast<size_t>(k)];
                    n += (d.linkPose[static_cast<size_t>(k)].act(L.com) - o).cross(L.mass * g);
                    for (int c : L.children)
                        stack.push_back(c);
                }
                EXPECT_NEAR(tau[j.qIndex], -axis.dot(n), 1e-9) << j.name << " seed " << seed;
            }
        }
    }
}

TEST(Balance, SingleSupportPutsEverythingOnTheStanceFoot)
{
    const Eigen::Vector3d L(0.0, 0.09, 0.0), R(0.1, -0.09, 0.0);
    Wrench w;
    w << 1.0, 2.0, 400.0, 3.0, -5.0, 0.7;
    const FootWrenches fw = splitContactWrench(w, L, R, Contacts{false, true});
    EXPECT_EQ(fw.leftShare, 0.0);
    EXPECT_LT(fw.wrench[0].norm(), 1e-15);
    EXPECT_LT((fw.cop[1] - zeroMomentPoint(w)).norm(), 1e-15);
    EXPECT_LT((fw.wrench[1].head<3>() - w.head<3>()).norm(), 1e-15);
    // The ZMP beyond the left sole centre along the line: clamped to the left foot.
    w << 0, 0, 400, 400 * 0.2, 0, 0;  // ZMP at y = 0.2
    const FootWrenches fl = splitContactWrench(w, L, R, Contacts{});
    EXPECT_EQ(fl.leftShare, 1.0);
    EXPECT_THROW(splitContactWrench(w, L, R, Contacts{false, false}), throwkit::InputError);
}

TEST(Balance, SplitFollowsTheZmpAlongTheLineBetweenTheSoles)
{
    // Soles at aL = (0, 0.1), aR = (0.2, -0.1) (a staggered stance). A 400 N vertical force whose ZMP lies a quarter
    // of the way from aR to aL, shifted 0.03 m off the line: alpha = 0.25, each centre of pressure is its sole
    // centre shifted by the same offset, and the force-weighted mean of the two is the ZMP.
    const Eigen::Vector3d L(0.0, 0.1, 0.0), R(0.2, -0.1, 0.0);
    const Eigen::Vector2d along = R.head<2>() + 0.25 * (L - R).head<2>();
    const Eigen::Vector2d normal = Eigen::Vector2d(1, 1).normalized();  // perpendicular to aL - aR = (-0.2, 0.2)
    const Eigen::Vector2d p = along + 0.03 * normal;
    Wrench w;
    const double fz = 400;
    w << 0, 0, fz, p.y() * fz, -p.x() * fz, 2.0;  // n_O = p x f (+ a vertical moment)
    ASSERT_LT((zeroMomentPoint(w) - p).norm(), 1e-15);
    const FootWrenches fw = splitContactWrench(w, L, R, Contacts{});
    EXPECT_NEAR(fw.leftShare, 0.25, 1e-12);
    EXPECT_NEAR(fw.wrench[0][2], 100.0, 1e-9);
    EXPECT_NEAR(fw.wrench[1][2], 300.0, 1e-9);
    EXPECT_LT((fw.cop[0] - (L.head<2>() + 0.03 * normal)).norm(), 1e-12);
    EXPECT_LT((fw.cop[1] - (R.head<2>() + 0.03 * normal)).norm(), 1e-12);
    // Vertical moment shared like the force.
    const Eigen::Vector3d cl(fw.cop[0].x(), fw.cop[0].y(), 0), cr(fw.cop[1].x(), fw.cop[1].y(), 0);
    const Eigen::Vector3d nl = Eigen::Vector3d(fw.wrench[0].tail<3>()) - (cl - L).cross(Eigen::Vector3d(fw.wrench[0].head<3>()));
    const Eigen::Vector3d nr = Eigen::Vector3d(fw.wrench[1].tail<3>()) - (cr - R).cross(Eigen::Vector3d(fw.wrench[1].head<3>()));
    EXPECT_NEAR(nl.z(), 0.5, 1e-12);
    EXPECT_NEAR(nr.z(), 1.5, 1e-12);
    EXPECT_LT(nl.head<2>().norm() + nr.head<2>().norm(), 1e-12);  // no horizontal moment about a centre of pressure
}
