// Cuts through an analysed run (RunCuts.h): an order that is not tracked, cut from the order map,
// has the amplitude and phase the synthetic run-up was made with; at a tracked order the cut is
// the track; the speed trace maps time to speed and back as the run-up's known ramp does.
#include <torsion/core/analysis/RunCuts.h>

#include <torsion/core/Error.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "SignalTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace torsion::core;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRpm0 = 1200.0, kRpm1 = 2400.0, kDuration = 6.0;
/// The order that is in the map but not among the tracked ones, and its constant phasor.
constexpr double kCutOrder = 5.25;
const std::complex<double> kCutPhasor = std::polar(3e-4, 0.9);
const std::complex<double> kTrackedPhasor = std::polar(2e-4, -0.4); // order 4.5

torsion::test::RunUp runUp()
{
    torsion::test::RunUp r;
    r.omega0 = rpmToRadPerSecond(kRpm0);
    r.alpha = (rpmToRadPerSecond(kRpm1) - r.omega0) / kDuration;
    r.orders = {4.5, kCutOrder};
    r.amplitude = [](std::size_t k, double) { return k == 0 ? kTrackedPhasor : kCutPhasor; };
    return r;
}

RunResult analysedRunUp()
{
    const torsion::test::RunUp ru = runUp();
    SyntheticTapeOptions tape;
    tape.stripesPerRevolution = 120;
    Run run;
    run.metadata.setSourceFile("runup.csv");
    run.metadata.setNumber("pulses_per_rev_casing", 120);
    run.pulses.push_back({"casing", synthesizePulses({[ru](double t) { return ru.theta(t); }, {}},
                                                     0.0, kDuration, tape)
                                        .edges_s});
    run.validate();
    RunAnalysisSettings settings;
    settings.orders = {4.5, 6.0}; // the map reaches order 6 in steps of 1/8: 5.25 is bin 42
    RunOutputs outputs;
    outputs.harmonics = false;
    outputs.identification = false;
    outputs.orderMap = true;
    return analyseRun(run, settings, outputs);
}

/// The phase of `order` with the mean rotation's shift at the cycle boundaries (the measured
/// angle passes them where the mean rotation does: a shift S = phi there, see tst_ordertracks).
double truePhase(std::complex<double> phasor, double order)
{
    const double shift = std::real(kTrackedPhasor) + std::real(kCutPhasor);
    return std::arg(phasor * std::polar(1.0, -order * shift));
}

double wrapped(double a)
{
    return std::remainder(a, 2.0 * kPi);
}

} // namespace

class TestRunCuts : public QObject
{
    Q_OBJECT

private slots:
    void untrackedOrderCutFromTheMap()
    {
        const RunResult r = analysedRunUp();
        const OrderMap *map = channelMap(r, "casing");
        QVERIFY(map);
        QVERIFY(map->blockCount() > 20);
        // A click a little off the bin snaps to it.
        const OrderTrack cut = cutOrder(*map, kCutOrder + 0.04);
        TORSION_COMPARE_NEAR(cut.order, kCutOrder, 1e-12, 0.0);
        QCOMPARE(cut.speed_rpm.size(), map->blockCount());
        QCOMPARE(cut.phase_rad.size(), map->blockCount());
        // Phases: the decoded angle's origin may sit off the synthetic tape's by an angle d (the
        // phase of order n then moves by -n d); d is measured per block on the tracked order
        // 4.5 and the cut order must carry the same origin.
        const OrderTrack &tracked = r.tracks.channels.front().tracks.front();
        QCOMPARE(tracked.order, 4.5);
        for (std::size_t b = 0; b < cut.speed_rpm.size(); ++b) {
            TORSION_COMPARE_NEAR(cut.amplitude_rad[b], std::abs(kCutPhasor), 0.0, 0.02);
            const double d = -wrapped(tracked.phase_rad[b] - truePhase(kTrackedPhasor, 4.5)) / 4.5;
            QVERIFY(std::abs(d) < 0.1); // a stripe or so
            TORSION_COMPARE_NEAR(
                wrapped(cut.phase_rad[b] - (truePhase(kCutPhasor, kCutOrder) - kCutOrder * d)), 0.0,
                0.02, 0.0);
            QVERIFY(std::isnan(cut.amplitudeStdErr_rad[b]));
        }
        // The speeds run up from about 1200 to 2400 r/min.
        QVERIFY(cut.speed_rpm.front() > kRpm0 && cut.speed_rpm.front() < kRpm0 + 100.0);
        QVERIFY(cut.speed_rpm.back() < kRpm1 && cut.speed_rpm.back() > kRpm1 - 100.0);
    }

