// analyseRun, the one run analysis: harmonics, tracks, identification per order and per block,
// waveform, order-map / Campbell grids and the peak block of synthetic runs against their
// closed-form truth; override precedence, tape-limited orders, cancellation, the output switches.
#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/damper/DamperIdentification.h>
#include <torsion/core/Error.h>

#include "RunAnalysisTestSupport.h"
#include "TestCompare.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stop_token>
#include <vector>

using namespace torsion::core;
using namespace torsion::core::test_support;

class TestAnalyseRun : public QObject
{
    Q_OBJECT

private slots:
    void analyseRunSteady();
    void analyseRunRunUp();
    void waveformIsDisplacementAboutCycleMean();
    void campbellIsOrderMapOnFrequency();
    void campbellOfRunUpFollowsOrderLine();
    void peakBlockIsResonance();
    void overridePrecedence();
    void tapeLimitedOnlyIntegerOrdersOfTapes();
    void analyseRunCancels();
    void outputsSwitchPartsOff();
};

void TestAnalyseRun::analyseRunSteady()
{
    // One call: harmonics of both channels and k, c per order equal the synthetic truth.
    Truth truth;
    const Run run = pulseRun(truth, 2.5, 360, 1e-8);
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0, 9.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    const RunResult r = analyseRun(run, settings);
    QVERIFY(r.steady);
    QVERIFY(r.steadyNote.empty());
    QCOMPARE(r.file, std::string("synthetic.csv"));
    QVERIFY(r.harmonics.has_value());
    QCOMPARE(r.harmonics->channels.size(), std::size_t(2));
    QCOMPARE(r.steadyPoints.size(), std::size_t(3));
    QVERIFY(r.ringInertia.has_value());
    TORSION_COMPARE_NEAR(r.ringInertia->inertia_kg_m2, truth.inertia, 0.0, 0.0);
    TORSION_COMPARE_NEAR(r.harmonics->speed_rpm, truth.speed_rpm, 0.0, 1e-6);
    // Phases refer to the casing's mean rotation, theta_m = w (t - T0), T0 the instant the casing
    // passes its angle origin: Phi_n = Phi_n(t = 0) e^{j n w T0} (SignalTestSupport.h).
    std::vector<torsion::test::Harmonic> casingMotion;
    for (const Harmonic &h : truth.harmonics)
        casingMotion.push_back({h.order, std::abs(h.casing_rad), std::arg(h.casing_rad)});
    const double t0 = torsion::test::steadyZeroCrossing(casingMotion, truth.omega());
    for (std::size_t i = 0; i < truth.harmonics.size(); ++i) {
        const Harmonic &h = truth.harmonics[i];
        const std::complex<double> casing =
            torsion::test::steadyTruth(casingMotion[i], truth.omega(), t0);
        const std::complex<double> ring = truth.ratio(h.order) * casing;
        const OrderHarmonic &c = r.harmonics->channels[0].orders[i];
        const OrderHarmonic &g = r.harmonics->channels[1].orders[i];
        const std::complex<double> cz = std::polar(c.amplitude_rad, c.phase_rad);
        const std::complex<double> gz = std::polar(g.amplitude_rad, g.phase_rad);
        TORSION_COMPARE_NEAR(std::abs(cz - casing), 0.0, 1e-3 * std::abs(casing), 0.0);
        TORSION_COMPARE_NEAR(std::abs(gz - ring), 0.0, 1e-3 * std::abs(ring), 0.0);
        const DamperPoint &p = r.steadyPoints[i];
        TORSION_COMPARE_NEAR(p.speed_rpm, truth.speed_rpm, 0.0, 1e-6);
        TORSION_COMPARE_NEAR(p.frequency_Hz, h.order * truth.speed_rpm / 60.0, 0.0, 1e-6);
        TORSION_COMPARE_NEAR(p.amplitudeRatio, std::abs(truth.ratio(h.order)), 0.0, 2e-3);
        TORSION_COMPARE_NEAR(p.phaseLag_rad, -std::arg(truth.ratio(h.order)), 2e-3, 0.0);
        QVERIFY2(!p.illConditioned, p.conditioningNote.c_str());
        QVERIFY(p.conditioningNote.empty());
        TORSION_COMPARE_NEAR(p.stiffness_Nm_per_rad, truth.stiffness,
                             4.0 * p.stiffnessStdErr_Nm_per_rad, 0.0);
        TORSION_COMPARE_NEAR(p.damping_Nms_per_rad, truth.damping,
                             4.0 * p.dampingStdErr_Nms_per_rad, 0.0);
        // The default 1 % of the ring inertia is in every error bar (k and c are proportional
        // to I): sigma_k >= 0.01 |k|.
        QVERIFY(p.stiffnessStdErr_Nm_per_rad >= 0.01 * std::abs(p.stiffness_Nm_per_rad));
        QVERIFY(p.dampingStdErr_Nms_per_rad >= 0.01 * std::abs(p.damping_Nms_per_rad));
    }
}

