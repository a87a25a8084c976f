// removeCycleMean: every harmonic of the engine cycle passes unchanged (a whole cycle of it sums
// to zero), a constant and a slow drift go; checked against the components the signal is built
// from and against the closed form of a moving average of a parabola. CycleMeanStream: a record
// in pieces gives removeCycleMean's bits, and both the window means summed afresh.
#include "TestCompare.h"

#include <torsion/core/Error.h>
#include <torsion/core/signal/AngleResampler.h>
#include <torsion/core/signal/CycleMeanStream.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <span>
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

    void piecesGiveTheSameBits_data()
    {
        QTest::addColumn<int>("perCycle");
        QTest::addColumn<int>("length");
        QTest::newRow("512 per cycle, 30.3 cycles") << 512 << 15530;
        QTest::newRow("odd window 63, 100 cycles") << 63 << 6300;
        QTest::newRow("exactly one cycle") << 64 << 64;
        QTest::newRow("one cycle and one") << 64 << 65;
        QTest::newRow("less than a cycle") << 64 << 40;
        QTest::newRow("window 1") << 1 << 100;
    }
    void piecesGiveTheSameBits()
    {
        QFETCH(int, perCycle);
        QFETCH(int, length);
        // A drifting record with a tape origin far from zero; pieces of 1 to 700 values.
        std::vector<double> values(static_cast<size_t>(length));
        for (size_t j = 0; j < values.size(); ++j)
            values[j] = 1.7 + 1e-6 * double(j) + 1e-3 * std::sin(0.01 * double(j) * double(j));
        const std::vector<double> whole = removeCycleMean(values, perCycle);
        torsion::core::CycleMeanStream stream(perCycle);
        std::vector<double> out;
        size_t at = 0;
        for (size_t piece = 1; at < values.size(); piece = (piece * 37 + 11) % 700 + 1) {
            const size_t n = std::min(piece, values.size() - at);
            stream.push(std::span<const double>(values).subspan(at, n), out);
            QVERIFY(out.size() <= at + n);
            at += n;
        }
        stream.finish(out);
        QCOMPARE(out.size(), whole.size());
        QVERIFY(std::memcmp(out.data(), whole.data(), out.size() * sizeof(double)) == 0);
        // And the moving cycle mean itself (a second method: each window summed afresh).
        const size_t w = size_t(perCycle), n = values.size();
        for (size_t j = 0; j < n; j += 13) {
            size_t start = 0, count = n;
            if (n > w) {
                start = std::min(j > w / 2 ? j - w / 2 : 0, n - w);
                count = w;
            }
            double sum = 0.0;
            for (size_t i = start; i < start + count; ++i)
                sum += values[i];
            TORSION_COMPARE_NEAR(out[j], values[j] - sum / double(count), 1e-12, 0.0);
        }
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
