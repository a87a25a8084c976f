// RunAnalysis end to end: synthetic runs whose damper k, c are known (the ring motion is made
// from the casing motion with the inverse relation r = Z / (Z - I w^2), Z = k + j w c, of the
// damper area), written as pulse trains with the signal area's tape generator or as sampled
// channels, then loaded and analysed through the same call the CLI and the GUI use.
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/AngleTrack.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "RunAnalysisTestSupport.h"
#include "TestCompare.h"

#include <QtConcurrent>
#include <QtTest>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <random>
#include <stop_token>
#include <vector>

using namespace torsion::core;
using namespace torsion::core::test_support;

class TestRunAnalysis : public QObject
{
    Q_OBJECT

private slots:
    void steadyPulseRun_data();
    void steadyPulseRun();
    void sampledDisplacementRun();
    void nearLockedRingIsFlagged_data();
    void nearLockedRingIsFlagged();
    void runUpTracks();
    void inertiaResolution();
    void missingInputs();
    void cancelAndProgress();
    void concurrentRuns();
    void channelThreadsChangeNothing();
};

void TestRunAnalysis::steadyPulseRun_data()
{
    QTest::addColumn<double>("speed_rpm");
    QTest::addColumn<double>("duration_s");
    QTest::addColumn<double>("jitter_s");
    // Lengths that are not whole numbers of cycles; noise from time-stamp jitter.
    QTest::newRow("1200 r/min") << 1200.0 << 4.13 << 2e-7;
    QTest::newRow("2000 r/min") << 2000.0 << 3.071 << 1e-7;
    QTest::newRow("2800 r/min") << 2800.0 << 2.337 << 1e-7;
    QTest::newRow("2000 r/min no noise") << 2000.0 << 2.5 << 0.0;
}

void TestRunAnalysis::steadyPulseRun()
{
    QFETCH(double, speed_rpm);
    QFETCH(double, duration_s);
    QFETCH(double, jitter_s);
    Truth truth;
    truth.speed_rpm = speed_rpm;
    Run run = pulseRun(truth, duration_s, 360, jitter_s);
    // Round trip through the file format on the way, as the CLI would read it.
    run = parseRunCsv(formatRunCsv(run), "steady.csv");

    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0, 9.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    const RunIdentification id = identifyRun(run, settings);
    QCOMPARE(id.ringInertia.source, RingInertiaSource::Override);
    TORSION_COMPARE_NEAR(id.speed_rpm, speed_rpm, 0.0, 1e-6);
    QCOMPARE(id.orders.size(), std::size_t(3));
    QCOMPARE(id.harmonics.channels.size(), std::size_t(2));
    for (std::size_t i = 0; i < truth.harmonics.size(); ++i) {
        const Harmonic &h = truth.harmonics[i];
        const DamperPoint &o = id.orders[i];
        const std::complex<double> r = truth.ratio(h.order);
        TORSION_COMPARE_NEAR(o.order, h.order, 0.0, 0.0);
        TORSION_COMPARE_NEAR(o.frequency_Hz, h.order * speed_rpm / 60.0, 0.0, 1e-6);
        TORSION_COMPARE_NEAR(o.casingAmplitude_rad, std::abs(h.casing_rad), 0.0, 0.01);
        TORSION_COMPARE_NEAR(o.ringAmplitude_rad, std::abs(r * h.casing_rad), 0.0, 0.01);
        TORSION_COMPARE_NEAR(o.amplitudeRatio, std::abs(r), 0.0, 0.01);
        TORSION_COMPARE_NEAR(o.phaseLag_rad, -std::arg(r), 0.01, 0.0);
        // The casing phase on the casing's own mean rotation is the synthesised psi.
        const OrderHarmonic &ph = id.harmonics.channels[0].orders[i];
        TORSION_COMPARE_NEAR(ph.phase_rad, std::arg(h.casing_rad), 0.01, 0.0);
        QVERIFY2(!o.illConditioned, o.conditioningNote.c_str());
        QVERIFY(std::isfinite(o.stiffnessStdErr_Nm_per_rad));
        // k and c within their own error bars (4 sigma) and within a few percent of the truth.
        const double kTol = 4.0 * o.stiffnessStdErr_Nm_per_rad + 0.03 * truth.stiffness;
        const double cTol = 4.0 * o.dampingStdErr_Nms_per_rad + 0.03 * truth.damping;
        TORSION_COMPARE_NEAR(o.stiffness_Nm_per_rad, truth.stiffness, kTol, 0.0);
        TORSION_COMPARE_NEAR(o.damping_Nms_per_rad, truth.damping, cTol, 0.0);
        QVERIFY(o.stiffnessStdErr_Nm_per_rad < 0.25 * truth.stiffness);
    }
}