void TestAnalyseRun::analyseRunRunUp()
{
    const RunUpTruth truth;
    const Run run = truth.run();
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0};
    const RunResult r = analyseRun(run, settings);
    // A run-up has no steady harmonics, and says why.
    QVERIFY(!r.steady);
    QVERIFY(!r.harmonics.has_value());
    QVERIFY(r.steadyPoints.empty());
    QVERIFY2(r.steadyNote.find("run-up") != std::string::npos, r.steadyNote.c_str());
    QCOMPARE(r.identified.size(), std::size_t(2));
    const OrderTrack &casing6 = r.tracks.channels[0].tracks[1];
    const IdentifiedTrack &k6 = r.identified[1];
    TORSION_COMPARE_NEAR(k6.order, 6.0, 0.0, 0.0);
    QCOMPARE(k6.points.size(), casing6.speed_rpm.size());
    QVERIFY(k6.points.size() > 10);
    int checked = 0;
    for (std::size_t b = 0; b < k6.points.size(); ++b) {
        const DamperPoint &p = k6.points[b];
        TORSION_COMPARE_NEAR(p.speed_rpm, casing6.speed_rpm[b], 0.0, 0.0);
        TORSION_COMPARE_NEAR(p.frequency_Hz, 6.0 * p.speed_rpm / 60.0, 0.0, 1e-12);
        if (p.illConditioned)
            continue;
        // k, c are frequency independent: every block identifies them within its error bar and
        // the leakage of a block of a changing speed (a few percent).
        TORSION_COMPARE_NEAR(p.stiffness_Nm_per_rad, truth.damper.stiffness,
                             4.0 * p.stiffnessStdErr_Nm_per_rad + 0.05 * truth.damper.stiffness,
                             0.0);
        TORSION_COMPARE_NEAR(p.damping_Nms_per_rad, truth.damper.damping,
                             4.0 * p.dampingStdErr_Nms_per_rad + 0.05 * truth.damper.damping, 0.0);
        ++checked;
    }
    QVERIFY(checked > 5);
    // Asked to require a steady run, the same call refuses it and names the file.
    RunOutputs steadyOnly;
    steadyOnly.requireSteady = true;
    const std::string err = errorOf([&] { (void)analyseRun(run, settings, steadyOnly); });
    QVERIFY2(err.find("runup.csv") != std::string::npos, err.c_str());
    QVERIFY2(err.find("run-up") != std::string::npos, err.c_str());
}

