// Erbatur & Kurt natural-ZMP Fourier references: LIPM residual, convergence to the exact periodic closed forms,
// Gibbs overshoot, Lanczos sigma and the double support it creates (docs/walking-math.md §2.5-2.6, §2.8 items 5-6).
#include <throwkit/walking/errors.hpp>
#include <throwkit/walking/fourier.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tw = throwkit::walking;

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// walking-math §2.5: T0 = 1.5 s, z_c = 0.7 m, A = 0.05 m, b = 0.03 m, B = 0.105 m (7 cm/s).
tw::NaturalZmpParameters reference(int terms, tw::SigmaMode sigma, double d = 10.0)
{
    tw::NaturalZmpParameters p;
    p.stepTime = 1.5;
    p.comHeight = 0.7;
    p.zmpLateral = 0.05;
    p.zmpTravel = 0.03;
    p.stepLength = 0.105;
    p.terms = terms;
    p.sigma = sigma;
    p.sigmaD = d;
    return p;
}

struct Errors
{
    double com = 0.0;   ///< max |c - c_exact| over both axes
    double comX = 0.0;
    double comY = 0.0;
    double zmpX = 0.0;  ///< max |p_x - p_x,exact|
    double zmpY = 0.0;
};

/// Max deviation of the series from the closed forms over one walk cycle [0, 2 T0] on a grid fine enough to
/// resolve the error peaks next to the support exchanges (they sit about T0/N from them).
Errors seriesVsExact(const tw::NaturalZmpFourier& f, int samples)
{
    Errors e;
    const double period = 2.0 * f.parameters().stepTime;
    for (int i = 0; i <= samples; ++i)
    {
        const double t = period * i / samples;
        tw::ComState a;
        tw::ComState b;
        f.evaluate(t, a);
        f.evaluateExact(t, b);
        e.comX = std::max(e.comX, std::abs(a.position.x() - b.position.x()));
        e.comY = std::max(e.comY, std::abs(a.position.y() - b.position.y()));
        e.zmpX = std::max(e.zmpX, std::abs(a.zmp.x() - b.zmp.x()));
        e.zmpY = std::max(e.zmpY, std::abs(a.zmp.y() - b.zmp.y()));
    }
    e.com = std::max(e.comX, e.comY);
    return e;
}

}  // namespace

TEST(Fourier, SincIsUnnormalised)
{
    EXPECT_DOUBLE_EQ(tw::NaturalZmpFourier::sinc(0.0), 1.0);
    EXPECT_NEAR(tw::NaturalZmpFourier::sinc(kPi / 2.0), 2.0 / kPi, 1e-15);
    EXPECT_NEAR(tw::NaturalZmpFourier::sinc(kPi), 0.0, 1e-16);
    EXPECT_NEAR(tw::NaturalZmpFourier::sinc(1e-5), std::sin(1e-5) / 1e-5, 2.3e-16);
    // sigma_n = sinc(n pi/d) reaches 0 at n = d and is negative for d < n < 2d (not clipped).
    const tw::NaturalZmpFourier f(reference(40, tw::SigmaMode::Fixed, 10.0));
    EXPECT_NEAR(f.sigma(10), 0.0, 1e-16);
    EXPECT_LT(f.sigma(15), 0.0);
    EXPECT_NEAR(f.sigma(15), std::sin(1.5 * kPi) / (1.5 * kPi), 1e-15);
    EXPECT_NEAR(f.doubleSupportDuration(), 0.3, 1e-15);  // 2 T0/d
}

TEST(Fourier, SeriesSatisfiesTheLipmForAnyN)
{
    // walking-math §2.5: p_N - (c_N - c_N''/omega^2) = 0 identically (analytic derivatives; < 1e-12).
    for (tw::SigmaMode mode : {tw::SigmaMode::None, tw::SigmaMode::Lanczos, tw::SigmaMode::Fixed})
    {
        for (int n : {1, 2, 11, 101, 1001})
        {
            const tw::NaturalZmpFourier f(reference(n, mode));
            const double w2 = f.omega() * f.omega();
            double worst = 0.0;
            for (int i = 0; i <= 600; ++i)
            {
                tw::ComState s;
                f.evaluate(-1.0 + 7.0 * i / 600.0, s);
                worst = std::max(worst, (s.zmp - (s.position - s.acceleration / w2)).cwiseAbs().maxCoeff());
            }
            EXPECT_LT(worst, 1e-12) << "N=" << n;
        }
    }
}