    void trackedOrderCutIsTheTrack()
    {
        const RunResult r = analysedRunUp();
        const OrderTrack cut = cutOrder(*channelMap(r, "casing"), 4.5);
        const OrderTrack &track = r.tracks.channels.front().tracks.front();
        QCOMPARE(track.order, 4.5);
        QCOMPARE(cut.speed_rpm.size(), track.speed_rpm.size());
        for (std::size_t b = 0; b < track.speed_rpm.size(); ++b) {
            TORSION_COMPARE_NEAR(cut.amplitude_rad[b], track.amplitude_rad[b], 1e-15, 1e-9);
            TORSION_COMPARE_NEAR(wrapped(cut.phase_rad[b] - track.phase_rad[b]), 0.0, 1e-9, 0.0);
        }
    }

    void orderOutsideTheMapIsAnError()
    {
        const RunResult r = analysedRunUp();
        const OrderMap &map = *channelMap(r, "casing");
        QVERIFY_THROWS_EXCEPTION(InputError, (void)cutOrder(map, 9.0));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)cutOrder(map, -1.0));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)cutOrder(OrderMap{}, 1.0));
        QVERIFY(!channelMap(r, "ring"));
    }

    void speedTraceFollowsTheRamp()
    {
        const RunResult r = analysedRunUp();
        const OrderMap &map = *channelMap(r, "casing");
        // The ramp: speed(t) = 1200 + 200 t r/min. Block speeds are means over 8 revolutions,
        // the centre the middle sample: within a few r/min of the ramp.
        const auto ramp = [](double t) { return kRpm0 + (kRpm1 - kRpm0) * t / kDuration; };
        for (double t : {1.0, 2.5, 4.0, 5.0})
            TORSION_COMPARE_NEAR(speedAtTime(map, t), ramp(t), 5.0, 0.0);
        for (double s : {1500.0, 1800.0, 2200.0}) {
            const std::vector<double> times = timesAtSpeed(map, s);
            QCOMPARE(times.size(), std::size_t(1));
            TORSION_COMPARE_NEAR(times.front(), (s - kRpm0) * kDuration / (kRpm1 - kRpm0), 0.03,
                                 0.0);
            TORSION_COMPARE_NEAR(speedAtTime(map, times.front()), s, 1e-9, 0.0); // inverse
        }
        QVERIFY(timesAtSpeed(map, 3000.0).empty());
        // Nearest block: the block speeds are ascending, so the nearest is next to the ramp's.
        const std::size_t b = nearestBlock(map.speed_rpm, 1800.0);
        QVERIFY(std::abs(map.speed_rpm[b] - 1800.0) <=
                0.5 * (map.speed_rpm[b + 1] - map.speed_rpm[b - 1]));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)nearestBlock({}, 1.0));
    }

    void upAndDownPassesTwice()
    {
        // A trace 1000 -> 2000 r/min in 1 s and back in 1 s: 1500 r/min at 0.5 s and 1.5 s.
        OrderMap map;
        for (int i = 0; i <= 20; ++i) {
            const double t = 0.1 * i;
            map.time_s.push_back(t);
            map.speed_rpm.push_back(t <= 1.0 ? 1000.0 + 1000.0 * t : 3000.0 - 1000.0 * t);
        }
        const std::vector<double> times = timesAtSpeed(map, 1500.0);
        QCOMPARE(times.size(), std::size_t(2));
        TORSION_COMPARE_NEAR(times[0], 0.5, 1e-12, 0.0);
        TORSION_COMPARE_NEAR(times[1], 1.5, 1e-12, 0.0);
        // The top knot (2000 r/min at 1 s) counts once; speeds beyond the ends hold.
        QCOMPARE(timesAtSpeed(map, 2000.0).size(), std::size_t(1));
        TORSION_COMPARE_NEAR(speedAtTime(map, 1.25), 1750.0, 1e-9, 0.0);
        TORSION_COMPARE_NEAR(speedAtTime(map, -1.0), 1000.0, 0.0, 0.0);
        TORSION_COMPARE_NEAR(speedAtTime(map, 9.0), 1000.0, 1e-9, 0.0);
        QVERIFY(std::isnan(speedAtTime(OrderMap{}, 1.0)));
    }
};

QTEST_GUILESS_MAIN(TestRunCuts)
#include "tst_runcuts.moc"
