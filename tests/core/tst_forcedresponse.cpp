// Transfer-matrix forced response against closed forms, a direct dynamic-stiffness solve,
// the energy balance and the damper's limiting cases.
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/Error.h>

#include "TestCompare.h"

#include <QTest>

#include "CrankshaftTestSupport.h"

#include <cmath>
#include <numbers>
#include <random>

using namespace torsion::core;
using torsion::test::addDamper;
using torsion::test::chain;

namespace {

/// A random damped chain of n stations (seeded), optionally with a damper somewhere.
CrankshaftModel randomChain(unsigned seed, int n, bool damper)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    CrankshaftModel m;
    for (int i = 0; i < n; ++i)
        m.stations.push_back({"s" + std::to_string(i),
                              0.005 + 2.0 * u(gen) * u(gen),
                              u(gen) < 0.5 ? 0.0 : 10.0 * u(gen),
                              0,
                              {}});
    for (int i = 0; i + 1 < n; ++i)
        m.shafts.push_back({2e4 + 3e6 * u(gen),
                            u(gen) < 0.5 ? 0.0 : 5.0 * u(gen),
                            u(gen) < 0.5 ? 0.0 : 0.05 * u(gen),
                            0.05,
                            {}});
    if (damper)
        addDamper(m, static_cast<size_t>(gen() % static_cast<unsigned>(n)), 0.01 + 0.05 * u(gen),
                  1e4 + 5e4 * u(gen), 10.0 + 3e3 * u(gen));
    return m;
}

std::vector<Complex> randomTorques(unsigned seed, int n)
{
    std::mt19937 gen(seed + 1000);
    std::normal_distribution<double> g(0.0, 100.0);
    std::vector<Complex> t(static_cast<size_t>(n));
    for (auto &x : t)
        x = Complex{g(gen), g(gen)};
    return t;
}

double maxAbs(const std::vector<Complex> &v)
{
    double m = 0.0;
    for (const Complex &x : v)
        m = std::max(m, std::abs(x));
    return m;
}

} // namespace

class TestForcedResponse : public QObject
{
    Q_OBJECT

private slots:
    void undampedTwoDof_data()
    {
        QTest::addColumn<double>("f");
        QTest::newRow("below resonance") << 50.0;
        QTest::newRow("above resonance") << 400.0;
        QTest::newRow("far above") << 3000.0;
    }

    void undampedTwoDof()
    {
        // J1 th1'' + k (th1 - th2) = M, J2 th2'' + k (th2 - th1) = 0 at omega:
        // th1 = M (k - w^2 J2) / D, th2 = M k / D, D = (k - w^2 J1)(k - w^2 J2) - k^2.
        QFETCH(double, f);
        const double j1 = 0.03, j2 = 0.5, k = 1.0e6, w = 2 * std::numbers::pi * f;
        const Complex m{120.0, -35.0};
        const TransferMatrixSolver solver(chain({j1, j2}, {k}));
        const ForcedSolution s = solver.solve(w, std::vector<Complex>{m, 0.0});
        const double d = (k - w * w * j1) * (k - w * w * j2) - k * k;
        const Complex th1 = m * (k - w * w * j2) / d, th2 = m * k / d;
        TORSION_COMPARE_NEAR(std::abs(s.stations_rad[0] - th1), 0.0, 1e-13 * std::abs(th1), 0);
        TORSION_COMPARE_NEAR(std::abs(s.stations_rad[1] - th2), 0.0, 1e-13 * std::abs(th2), 0);
        // Shaft torque k (th2 - th1).
        const Complex t = k * (th2 - th1);
        TORSION_COMPARE_NEAR(std::abs(s.shaftTorques_Nm[0] - t), 0.0, 1e-12 * std::abs(t), 0);
    }

    void transferMatrixMatchesDirectSolve_data()
    {
        QTest::addColumn<unsigned>("seed");
        QTest::addColumn<int>("n");
        QTest::addColumn<bool>("damper");
        QTest::addColumn<double>("f");
        for (unsigned seed = 1; seed <= 12; ++seed) {
            const int n = 2 + static_cast<int>((seed * 7) % 14);
            const double f = 5.0 + 97.0 * seed;
            QTest::addRow("seed %u n %d damper", seed, n) << seed << n << true << f;
            QTest::addRow("seed %u n %d plain", seed, n) << seed << n << false << f * 1.3;
        }
    }

