// Run-up order tracks and order maps, one channel and casing + ring on a common reference,
// against a synthetic run-up whose order amplitudes are known functions of speed.

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "SignalTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace torsion::core;
using torsion::test::RunUp;

namespace {

// A resonance-shaped complex amplitude per order: a_k / (1 - x^2 + 2 j zeta x), x = n Omega / wr.
RunUp makeRunUp(double rpm0, double rpm1, double duration_s)
{
    RunUp r;
    r.omega0 = rpmToRadPerSecond(rpm0);
    r.alpha = (rpmToRadPerSecond(rpm1) - r.omega0) / duration_s;
    r.orders = {3.0, 4.5, 6.0};
    r.amplitude = [](std::size_t k, double omega) {
        static const double a[] = {2e-4, 1e-4, 1.5e-4};
        static const double n[] = {3.0, 4.5, 6.0};
        const double wr = 2.0 * std::numbers::pi * 200.0; // 200 Hz mode
        const double x = n[k] * omega / wr;
        return a[k] / std::complex<double>(1.0 - x * x, 2.0 * 0.15 * x);
    };
    return r;
}

AngleTrack sampledTrack(const std::function<double(double)> &theta, double duration_s, double dt)
{
    AngleTrack t;
    for (double x = 0.0; x <= duration_s; x += dt) {
        t.time_s.push_back(x);
        t.angle_rad.push_back(theta(x));
    }
    return t;
}

// Truth of a block: P_n at the block's mean speed, referenced to the mean rotation (which
// passes the cycle boundaries when the measured angle does: a shift S = phi at the knots).
std::complex<double> blockTruth(const RunUp &r, std::size_t k, double omega)
{
    double s = 0.0;
    for (std::size_t m = 0; m < r.orders.size(); ++m)
        s += std::real(r.amplitude(m, omega));
    return r.amplitude(k, omega) * std::polar(1.0, -r.orders[k] * s);
}

} // namespace

class TestOrderTracks : public QObject
{
    Q_OBJECT

private slots:
    void runUpTracksFollowTheAmplitudeCurve()
    {
        const double duration = 10.0;
        const RunUp ru = makeRunUp(1000.0, 3000.0, duration);
        const AngleTrack track =
            sampledTrack([&](double t) { return ru.theta(t); }, duration, 1.0 / 20000.0);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const AngleDomainSignal s = resampleToAngle(track, ro);
        TrackOptions to;
        to.orders = {3.0, 4.5, 6.0, 7.5};
        to.blockRevolutions = 8.0;
        to.overlap = 0.5;
        const OrderTracks tr = trackOrders(s, to);
        QVERIFY(tr.blocks.size() > 50);
        double worst = 0.0;
        for (std::size_t b = 0; b < tr.blocks.size(); ++b) {
            const TrackBlock &blk = tr.blocks[b];
            // Block speed = the truth's mean speed over the block's time span (constant
            // acceleration: the speed at the middle of the block's time span).
            const double omegaMid = ru.speed(0.5 * (blk.startTime_s + blk.endTime_s));
            TORSION_COMPARE_NEAR(blk.meanSpeed_rad_s, omegaMid, 0.0, 2e-5);
            for (std::size_t k = 0; k < 3; ++k) {
                const std::complex<double> truth = blockTruth(ru, k, omegaMid);
                const double peak =
                    std::abs(ru.amplitude(k, 2.0 * std::numbers::pi * 200.0 / ru.orders[k]));
                const double err = std::abs(tr.at(b, k).phasor_rad - truth) / peak;
                worst = std::max(worst, err);
                QVERIFY2(err < 0.02, qPrintable(QStringLiteral("block %1 (%2 rpm) order %3: "
                                                               "relative error %4")
                                                    .arg(b)
                                                    .arg(blk.speed_rpm)
                                                    .arg(ru.orders[k])
                                                    .arg(err)));
            }
            // Order 7.5 is absent: it stays near the floor.
            QVERIFY(tr.at(b, 3).amplitude_rad() < 2e-6);
        }
        qInfo("worst relative error over %zu blocks: %.3g", tr.blocks.size(), worst);
        // Blocks step by half a block (4 revolutions = 2 cycles) and start on cycle boundaries.
        QCOMPARE(tr.blocks[1].firstSample - tr.blocks[0].firstSample,
                 static_cast<std::size_t>(2 * s.samplesPerCycle));
        // The order map at the order bins is the track's amplitude.
        QCOMPARE(tr.map.blockCount(), tr.blocks.size());
        TORSION_COMPARE_NEAR(tr.map.orders[1], 1.0 / 8.0, 1e-15, 0.0);
        for (std::size_t b = 0; b < tr.blocks.size(); b += 17) {
            const std::size_t bin = 24; // order 3 with 8 revolutions per block
            TORSION_COMPARE_NEAR(tr.map.orders[bin], 3.0, 1e-12, 0.0);
            TORSION_COMPARE_NEAR(tr.map.at(b, bin), tr.at(b, 0).amplitude_rad(), 1e-15, 1e-12);
        }
    }

