// Maxwell fluid models: limits, sign convention C* = K_g mu* = c - j k/omega, multi-mode sums,
// single-point inversion, temperature shift factors and time-temperature superposition.

#include <torsion/core/damper/MaxwellFluid.h>

#include "DamperTestSupport.h"
#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace torsion::core;
using torsion::test::inputErrorField;
using cd = std::complex<double>;

class TestMaxwellFluid : public QObject
{
    Q_OBJECT

private slots:
    void singleModeLimits()
    {
        const double kg = 1.5;   // m^3
        const double mu0 = 97.0; // Pa s
        const double lambda = 2.0e-4;
        const MaxwellFluid fluid({{mu0, lambda}});
        // omega -> 0: c -> K_g mu0, k -> 0 like K_g mu0 lambda omega^2.
        const double wLow = 1e-3;
        const auto low = damperCoefficients(fluid, kg, wLow);
        TORSION_COMPARE_NEAR(low.damping_Nms_per_rad, kg * mu0, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(low.stiffness_Nm_per_rad, kg * mu0 * lambda * wLow * wLow, 0.0, 1e-12);
        const auto zero = damperCoefficients(fluid, kg, 0.0);
        TORSION_COMPARE_NEAR(zero.stiffness_Nm_per_rad, 0.0, 1e-300, 0.0);
        // omega lambda = 1: c = k / omega = K_g mu0 / 2.
        const double wc = 1.0 / lambda;
        const auto cross = damperCoefficients(fluid, kg, wc);
        TORSION_COMPARE_NEAR(cross.damping_Nms_per_rad, cross.stiffness_Nm_per_rad / wc, 0.0,
                             1e-14);
        TORSION_COMPARE_NEAR(cross.damping_Nms_per_rad, kg * mu0 / 2.0, 0.0, 1e-14);
        // omega -> infinity: k -> K_g G with G = mu0 / lambda (the series spring), c -> 0.
        const double wHigh = 1e6 / lambda;
        const auto high = damperCoefficients(fluid, kg, wHigh);
        TORSION_COMPARE_NEAR(high.stiffness_Nm_per_rad, kg * mu0 / lambda, 0.0, 1e-11);
        QVERIFY(high.damping_Nms_per_rad < 1e-11 * kg * mu0);
    }

    void complexViscositySignConvention_data()
    {
        QTest::addColumn<double>("omega");
        QTest::newRow("50 Hz") << 2.0 * std::numbers::pi * 50.0;
        QTest::newRow("300 Hz") << 2.0 * std::numbers::pi * 300.0;
        QTest::newRow("3 kHz") << 2.0 * std::numbers::pi * 3000.0;
    }

    void complexViscositySignConvention()
    {
        QFETCH(double, omega);
        const MaxwellFluid fluid({{60.0, 1e-3}, {30.0, 1e-4}, {7.0, 0.0}});
        cd expected = 0.0;
        for (const auto &m : fluid.modes())
            expected += m.viscosity_Pa_s / cd(1.0, omega * m.relaxationTime_s);
        const cd mu = fluid.complexViscosity(omega);
        TORSION_COMPARE_NEAR(mu.real(), expected.real(), 0.0, 1e-14);
        TORSION_COMPARE_NEAR(mu.imag(), expected.imag(), 0.0, 1e-14);
        QVERIFY(mu.imag() < 0.0); // mu* = mu' - j G'/omega with G' > 0
        TORSION_COMPARE_NEAR(fluid.storageModulus(omega), -omega * expected.imag(), 0.0, 1e-14);
        // C* = K_g mu* = c - j k / omega.
        const double kg = 0.8;
        const auto dc = damperCoefficients(fluid, kg, omega);
        const cd cStar = kg * expected;
        TORSION_COMPARE_NEAR(dc.damping_Nms_per_rad, cStar.real(), 0.0, 1e-14);
        TORSION_COMPARE_NEAR(dc.stiffness_Nm_per_rad, -omega * cStar.imag(), 0.0, 1e-14);
        TORSION_COMPARE_NEAR(fluid.zeroShearViscosity(), 97.0, 0.0, 1e-15);
    }

    void newtonianFluid()
    {
        const auto f = MaxwellFluid::newtonian(970.0 * 0.1);
        const auto dc = damperCoefficients(f, 1.5, 2000.0);
        TORSION_COMPARE_NEAR(dc.stiffness_Nm_per_rad, 0.0, 1e-300, 0.0);
        TORSION_COMPARE_NEAR(dc.damping_Nms_per_rad, newtonianDamping(1.5, 970.0, 0.1), 0.0, 1e-15);
    }

    void singlePointInversionRoundTrip_data()
    {
        QTest::addColumn<double>("mu0");
        QTest::addColumn<double>("lambda");
        QTest::addColumn<double>("omega");
        QTest::newRow("below crossover") << 97.0 << 1e-4 << 600.0;
        QTest::newRow("at crossover") << 97.0 << 1e-3 << 1000.0;
        QTest::newRow("above crossover") << 291.0 << 1e-2 << 1900.0;
    }

    void singlePointInversionRoundTrip()
    {
        QFETCH(double, mu0);
        QFETCH(double, lambda);
        QFETCH(double, omega);
        const double kg = 1.2;
        const auto point = damperCoefficients(MaxwellFluid({{mu0, lambda}}), kg, omega);
        const MaxwellMode m = maxwellModeFromPoint(point, omega, kg);
        TORSION_COMPARE_NEAR(m.viscosity_Pa_s, mu0, 0.0, 1e-12);
        TORSION_COMPARE_NEAR(m.relaxationTime_s, lambda, 0.0, 1e-12);
    }

    void shiftFactors()
    {
        const double tref = 333.0;
        const double ea = kSiliconeActivationEnergy_J_per_mol;
        TORSION_COMPARE_NEAR(arrheniusShiftFactor(tref, tref, ea), 1.0, 0.0, 1e-15);
        const double expected = std::exp(ea / 8.314462618 * (1.0 / 343.0 - 1.0 / tref));
        TORSION_COMPARE_NEAR(arrheniusShiftFactor(343.0, tref, ea), expected, 0.0, 1e-13);
        QVERIFY(arrheniusShiftFactor(343.0, tref, ea) < 1.0); // hotter oil is thinner
        QVERIFY(arrheniusShiftFactor(323.0, tref, ea) > 1.0);
        TORSION_COMPARE_NEAR(wlfShiftFactor(tref, tref, 8.86, 101.6), 1.0, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(wlfShiftFactor(353.0, tref, 8.86, 101.6),
                             std::pow(10.0, -8.86 * 20.0 / 121.6), 0.0, 1e-13);
        QCOMPARE(inputErrorField([] { return wlfShiftFactor(200.0, 333.0, 8.86, 101.6); }),
                 QStringLiteral("temperature_K"));
        QCOMPARE(inputErrorField([] { return arrheniusShiftFactor(-1.0, 333.0, 15e3); }),
                 QStringLiteral("temperature_K"));
    }

    void timeTemperatureSuperposition()
    {
        // mu*_T(omega) = a_T mu*_ref(a_T omega): the shifted fluid at omega equals the reference
        // fluid at the reduced frequency a_T omega, scaled by a_T.
        const MaxwellFluid ref({{60.0, 1e-3}, {30.0, 1e-4}});
        const double aT = arrheniusShiftFactor(353.0, 333.0, kSiliconeActivationEnergy_J_per_mol);
        const MaxwellFluid hot = ref.shifted(aT);
        for (double w : {100.0, 1000.0, 1e4}) {
            const cd lhs = hot.complexViscosity(w);
            const cd rhs = aT * ref.complexViscosity(aT * w);
            TORSION_COMPARE_NEAR(lhs.real(), rhs.real(), 0.0, 1e-13);
            TORSION_COMPARE_NEAR(lhs.imag(), rhs.imag(), 0.0, 1e-13);
        }
        TORSION_COMPARE_NEAR(hot.zeroShearViscosity(), aT * 90.0, 0.0, 1e-14);
    }

    void badInputIsRejected()
    {
        const double nan = std::nan("");
        QCOMPARE(inputErrorField([] { return MaxwellFluid(std::vector<MaxwellMode>{}); }),
                 QStringLiteral("/modes"));
        QCOMPARE(inputErrorField([] {
                     return MaxwellFluid({{1.0, 1e-3}, {-2.0, 1e-3}});
                 }),
                 QStringLiteral("/modes/1/viscosity_Pa_s"));
        QCOMPARE(inputErrorField([&] {
                     return MaxwellFluid({{1.0, nan}});
                 }),
                 QStringLiteral("/modes/0/relaxation_time_s"));
        const MaxwellFluid f({{1.0, 1e-3}});
        QCOMPARE(inputErrorField([&] { return f.complexViscosity(-1.0); }),
                 QStringLiteral("omega_rad_s"));
        QCOMPARE(inputErrorField([&] { return damperCoefficients(f, 0.0, 10.0); }),
                 QStringLiteral("damper_constant_m3"));
        QCOMPARE(inputErrorField([&] { return f.shifted(0.0); }), QStringLiteral("shift_factor"));
        QCOMPARE(inputErrorField([] {
                     return maxwellModeFromPoint({1.0, 0.0}, 10.0, 1.0);
                 }),
                 QStringLiteral("damping_Nms_per_rad"));
    }
};

QTEST_GUILESS_MAIN(TestMaxwellFluid)
#include "tst_maxwellfluid.moc"