    void transferMatrixMatchesDirectSolve()
    {
        QFETCH(unsigned, seed);
        QFETCH(int, n);
        QFETCH(bool, damper);
        QFETCH(double, f);
        const CrankshaftModel m = randomChain(seed, n, damper);
        const std::vector<Complex> t = randomTorques(seed, n);
        const double w = 2 * std::numbers::pi * f;
        const ForcedSolution a = TransferMatrixSolver(m).solve(w, t);
        const ForcedSolution b = solveDynamicStiffness(m, w, t);
        const double scale = maxAbs(b.stations_rad);
        for (size_t i = 0; i < a.stations_rad.size(); ++i)
            TORSION_COMPARE_NEAR(std::abs(a.stations_rad[i] - b.stations_rad[i]), 0.0,
                                 1e-12 * scale, 0);
        TORSION_COMPARE_NEAR(std::abs(a.ring_rad - b.ring_rad), 0.0, 1e-12 * scale, 0);
        const double tscale = maxAbs(b.shaftTorques_Nm) + maxAbs(t);
        for (size_t i = 0; i < a.shaftTorques_Nm.size(); ++i)
            TORSION_COMPARE_NEAR(std::abs(a.shaftTorques_Nm[i] - b.shaftTorques_Nm[i]), 0.0,
                                 1e-12 * tscale, 0);
        // Fast path of the sweeps agrees with the full solution.
        const TransferMatrixSolver solver(m);
        for (int st = 0; st < n; ++st) {
            Complex angle, ring;
            QVERIFY(solver.solveAt(w, solver.damperCoefficients(w), t, st, angle, &ring));
            TORSION_COMPARE_NEAR(std::abs(angle - a.stations_rad[size_t(st)]), 0.0, 1e-12 * scale,
                                 0);
            if (damper)
                TORSION_COMPARE_NEAR(std::abs(ring - a.ring_rad), 0.0, 1e-12 * scale, 0);
        }
    }

    void energyBalance_data()
    {
        QTest::addColumn<unsigned>("seed");
        for (unsigned seed = 21; seed <= 28; ++seed)
            QTest::addRow("seed %u", seed) << seed;
    }

    void energyBalance()
    {
        // Steady state: the mean power put in by the torques equals the mean power dissipated
        // by absolute, relative (viscous and hysteretic) and damper damping.
        QFETCH(unsigned, seed);
        const int n = 3 + int(seed % 9);
        const CrankshaftModel m = randomChain(seed, n, true);
        const std::vector<Complex> t = randomTorques(seed, n);
        for (double f : {30.0, 180.0, 640.0}) {
            const double w = 2 * std::numbers::pi * f;
            const ForcedSolution s = TransferMatrixSolver(m).solve(w, t);
            const double in = inputPower_W(s, w, t);
            const double out = dissipatedPower_W(m, s, w);
            QVERIFY(out > 0.0);
            TORSION_COMPARE_NEAR(in, out, 0, 1e-9);
        }
    }

    void damperLimits()
    {
        // Casing at the chain's end, so the ring on a spring is a chain with one more station.
        const std::vector<double> j{0.025, 0.009, 0.05, 0.05, 1.5};
        const std::vector<double> k{1.1e6, 1.6e6, 1.25e6, 2e6};
        const double ring = 0.032, kd = 3.0e4;
        std::vector<Complex> t{0.0, 0.0, Complex{50.0, 10.0}, Complex{-20.0, 40.0}, 0.0};
        for (double f : {90.0, 140.0, 210.0, 500.0}) {
            const double w = 2 * std::numbers::pi * f;
            // c -> 0: ring on spring k (no damping) == extra station "ring" on shaft kd.
            CrankshaftModel m = chain(j, k);
            addDamper(m, 0, ring, kd, 1e-12);
            std::vector<double> jr = j, kr = k;
            jr.insert(jr.begin(), ring);
            kr.insert(kr.begin(), kd);
            std::vector<Complex> tr = t;
            tr.insert(tr.begin(), 0.0);
            const ForcedSolution a = TransferMatrixSolver(m).solve(w, t);
            const ForcedSolution b = solveDynamicStiffness(chain(jr, kr), w, tr);
            const double scale = maxAbs(b.stations_rad);
            TORSION_COMPARE_NEAR(std::abs(a.ring_rad - b.stations_rad[0]), 0.0, 1e-9 * scale, 0);
            for (size_t i = 0; i < j.size(); ++i)
                TORSION_COMPARE_NEAR(std::abs(a.stations_rad[i] - b.stations_rad[i + 1]), 0.0,
                                     1e-9 * scale, 0);

            // c -> infinity: ring locked == its inertia added to the casing, no damper.
            CrankshaftModel lockedRing = chain(j, k);
            addDamper(lockedRing, 0, ring, kd, 1e12);
            std::vector<double> jl = j;
            jl[0] += ring;
            const ForcedSolution c = TransferMatrixSolver(lockedRing).solve(w, t);
            const ForcedSolution d = solveDynamicStiffness(chain(jl, k), w, t);
            const double s2 = maxAbs(d.stations_rad);
            for (size_t i = 0; i < j.size(); ++i)
                TORSION_COMPARE_NEAR(std::abs(c.stations_rad[i] - d.stations_rad[i]), 0.0,
                                     1e-7 * s2, 0);
            TORSION_COMPARE_NEAR(std::abs(c.ring_rad - d.stations_rad[0]), 0.0, 1e-7 * s2, 0);
        }
    }