void TestAnalyseRun::waveformIsDisplacementAboutCycleMean()
{
    // Steady sampled run: theta = w t + phi(t), phi a sum of half orders, so the casing's mean
    // rotation is theta_m = w (t - T0) + theta_m(T0) with T0 the instant theta passes the first
    // cycle boundary, and about its cycle mean the displacement is phi itself (every half order
    // passes the one-cycle mean unchanged, the ring's tape offset 0.7 is removed).
    Truth truth;
    truth.speed_rpm = 1500.0;
    const Run run = sampledRun(truth, 1.3, 20000.0, 0.0);
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0, 9.0};
    RunOutputs outputs = nothing();
    outputs.waveform = true;
    const RunWaveform w = analyseRun(run, settings, outputs).waveform;
    QVERIFY(w.cycleMeanRemoved);
    QVERIFY(w.time_s.size() > 1000);
    QCOMPARE(w.casing_rad.size(), w.time_s.size());
    QCOMPARE(w.ring_rad.size(), w.time_s.size());
    const double om = truth.omega();
    const auto phi = [&](double t, bool ring) {
        double p = 0.0;
        for (const Harmonic &h : truth.harmonics)
            p += std::real((ring ? truth.ratio(h.order) : 1.0) * h.casing_rad *
                           std::polar(1.0, h.order * om * t));
        return p;
    };
    // The first sample lies on a cycle boundary (a multiple of 4 pi): T0 by bisection.
    const double boundary = w.crankAngle_rad(0);
    TORSION_COMPARE_NEAR(std::remainder(boundary, 4.0 * kPi), 0.0, 1e-9, 0.0);
    double lo = (boundary - 0.1) / om, hi = (boundary + 0.1) / om;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (om * mid + phi(mid, false) > boundary ? hi : lo) = mid;
    }
    const double t0 = 0.5 * (lo + hi);
    const double step = 4.0 * kPi / 512.0; // automatic density for order 24: 512 per cycle
    for (std::size_t j = 0; j < w.time_s.size(); j += 7) {
        const double t = w.time_s[j];
        TORSION_COMPARE_NEAR(w.crankAngle_rad(j), boundary + step * double(j), 1e-9, 0.0);
        TORSION_COMPARE_NEAR(w.crankAngle_rad(j), boundary + om * (t - t0), 1e-6, 0.0);
        TORSION_COMPARE_NEAR(w.casing_rad[j], phi(t, false), 2e-6, 0.0);
        TORSION_COMPARE_NEAR(w.ring_rad[j], phi(t, true), 2e-6, 0.0);
    }
}

void TestAnalyseRun::campbellIsOrderMapOnFrequency()
{
    // A map with a distinct value in every cell: the Campbell cell (speed, f) must hold the
    // order-grid cell at order 60 f / speed, and NaN beyond the map's orders.
    OrderMap map;
    for (int k = 0; k <= 48; ++k)
        map.orders.push_back(0.25 * k);
    map.speed_rpm = {1000.0, 1500.0, 2250.0, 3000.0};
    map.time_s = {0.0, 1.0, 2.0, 3.0};
    for (std::size_t b = 0; b < map.speed_rpm.size(); ++b)
        for (std::size_t k = 0; k < map.orders.size(); ++k)
            map.amplitude_rad.push_back(1000.0 * double(b) + double(k));
    const AmplitudeGrid orders = orderGrid(map);
    QCOMPARE(orders.rows, map.orders.size());
    QCOMPARE(orders.columns(), std::size_t(4));
    TORSION_COMPARE_NEAR(orders.yMin, 0.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(orders.yMax, 12.0, 0.0, 0.0);
    const AmplitudeGrid campbell = campbellGrid(map, 97);
    QCOMPARE(campbell.rows, std::size_t(97));
    QCOMPARE(campbell.columns(), std::size_t(4));
    TORSION_COMPARE_NEAR(campbell.yMax, 12.0 * 3000.0 / 60.0, 0.0, 1e-12); // highest order, speed
    const double orderStep = (orders.yMax - orders.yMin) / double(orders.rows - 1);
    int covered = 0, outside = 0;
    for (std::size_t r = 0; r < campbell.rows; ++r) {
        const double f = campbell.yMin + double(r) * (campbell.yMax - campbell.yMin) / 96.0;
        for (std::size_t c = 0; c < campbell.columns(); ++c) {
            const double order = 60.0 * f / campbell.speed_rpm[c];
            const double row = std::round((order - orders.yMin) / orderStep);
            const double value = campbell.amplitude_rad[r * campbell.columns() + c];
            if (row > double(orders.rows - 1)) {
                QVERIFY(std::isnan(value));
                ++outside;
                continue;
            }
            const double expected = orders.amplitude_rad[std::size_t(row) * orders.columns() + c];
            TORSION_COMPARE_NEAR(value, expected, 0.0, 0.0);
            ++covered;
        }
    }
    QVERIFY(covered > 100);
    QVERIFY(outside > 10);
    QVERIFY_THROWS_EXCEPTION(InputError, (void)campbellGrid(map, 1));
}

void TestAnalyseRun::campbellOfRunUpFollowsOrderLine()
{
    // The run-up's order 6 shows on the Campbell grid at f = 6 n / 60 in every column.
    const RunUpTruth truth;
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0};
    RunOutputs outputs = nothing();
    outputs.orderMap = true;
    outputs.campbell = true;
    const RunResult r = analyseRun(truth.run(), settings, outputs);
    QVERIFY(!r.orderMap.empty());
    QVERIFY(!r.campbell.empty());
    const AmplitudeGrid &g = r.campbell;
    const double rowStep = (g.yMax - g.yMin) / double(g.rows - 1);
    for (std::size_t c = 0; c < g.columns(); ++c) {
        // Above order 1 (order 0 holds the run-up's drift), order 6 stands out.
        std::size_t best = 0;
        double bestValue = -1.0;
        for (std::size_t row = 0; row < g.rows; ++row) {
            const double v = g.amplitude_rad[row * g.columns() + c];
            const double order = 60.0 * (g.yMin + double(row) * rowStep) / g.speed_rpm[c];
            if (order >= 1.0 && std::isfinite(v) && v > bestValue) {
                best = row;
                bestValue = v;
            }
        }
        const double f = g.yMin + double(best) * rowStep;
        // Within one row and one order bin (1/8 order at 8-revolution blocks).
        TORSION_COMPARE_NEAR(f, 6.0 * g.speed_rpm[c] / 60.0,
                             rowStep + 0.125 * g.speed_rpm[c] / 60.0, 0.0);
    }
}

