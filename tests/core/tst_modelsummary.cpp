// Model summary (ModelSummary.h) against closed forms: two-disc natural frequency, the ring as a
// third disc, the driving-point receptance of two discs, and the damper's k, c where it works.
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelSummary.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QTest>

#include "CrankshaftTestSupport.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

using namespace torsion::core;
using torsion::test::addDamper;
using torsion::test::chain;

namespace {

constexpr double kPi = std::numbers::pi;

/// Nonzero eigenvalues lambda = omega^2 of the free-free chain a -k1- b -k2- c:
/// a b c lambda^2 - (k1 c (a + b) + k2 a (b + c)) lambda + k1 k2 (a + b + c) = 0.
double threeDiscResidual(double a, double b, double c, double k1, double k2, double lambda)
{
    return a * b * c * lambda * lambda - (k1 * c * (a + b) + k2 * a * (b + c)) * lambda +
           k1 * k2 * (a + b + c);
}

std::pair<double, double> threeDiscFrequencies_Hz(double a, double b, double c, double k1,
                                                  double k2)
{
    const double qa = a * b * c, qb = -(k1 * c * (a + b) + k2 * a * (b + c)),
                 qc = k1 * k2 * (a + b + c);
    const double root = std::sqrt(qb * qb - 4 * qa * qc);
    return {std::sqrt((-qb - root) / (2 * qa)) / (2 * kPi),
            std::sqrt((-qb + root) / (2 * qa)) / (2 * kPi)};
}

} // namespace

class TestModelSummary : public QObject
{
    Q_OBJECT

private slots:
    void twoDiscsWithoutDamper()
    {
        const double j1 = 0.03, j2 = 0.9, k = 8.0e5;
        const ModelSummary s = summariseModel(chain({j1, j2}, {k}));
        QCOMPARE(s.naturalFrequencies_Hz.size(), size_t(2));
        QCOMPARE(s.naturalFrequencies_Hz[0], 0.0);
        QCOMPARE(s.modes.size(), size_t(1));
        const double f = std::sqrt(k * (j1 + j2) / (j1 * j2)) / (2 * kPi);
        TORSION_COMPARE_NEAR(s.modes[0].frequency_Hz, f, 0, 1e-12);
        QCOMPARE(s.modes[0].shape.size(), size_t(2));
        // Momentum balance J1 x1 + J2 x2 = 0, the light disc moving most (+1).
        TORSION_COMPARE_NEAR(s.modes[0].shape[0], 1.0, 1e-14, 0);
        TORSION_COMPARE_NEAR(j1 * s.modes[0].shape[0] + j2 * s.modes[0].shape[1], 0.0, 1e-14, 0);
        QVERIFY(std::isnan(s.modes[0].ringAmplitude));
        QCOMPARE(s.damperStation, -1);
        QVERIFY(std::isnan(s.damperFrequency_Hz));
        QVERIFY(!s.damperFromFluidLaw);
        QCOMPARE(s.frfStation, 0);
    }

