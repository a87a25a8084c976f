// Prediction (Prediction.h): shaft torque and stress of a two-disc engine against the closed
// form k (theta_2 - theta_1) synthesised by brute force, peaks taken from the one sweep, heat
// load per wetted area, bad requests.
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QTest>

#include "CrankshaftTestSupport.h"

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace torsion::core;

namespace {

constexpr double kPi = std::numbers::pi;

/// Damper end (no cylinder) on shaft k to one firing cylinder: a one-cylinder 4-stroke engine
/// with the synthetic Wiebe trace, station damping so that no speed is singular.
CrankshaftModel twoDiscEngine(double k, double diameter_m)
{
    CrankshaftModel m = torsion::test::chain({0.03, 0.5}, {k});
    m.stations[0].damping_Nms_per_rad = 4.0;
    m.stations[1].damping_Nms_per_rad = 6.0;
    m.stations[1].cylinder = 1;
    m.shafts[0].diameter_m = diameter_m;
    EngineData e;
    e.cylinders = 1;
    e.bore_m = 0.105;
    e.stroke_m = 0.125;
    e.conrodLength_m = 0.21;
    e.compressionRatio = 17.0;
    e.reciprocatingMass_kg = 2.4;
    e.firingOrder = {1};
    e.source = ExcitationSource::Wiebe;
    e.imep_Pa = 1.5e6;
    m.engine = e;
    return m;
}

/// Half peak-to-peak of sum_n Re{X_n e^{j n theta}} over [0, 4 pi) by dense sampling (an
/// independent check of synthesisedAmplitude's sampling + Newton polish).
double bruteForceHalfPeakToPeak(const std::vector<double> &orders,
                                const std::vector<Complex> &amplitudes)
{
    constexpr int samples = 100000; // misses an extreme by <= (n 2 pi / samples)^2 / 2
    double lo = 0.0, hi = 0.0;
    for (int i = 0; i < samples; ++i) {
        const double th = 4.0 * kPi * i / samples;
        double x = 0.0;
        for (size_t o = 0; o < orders.size(); ++o)
            x += amplitudes[o].real() * std::cos(orders[o] * th) -
                 amplitudes[o].imag() * std::sin(orders[o] * th);
        lo = i == 0 ? x : std::min(lo, x);
        hi = i == 0 ? x : std::max(hi, x);
    }
    return 0.5 * (hi - lo);
}

std::vector<double> grid(double from, double to, double step)
{
    std::vector<double> v;
    for (int i = 0; from + i * step <= to + 1e-9; ++i)
        v.push_back(from + i * step);
    return v;
}

std::vector<double> halfOrders()
{
    std::vector<double> o;
    for (int k = 1; k <= 24; ++k)
        o.push_back(0.5 * k);
    return o;
}

} // namespace

class TestPrediction : public QObject
{
    Q_OBJECT

private slots:
    void shaftTorqueOfTwoDiscsIsStiffnessTimesTwist()
    {
        const double k = 4.0e5, d = 0.06;
        const CrankshaftModel m = twoDiscEngine(k, d);
        const EngineExcitation ex(m);
        PredictionRequest r;
        r.orders = {0.5, 1.0, 1.5, 2.0, 3.0, 4.5};
        r.speeds_rpm = {900.0, 1750.0, 2600.0};
        const Prediction p = predictResponse(m, ex, r);
        QCOMPARE(p.shafts.size(), size_t(1));
        QCOMPARE(p.shafts[0].name, std::string("s0 - s1"));
        QCOMPARE(p.station, 0); // no damper: station 0
        QVERIFY(p.damperPower_W.empty());
        QVERIFY(p.heatLoad_W_per_m2.empty());
        std::vector<Complex> torques(2), shaft(r.orders.size());
        for (size_t s = 0; s < r.speeds_rpm.size(); ++s) {
            for (size_t o = 0; o < r.orders.size(); ++o) {
                // Dynamic-stiffness solve (the independent method), T = k (theta_2 - theta_1).
                const double w = r.orders[o] * r.speeds_rpm[s] * kPi / 30.0;
                ex.stationTorques(r.orders[o], r.speeds_rpm[s], torques);
                const ForcedSolution x = solveDynamicStiffness(m, w, torques);
                shaft[o] = k * (x.stations_rad[1] - x.stations_rad[0]);
            }
            const double t = bruteForceHalfPeakToPeak(r.orders, shaft);
            TORSION_COMPARE_NEAR(p.shafts[0].vibratoryTorque_Nm[s], t, 0, 1e-7);
            TORSION_COMPARE_NEAR(p.shafts[0].shearStress_Pa[s], 16.0 * t / (kPi * d * d * d), 0,
                                 1e-7);
        }
    }

    void noDiameterNoStress()
    {
        const CrankshaftModel m = twoDiscEngine(4.0e5, 0.0);
        PredictionRequest r;
        r.orders = {1.0};
        r.speeds_rpm = {1500.0};
        const Prediction p = predictResponse(m, EngineExcitation(m), r);
        QCOMPARE(p.shafts[0].vibratoryTorque_Nm.size(), size_t(1));
        QVERIFY(p.shafts[0].shearStress_Pa.empty());
    }

