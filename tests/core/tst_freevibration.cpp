// Free vibration K x = omega^2 J x against closed forms and limiting cases.
#include <torsion/core/crankshaft/FreeVibration.h>

#include "TestCompare.h"

#include <QTest>

#include "CrankshaftTestSupport.h"

#include <cmath>
#include <numbers>

using namespace torsion::core;
using torsion::test::addDamper;
using torsion::test::chain;

class TestFreeVibration : public QObject
{
    Q_OBJECT

private slots:
    void twoDiscs_data()
    {
        QTest::addColumn<double>("j1");
        QTest::addColumn<double>("j2");
        QTest::addColumn<double>("k");
        QTest::newRow("equal") << 0.05 << 0.05 << 1.0e6;
        QTest::newRow("pulley and flywheel") << 0.02 << 1.6 << 1.2e6;
        QTest::newRow("heavy first") << 2.0 << 0.1 << 3.0e5;
    }

    void twoDiscs()
    {
        QFETCH(double, j1);
        QFETCH(double, j2);
        QFETCH(double, k);
        const ModalResult r = computeModes(chain({j1, j2}, {k}), RingCoupling::Removed);
        QCOMPARE(r.naturalFrequencies_Hz.size(), size_t(2));
        QCOMPARE(r.naturalFrequencies_Hz[0], 0.0); // free-free rigid-body mode
        const double f = std::sqrt(k * (j1 + j2) / (j1 * j2)) / (2 * std::numbers::pi);
        TORSION_COMPARE_NEAR(r.naturalFrequencies_Hz[1], f, 0, 1e-12);
        // Momentum balance of the elastic mode: J1 x1 + J2 x2 = 0, max |x| = 1 and positive.
        const double x1 = r.shapes(0, 1), x2 = r.shapes(1, 1);
        TORSION_COMPARE_NEAR(j1 * x1 + j2 * x2, 0.0, 1e-12, 0);
        TORSION_COMPARE_NEAR(std::max(std::abs(x1), std::abs(x2)), 1.0, 1e-14, 0);
        TORSION_COMPARE_NEAR(std::abs(x1) >= std::abs(x2) ? x1 : x2, 1.0, 1e-14, 0);
        // Rigid-body mode: all ones.
        TORSION_COMPARE_NEAR(r.shapes(0, 0), 1.0, 1e-12, 0);
        TORSION_COMPARE_NEAR(r.shapes(1, 0), 1.0, 1e-12, 0);
    }

    void uniformChain_data()
    {
        QTest::addColumn<int>("n");
        QTest::newRow("2") << 2;
        QTest::newRow("3") << 3;
        QTest::newRow("6") << 6;
        QTest::newRow("13") << 13;
    }

    void uniformChain()
    {
        // n equal discs J on n-1 equal springs k, both ends free. With x_i = cos(m pi (i-1/2)/n)
        // (i = 1..n) the interior equation k (x_{i+1} - 2 x_i + x_{i-1}) = -omega^2 J x_i holds
        // with omega^2 J = 2 k (1 - cos(m pi/n)) = 4 k sin^2(m pi/(2n)); the free ends act as
        // mirror ghosts x_0 = x_1, x_{n+1} = x_n, which this x satisfies. Hence
        //     f_m = (1/pi) sqrt(k/J) sin(m pi / (2n)),   m = 0 .. n-1.
        QFETCH(int, n);
        const double j = 0.04, k = 1.25e6;
        const ModalResult r = computeModes(
            chain(std::vector<double>(size_t(n), j), std::vector<double>(size_t(n - 1), k)));
        QCOMPARE(r.naturalFrequencies_Hz.size(), size_t(n));
        for (int m = 0; m < n; ++m) {
            const double f =
                std::sqrt(k / j) * std::sin(m * std::numbers::pi / (2.0 * n)) / std::numbers::pi;
            TORSION_COMPARE_NEAR(r.naturalFrequencies_Hz[size_t(m)], f, 1e-9, 1e-11);
            // Shape: cos(m pi (i - 1/2)/n) up to the normalisation.
            Eigen::VectorXd x(n);
            for (int i = 0; i < n; ++i)
                x(i) = std::cos(m * std::numbers::pi * (i + 0.5) / n);
            // Normalisation of the contract: the first entry within 1e-9 of max |x| is +1.
            const double peak = x.cwiseAbs().maxCoeff();
            Eigen::Index at = 0;
            while (std::abs(x(at)) < peak * (1 - 1e-9))
                ++at;
            x /= x(at);
            for (int i = 0; i < n; ++i)
                TORSION_COMPARE_NEAR(r.shapes(i, m), x(i), 1e-9, 0);
        }
    }