void TestRunAnalysis::sampledDisplacementRun()
{
    Truth truth;
    truth.speed_rpm = 1500.0;
    const Run run = sampledRun(truth, 3.05, 20000.0, 2e-6);
    RunAnalysisSettings settings;
    settings.orders = {6.0, 4.5};
    const RunIdentification id = identifyRun(run, settings);
    QCOMPARE(id.ringInertia.source, RingInertiaSource::Metadata);
    TORSION_COMPARE_NEAR(id.speed_rpm, 1500.0, 0.0, 1e-3);
    const DamperPoint &o6 = id.orders[0];
    TORSION_COMPARE_NEAR(o6.order, 6.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(o6.casingAmplitude_rad, 1.2e-3, 0.0, 0.01);
    TORSION_COMPARE_NEAR(o6.stiffness_Nm_per_rad, truth.stiffness,
                         4.0 * o6.stiffnessStdErr_Nm_per_rad + 0.03 * truth.stiffness, 0.0);
    TORSION_COMPARE_NEAR(o6.damping_Nms_per_rad, truth.damping,
                         4.0 * o6.dampingStdErr_Nms_per_rad + 0.03 * truth.damping, 0.0);
    // The same run as speed channels (rad/s, numerically differentiated displacement).
    Run speed = run;
    speed.metadata.remove("speed_rpm");
    for (SampledChannel &c : speed.sampled) {
        const RotationFunction f = truth.rotation(c.name == "ring");
        c.quantity = SampledQuantity::Speed_rad_s;
        for (std::size_t i = 0; i < speed.time_s.size(); ++i)
            c.values[i] = f.speed_rad_s(speed.time_s[i]);
    }
    const RunHarmonics h = analyseHarmonics(speed, settings);
    TORSION_COMPARE_NEAR(h.speed_rpm, 1500.0, 0.0, 1e-4);
    TORSION_COMPARE_NEAR(h.channels[0].orders[0].amplitude_rad, 1.2e-3, 0.0, 0.01);
}

void TestRunAnalysis::nearLockedRingIsFlagged_data()
{
    QTest::addColumn<double>("jitter_s");
    QTest::newRow("clean") << 1e-8;
    QTest::newRow("noisy") << 1e-6;
}

void TestRunAnalysis::nearLockedRingIsFlagged()
{
    QFETCH(double, jitter_s);
    // Paper-like magnitudes (c of a few 1e3 N m s/rad or more): the ring hardly moves relative
    // to the casing, D -> 0. The identification must say so instead of printing k, c as exact.
    Truth truth;
    truth.damping = 4e4;
    truth.stiffness = 3e4;
    truth.speed_rpm = 2000.0;
    const Run run = pulseRun(truth, 2.5, 360, jitter_s);
    RunAnalysisSettings settings;
    settings.orders = {6.0, 9.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    const RunIdentification id = identifyRun(run, settings);
    for (const DamperPoint &o : id.orders) {
        QVERIFY2(std::abs(truth.ratio(o.order) - 1.0) < 0.01, "test set-up: not near lock");
        QVERIFY2(o.illConditioned, "a near-locked ring was reported as well-conditioned");
        QVERIFY(!o.conditioningNote.empty());
        TORSION_COMPARE_NEAR(o.amplitudeRatio, std::abs(truth.ratio(o.order)), 0.0, 0.02);
    }
}

void TestRunAnalysis::runUpTracks()
{
    // A linear run-up 1200 -> 2400 r/min in 8 s; the casing vibrates in order 6 with a constant
    // amplitude, so every block's order-6 amplitude must be that amplitude.
    const double w0 = rpmToRadPerSecond(1200.0);
    const double a = rpmToRadPerSecond(1200.0) / 8.0;
    const double amp = 1e-3;
    RotationFunction f{[=](double t) {
                           const double m = w0 * t + 0.5 * a * t * t;
                           return m + amp * std::cos(6.0 * m + 0.4);
                       },
                       [=](double t) {
                           const double m = w0 * t + 0.5 * a * t * t;
                           return (w0 + a * t) * (1.0 - 6.0 * amp * std::sin(6.0 * m + 0.4));
                       }};
    SyntheticTapeOptions tape;
    tape.stripesPerRevolution = 360;
    tape.buttJointError = 0.2;
    Run run;
    run.metadata.setSourceFile("runup.csv");
    run.metadata.setNumber("pulses_per_rev_casing", 360);
    run.pulses.push_back({"casing", synthesizePulses(f, 0.0, 8.0, tape).edges_s});
    RunAnalysisSettings settings;
    settings.orders = {3.0, 6.0};
    settings.computeOrderMap = false;
    const RunTracks tracks = trackRun(run, settings);
    QCOMPARE(tracks.channels.size(), std::size_t(1));
    const OrderTrack &t6 = tracks.channels[0].tracks[1];
    TORSION_COMPARE_NEAR(t6.order, 6.0, 0.0, 0.0);
    QVERIFY(t6.speed_rpm.size() > 20);
    for (std::size_t b = 0; b < t6.speed_rpm.size(); ++b) {
        TORSION_COMPARE_NEAR(t6.amplitude_rad[b], amp, 0.0, 0.02);
        if (b > 0)
            QVERIFY(t6.speed_rpm[b] > t6.speed_rpm[b - 1]);
    }
    TORSION_COMPARE_NEAR(t6.speed_rpm.front(), 1200.0, 0.0, 0.05);
    TORSION_COMPARE_NEAR(t6.speed_rpm.back(), 2400.0, 0.0, 0.05);
    // Order 3 is absent: its track stays at the noise level.
    for (double v : tracks.channels[0].tracks[0].amplitude_rad)
        QVERIFY(v < 0.02 * amp);
    // A steady-run analysis refuses the run-up.
    const std::string err = errorOf([&] { (void)analyseHarmonics(run, settings); });
    QVERIFY2(err.find("run-up") != std::string::npos, err.c_str());
}

void TestRunAnalysis::inertiaResolution()
{
    Run run;
    run.metadata.setSourceFile("r.csv");
    run.metadata.set("ring", "No.03-L");
    const double listed = DamperCatalogue::builtIn().ring("No.03-L").inertia_kg_m2;
    TORSION_COMPARE_NEAR(listed, 3.029e-2, 0.0, 1e-12); // DOMAIN.md Table II
    ResolvedRingInertia r = resolveRingInertia(run, std::nullopt);
    QCOMPARE(r.source, RingInertiaSource::Catalogue);
    TORSION_COMPARE_NEAR(r.inertia_kg_m2, listed, 0.0, 0.0);
    r = resolveRingInertia(run, 0.05);
    QCOMPARE(r.source, RingInertiaSource::Override);
    TORSION_COMPARE_NEAR(r.inertia_kg_m2, 0.05, 0.0, 0.0);
    // The override outranks the run's metadata (a value typed on the command line or given in
    // the campaign is meant to be used), the metadata outranks the catalogue.
    run.metadata.setNumber("ring_inertia_kg_m2", 0.031);
    r = resolveRingInertia(run, 0.05);
    QCOMPARE(r.source, RingInertiaSource::Override);
    TORSION_COMPARE_NEAR(r.inertia_kg_m2, 0.05, 0.0, 0.0);
    r = resolveRingInertia(run, std::nullopt);
    QCOMPARE(r.source, RingInertiaSource::Metadata);
    TORSION_COMPARE_NEAR(r.inertia_kg_m2, 0.031, 0.0, 0.0);

    Run unknown;
    unknown.metadata.setSourceFile("u.csv");
    unknown.metadata.set("ring", "No.99-X");
    std::string err = errorOf([&] { (void)resolveRingInertia(unknown, std::nullopt); });
    QVERIFY2(err.find("u.csv") != std::string::npos, err.c_str());
    QVERIFY2(err.find("No.99-X") != std::string::npos, err.c_str());
    QVERIFY2(err.find("No.03-L") != std::string::npos, err.c_str()); // lists the known ids
    Run none;
    none.metadata.setSourceFile("n.csv");
    err = errorOf([&] { (void)resolveRingInertia(none, std::nullopt); });
    QVERIFY2(err.find("n.csv") != std::string::npos, err.c_str());
    QVERIFY2(err.find("ring_inertia_kg_m2") != std::string::npos, err.c_str());
    err = errorOf([&] { (void)resolveRingInertia(none, -1.0); });
    QVERIFY2(err.find("positive") != std::string::npos, err.c_str());
}

void TestRunAnalysis::missingInputs()
{
    Truth truth;
    Run run = pulseRun(truth, 1.5, 60, 0.0);
    RunAnalysisSettings settings;
    settings.orders = {6.0};
    // No inertia anywhere.
    std::string err = errorOf([&] { (void)identifyRun(run, settings); });
    QVERIFY2(err.find("synthetic.csv") != std::string::npos, err.c_str());
    QVERIFY2(err.find("ring_inertia_kg_m2") != std::string::npos, err.c_str());
    // Stripe count missing for a pulse channel.
    run.metadata.remove("pulses_per_rev_ring");
    settings.overrides.ringInertia_kg_m2 = 0.03;
    err = errorOf([&] { (void)identifyRun(run, settings); });
    QVERIFY2(err.find("pulses_per_rev_ring") != std::string::npos, err.c_str());
    QVERIFY2(err.find("synthetic.csv") != std::string::npos, err.c_str());
    // Displacement without the mean speed.
    Run sampled = sampledRun(truth, 0.5, 10000.0, 0.0);
    sampled.metadata.remove("speed_rpm");
    err = errorOf([&] { (void)analyseHarmonics(sampled, settings); });
    QVERIFY2(err.find("missing metadata key 'speed_rpm'") != std::string::npos, err.c_str());
    // Identification without a ring channel.
    Run casingOnly = run;
    casingOnly.pulses.pop_back();
    err = errorOf([&] { (void)identifyRun(casingOnly, settings); });
    QVERIFY2(err.find("missing channel 'ring'") != std::string::npos, err.c_str());
}

void TestRunAnalysis::cancelAndProgress()
{
    Truth truth;
    const Run run = pulseRun(truth, 1.5, 60, 0.0);
    RunAnalysisSettings settings;
    settings.orders = {6.0};
    std::vector<double> seen;
    AnalysisControl control;
    control.progress = [&](double f) { seen.push_back(f); };
    (void)analyseHarmonics(run, settings, control);
    QVERIFY(seen.size() >= 2);
    TORSION_COMPARE_NEAR(seen.back(), 1.0, 0.0, 0.0);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));

    std::stop_source source;
    source.request_stop();
    AnalysisControl cancelled;
    cancelled.stop = source.get_token();
    QVERIFY_THROWS_EXCEPTION(AnalysisCancelled, (void)trackRun(run, settings, cancelled));
}