    void ringIsItsOwnDegreeOfFreedom()
    {
        // Ring I -kd- casing J1 -k- flywheel J2: a three-disc chain.
        const double ring = 0.032, j1 = 0.025, j2 = 0.6, kd = 3.0e4, k = 1.1e6, c = 50.0;
        CrankshaftModel m = chain({j1, j2}, {k});
        addDamper(m, 0, ring, kd, c);
        const ModelSummary s = summariseModel(m);
        QCOMPARE(s.modes.size(), size_t(2));
        const auto [f1, f2] = threeDiscFrequencies_Hz(ring, j1, j2, kd, k);
        TORSION_COMPARE_NEAR(s.modes[0].frequency_Hz, f1, 0, 1e-10);
        TORSION_COMPARE_NEAR(s.modes[1].frequency_Hz, f2, 0, 1e-10);
        for (const ModelMode &mode : s.modes) {
            const double w2 = std::pow(2 * kPi * mode.frequency_Hz, 2);
            // Ring equation (kd - w^2 I) x_ring = kd x_casing and momentum balance.
            TORSION_COMPARE_NEAR(mode.ringAmplitude, kd * mode.shape[0] / (kd - w2 * ring), 1e-12,
                                 1e-9);
            TORSION_COMPARE_NEAR(
                ring * mode.ringAmplitude + j1 * mode.shape[0] + j2 * mode.shape[1], 0.0, 1e-12, 0);
        }
        // Damper values: the constants, quoted at the ring-locked fundamental.
        QCOMPARE(s.damperStation, 0);
        TORSION_COMPARE_NEAR(s.damperFrequency_Hz,
                             std::sqrt(k * (j1 + ring + j2) / ((j1 + ring) * j2)) / (2 * kPi), 0,
                             1e-12);
        QCOMPARE(s.damperStiffness_Nm_per_rad, kd);
        QCOMPARE(s.damperDamping_Nms_per_rad, c);
        QVERIFY(!s.damperFromFluidLaw);
    }

    void fluidLawModesSatisfyTheirOwnStiffness()
    {
        // k(omega) = a omega: each mode frequency f must be a root of the three-disc equation
        // with kd = k(2 pi f) (an independent check of the iteration), and k, c are quoted at
        // the ring-locked fundamental.
        const double ring = 0.032, j1 = 0.025, j2 = 0.6, k = 1.1e6, a = 40.0;
        CrankshaftModel m = chain({j1, j2}, {k});
        addDamper(m, 0, ring, 0.0, 0.0);
        m.damper->law = [a](double w) { return DamperCoefficients{a * w, 2.0e4 / (1.0 + w)}; };
        const ModelSummary s = summariseModel(m);
        QVERIFY(s.damperFromFluidLaw);
        QCOMPARE(s.modes.size(), size_t(2));
        for (const ModelMode &mode : s.modes) {
            const double w = 2 * kPi * mode.frequency_Hz;
            const double scale = ring * j1 * j2 * std::pow(w, 4);
            TORSION_COMPARE_NEAR(threeDiscResidual(ring, j1, j2, a * w, k, w * w), 0.0,
                                 1e-7 * scale, 0);
        }
        const double fLocked = std::sqrt(k * (j1 + ring + j2) / ((j1 + ring) * j2)) / (2 * kPi);
        TORSION_COMPARE_NEAR(s.damperFrequency_Hz, fLocked, 0, 1e-12);
        const double w = 2 * kPi * fLocked;
        TORSION_COMPARE_NEAR(s.damperStiffness_Nm_per_rad, a * w, 0, 1e-12);
        TORSION_COMPARE_NEAR(s.damperDamping_Nms_per_rad, 2.0e4 / (1.0 + w), 0, 1e-12);
        // The mode data is the CLI's (computeModesIterated), one code path.
        const ModalResult iterated = computeModesIterated(m);
        QCOMPARE(s.naturalFrequencies_Hz, iterated.naturalFrequencies_Hz);
    }

    void receptanceOfTwoDiscs()
    {
        // Station 0 (J1, absolute damping c1) on spring k to J2: with M on disc 1,
        //   x1 / M = (k - w^2 J2) / ((k - w^2 J1 + j w c1)(k - w^2 J2) - k^2).
        const double j1 = 0.05, j2 = 0.8, k = 6.0e5, c1 = 3.0;
        CrankshaftModel m = chain({j1, j2}, {k});
        m.stations[0].damping_Nms_per_rad = c1;
        const ModelSummary s = summariseModel(m);
        QCOMPARE(s.frfFrequency_Hz.size(), size_t(496)); // 10, 12, ..., 1000 Hz
        QCOMPARE(s.frfFrequency_Hz.front(), 10.0);
        QCOMPARE(s.frfFrequency_Hz.back(), 1000.0);
        QCOMPARE(s.frfReceptance_rad_per_Nm.size(), s.frfFrequency_Hz.size());
        for (size_t i = 0; i < s.frfFrequency_Hz.size(); ++i) {
            const double w = 2 * kPi * s.frfFrequency_Hz[i];
            const std::complex<double> d1(k - w * w * j1, w * c1);
            const double d2 = k - w * w * j2;
            const double expected = std::abs(d2 / (d1 * d2 - k * k));
            TORSION_COMPARE_NEAR(s.frfReceptance_rad_per_Nm[i], expected, 0, 1e-9);
        }
    }

