// Steady-run order analysis: the whole chain angle track -> mean rotation -> angle-domain
// resampling -> FFTW harmonics, against closed-form truth (SignalTestSupport.h).

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/TorsionalDisplacement.h>

#include "SignalTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;
using torsion::test::Harmonic;

namespace {

const std::vector<Harmonic> kHarmonics{
    {0.5, 5e-4, 1.0}, {3.0, 1e-3, 0.4},   {4.5, 4e-4, -1.2},
    {6.0, 2e-4, 2.5}, {12.0, 1e-4, -2.9}, {24.0, 5e-5, 0.3},
};

std::size_t indexOf(const std::vector<OrderEstimate> &v, double order)
{
    for (std::size_t k = 0; k < v.size(); ++k)
        if (std::abs(v[k].order - order) < 1e-12)
            return k;
    return v.size();
}

} // namespace

class TestOrderAnalysis : public QObject
{
    Q_OBJECT

private slots:
    void pureToneClosedForm()
    {
        // A pure order-3 tone on an angle-domain signal built directly: one bin, exact value.
        AngleDomainSignal s;
        s.samplesPerCycle = 64;
        s.startAngle_rad = 8.0 * std::numbers::pi; // a cycle boundary, not 0
        const std::size_t n = 10 * 64;
        const double step = s.angleStep_rad();
        for (std::size_t j = 0; j < n; ++j) {
            const double a = s.startAngle_rad + static_cast<double>(j) * step;
            s.time_s.push_back(a / 100.0);
            s.displacement_rad.push_back(2e-3 * std::cos(3.0 * a + 0.7));
        }
        s.endTime_s = (s.startAngle_rad + static_cast<double>(n) * step) / 100.0;
        HarmonicOptions opt;
        opt.orders = {2.5, 3.0, 3.5};
        const OrderSpectrum r = analyseOrders(s, opt);
        QCOMPARE(r.cycles, std::size_t(10));
        TORSION_COMPARE_NEAR(r.meanSpeed_rad_s, 100.0, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(r.orders[1].amplitude_rad(), 2e-3, 1e-15, 1e-12);
        TORSION_COMPARE_NEAR(r.orders[1].phase_rad(), 0.7, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(r.orders[0].amplitude_rad(), 0.0, 1e-15, 0.0);
        TORSION_COMPARE_NEAR(r.orders[2].amplitude_rad(), 0.0, 1e-15, 0.0);
        // Noise-free: the noise floor is at rounding level.
        QVERIFY(r.orders[1].componentStdErr_rad < 1e-15);
    }

    void steadyRuns_data()
    {
        QTest::addColumn<double>("speed_rpm");
        QTest::addColumn<double>("duration_s");
        QTest::addColumn<int>("samplesPerRev");
        QTest::newRow("1000 rpm, 2.37 s (not whole cycles)") << 1000.0 << 2.37 << 360;
        QTest::newRow("1850 rpm, 1.111 s") << 1850.0 << 1.111 << 360;
        QTest::newRow("3000 rpm, 0.8 s, 720 samples/rev") << 3000.0 << 0.8 << 720;
    }
    void steadyRuns()
    {
        QFETCH(double, speed_rpm);
        QFETCH(double, duration_s);
        QFETCH(int, samplesPerRev);
        const double omega = rpmToRadPerSecond(speed_rpm);
        const AngleTrack track =
            torsion::test::steadyTrack(kHarmonics, omega, duration_s, samplesPerRev);
        ResampleOptions ro;
        ro.maxOrder = 24.0;
        const AngleDomainSignal s = resampleToAngle(track, ro);
        // Whole cycles only, and the warning says so.
        const double c = 4.0 * std::numbers::pi;
        const double expectedCycles =
            std::floor(track.angle_rad.back() / c) - std::ceil(track.angle_rad.front() / c);
        QCOMPARE(static_cast<double>(s.cycleCount()), expectedCycles);
        QVERIFY(!s.warnings.empty());
        const OrderSpectrum r = analyseOrders(s);
        TORSION_COMPARE_NEAR(r.speed_rpm, speed_rpm, 0.0, 1e-9);
        const double t0 = torsion::test::steadyZeroCrossing(kHarmonics, omega);
        for (const Harmonic &h : kHarmonics) {
            const std::size_t k = indexOf(r.orders, h.order);
            QVERIFY(k < r.orders.size());
            const std::complex<double> truth = torsion::test::steadyTruth(h, omega, t0);
            // Four-point interpolation error scales as (order * sample step)^4.
            const double tol =
                1e-9 + 2e-3 * h.amplitude_rad * std::pow(h.order / 24.0 * 360.0 / samplesPerRev, 4);
            TORSION_COMPARE_NEAR(std::abs(r.orders[k].phasor_rad - truth), 0.0, tol, 0.0);
        }
        // Orders that are not in the signal stay at the interpolation-error level.
        for (const OrderEstimate &e : r.orders) {
            bool present = false;
            for (const Harmonic &h : kHarmonics)
                present = present || std::abs(h.order - e.order) < 1e-12;
            if (!present)
                TORSION_COMPARE_NEAR(e.amplitude_rad(), 0.0, 2e-8, 0.0);
        }
    }

    void noiseWithinStatedStandardError()
    {
        // White angle noise: over many seeds the z-scores of Re and Im must have std ~ 1.
        const double omega = rpmToRadPerSecond(1500.0);
        const std::vector<Harmonic> h{{3.0, 1e-3, 0.4}, {4.5, 4e-4, -1.2}, {9.0, 2e-4, 2.0}};
        const double t0 = torsion::test::steadyZeroCrossing(h, omega);
        double sumZ2 = 0.0;
        int count = 0;
        int beyond3 = 0;
        for (std::uint64_t seed = 1; seed <= 60; ++seed) {
            const AngleTrack track = torsion::test::steadyTrack(h, omega, 0.8, 360, 2e-4, seed);
            ResampleOptions ro;
            ro.maxOrder = 12.0;
            HarmonicOptions ho;
            ho.orders = {3.0, 4.5, 9.0};
            const OrderSpectrum r = analyseOrders(resampleToAngle(track, ro), ho);
            for (std::size_t k = 0; k < h.size(); ++k) {
                const std::complex<double> err =
                    r.orders[k].phasor_rad - torsion::test::steadyTruth(h[k], omega, t0);
                const double s = r.orders[k].componentStdErr_rad;
                QVERIFY(std::isfinite(s) && s > 0.0);
                for (double z : {err.real() / s, err.imag() / s}) {
                    sumZ2 += z * z;
                    ++count;
                    beyond3 += std::abs(z) > 3.5 ? 1 : 0;
                }
            }
        }
        const double zStd = std::sqrt(sumZ2 / count);
        qInfo("z-score std over %d components: %.3f", count, zStd);
        TORSION_COMPARE_NEAR(zStd, 1.0, 0.2, 0.0);
        QVERIFY(beyond3 <= 2);
    }

    void blockScatterAgreesWithNoiseFloor()
    {
        const double omega = rpmToRadPerSecond(2000.0);
        const std::vector<Harmonic> h{{6.0, 5e-4, 1.1}};
        double sumZ2Scatter = 0.0;
        int count = 0;
        const double t0 = torsion::test::steadyZeroCrossing(h, omega);
        for (std::uint64_t seed = 1; seed <= 40; ++seed) {
            const AngleTrack track = torsion::test::steadyTrack(h, omega, 1.0, 360, 2e-4, seed);
            ResampleOptions ro;
            ro.maxOrder = 12.0;
            const AngleDomainSignal s = resampleToAngle(track, ro);
            HarmonicOptions a;
            a.orders = {6.0};
            HarmonicOptions b = a;
            b.stdErr = StdErrEstimator::BlockScatter;
            b.scatterBlockCycles = 2;
            const OrderSpectrum ra = analyseOrders(s, a);
            const OrderSpectrum rb = analyseOrders(s, b);
            const std::complex<double> err =
                rb.orders[0].phasor_rad - torsion::test::steadyTruth(h[0], omega, t0);
            sumZ2Scatter += std::norm(err) / (2.0 * std::pow(rb.orders[0].componentStdErr_rad, 2));
            ++count;
            // Both estimate the same thing: within a factor of 2 of each other.
            const double ratio =
                rb.orders[0].componentStdErr_rad / ra.orders[0].componentStdErr_rad;
            QVERIFY2(ratio > 0.4 && ratio < 2.5, qPrintable(QString::number(ratio)));
        }
        TORSION_COMPARE_NEAR(std::sqrt(sumZ2Scatter / count), 1.0, 0.3, 0.0);
    }

    void displacementIsDriftFree()
    {
        // Slow speed drift (0.5 % over the record) must not leak into the orders.
        const double omega = rpmToRadPerSecond(1200.0);
        AngleTrack track;
        const double alpha = 0.005 * omega / 2.0;
        for (double t = 0.0; t <= 2.0; t += 1e-4) {
            track.time_s.push_back(t);
            const double th = omega * t + 0.5 * alpha * t * t;
            track.angle_rad.push_back(th + 1e-3 * std::cos(3.0 * th + 0.2));
        }
        const DisplacementTrack d = torsionalDisplacement(track);
        double maxAbs = 0.0;
        for (double p : d.displacement_rad)
            maxAbs = std::max(maxAbs, std::abs(p));
        // phi = 1e-3 cos(...) + constant offset (the knots' value), nothing quadratic.
        QVERIFY2(maxAbs < 2.1e-3, qPrintable(QString::number(maxAbs)));
        ResampleOptions ro;
        ro.maxOrder = 6.0;
        HarmonicOptions ho;
        ho.orders = {0.5, 1.0, 3.0};
        const OrderSpectrum r = analyseOrders(resampleToAngle(track, ro), ho);
        TORSION_COMPARE_NEAR(r.orders[2].amplitude_rad(), 1e-3, 0.0, 1e-4);
        TORSION_COMPARE_NEAR(r.orders[0].amplitude_rad(), 0.0, 1e-7, 0.0);
        TORSION_COMPARE_NEAR(r.orders[1].amplitude_rad(), 0.0, 1e-7, 0.0);
    }

    void badInput()
    {
        const double omega = rpmToRadPerSecond(1000.0);
        const AngleTrack track = torsion::test::steadyTrack({{3.0, 1e-3, 0.0}}, omega, 0.5, 90);
        ResampleOptions ro;
        ro.samplesPerCycle = 100; // not a power of two
        QVERIFY_THROWS_EXCEPTION(InputError, (void)resampleToAngle(track, ro));
        ro.samplesPerCycle = 16; // Nyquist order 4 < maxOrder
        ro.maxOrder = 12.0;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)resampleToAngle(track, ro));
        ro = ResampleOptions{};
        ro.maxOrder = 12.0;
        const AngleDomainSignal s = resampleToAngle(track, ro);
        HarmonicOptions ho;
        ho.orders = {3.0 + 1.0 / 7.0}; // not on a bin
        QVERIFY_THROWS_EXCEPTION(InputError, (void)analyseOrders(s, ho));
        ho.orders = {200.0}; // above Nyquist
        QVERIFY_THROWS_EXCEPTION(InputError, (void)analyseOrders(s, ho));
        ho.orders = {-1.0};
        QVERIFY_THROWS_EXCEPTION(InputError, (void)analyseOrders(s, ho));
        // Too short: less than 2 whole cycles.
        const AngleTrack shortTrack = torsion::test::steadyTrack({}, omega, 0.15, 90);
        QVERIFY_THROWS_EXCEPTION(ComputationError, (void)resampleToAngle(shortTrack, ro));
        // Non-monotonic angle.
        AngleTrack broken = track;
        broken.angle_rad[10] = broken.angle_rad[9] - 1e-3;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)resampleToAngle(broken, ro));
    }
};

QTEST_GUILESS_MAIN(TestOrderAnalysis)
#include "tst_orderanalysis.moc"