    void batchMatchesSingleSolves()
    {
        const CrankshaftModel m = randomChain(31, 10, true);
        const TransferMatrixSolver s(m);
        const std::vector<Complex> t = randomTorques(31, 10);
        std::vector<double> w;
        std::vector<DamperCoefficients> d;
        for (int i = 0; i < 11; ++i) { // not a multiple of the 4 lanes
            w.push_back(2 * std::numbers::pi * (20.0 + 137.0 * i));
            d.push_back({2e4 + 1e3 * i, 50.0 * i});
        }
        for (int station : {0, 4, 9}) {
            std::vector<Complex> a(w.size()), r(w.size());
            QVERIFY(s.solveAtBatch(w, d, t, station, a, r));
            for (size_t i = 0; i < w.size(); ++i) {
                Complex a1, r1;
                QVERIFY(s.solveAt(w[i], d[i], t, station, a1, &r1));
                TORSION_COMPARE_NEAR(std::abs(a[i] - a1), 0.0, 1e-13 * std::abs(a1), 0);
                TORSION_COMPARE_NEAR(std::abs(r[i] - r1), 0.0, 1e-13 * std::abs(r1), 0);
            }
        }
    }

    void receptanceIsReciprocal()
    {
        const CrankshaftModel m = randomChain(77, 9, true);
        const TransferMatrixSolver s(m);
        const double w = 2 * std::numbers::pi * 233.0;
        for (int i = 0; i < 9; i += 2)
            for (int k = 1; k < 9; k += 3) {
                const Complex a = s.receptance(w, i, k), b = s.receptance(w, k, i);
                TORSION_COMPARE_NEAR(std::abs(a - b), 0.0, 1e-11 * std::abs(a), 0);
            }
    }

    void damperLawOverride()
    {
        CrankshaftModel m = randomChain(5, 6, true);
        TransferMatrixSolver s(m);
        const DamperCoefficients other{4.4e4, 123.0};
        s.setDamperLaw([other](double) { return other; });
        const std::vector<Complex> t = randomTorques(5, 6);
        const double w = 2 * std::numbers::pi * 150.0;
        const ForcedSolution a = s.solve(w, t);
        const ForcedSolution b = solveDynamicStiffness(m, w, t, &other);
        TORSION_COMPARE_NEAR(std::abs(a.ring_rad - b.ring_rad), 0.0, 1e-11 * std::abs(b.ring_rad),
                             0);
    }

    void shearStress()
    {
        // 16 T / (pi d^3): 1 kN m on a 50 mm shaft is 40.74 MPa.
        TORSION_COMPARE_NEAR(nominalShearStress_Pa(1000.0, 0.05),
                             16.0 * 1000.0 / (std::numbers::pi * 1.25e-4), 0, 1e-15);
        QCOMPARE(nominalShearStress_Pa(1000.0, 0.0), 0.0);
    }

    void badInput()
    {
        const TransferMatrixSolver s(chain({1.0, 2.0}, {1e5}));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)s.solve(10.0, std::vector<Complex>{1.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)s.solve(0.0, std::vector<Complex>{1.0, 0.0}));
        QVERIFY_THROWS_EXCEPTION(InputError, (void)s.receptance(10.0, 5, 0));
    }
};

QTEST_GUILESS_MAIN(TestForcedResponse)
#include "tst_forcedresponse.moc"