void TestRunAnalysis::concurrentRuns()
{
    // The campaign analysis runs many analyses in parallel: same results as one at a time.
    std::vector<Run> runs;
    std::vector<double> speeds{1300.0, 1700.0, 2100.0, 2500.0};
    for (double s : speeds) {
        Truth t;
        t.speed_rpm = s;
        runs.push_back(pulseRun(t, 1.6, 60, 1e-7, static_cast<std::uint64_t>(s)));
    }
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0};
    settings.overrides.ringInertia_kg_m2 = Truth{}.inertia;
    const std::vector<RunIdentification> parallel =
        QtConcurrent::blockingMapped(runs, [&](const Run &r) { return identifyRun(r, settings); });
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunIdentification serial = identifyRun(runs[i], settings);
        for (std::size_t k = 0; k < serial.orders.size(); ++k)
            TORSION_COMPARE_NEAR(parallel[i].orders[k].stiffness_Nm_per_rad,
                                 serial.orders[k].stiffness_Nm_per_rad, 0.0, 0.0);
        TORSION_COMPARE_NEAR(serial.speed_rpm, speeds[i], 0.0, 1e-6);
    }
}

void TestRunAnalysis::channelThreadsChangeNothing()
{
    // One run with its channels on several threads (the CLI and the run on screen) gives the
    // same numbers to the last bit as on one thread, and the same warnings in the same order,
    // including a further channel that cannot be decoded.
    const RunUpTruth truth;
    Run run = truth.run();
    run.metadata.setNumber("pulses_per_rev_spare", 120);
    run.pulses.push_back({"spare", {0.0, 0.001, 0.002, 0.003}}); // far too short: not analysed
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0};
    RunOutputs outputs;
    outputs.harmonics = false;
    outputs.orderMap = true;
    outputs.waveform = true;
    AnalysisControl one, all;
    all.threads = 0;
    const RunResult a = analyseRun(run, settings, outputs, one);
    const RunResult b = analyseRun(run, settings, outputs, all);
    QCOMPARE(b.warnings, a.warnings);
    QVERIFY(std::any_of(a.warnings.begin(), a.warnings.end(), [](const std::string &w) {
        return w.find("channel 'spare' not analysed") != std::string::npos;
    }));
    QCOMPARE(b.tracks.channels.size(), a.tracks.channels.size());
    for (std::size_t c = 0; c < a.tracks.channels.size(); ++c) {
        const ChannelTracks &x = a.tracks.channels[c], &y = b.tracks.channels[c];
        QCOMPARE(y.channel, x.channel);
        for (std::size_t k = 0; k < x.tracks.size(); ++k) {
            QCOMPARE(y.tracks[k].speed_rpm, x.tracks[k].speed_rpm); // exact: operator==
            QCOMPARE(y.tracks[k].amplitude_rad, x.tracks[k].amplitude_rad);
            QCOMPARE(y.tracks[k].phase_rad, x.tracks[k].phase_rad);
            QCOMPARE(y.tracks[k].amplitudeStdErr_rad, x.tracks[k].amplitudeStdErr_rad);
        }
    }
    QCOMPARE(b.identified.size(), a.identified.size());
    for (std::size_t k = 0; k < a.identified.size(); ++k)
        for (std::size_t p = 0; p < a.identified[k].points.size(); ++p) {
            const DamperPoint &x = a.identified[k].points[p], &y = b.identified[k].points[p];
            QCOMPARE(y.stiffness_Nm_per_rad, x.stiffness_Nm_per_rad);
            QCOMPARE(y.damping_Nms_per_rad, x.damping_Nms_per_rad);
        }
    // Bit for bit (the grids hold NaN where the data does not reach).
    const auto sameBits = [](const std::vector<double> &x, const std::vector<double> &y) {
        return x.size() == y.size() &&
               std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
    };
    QVERIFY(!a.orderMap.empty());
    QVERIFY(sameBits(b.orderMap.amplitude_rad, a.orderMap.amplitude_rad));
    QVERIFY(sameBits(b.orderMap.speed_rpm, a.orderMap.speed_rpm));
    QVERIFY(!a.waveform.casing_rad.empty());
    QVERIFY(sameBits(b.waveform.casing_rad, a.waveform.casing_rad));
    QVERIFY(sameBits(b.waveform.ring_rad, a.waveform.ring_rad));
    QVERIFY(sameBits(b.waveform.time_s, a.waveform.time_s));
}

QTEST_GUILESS_MAIN(TestRunAnalysis)
#include "tst_runanalysis.moc"
