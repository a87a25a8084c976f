// Pulses -> angle: synthetic zebra-tape trains with a butt joint, stripe-width errors, timing
// jitter, a dropped and an extra edge; the decoded angle and the orders must be right and every
// repair must be reported.

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/OrderAnalysis.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "SignalTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace torsion::core;
using torsion::test::Harmonic;

namespace {

RotationFunction steadyRotation(const std::vector<Harmonic> &h, double omega)
{
    RotationFunction f;
    f.angle_rad = [h, omega](double t) {
        return omega * t + torsion::test::steadyPhi(h, omega, t);
    };
    f.speed_rad_s = [h, omega](double t) {
        double v = omega;
        for (const Harmonic &x : h)
            v -= x.amplitude_rad * x.order * omega * std::sin(x.order * omega * t + x.phase_rad);
        return v;
    };
    return f;
}

bool hasWarningContaining(const std::vector<SignalWarning> &w, const char *text)
{
    for (const SignalWarning &x : w)
        if (x.message.find(text) != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestPulseDecoder : public QObject
{
    Q_OBJECT

private slots:
    void syntheticEdgesAreAtStripeAngles()
    {
        const double omega = rpmToRadPerSecond(1500.0);
        const std::vector<Harmonic> h{{3.0, 1e-3, 0.4}};
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 60;
        o.buttJointError = 0.4;
        o.stripeWidthStd = 0.01;
        const RotationFunction f = steadyRotation(h, omega);
        const SyntheticPulseTrain train = synthesizePulses(f, 0.0, 0.2, o);
        double sum = 0.0;
        for (double w : train.geometry.width_rad)
            sum += w;
        TORSION_COMPARE_NEAR(sum, 2.0 * std::numbers::pi, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(train.geometry.width_rad[0] /
                                 (train.geometry.width_rad[1] + train.geometry.width_rad[2]) * 2.0,
                             1.4, 0.05, 0.0);
        // Inverse relation: theta(edge) = stripe start angle + 2 pi r.
        std::vector<double> start(60, 0.0);
        for (std::size_t s = 1; s < 60; ++s)
            start[s] = start[s - 1] + train.geometry.width_rad[s - 1];
        for (std::size_t i = 0; i < train.edges_s.size(); ++i) {
            const double a = f.angle_rad(train.edges_s[i]);
            const double rel = a - start[static_cast<std::size_t>(train.stripeIndex[i])];
            const double turns = rel / (2.0 * std::numbers::pi);
            TORSION_COMPARE_NEAR(turns, std::round(turns), 1e-11, 0.0);
        }
    }

    void syntheticFromSampledHistory()
    {
        // The sampled-history overload (interpolated) agrees with the exact function.
        const double omega = rpmToRadPerSecond(1800.0);
        const std::vector<Harmonic> h{{3.0, 1e-3, 0.4}, {6.0, 3e-4, 1.0}};
        const RotationFunction f = steadyRotation(h, omega);
        AngleTrack sampled;
        for (double t = 0.0; t <= 0.3; t += 1e-5) {
            sampled.time_s.push_back(t);
            sampled.angle_rad.push_back(f.angle_rad(t));
        }
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 120;
        o.buttJointError = 0.2;
        const SyntheticPulseTrain a = synthesizePulses(f, 0.0, 0.3, o);
        const SyntheticPulseTrain b = synthesizePulses(sampled, o);
        // The sampled history may end a fraction of a step before 0.3 s: one edge less at most.
        QVERIFY(a.edges_s.size() - b.edges_s.size() <= 1);
        for (std::size_t i = 0; i < b.edges_s.size(); ++i)
            TORSION_COMPARE_NEAR(b.edges_s[i], a.edges_s[i], 1e-10, 0.0);
    }

    void decodesJointStripeErrorsAndRepairs_data()
    {
        QTest::addColumn<double>("jointError");
        QTest::addColumn<double>("stripeStd");
        QTest::addColumn<bool>("dropEdge");
        QTest::addColumn<bool>("extraEdge");
        QTest::newRow("clean tape") << 0.0 << 0.0 << false << false;
        QTest::newRow("joint +30 %") << 0.3 << 0.0 << false << false;
        QTest::newRow("joint -40 %, stripes 0.3 %") << -0.4 << 0.003 << false << false;
        QTest::newRow("joint +30 %, stripes 0.3 %, dropped + extra edge")
            << 0.3 << 0.003 << true << true;
        QTest::newRow("joint +8 % (small), dropped edge") << 0.08 << 0.002 << true << false;
    }
    void decodesJointStripeErrorsAndRepairs()
    {
        QFETCH(double, jointError);
        QFETCH(double, stripeStd);
        QFETCH(bool, dropEdge);
        QFETCH(bool, extraEdge);
        const double omega = rpmToRadPerSecond(2000.0);
        const std::vector<Harmonic> h{{1.5, 6e-4, -0.5},
                                      {3.0, 1e-3, 0.4},
                                      {4.5, 4e-4, -1.2},
                                      {6.0, 3e-4, 2.0},
                                      {9.0, 1e-4, 1.0}};
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 360;
        o.buttJointError = jointError;
        o.stripeWidthStd = stripeStd;
        o.timingJitter_s = 5e-9;
        o.seed = 7;
        SyntheticPulseTrain train = synthesizePulses(steadyRotation(h, omega), 0.0, 1.5, o);
        std::vector<double> edges = train.edges_s;
        std::size_t dropped = 0, inserted = 0;
        if (dropEdge) {
            dropped = 12345;
            edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(dropped));
        }
        if (extraEdge) {
            inserted = 9001;
            const double tx = edges[inserted] + 0.37 * (edges[inserted + 1] - edges[inserted]);
            edges.insert(edges.begin() + static_cast<std::ptrdiff_t>(inserted + 1), tx);
        }
        PulseDecoderOptions po;
        po.stripesPerRevolution = 360;
        const PulseDecodeResult r = decodePulses(edges, po);
        QCOMPARE(r.missingEdgesInserted, dropEdge ? 1 : 0);
        QCOMPARE(r.extraEdgesRemoved, extraEdge ? 1 : 0);
        if (dropEdge)
            QVERIFY(hasWarningContaining(r.track.warnings, "missing edge"));
        if (extraEdge)
            QVERIFY(hasWarningContaining(r.track.warnings, "extra edge"));
        QCOMPARE(r.track.size(), train.edges_s.size());
        QCOMPARE(r.jointFound, std::abs(jointError) > 0.05);
        if (r.jointFound) {
            // The joint's width is known to about one stripe's random error (sd ~ sqrt(2) s of
            // a nominal stripe, estimated from the stripe orders above the protected band).
            const double nominal = 2.0 * std::numbers::pi / 360.0;
            TORSION_COMPARE_NEAR(r.geometry.width_rad[0], train.geometry.width_rad[0],
                                 nominal * (2e-5 + 4.0 * std::sqrt(2.0) * stripeStd), 0.0);
            // The decoded angle equals the true one at every edge (origin at the joint, first
            // edge in [0, 2 pi)): stripe-to-stripe errors corrected, only a smooth (low-order)
            // residue of the random stripe errors may remain.
            double maxErr = 0.0;
            for (std::size_t i = 0; i < r.track.size(); ++i) {
                const double truth = steadyRotation(h, omega).angle_rad(train.edges_s[i]);
                maxErr = std::max(maxErr, std::abs(r.track.angle_rad[i] - truth));
            }
            qInfo("max angle error %.3g rad", maxErr);
            QVERIFY(maxErr < 5e-3 * (2.0 * std::numbers::pi / 360.0) +
                                 60.0 * stripeStd * 2.0 * std::numbers::pi / 360.0);
        }
        // Orders: half orders are immune to the (revolution-periodic) stripe errors; integer
        // orders carry what no single tape can separate, the low-order residue of random stripe
        // errors, whose size we bound by the truth of the tape itself.
        ResampleOptions ro;
        ro.maxOrder = 12.0;
        const AngleDomainSignal s = resampleToAngle(r.track, ro);
        HarmonicOptions ho;
        ho.orders = {1.5, 3.0, 4.5, 6.0, 9.0};
        const OrderSpectrum spec = analyseOrders(s, ho);
        // Angle origin: the joint's leading edge; without a joint, the first edge.
        const double origin =
            r.jointFound ? 0.0 : steadyRotation(h, omega).angle_rad(train.edges_s[0]);
        const double t0 = torsion::test::steadyZeroCrossing(h, omega, origin);
        // The tape uncertainty the decoder states, against the one the true tape implies.
        double trueStd = 0.0;
        for (std::size_t k = 1; k < 360; ++k)
            trueStd +=
                std::pow(train.geometry.width_rad[k] * 360.0 / (2.0 * std::numbers::pi) - 1.0, 2);
        trueStd = std::sqrt(trueStd / 359.0);
        if (stripeStd > 0.0) {
            qInfo("stripe std: stated %.3g, true %.3g", r.stripeWidthStd, trueStd);
            TORSION_COMPARE_NEAR(r.stripeWidthStd, trueStd, 0.0, 0.2);
            QVERIFY(hasWarningContaining(r.track.warnings, "integer orders"));
        }
        for (std::size_t k = 0; k < h.size(); ++k) {
            const std::complex<double> truth = torsion::test::steadyTruth(h[k], omega, t0);
            const double err = std::abs(spec.orders[k].phasor_rad - truth);
            const double tape = r.tapeGeometryStdErr_rad(h[k].order);
            qInfo("order %.1f: |error| %.3g rad (stderr %.3g, tape %.3g)", h[k].order, err,
                  spec.orders[k].componentStdErr_rad, tape);
            // The spectrum's standard error includes the tape's share for integer orders.
            const double u = spec.orders[k].componentStdErr_rad;
            QVERIFY(u >= tape);
            // |error| of a complex estimate with per-component sd u has rms sqrt(2) u.
            const double allowed = 1e-6 + 4.5 * std::sqrt(2.0) * u;
            QVERIFY2(err < allowed, qPrintable(QStringLiteral("order %1: error %2 > %3")
                                                   .arg(h[k].order)
                                                   .arg(err)
                                                   .arg(allowed)));
        }
    }

    void unrepairableThrowsWithLocation()
    {
        const double omega = rpmToRadPerSecond(1000.0);
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 60;
        o.buttJointError = 0.3;
        std::vector<double> edges =
            synthesizePulses(steadyRotation({}, omega), 0.0, 1.0, o).edges_s;
        // Move one edge by 60 % of an interval: 1.6 + 0.4 stripes, neither a joint nor a
        // missing nor an extra edge.
        const std::size_t k = 500;
        edges[k] += 0.6 * (edges[k + 1] - edges[k]);
        PulseDecoderOptions po;
        po.stripesPerRevolution = 60;
        try {
            (void)decodePulses(edges, po);
            QFAIL("expected ComputationError");
        } catch (const ComputationError &e) {
            const std::string msg = e.what();
            QVERIFY2(msg.find("edge 499") != std::string::npos, e.what());
            QVERIFY2(msg.find("t = ") != std::string::npos, e.what());
        }
    }

    void noJointIsAWarning()
    {
        const double omega = rpmToRadPerSecond(1000.0);
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 60;
        const std::vector<double> edges =
            synthesizePulses(steadyRotation({{3.0, 1e-3, 0.0}}, omega), 0.0, 1.0, o).edges_s;
        PulseDecoderOptions po;
        po.stripesPerRevolution = 60;
        const PulseDecodeResult r = decodePulses(edges, po);
        QVERIFY(!r.jointFound);
        QVERIFY(hasWarningContaining(r.track.warnings, "no butt joint"));
    }

    void calibrationGeometryFromAQuietRecord()
    {
        // PerRevolution on a vibration-free (motored) record gives the full stripe geometry,
        // which then decodes a vibrating record with integer orders free of stripe errors.
        SyntheticTapeOptions o;
        o.stripesPerRevolution = 120;
        o.buttJointError = 0.25;
        o.stripeWidthStd = 0.01;
        o.seed = 3;
        const double omega = rpmToRadPerSecond(1200.0);
        const SyntheticPulseTrain quiet = synthesizePulses(steadyRotation({}, omega), 0.0, 2.0, o);
        PulseDecoderOptions po;
        po.stripesPerRevolution = 120;
        po.correction = StripeCorrection::PerRevolution;
        const PulseDecodeResult cal = decodePulses(quiet.edges_s, po);
        QVERIFY(hasWarningContaining(cal.track.warnings, "calibration record"));
        for (std::size_t s = 0; s < 120; ++s)
            TORSION_COMPARE_NEAR(cal.geometry.width_rad[s], quiet.geometry.width_rad[s], 1e-9, 0.0);
        const std::vector<Harmonic> h{{2.0, 5e-4, 0.3}, {3.0, 1e-3, -0.4}};
        const SyntheticPulseTrain run = synthesizePulses(steadyRotation(h, omega), 0.0, 2.0, o);
        PulseDecoderOptions use;
        use.stripesPerRevolution = 120;
        use.geometry = cal.geometry;
        const PulseDecodeResult r = decodePulses(run.edges_s, use);
        ResampleOptions ro;
        ro.maxOrder = 6.0;
        HarmonicOptions ho;
        ho.orders = {2.0, 3.0};
        const OrderSpectrum spec = analyseOrders(resampleToAngle(r.track, ro), ho);
        const double t0 = torsion::test::steadyZeroCrossing(h, omega);
        for (std::size_t k = 0; k < 2; ++k)
            TORSION_COMPARE_NEAR(
                std::abs(spec.orders[k].phasor_rad - torsion::test::steadyTruth(h[k], omega, t0)),
                0.0, 2e-7, 0.0);
    }

    void badInput()
    {
        PulseDecoderOptions po;
        po.stripesPerRevolution = 60;
        std::vector<double> few(100);
        for (std::size_t i = 0; i < few.size(); ++i)
            few[i] = 1e-3 * static_cast<double>(i);
        QVERIFY_THROWS_EXCEPTION(InputError, (void)decodePulses(few, po)); // < 3 revolutions
        std::vector<double> edges(400);
        for (std::size_t i = 0; i < edges.size(); ++i)
            edges[i] = 1e-3 * static_cast<double>(i);
        edges[200] = edges[199];
        try {
            (void)decodePulses(edges, po);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("edges_s[200]"));
        }
        edges[200] = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, (void)decodePulses(edges, po));
        po.stripesPerRevolution = 2;
        QVERIFY_THROWS_EXCEPTION(InputError, (void)decodePulses(few, po));
    }
};

QTEST_GUILESS_MAIN(TestPulseDecoder)
#include "tst_pulsedecoder.moc"