TEST(Fourier, AnalyticDerivativesMatchFiniteDifferences)
{
    const tw::NaturalZmpFourier f(reference(101, tw::SigmaMode::Fixed));
    const double h = 1e-5;
    for (double t = 0.05; t < 3.0; t += 0.137)
    {
        tw::ComState s;
        tw::ComState ahead;
        tw::ComState behind;
        f.evaluate(t, s);
        f.evaluate(t + h, ahead);
        f.evaluate(t - h, behind);
        EXPECT_LT(((ahead.position - behind.position) / (2.0 * h) - s.velocity).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_LT(((ahead.velocity - behind.velocity) / (2.0 * h) - s.acceleration).cwiseAbs().maxCoeff(), 1e-6);
    }
}

TEST(Fourier, ExactClosedFormsAreThePeriodicLipmSolution)
{
    // c_y, c_x of walking-math §2.5: p = c - c''/omega^2 on every step, C^1 across the exchanges, and periodic
    // (c_y with 2 T0; c_x advances 2B per cycle, mean speed B/T0 = 7 cm/s).
    const tw::NaturalZmpFourier f(reference(11, tw::SigmaMode::None));
    const double w2 = f.omega() * f.omega();
    const double t0 = 1.5;
    for (double t = -2.0; t < 5.0; t += 0.0731)
    {
        tw::ComState s;
        tw::ComState later;
        f.evaluateExact(t, s);
        f.evaluateExact(t + 2.0 * t0, later);
        EXPECT_LT((s.zmp - (s.position - s.acceleration / w2)).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_NEAR(later.position.y(), s.position.y(), 1e-14);
        EXPECT_NEAR(later.position.x() - s.position.x(), 2.0 * 0.105, 1e-14);
    }
    for (int k = -1; k <= 3; ++k)
    {
        tw::ComState before;
        tw::ComState after;
        f.evaluateExact(k * t0 - 1e-12, before);
        f.evaluateExact(k * t0 + 1e-12, after);
        EXPECT_LT((after.position - before.position).cwiseAbs().maxCoeff(), 1e-11);
        EXPECT_LT((after.velocity - before.velocity).cwiseAbs().maxCoeff(), 1e-10);
        EXPECT_NEAR(std::abs(after.zmp.y() - before.zmp.y()), 0.1, 1e-12);  // the ZMP jumps 2A
    }
    // Derived numbers: max c_y = A (1 - sech(omega T0/2)) = 0.0440 m (T0 = 1.5), 0.0496 m (T0 = 3);
    // c_x'(0) = 2b/T0 + (B - 2b) omega / (2 tanh(omega T0/2)).
    tw::ComState mid;
    f.evaluateExact(0.75, mid);
    EXPECT_NEAR(mid.position.y(), 0.05 * (1.0 - 1.0 / std::cosh(0.75 * f.omega())), 1e-15);
    EXPECT_NEAR(mid.position.y(), 0.0440, 5e-5);
    tw::NaturalZmpParameters slow = reference(11, tw::SigmaMode::None);
    slow.stepTime = 3.0;
    tw::ComState midSlow;
    tw::NaturalZmpFourier(slow).evaluateExact(1.5, midSlow);
    EXPECT_NEAR(midSlow.position.y(), 0.0496, 5e-5);
    tw::ComState start;
    f.evaluateExact(0.0, start);
    EXPECT_NEAR(start.velocity.x(), 2.0 * 0.03 / t0 + 0.045 * f.omega() / (2.0 * std::tanh(0.75 * f.omega())), 1e-14);
}

TEST(Fourier, SeriesConvergesToTheClosedForms)
{
    // walking-math §2.5 table (T0 = 1.5 s, z_c = 0.7 m): N = 11 -> c_x 1.4e-4, c_y 2.6e-4. The CoM coefficients
    // fall as 1/n^3, so the sup error falls as 1/N^2. Resolving the peak (about 4 ms after each exchange at
    // N = 101) gives 3.75e-6 at N = 101 and 3.9e-8 at N = 1001; the §2.5 table's 3.0e-6 and 5.7e-9 come from a
    // grid that misses that peak (its own 1/N^2 claim predicts ~3e-8 at N = 1001). The bound tested here is the
    // resolved sup error.
    const Errors e11 = seriesVsExact(tw::NaturalZmpFourier(reference(11, tw::SigmaMode::None)), 30000);
    EXPECT_NEAR(e11.comX, 1.4e-4, 0.05e-4);
    EXPECT_NEAR(e11.comY, 2.6e-4, 0.1e-4);
    const Errors e101 = seriesVsExact(tw::NaturalZmpFourier(reference(101, tw::SigmaMode::None)), 30000);
    EXPECT_LT(e101.com, 3.8e-6);
    EXPECT_GT(e101.com, 3.0e-6);
    const Errors e1001 = seriesVsExact(tw::NaturalZmpFourier(reference(1001, tw::SigmaMode::None)), 300000);
    EXPECT_LT(e1001.com, 4.0e-8);
    // 1/N^2: the ratio of the sup errors for N = 101 and 1001 is (1001/101)^2 = 98 to within 5%.
    EXPECT_NEAR(e101.com / e1001.com, (1001.0 / 101.0) * (1001.0 / 101.0), 5.0);
}

TEST(Fourier, GibbsOvershootWithoutAndWithLanczosSigma)
{
    // walking-math §2.6: overshoot as a fraction of the jump (2A for p_y, B - 2b for p_x).
    struct Case
    {
        int n;
        double plain, lanczos;
    };
    const Case cases[] = {{9, 0.09116, 0.01137}, {49, 0.08956, 0.01185}, {199, 0.08949, 0.01187}};
    const tw::NaturalZmpFourier exact(reference(1, tw::SigmaMode::None));  // the unsmoothed references
    for (const Case& c : cases)
    {
        for (tw::SigmaMode mode : {tw::SigmaMode::None, tw::SigmaMode::Lanczos})
        {
            const tw::NaturalZmpFourier f(reference(c.n, mode));
            double peakY = -1.0;
            double peakX = -1.0;
            const int samples = 200000;
            for (int i = 1; i < samples; ++i)
            {
                const double tau = 0.75 * i / samples;  // (0, T0/2) after an exchange
                tw::ComState s;
                tw::ComState ref;
                f.evaluate(tau, s);
                peakY = std::max(peakY, s.zmp.y());
                f.evaluate(1.5 + tau, s);
                exact.evaluateExact(1.5 + tau, ref);
                peakX = std::max(peakX, s.zmp.x() - ref.zmp.x());
            }
            const double expected = mode == tw::SigmaMode::None ? c.plain : c.lanczos;
            EXPECT_NEAR((peakY - 0.05) / 0.1, expected, 1e-5) << "N=" << c.n;
            // p_x: walking-math gives 9.156/8.956/8.949% and 1.287/1.191/1.187%.
            const double expectedX = mode == tw::SigmaMode::None ? (c.n == 9 ? 0.09156 : c.plain)
                                                                 : (c.n == 9 ? 0.01287 : (c.n == 49 ? 0.01191 : 0.01187));
            EXPECT_NEAR(peakX / 0.045, expectedX, 1e-5) << "N=" << c.n;
        }
    }
    // The N -> infinity limit without sigma: Si(pi)/pi - 1/2 = 8.949% (a peak of 1.17898 A).
    EXPECT_NEAR(1.0 + 2.0 * 0.08949, 1.17898, 1e-4);
}

TEST(Fourier, FixedSigmaMakesATrapezoidWithDoubleSupport)
{
    // walking-math §2.6: with sigma_n = sinc(n pi/d) the series is the box filter of the references over +-T0/d;
    // p_y becomes a trapezoid whose transition lasts T_ds = 2 T0/d (0.3 s at d = 10). At N = 4001:
    // max |p_y - trapezoid| = 1.3e-5, max |p_x - box(p_x)| = 5.7e-6, and p_y stays within +-A (the overshoot,
    // 8.95% of the jump without sigma, is down to 4e-6 m = 0.004% of it, vanishing as d/N).
    const tw::NaturalZmpFourier f(reference(4001, tw::SigmaMode::Fixed, 10.0));
    const double a = 0.05;
    const double h = f.halfWindow();
    EXPECT_NEAR(h, 0.15, 1e-15);
    // The exact (box-filtered) reference: linear from -A to A over [-h, h], flat A on [h, T0 - h].
    for (double t = -h; t <= h; t += h / 10.0)
    {
        tw::ComState s;
        f.evaluateExact(t, s);
        EXPECT_NEAR(s.zmp.y(), a * t / h, 1e-14);
    }
    tw::NaturalZmpFourier plain(reference(1, tw::SigmaMode::None));
    for (double t = h; t <= 1.5 - h; t += 0.01)
    {
        tw::ComState s;
        tw::ComState raw;
        f.evaluateExact(t, s);
        plain.evaluateExact(t, raw);
        EXPECT_NEAR(s.zmp.y(), a, 1e-15);
        EXPECT_NEAR(s.zmp.x(), raw.zmp.x(), 1e-15);  // single support ZMP unchanged outside the window
    }
    // Trapezoid corners: the transition is exactly T_ds = 2h long.
    tw::ComState corner;
    f.evaluateExact(h - 1e-3, corner);
    EXPECT_LT(corner.zmp.y(), a - 1e-4);
    f.evaluateExact(h, corner);
    EXPECT_NEAR(corner.zmp.y(), a, 1e-15);
    EXPECT_NEAR(2.0 * h, 2.0 * 1.5 / 10.0, 1e-15);

    const Errors e = seriesVsExact(f, 6000);
    EXPECT_LT(e.zmpY, 1.3e-5);
    EXPECT_LT(e.zmpX, 6.0e-6);
    EXPECT_LT(e.com, 1e-11);  // the CoM series converges much faster (1/n^3 times sigma)
    double peak = 0.0;
    for (int i = 0; i <= 20000; ++i)
    {
        tw::ComState s;
        f.evaluate(3.0 * i / 20000.0, s);
        peak = std::max(peak, std::abs(s.zmp.y()));
    }
    EXPECT_LT(peak - a, 5e-6);
    EXPECT_LT((peak - a) / (2.0 * a), 1e-4);
}

TEST(Fourier, SmoothedCoMIsTheLipmSolutionForTheSmoothedZmp)
{
    // LTI filtering commutes with the LIPM (walking-math §2.6): the sigma-weighted CoM series equals the
    // box-filtered exact CoM, and the box-filtered exact CoM satisfies the LIPM for the box-filtered ZMP.
    for (double d : {10.0, 30.0})
    {
        const tw::NaturalZmpFourier f(reference(1001, tw::SigmaMode::Fixed, d));
        const double w2 = f.omega() * f.omega();
        for (double t = -0.3; t < 3.3; t += 0.0123)
        {
            tw::ComState s;
            tw::ComState x;
            f.evaluate(t, s);
            f.evaluateExact(t, x);
            EXPECT_LT((s.position - x.position).cwiseAbs().maxCoeff(), 1e-9);
            EXPECT_LT((s.velocity - x.velocity).cwiseAbs().maxCoeff(), 3e-7);
            EXPECT_LT((x.zmp - (x.position - x.acceleration / w2)).cwiseAbs().maxCoeff(), 1e-13);
        }
    }
}

TEST(Fourier, RejectsBadParameters)
{
    auto bad = [](auto mutate)
    {
        tw::NaturalZmpParameters p = reference(101, tw::SigmaMode::Fixed);
        mutate(p);
        EXPECT_THROW(tw::NaturalZmpFourier{p}, tw::WalkingInputError);
    };
    bad([](tw::NaturalZmpParameters& p) { p.terms = 0; });
    bad([](tw::NaturalZmpParameters& p) { p.terms = -5; });
    bad([](tw::NaturalZmpParameters& p) { p.sigmaD = 0.0; });
    bad([](tw::NaturalZmpParameters& p) { p.sigmaD = -2.0; });
    bad([](tw::NaturalZmpParameters& p) { p.stepTime = 0.0; });
    bad([](tw::NaturalZmpParameters& p) { p.comHeight = -0.7; });
    bad([](tw::NaturalZmpParameters& p) { p.zmpLateral = -0.01; });
    try
    {
        tw::NaturalZmpParameters p = reference(101, tw::SigmaMode::Fixed);
        p.sigmaD = 0.0;
        tw::NaturalZmpFourier f(p);
        FAIL();
    }
    catch (const tw::WalkingInputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("sigmaD"), std::string::npos);
    }
    // d <= 2 leaves no single support in a walk.
    tw::FourierWalkOptions o;
    o.zmp.sigmaD = 2.0;
    EXPECT_THROW(tw::generateFourierWalk(o), tw::WalkingInputError);
    o.zmp.sigmaD = 10.0;
    o.steps = 0;
    EXPECT_THROW(tw::generateFourierWalk(o), tw::WalkingInputError);
}