    void ringLimits()
    {
        const CrankshaftModel base =
            chain({0.025, 0.009, 0.05, 0.05, 1.5}, {1.1e6, 1.6e6, 1.25e6, 2e6});
        CrankshaftModel m = base;
        addDamper(m, 0, 0.032, 3.0e4, 2.0e3);

        // Removed: as if there were no damper.
        const ModalResult removed = computeModes(m, RingCoupling::Removed);
        const ModalResult plain = computeModes(base);
        QCOMPARE(removed.naturalFrequencies_Hz.size(), base.stations.size());
        for (size_t i = 0; i < plain.naturalFrequencies_Hz.size(); ++i)
            TORSION_COMPARE_NEAR(removed.naturalFrequencies_Hz[i], plain.naturalFrequencies_Hz[i],
                                 1e-9, 1e-12);

        // Locked: ring inertia added to the casing.
        CrankshaftModel heavier = base;
        heavier.stations[0].inertia_kg_m2 += 0.032;
        const ModalResult locked = computeModes(m, RingCoupling::Locked);
        const ModalResult heavy = computeModes(heavier);
        for (size_t i = 0; i < heavy.naturalFrequencies_Hz.size(); ++i)
            TORSION_COMPARE_NEAR(locked.naturalFrequencies_Hz[i], heavy.naturalFrequencies_Hz[i],
                                 1e-9, 1e-12);

        // Spring: the ring is its own DOF; the casing is at the chain's end, so this is the
        // chain with the ring as a new first station on a shaft of stiffness k.
        CrankshaftModel extended = base;
        extended.stations.insert(extended.stations.begin(), {"ring", 0.032, 0.0, 0, {}});
        extended.shafts.insert(extended.shafts.begin(), {3.0e4, 0.0, 0.0, 0.0, {}});
        const ModalResult spring = computeModes(m, RingCoupling::Spring);
        const ModalResult ext = computeModes(extended);
        QCOMPARE(spring.naturalFrequencies_Hz.size(), base.stations.size() + 1);
        QCOMPARE(spring.dofNames.back(), std::string("damper ring"));
        for (size_t i = 0; i < ext.naturalFrequencies_Hz.size(); ++i)
            TORSION_COMPARE_NEAR(spring.naturalFrequencies_Hz[i], ext.naturalFrequencies_Hz[i],
                                 1e-9, 1e-11);
        // Ring row of the spring model = first row of the extended chain (same normalisation).
        for (Eigen::Index mo = 1; mo < spring.shapes.cols(); ++mo)
            TORSION_COMPARE_NEAR(spring.shapes(spring.shapes.rows() - 1, mo), ext.shapes(0, mo),
                                 1e-8, 0);

        // Interlacing: adding the ring on a spring puts one mode between each locked pair.
        QVERIFY(spring.naturalFrequencies_Hz[1] < removed.naturalFrequencies_Hz[1]);
    }