    void receptanceOfOneDiscOnASpringToAHeavyDisc()
    {
        // A heavy second disc is a ground: |x/M| -> 1 / |k - w^2 J| (single spring-mass).
        const double j = 0.04, k = 2.0e5, ground = 1.0e9;
        ModelSummaryOptions o;
        o.frfStart_Hz = 5.0;
        o.frfStop_Hz = 200.0;
        o.frfStep_Hz = 5.0;
        const ModelSummary s = summariseModel(chain({j, ground}, {k}), o);
        QCOMPARE(s.frfFrequency_Hz.size(), size_t(40));
        for (size_t i = 0; i < s.frfFrequency_Hz.size(); ++i) {
            const double w = 2 * kPi * s.frfFrequency_Hz[i];
            TORSION_COMPARE_NEAR(s.frfReceptance_rad_per_Nm[i], 1.0 / std::abs(k - w * w * j), 0,
                                 1e-6);
        }
    }

    void maxModesLimitsTheList()
    {
        const CrankshaftModel m =
            chain({0.025, 0.009, 0.05, 0.05, 0.05, 1.5}, {1.1e6, 1.6e6, 1.25e6, 1.25e6, 2e6});
        QCOMPARE(summariseModel(m).modes.size(), size_t(4)); // default: the view's four
        ModelSummaryOptions all;
        all.maxModes = 0;
        const ModelSummary s = summariseModel(m, all);
        QCOMPARE(s.modes.size(), size_t(5));
        for (size_t i = 0; i < s.modes.size(); ++i)
            QCOMPARE(s.modes[i].frequency_Hz, s.naturalFrequencies_Hz[i + 1]);
    }

    void badOptionsNameTheField_data()
    {
        QTest::addColumn<double>("start");
        QTest::addColumn<double>("stop");
        QTest::addColumn<double>("step");
        QTest::addColumn<QString>("field");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("zero start") << 0.0 << 100.0 << 1.0 << "frfStart_Hz";
        QTest::newRow("stop below start") << 50.0 << 10.0 << 1.0 << "frfStop_Hz";
        QTest::newRow("zero step") << 10.0 << 100.0 << 0.0 << "frfStep_Hz";
        QTest::newRow("nan step") << 10.0 << 100.0 << nan << "frfStep_Hz";
    }

    void badOptionsNameTheField()
    {
        QFETCH(double, start);
        QFETCH(double, stop);
        QFETCH(double, step);
        QFETCH(QString, field);
        ModelSummaryOptions o;
        o.frfStart_Hz = start;
        o.frfStop_Hz = stop;
        o.frfStep_Hz = step;
        try {
            (void)summariseModel(chain({0.1, 0.2}, {1e5}), o);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.location().field), field);
        }
    }

    void invalidModelIsAnInputError()
    {
        CrankshaftModel m = chain({0.1, 0.2}, {1e5});
        m.stations[1].inertia_kg_m2 = -1.0;
        try {
            (void)summariseModel(m);
            QFAIL("expected InputError");
        } catch (const InputError &e) {
            QCOMPARE(e.location().field, std::string("/stations/1/inertia_kg_m2"));
        }
    }
};

QTEST_GUILESS_MAIN(TestModelSummary)
#include "tst_modelsummary.moc"