void TestAnalyseRun::peakBlockIsResonance()
{
    const RunUpTruth truth;
    RunAnalysisSettings settings;
    settings.orders = {6.0};
    RunOutputs outputs = nothing();
    outputs.tracks = true;
    const RunResult r = analyseRun(truth.run(), settings, outputs);
    const std::vector<double> &speed = r.tracks.channels[0].tracks[0].speed_rpm;
    QVERIFY(r.peakBlock > 0 && r.peakBlock + 1 < speed.size());
    // The block speeds step by about (2400 - 1200) / blocks: the peak block is the one nearest
    // the resonance's peak speed.
    const double spacing = speed[r.peakBlock + 1] - speed[r.peakBlock];
    TORSION_COMPARE_NEAR(speed[r.peakBlock], truth.peakSpeed_rpm(), spacing, 0.0);
}

void TestAnalyseRun::overridePrecedence()
{
    // Override > metadata > catalogue, for the ring inertia and the fluid; nothing is written
    // into the run.
    Truth truth;
    Run run = pulseRun(truth, 1.5, 60, 0.0);
    run.metadata.set("ring", "No.03-L");
    run.metadata.set("fluid", "No.02");
    RunAnalysisSettings settings;
    settings.orders = {4.5};
    RunOutputs outputs = nothing();
    outputs.harmonics = true;
    outputs.identification = true;
    const auto inertiaOf = [&] { return *analyseRun(run, settings, outputs).ringInertia; };
    const FluidSpec &no02 = DamperCatalogue::builtIn().fluid("No.02");
    TORSION_COMPARE_NEAR(no02.kinematicViscosity_m2_s, 1.0e-1, 0.0, 1e-12); // DOMAIN.md Table III

    QCOMPARE(inertiaOf().source, RingInertiaSource::Catalogue);
    TORSION_COMPARE_NEAR(inertiaOf().inertia_kg_m2, 3.029e-2, 0.0, 1e-12);
    RunFluid f = resolveFluid(run, settings.overrides);
    TORSION_COMPARE_NEAR(f.kinematicViscosity_m2_s, no02.kinematicViscosity_m2_s, 0.0, 0.0);
    TORSION_COMPARE_NEAR(f.density_kg_m3, no02.density_kg_m3, 0.0, 0.0);
    TORSION_COMPARE_NEAR(f.temperature_K, 0.0, 0.0, 0.0);

    run.metadata.setNumber("ring_inertia_kg_m2", 0.031);
    run.metadata.setNumber("kinematic_viscosity_m2_s", 0.2);
    run.metadata.setNumber("density_kg_m3", 960.0);
    run.metadata.setNumber("temperature_K", 333.0);
    QCOMPARE(inertiaOf().source, RingInertiaSource::Metadata);
    TORSION_COMPARE_NEAR(inertiaOf().inertia_kg_m2, 0.031, 0.0, 0.0);
    f = resolveFluid(run, settings.overrides);
    TORSION_COMPARE_NEAR(f.kinematicViscosity_m2_s, 0.2, 0.0, 0.0);
    TORSION_COMPARE_NEAR(f.density_kg_m3, 960.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(f.temperature_K, 333.0, 0.0, 0.0);

    settings.overrides.ringInertia_kg_m2 = 0.05;
    settings.overrides.kinematicViscosity_m2_s = 0.3;
    settings.overrides.temperature_K = 313.0;
    const RunResult r = analyseRun(run, settings, outputs);
    QCOMPARE(r.ringInertia->source, RingInertiaSource::Override);
    TORSION_COMPARE_NEAR(r.ringInertia->inertia_kg_m2, 0.05, 0.0, 0.0);
    TORSION_COMPARE_NEAR(r.fluid.kinematicViscosity_m2_s, 0.3, 0.0, 0.0);
    TORSION_COMPARE_NEAR(r.fluid.density_kg_m3, 960.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(r.fluid.temperature_K, 313.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(*run.metadata.ringInertia_kg_m2(), 0.031, 0.0, 0.0); // not written back
    // k and c are proportional to I (Eqs. 5-6): the override is the inertia actually used.
    settings.overrides.ringInertia_kg_m2 = 0.1;
    const RunResult twice = analyseRun(run, settings, outputs);
    TORSION_COMPARE_NEAR(twice.steadyPoints[0].stiffness_Nm_per_rad,
                         2.0 * r.steadyPoints[0].stiffness_Nm_per_rad, 0.0, 1e-12);

    settings.overrides.kinematicViscosity_m2_s = -1.0;
    const std::string err = errorOf([&] { (void)resolveFluid(run, settings.overrides); });
    QVERIFY2(err.find("kinematic_viscosity_m2_s") != std::string::npos, err.c_str());
}

void TestAnalyseRun::tapeLimitedOnlyIntegerOrdersOfTapes()
{
    Truth truth;
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0, 9.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    const RunResult tapes = analyseRun(pulseRun(truth, 1.6, 120, 0.0), settings);
    for (const DamperPoint &p : tapes.steadyPoints)
        QCOMPARE(p.tapeLimited, p.order != 4.5);
    for (const IdentifiedTrack &t : tapes.identified)
        for (const DamperPoint &p : t.points)
            QCOMPARE(p.tapeLimited, t.order != 4.5);
    QVERIFY(!tapes.identified.empty() && !tapes.identified[0].points.empty());
    // Sampled channels have no stripes.
    const RunResult sampled = analyseRun(sampledRun(truth, 1.6, 20000.0, 1e-6), settings);
    QCOMPARE(sampled.steadyPoints.size(), std::size_t(3));
    for (const DamperPoint &p : sampled.steadyPoints)
        QVERIFY(!p.tapeLimited);
    for (const IdentifiedTrack &t : sampled.identified)
        for (const DamperPoint &p : t.points)
            QVERIFY(!p.tapeLimited);
}

void TestAnalyseRun::analyseRunCancels()
{
    Truth truth;
    const Run run = pulseRun(truth, 1.5, 60, 0.0);
    RunAnalysisSettings settings;
    settings.orders = {6.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    std::stop_source before;
    before.request_stop();
    AnalysisControl cancelled;
    cancelled.stop = before.get_token();
    QVERIFY_THROWS_EXCEPTION(AnalysisCancelled, (void)analyseRun(run, settings, {}, cancelled));
    // A stop requested while it runs (here from its own progress report) ends it too.
    std::stop_source during;
    AnalysisControl control;
    control.stop = during.get_token();
    std::vector<double> seen;
    control.progress = [&](double f) {
        seen.push_back(f);
        if (f > 0.0)
            during.request_stop();
    };
    QVERIFY_THROWS_EXCEPTION(AnalysisCancelled, (void)analyseRun(run, settings, {}, control));
    QVERIFY(!seen.empty() && seen.back() < 1.0);
    // Without a stop, progress rises to 1.
    seen.clear();
    AnalysisControl watched;
    watched.progress = [&](double f) { seen.push_back(f); };
    RunOutputs all;
    all.waveform = all.orderMap = all.campbell = true;
    (void)analyseRun(run, settings, all, watched);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    TORSION_COMPARE_NEAR(seen.back(), 1.0, 0.0, 0.0);
}

void TestAnalyseRun::outputsSwitchPartsOff()
{
    Truth truth;
    const Run run = pulseRun(truth, 1.6, 120, 0.0);
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0};
    settings.overrides.ringInertia_kg_m2 = truth.inertia;
    RunOutputs all;
    all.waveform = all.orderMap = all.campbell = true;
    const RunResult full = analyseRun(run, settings, all);
    QVERIFY(full.harmonics && !full.steadyPoints.empty() && !full.tracks.channels.empty());
    QVERIFY(!full.identified.empty() && !full.waveform.time_s.empty());
    // A steady run's block speeds are not ascending, so its grids have columns but no rows
    // (AmplitudeGrid); the run-up's grids are tested above.
    QCOMPARE(full.orderMap.columns(), full.tracks.channels[0].tracks[0].speed_rpm.size());
    QCOMPARE(full.campbell.columns(), full.orderMap.columns());

    const RunResult none = analyseRun(run, settings, nothing());
    QVERIFY(!none.harmonics && !none.steady && none.steadyNote.empty());
    QVERIFY(none.steadyPoints.empty() && none.tracks.channels.empty() && none.identified.empty());
    QVERIFY(!none.ringInertia && none.waveform.time_s.empty());
    QVERIFY(none.orderMap.columns() == 0 && none.campbell.columns() == 0);

    RunOutputs noId;
    noId.identification = false;
    const RunResult plain = analyseRun(run, settings, noId);
    QVERIFY(plain.harmonics && !plain.tracks.channels.empty());
    QVERIFY(plain.steadyPoints.empty() && plain.identified.empty() && !plain.ringInertia);
    // Same harmonics, whatever else is computed (one decoding, one resampling).
    TORSION_COMPARE_NEAR(plain.harmonics->channels[0].orders[1].amplitude_rad,
                         full.harmonics->channels[0].orders[1].amplitude_rad, 0.0, 0.0);

    // No inertia anywhere: a warning and no k, c, unless the caller requires them.
    RunAnalysisSettings noInertia = settings;
    noInertia.overrides.ringInertia_kg_m2.reset();
    const RunResult warned = analyseRun(run, noInertia);
    QVERIFY(warned.harmonics && warned.steadyPoints.empty() && !warned.ringInertia);
    QVERIFY(std::any_of(warned.warnings.begin(), warned.warnings.end(), [](const std::string &w) {
        return w.find("no identification") != std::string::npos &&
               w.find("ring_inertia_kg_m2") != std::string::npos;
    }));
    RunOutputs required;
    required.requireIdentification = true;
    const std::string err = errorOf([&] { (void)analyseRun(run, noInertia, required); });
    QVERIFY2(err.find("ring_inertia_kg_m2") != std::string::npos, err.c_str());
}

QTEST_GUILESS_MAIN(TestAnalyseRun)
#include "tst_analyserun.moc"
