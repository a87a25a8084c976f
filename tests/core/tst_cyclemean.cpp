// removeCycleMean: every harmonic of the engine cycle passes unchanged (a whole cycle of it sums
// to zero), a constant and a slow drift go; checked against the components the signal is built
// from and against the closed form of a moving average of a parabola.
#include "TestCompare.h"

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using torsion::core::removeCycleMean;

class TestCycleMean : public QObject
{
    Q_OBJECT

private slots:
    void cycleHarmonicsPassUnchanged_data()
    {
        QTest::addColumn<int>("perCycle");
        QTest::addColumn<int>("cycles");
        QTest::newRow("512 per cycle, 40 cycles") << 512 << 40;
        QTest::newRow("odd window 63, 7 cycles") << 63 << 7;
    }

    void cycleHarmonicsPassUnchanged()
    {
        QFETCH(int, perCycle);
        QFETCH(int, cycles);
        // Half orders 0.5, 1.5, 3 and 4.5 of a 4-stroke cycle (720 deg): k = 1, 3, 6, 9 periods
        // per cycle, plus an offset of 2 rad the view must not show.
        const auto n = size_t(perCycle) * size_t(cycles) + 17; // a partial cycle at the end
        std::vector<double> engine(n), signal(n);
        for (size_t j = 0; j < n; ++j) {
            const double a = 2.0 * std::numbers::pi * double(j) / perCycle; // cycle phase
            engine[j] = 1e-3 * std::sin(a + 0.3) + 4e-4 * std::cos(3.0 * a) +
                        2e-3 * std::sin(6.0 * a - 1.0) + 5e-4 * std::cos(9.0 * a + 2.0);
            signal[j] = 2.0 + engine[j];
        }
        const std::vector<double> out = removeCycleMean(signal, perCycle);
        QCOMPARE(out.size(), n);
        for (size_t j = 0; j < n; j += 7)
            TORSION_COMPARE_NEAR(out[j], engine[j], 1e-13, 0.0);
    }

    void slowDriftLeavesTheMovingAverageResidual()
    {
        // A parabola d = c t^2 sampled at unit steps: its centred mean over an odd window of N
        // samples is d + c (N^2 - 1) / 12, so the residual is exactly -c (N^2 - 1) / 12 inside.
        const int window = 101;
        const size_t n = 5000;
        const double c = 1e-9;
        std::vector<double> drift(n);
        for (size_t j = 0; j < n; ++j)
            drift[j] = c * double(j) * double(j);
        const std::vector<double> out = removeCycleMean(drift, window);
        const double residual = -c * (double(window) * window - 1.0) / 12.0;
        for (size_t j = 200; j < n - 200; j += 37)
            TORSION_COMPARE_NEAR(out[j], residual, 1e-12, 1e-9);
        // The drift itself (up to 0.025) is gone: only that residual remains.
        QVERIFY(std::abs(out[n / 2]) < 1e-6);
    }

    void shortAndInvalidInputs()
    {
        const std::vector<double> few{1.0, 2.0, 6.0};
        const std::vector<double> out = removeCycleMean(few, 8); // less than a cycle: plain mean
        TORSION_COMPARE_NEAR(out[0], -2.0, 1e-15, 0.0);
        TORSION_COMPARE_NEAR(out[2], 3.0, 1e-15, 0.0);
        QVERIFY(removeCycleMean(std::vector<double>{}, 4).empty());
        QVERIFY_THROWS_EXCEPTION(torsion::core::InputError, removeCycleMean(few, 0));
    }
};

QTEST_GUILESS_MAIN(TestCycleMean)
#include "tst_cyclemean.moc"
