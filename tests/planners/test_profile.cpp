// The release speed profile: continuity of position, velocity and acceleration, bounded jerk, exact hold.
#include <throwkit/planners/profile.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace throwkit::planners;

TEST(ReleaseProfile, ContinuousBoundedAndHoldsTheSpeed)
{
    for (double speed : {0.5, 4.9, 9.47})
        for (double hold : {0.0, 0.1, 0.25})
        {
            ReleaseProfileOptions o;
            o.hold = hold;
            const ReleaseProfile p(speed, o);
            // Starts and ends at rest, with zero acceleration.
            EXPECT_NEAR(p.at(0).velocity, 0, 1e-12);
            EXPECT_NEAR(p.at(0).acceleration, 0, 1e-12);
            EXPECT_NEAR(p.at(p.duration()).velocity, 0, 1e-9);
            EXPECT_NEAR(p.at(p.duration()).acceleration, 0, 1e-9);
            // Release point at distance 0, release speed over the whole hold.
            EXPECT_NEAR(p.at(p.releaseTime()).position, 0, 1e-12);
            for (double t = p.holdStart(); t <= p.holdEnd(); t += 0.001)
                EXPECT_NEAR(p.at(t).velocity, speed, 1e-9);
            // Continuity: state changes by O(dt) across every instant; acceleration and jerk bounded.
            const double dt = 1e-7;
            for (double t = dt; t < p.duration() - dt; t += 0.0005)
            {
                const MotionState a = p.at(t - dt), b = p.at(t + dt);
                EXPECT_LT(std::fabs(b.position - a.position), 2 * dt * (speed + 1e-9) + 1e-12);
                EXPECT_LT(std::fabs(b.velocity - a.velocity), 2 * dt * o.maxAcceleration * (1 + 1e-9));
                EXPECT_LT(std::fabs(b.acceleration - a.acceleration), 2 * dt * o.maxJerk * (1 + 1e-9));
                EXPECT_LE(std::fabs(p.at(t).acceleration), o.maxAcceleration + 1e-9);
                EXPECT_LE(std::fabs(p.at(t).jerk), o.maxJerk);
                // velocity is the derivative of position (central difference)
                EXPECT_NEAR((b.position - a.position) / (2 * dt), p.at(t).velocity, 1e-5);
            }
            // Line length: ramps cover v^2/(2 a_avg) each; the hold covers speed * hold.
            EXPECT_GE(p.length(), speed * hold);
        }
}

TEST(ReleaseProfile, RampIsTimeOptimalSCurve)
{
    // v >= A^2/J: three pieces, duration v/A + A/J.
    auto pieces = JerkProfile::ramp(6.0, 60.0, 2000.0);
    ASSERT_EQ(pieces.size(), 3u);
    double T = 0;
    for (auto& p : pieces)
        T += p.duration;
    EXPECT_NEAR(T, 6.0 / 60.0 + 60.0 / 2000.0, 1e-15);
    // Low speed: two pieces, duration 2 sqrt(v/J).
    pieces = JerkProfile::ramp(1.0, 60.0, 2000.0);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_NEAR(pieces[0].duration + pieces[1].duration, 2 * std::sqrt(1.0 / 2000.0), 1e-15);
    EXPECT_NEAR(JerkProfile(pieces).at(1.0).velocity, 1.0, 1e-12);
}

TEST(ReleaseProfile, SamplesAtTheControlPeriod)
{
    ReleaseProfileOptions o;
    const ReleaseProfile p(4.9, o);
    const auto t = p.sampleTimes();
    EXPECT_DOUBLE_EQ(t.front(), 0.0);
    EXPECT_NEAR(t.back(), p.duration(), 1e-12);
    for (size_t i = 1; i + 1 < t.size(); ++i)
        EXPECT_NEAR(t[i] - t[i - 1], 0.005, 1e-12);
}

TEST(JerkProfile, RestToRestCoversTheDistanceWithinLimits)
{
    for (double D : {1e-4, 0.01, 0.3, 1.0, 5.0})
        for (double V : {0.5, 3.0})
        {
            const JerkProfile p(JerkProfile::restToRest(D, V, 8.0, 60.0));
            EXPECT_NEAR(p.at(p.duration()).position, D, 1e-9 * std::max(1.0, D)) << D;
            EXPECT_NEAR(p.at(p.duration()).velocity, 0, 1e-9);
            EXPECT_NEAR(p.at(p.duration()).acceleration, 0, 1e-9);
            for (double t = 0; t <= p.duration(); t += p.duration() / 997)
            {
                const MotionState s = p.at(t);
                EXPECT_LE(s.velocity, V * (1 + 1e-12));
                EXPECT_GE(s.velocity, -1e-12);
                EXPECT_LE(std::fabs(s.acceleration), 8.0 + 1e-9);
                EXPECT_LE(std::fabs(s.jerk), 60.0);
            }
        }
}