    void twoChannelPhaseLagRecoveredExactly_data()
    {
        QTest::addColumn<bool>("fromPulses");
        QTest::newRow("sampled angles") << false;
        QTest::newRow("pulses, two tapes with joints") << true;
    }
    void twoChannelPhaseLagRecoveredExactly()
    {
        // Casing and ring from pulses (each tape with its own joint); the ring moves as
        // r * casing per order with a known constant r = M e^{-j theta}.
        const double duration = 6.0;
        const RunUp casing = makeRunUp(1200.0, 2400.0, duration);
        const double M = 1.35, lag = 0.42;
        const std::complex<double> ratio = std::polar(M, -lag);
        RunUp ring = casing;
        ring.amplitude = [casingAmp = casing.amplitude, ratio](std::size_t k, double omega) {
            return ratio * casingAmp(k, omega);
        };
        RotationFunction fc, fr;
        fc.angle_rad = [&](double t) { return casing.theta(t); };
        fr.angle_rad = [&](double t) { return ring.theta(t) + 0.9; }; // other tape origin
        SyntheticTapeOptions oc;
        oc.stripesPerRevolution = 360;
        oc.buttJointError = 0.3;
        SyntheticTapeOptions orr = oc;
        orr.buttJointError = -0.25;
        orr.seed = 99;
        const SyntheticPulseTrain pc = synthesizePulses(fc, 0.0, duration, oc);
        const SyntheticPulseTrain pr = synthesizePulses(fr, 0.0, duration, orr);
        PulseDecoderOptions po;
        po.stripesPerRevolution = 360;
        const PulseDecodeResult dc = decodePulses(pc.edges_s, po);
        const PulseDecodeResult dr = decodePulses(pr.edges_s, po);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const AngleTrack sc = sampledTrack(fc.angle_rad, duration, 1.0 / 20000.0);
        const AngleTrack sr = sampledTrack(fr.angle_rad, duration, 1.0 / 20000.0);
        QFETCH(bool, fromPulses);
        const TwoChannelAngleSignal s = fromPulses ? resampleTwoChannel(dc.track, dr.track, ro)
                                                   : resampleTwoChannel(sc, sr, ro);
        QCOMPARE(s.casing.time_s, s.ring.time_s);
        TrackOptions to;
        to.orders = {3.0, 4.5, 6.0};
        const TwoChannelOrderTracks tr = trackOrdersTwoChannel(s, to);
        QCOMPARE(tr.casing.size(), tr.blocks.size() * 3);
        QCOMPARE(tr.ringMap.blockCount(), tr.blocks.size());
        double worstLag = 0.0, worstM = 0.0;
        for (std::size_t b = 0; b < tr.blocks.size(); ++b) {
            for (std::size_t k = 0; k < 3; ++k) {
                const std::complex<double> r =
                    tr.ringAt(b, k).phasor_rad / tr.casingAt(b, k).phasor_rad;
                worstLag = std::max(worstLag, std::abs(std::arg(r) + lag));
                worstM = std::max(worstM, std::abs(std::abs(r) / M - 1.0));
            }
        }
        qInfo("worst lag error %.3g rad, worst relative M error %.3g", worstLag, worstM);
        // Sampled angles: exact up to interpolation (1e-5). From pulses, each tape's joint width
        // is estimated from the data; its residual (about 1e-5 of a stripe in this run-up)
        // leaves a revolution-periodic error of a few 1e-8 rad at integer orders, i.e. about
        // 1e-4 of these 2e-4 rad amplitudes, differently in the two channels.
        const double tol = fromPulses ? 3e-4 : 1e-5;
        TORSION_COMPARE_NEAR(worstLag, 0.0, tol, 0.0);
        TORSION_COMPARE_NEAR(worstM, 0.0, tol, 0.0);

        // Steady two-channel spectrum over the whole record gives the same ratio.
        HarmonicOptions ho;
        ho.orders = {3.0, 6.0};
        const TwoChannelOrderSpectrum sp = analyseOrdersTwoChannel(s, ho);
        for (std::size_t k = 0; k < 2; ++k) {
            const std::complex<double> r = sp.ring[k].phasor_rad / sp.casing[k].phasor_rad;
            // Over a run-up the whole-record spectrum smears the orders and the common-mode
            // mean-rotation residue leaks in: only a coarse check.
            TORSION_COMPARE_NEAR(std::arg(r), -lag, 2e-3, 0.0);
        }
    }