    void peaksComeFromTheOneSweep()
    {
        // The peaks are the sweep's own maxima: never below the largest amplitude of the
        // returned sweep on its grid (the earlier second sweep by another solver path could
        // land a few ulps below it), equal to it at a grid end, and within a parabola's error
        // (1 % on a 10 r/min grid) of the true maximum (a sweep 50 times finer).
        const CrankshaftModel &m = defaultCrankshaftModel();
        const EngineExcitation ex(m);
        PredictionRequest r;
        r.orders = halfOrders();
        r.speeds_rpm = grid(1000.0, 3000.0, 10.0);
        const Prediction p = predictResponse(m, ex, r);
        QCOMPARE(p.station, m.damperStation());
        QCOMPARE(p.campbell.peaks.size(), r.orders.size());
        const size_t ns = r.speeds_rpm.size();
        for (size_t o = 0; o < r.orders.size(); ++o) {
            size_t best = 0;
            for (size_t s = 1; s < ns; ++s)
                if (std::abs(p.sweep.angle(o, s)) > std::abs(p.sweep.angle(o, best)))
                    best = s;
            const double gridMax = std::abs(p.sweep.angle(o, best));
            const OrderPeak &peak = p.campbell.peaks[o];
            QCOMPARE(peak.order, r.orders[o]);
            QVERIFY2(peak.amplitude_rad >= gridMax,
                     qPrintable(QStringLiteral("order %1").arg(r.orders[o])));
            if (best == 0 || best + 1 == ns) {
                QCOMPARE(peak.amplitude_rad, gridMax);
                QCOMPARE(peak.speed_rpm, r.speeds_rpm[best]);
                continue;
            }
            QVERIFY(peak.speed_rpm > r.speeds_rpm[best - 1] &&
                    peak.speed_rpm < r.speeds_rpm[best + 1]);
            SweepRequest fine;
            fine.orders = {r.orders[o]};
            fine.speeds_rpm = grid(r.speeds_rpm[best - 1], r.speeds_rpm[best + 1], 0.2);
            const SweepResult f = sweepForcedResponse(m, ex, fine);
            double fineMax = 0.0;
            for (size_t s = 0; s < fine.speeds_rpm.size(); ++s)
                fineMax = std::max(fineMax, std::abs(f.angle(0, s)));
            TORSION_COMPARE_NEAR(peak.amplitude_rad, fineMax, 0, 1e-2);
        }
    }

    void totalsDamperAndCampbell()
    {
        const CrankshaftModel &m = defaultCrankshaftModel();
        const EngineExcitation ex(m);
        PredictionRequest r;
        r.orders = {4.5, 6.0, 9.0};
        r.speeds_rpm = grid(1000.0, 3000.0, 100.0);
        const Prediction p = predictResponse(m, ex, r);
        // Wetted area of the ring: both faces and both cylinders (closed form).
        const DamperModel &d = *m.damper;
        const double ro = d.ringOuterRadius_m, ri = d.ringInnerRadius_m, b = d.ringWidth_m;
        const double area = 2 * kPi * (ro * ro - ri * ri) + 2 * kPi * b * (ro + ri);
        TORSION_COMPARE_NEAR(p.wettedArea_m2, area, 0, 1e-12);
        QCOMPARE(p.heatLoad_W_per_m2.size(), r.speeds_rpm.size());
        for (size_t s = 0; s < r.speeds_rpm.size(); ++s) {
            double power = 0.0, sum = 0.0;
            std::vector<Complex> x;
            for (size_t o = 0; o < r.orders.size(); ++o) {
                power += p.sweep.damperPower_W[p.sweep.index(o, s)];
                sum += std::abs(p.sweep.angle(o, s));
                x.push_back(p.sweep.angle(o, s));
            }
            TORSION_COMPARE_NEAR(p.damperPower_W[s], power, 0, 1e-14);
            TORSION_COMPARE_NEAR(p.heatLoad_W_per_m2[s], power / area, 0, 1e-12);
            TORSION_COMPARE_NEAR(p.total.amplitudeSum_rad[s], sum, 0, 1e-14);
            TORSION_COMPARE_NEAR(p.total.synthesisedAmplitude_rad[s],
                                 bruteForceHalfPeakToPeak(r.orders, x), 0, 1e-6);
        }
        // Campbell lines from free vibration: crossings at 60 f / n inside the speed range.
        QVERIFY(!p.campbell.naturalFrequencies_Hz.empty());
        for (const CampbellCrossing &c : p.campbell.crossings) {
            TORSION_COMPARE_NEAR(c.speed_rpm, 60.0 * c.frequency_Hz / c.order, 0, 1e-12);
            QVERIFY(c.speed_rpm >= 1000.0 && c.speed_rpm <= 3000.0);
        }
    }

    void badStationIsAnInputError()
    {
        const CrankshaftModel &m = defaultCrankshaftModel();
        PredictionRequest r;
        r.orders = {6.0};
        r.speeds_rpm = {2000.0};
        r.station = static_cast<int>(m.stations.size());
        try {
            (void)predictResponse(m, EngineExcitation(m), r);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("station"));
        }
        r.station = 0;
        r.speeds_rpm = {-5.0};
        QVERIFY_THROWS_EXCEPTION(InputError, (void)predictResponse(m, EngineExcitation(m), r));
    }
};

QTEST_GUILESS_MAIN(TestPrediction)
#include "tst_prediction.moc"
