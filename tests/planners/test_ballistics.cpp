// Release solver and ball flight: closed forms, the paper's known answer, and drag invariants.
#include <throwkit/planners/ballistics.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit::planners;

namespace
{
constexpr double kDeg = 3.14159265358979323846 / 180.0;

BallModel vacuum()
{
    BallModel b;
    b.drag = false;
    return b;
}
}  // namespace

TEST(Ballistics, PaperKnownAnswer45DegreesTo914Metres)
{
    // Seed 002: 45 degrees from ground level to 9.14 m in vacuum needs 9.47 m/s (v = sqrt(g R)).
    const double v = releaseSpeedFor({0, 0, 0}, {9.14, 0, 0}, 45 * kDeg, vacuum());
    EXPECT_NEAR(v, std::sqrt(9.81 * 9.14), 1e-12);
    EXPECT_NEAR(v, 9.47, 0.005);
}

TEST(Ballistics, VacuumRangeFormulaAndFlightAgree)
{
    for (double e : {15.0, 30.0, 45.0, 60.0, 75.0})
        for (double v : {3.0, 7.5, 12.0})
        {
            const Flight f = fly({0, 0, 0}, v * releaseDirection(e * kDeg, 0.3), 0.0, vacuum());
            ASSERT_TRUE(f.reached);
            EXPECT_NEAR(f.landing.head<2>().norm(), v * v * std::sin(2 * e * kDeg) / 9.81, 1e-12);
            EXPECT_NEAR(f.time, 2 * v * std::sin(e * kDeg) / 9.81, 1e-12);
            EXPECT_NEAR(std::atan2(f.landing.y(), f.landing.x()), 0.3, 1e-12);
            // The solver inverts the flight.
            EXPECT_NEAR(releaseSpeedFor({0, 0, 0}, f.landing, e * kDeg, vacuum()), v, 1e-9);
        }
}

TEST(Ballistics, DragShortensTheRangeAndNeedsMoreSpeed)
{
    BallModel air;
    const Eigen::Vector3d v = 9.47 * releaseDirection(45 * kDeg, 0);
    const Flight inAir = fly({0, 0, 0}, v, 0.0, air);
    const Flight inVacuum = fly({0, 0, 0}, v, 0.0, vacuum());
    ASSERT_TRUE(inAir.reached);
    EXPECT_LT(inAir.landing.x(), inVacuum.landing.x());
    EXPECT_GT(inAir.landing.x(), 0.8 * inVacuum.landing.x());  // a baseball at 9.5 m/s loses a few percent
    const double needed = releaseSpeedFor({0, 0, 0}, {9.14, 0, 0}, 45 * kDeg, air);
    EXPECT_GT(needed, 9.47);
    // Flying at that speed lands on the target.
    const Flight check = fly({0, 0, 0}, needed * releaseDirection(45 * kDeg, 0), 0.0, air);
    EXPECT_NEAR(check.landing.x(), 9.14, 1e-3);
}

TEST(Ballistics, RungeKuttaMatchesVacuumWhenDragIsZero)
{
    BallModel b;
    b.dragCoefficient = 0.0;  // the integrator path with zero drag must reproduce the closed form
    const Eigen::Vector3d v(5, 1, 6);
    const Flight numeric = fly({0, 0, 1.5}, v, 0.3, b);
    const Flight exact = fly({0, 0, 1.5}, v, 0.3, vacuum());
    EXPECT_NEAR(numeric.time, exact.time, 1e-9);
    EXPECT_LT((numeric.landing - exact.landing).norm(), 1e-9);
}

TEST(Ballistics, MinimumSpeedElevation)
{
    // Level ground: 45 degrees and v = sqrt(g R).
    double v = 0;
    EXPECT_NEAR(minimumSpeedElevation({0, 0, 0}, {9.14, 0, 0}, vacuum(), &v), 45 * kDeg, 1e-12);
    EXPECT_NEAR(v, std::sqrt(9.81 * 9.14), 1e-12);
    // Release above the target: below 45 degrees, and no other elevation needs less speed.
    const Eigen::Vector3d release(0, 0, 1.8), plate(9.22, 0, 0.8);
    const double e = minimumSpeedElevation(release, plate, vacuum(), &v);
    EXPECT_LT(e, 45 * kDeg);
    for (double other = 5; other < 85; other += 2.5)
        EXPECT_GE(releaseSpeedFor(release, plate, other * kDeg, vacuum()), v - 1e-9);
    // With drag the optimum is found by search: still below 45 and a local minimum.
    BallModel air;
    double va = 0;
    const double ea = minimumSpeedElevation(release, plate, air, &va);
    EXPECT_LT(ea, 45 * kDeg);
    EXPECT_LE(va, releaseSpeedFor(release, plate, ea + 3 * kDeg, air));
    EXPECT_LE(va, releaseSpeedFor(release, plate, ea - 3 * kDeg, air));
    EXPECT_GT(va, v);
}

TEST(Ballistics, UnreachableTargetsGiveNaN)
{
    // An elevation whose line passes below the target can never reach it.
    EXPECT_TRUE(std::isnan(releaseSpeedFor({0, 0, 0}, {1, 0, 5}, 30 * kDeg, vacuum())));
    EXPECT_TRUE(std::isnan(releaseSpeedFor({0, 0, 0}, {0, 0, 0}, 30 * kDeg, vacuum())));
    // A ball thrown down from below the height never reaches it.
    EXPECT_FALSE(fly({0, 0, 0}, {1, 0, -1}, 1.0, vacuum()).reached);
}

TEST(Ballistics, FlightPathStartsAtTheReleaseAndEndsAtTheLanding)
{
    // The path fly() records (flight.csv, the flight figure): from the release to the crossing, every 0.01 s.
    for (const bool drag : {false, true})
    {
        BallModel ball = vacuum();
        ball.drag = drag;
        const Eigen::Vector3d p0(0.1, -0.4, 1.2), v0(5.0, 0.2, 4.0);
        std::vector<Eigen::Vector4d> path;
        const Flight f = fly(p0, v0, 0.0, ball, 1e-4, 20.0, &path, 0.01);
        ASSERT_TRUE(f.reached);
        ASSERT_GT(path.size(), 50u);
        EXPECT_LT((path.front().tail<3>() - p0).norm(), 1e-12);
        EXPECT_NEAR(path.back()[0], f.time, 1e-12);
        EXPECT_LT((path.back().tail<3>() - f.landing).norm(), 1e-12);
        for (size_t i = 1; i < path.size(); ++i)
            EXPECT_GT(path[i][0], path[i - 1][0]);
        // Vacuum: every point on the parabola.
        if (!drag)
        {
            for (const auto& q : path)
                EXPECT_NEAR(q[3], p0.z() + v0.z() * q[0] - 0.5 * ball.gravity * q[0] * q[0], 1e-9);
        }
        // Without a path the flight is the same.
        const Flight g = fly(p0, v0, 0.0, ball);
        EXPECT_EQ(g.landing, f.landing);
    }
}