    void blockStandardErrorsAreHonest_data()
    {
        QTest::addColumn<int>("window");
        QTest::newRow("Hann") << int(SpectralWindow::Hann);
        QTest::newRow("rectangular") << int(SpectralWindow::Rectangular);
    }
    void blockStandardErrorsAreHonest()
    {
        // Steady run with white angle noise, non-overlapping blocks: the z-scores of Re and Im
        // over all blocks must have std ~ 1.
        QFETCH(int, window);
        const double omega = rpmToRadPerSecond(1500.0);
        const std::vector<torsion::test::Harmonic> h{
            {3.0, 1e-3, 0.4}, {4.5, 4e-4, -1.2}, {9.0, 2e-4, 2.0}};
        const double t0 = torsion::test::steadyZeroCrossing(h, omega);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        TrackOptions to;
        to.orders = {3.0, 4.5, 9.0};
        to.overlap = 0.0;
        to.window = static_cast<SpectralWindow>(window);
        to.computeMap = false;
        double sumZ2 = 0.0;
        int count = 0;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const AngleTrack track = torsion::test::steadyTrack(h, omega, 4.0, 360, 2e-4, seed);
            const OrderTracks tr = trackOrders(resampleToAngle(track, ro), to);
            for (std::size_t b = 0; b < tr.blocks.size(); ++b) {
                for (std::size_t k = 0; k < h.size(); ++k) {
                    const std::complex<double> err =
                        tr.at(b, k).phasor_rad - torsion::test::steadyTruth(h[k], omega, t0);
                    const double sd = tr.at(b, k).componentStdErr_rad;
                    sumZ2 += std::norm(err) / (sd * sd);
                    count += 2;
                }
            }
        }
        const double zStd = std::sqrt(sumZ2 / count);
        qInfo("z-score std over %d components: %.3f", count, zStd);
        TORSION_COMPARE_NEAR(zStd, 1.0, 0.2, 0.0);
    }

    void runUpIsNotASteadyRun()
    {
        const RunUp ru = makeRunUp(1000.0, 2000.0, 2.0);
        const AngleTrack track =
            sampledTrack([&](double t) { return ru.theta(t); }, 2.0, 1.0 / 20000.0);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const OrderSpectrum sp = analyseOrders(resampleToAngle(track, ro));
        bool warned = false;
        for (const SignalWarning &w : sp.warnings)
            warned = warned || w.message.find("not a steady run") != std::string::npos;
        QVERIFY(warned);
        // Orders above half the sampling density of the track would alias: refused.
        const AngleTrack coarse =
            sampledTrack([&](double t) { return ru.theta(t); }, 2.0, 1.0 / 1000.0);
        ro.maxOrder = 24.0; // the track has about 35 samples per revolution
        QVERIFY_THROWS_EXCEPTION(InputError, (void)resampleToAngle(coarse, ro));
    }

    void badInput()
    {
        const RunUp ru = makeRunUp(1000.0, 1100.0, 1.0);
        const AngleTrack track =
            sampledTrack([&](double t) { return ru.theta(t); }, 1.0, 1.0 / 10000.0);
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const AngleDomainSignal s = resampleToAngle(track, ro);
        TrackOptions to;
        to.overlap = 1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)trackOrders(s, to));
        to.overlap = 0.5;
        to.blockRevolutions = 200.0; // longer than the record
        QVERIFY_THROWS_EXCEPTION(ComputationError, (void)trackOrders(s, to));
        to.blockRevolutions = 2.0;
        to.orders = {0.25}; // not on a bin of a one-cycle block
        QVERIFY_THROWS_EXCEPTION(InputError, (void)trackOrders(s, to));
        // One-cycle blocks have no noise bins: the standard error is NaN and a warning says so.
        to.orders = {3.0};
        to.window = SpectralWindow::Rectangular;
        const OrderTracks tr = trackOrders(s, to);
        QVERIFY(std::isnan(tr.at(0, 0).componentStdErr_rad));
        bool warned = false;
        for (const SignalWarning &w : tr.warnings)
            warned = warned || w.message.find("standard errors unknown") != std::string::npos;
        QVERIFY(warned);
        // Channels not on a common reference are refused.
        TwoChannelAngleSignal bad{s, s};
        bad.ring.time_s.back() += 1e-6;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)trackOrdersTwoChannel(bad, TrackOptions{}));
    }
};

QTEST_GUILESS_MAIN(TestOrderTracks)
#include "tst_ordertracks.moc"