    void frequencyDependentStiffnessIsIterated()
    {
        CrankshaftModel m = chain({0.025, 0.05, 1.5}, {1.1e6, 1.6e6});
        addDamper(m, 0, 0.032, 0.0, 0.0);
        // k(omega) = a omega (grows with frequency); a mode m must satisfy
        // f = f_m(k(2 pi f)): check by re-evaluating the modes at the returned frequencies.
        const double a = 40.0;
        m.damper->law = [a](double w) { return DamperCoefficients{a * w, 100.0}; };
        const std::vector<double> f = naturalFrequenciesIterated(m);
        QCOMPARE(f.size(), size_t(4));
        QCOMPARE(f[0], 0.0);
        for (size_t i = 1; i < f.size(); ++i) {
            const ModalResult at =
                computeModes(m, RingCoupling::Spring, 2 * std::numbers::pi * f[i]);
            TORSION_COMPARE_NEAR(at.naturalFrequencies_Hz[i], f[i], 0, 1e-8);
        }
    }

    void dampedTwoDiscs()
    {
        // Two discs on a shaft with relative damping c: the relative coordinate is a 1-DOF
        // oscillator of inertia mu = J1 J2 / (J1 + J2): w_n = sqrt(k / mu), zeta = c / (2 sqrt(k
        // mu)).
        const double j1 = 0.03, j2 = 0.5, k = 1.0e6, c = 25.0;
        CrankshaftModel m = chain({j1, j2}, {k});
        m.shafts[0].damping_Nms_per_rad = c;
        const DampedModalResult r = computeDampedModes(m, 0.0);
        QCOMPARE(r.modes.size(), size_t(1));
        const double mu = j1 * j2 / (j1 + j2);
        const double wn = std::sqrt(k / mu), zeta = c / (2 * std::sqrt(k * mu));
        TORSION_COMPARE_NEAR(r.modes[0].undampedFrequency_Hz, wn / (2 * std::numbers::pi), 0,
                             1e-10);
        TORSION_COMPARE_NEAR(r.modes[0].dampingRatio, zeta, 0, 1e-9);
        TORSION_COMPARE_NEAR(r.modes[0].frequency_Hz,
                             wn * std::sqrt(1 - zeta * zeta) / (2 * std::numbers::pi), 0, 1e-10);
    }

    void dampedModesReachTheLimits()
    {
        const CrankshaftModel base =
            chain({0.025, 0.009, 0.05, 0.05, 1.5}, {1.1e6, 1.6e6, 1.25e6, 2e6});
        // Tiny damping: the undamped ring-on-spring frequencies.
        CrankshaftModel m = base;
        addDamper(m, 0, 0.032, 3.0e4, 1e-6);
        const DampedModalResult light = computeDampedModes(m, 1.0);
        const ModalResult spring = computeModes(m, RingCoupling::Spring);
        QCOMPARE(light.modes.size(), spring.naturalFrequencies_Hz.size() - 1);
        for (size_t i = 0; i < light.modes.size(); ++i)
            TORSION_COMPARE_NEAR(light.modes[i].frequency_Hz, spring.naturalFrequencies_Hz[i + 1],
                                 0, 1e-7); // non-symmetric QR: a few digits below machine precision
        // Very large c: the ring locks; the oscillatory modes are those of the locked chain and
        // the ring's relative motion is one fast over-damped decay.
        addDamper(m, 0, 0.032, 3.0e4, 1e7);
        const DampedModalResult heavy = computeDampedModes(m, 1.0);
        const ModalResult locked = computeModes(m, RingCoupling::Locked);
        QCOMPARE(heavy.modes.size(), locked.naturalFrequencies_Hz.size() - 1);
        for (size_t i = 0; i < heavy.modes.size(); ++i)
            TORSION_COMPARE_NEAR(heavy.modes[i].frequency_Hz, locked.naturalFrequencies_Hz[i + 1],
                                 0, 1e-4);
        QVERIFY(!heavy.overdampedRates_per_s.empty());
    }
};

QTEST_GUILESS_MAIN(TestFreeVibration)
#include "tst_freevibration.moc"
