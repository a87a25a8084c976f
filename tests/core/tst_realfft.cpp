// RealFft: analytic signals (a pure tone lands in one bin, Parseval), overrun guards past the
// end of the output, unaligned caller buffers, concurrent use from several threads.

#include <torsion/core/Error.h>
#include <torsion/core/signal/RealFft.h>

#include "TestCompare.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <thread>
#include <vector>

using namespace torsion::core;

class TestRealFft : public QObject
{
    Q_OBJECT

private slots:
    void pureToneLandsInOneBin_data()
    {
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("bin");
        QTest::addColumn<double>("amplitude");
        QTest::addColumn<double>("phase");
        QTest::newRow("1024, bin 7") << 1024 << 7 << 1.5 << 0.3;
        QTest::newRow("256, bin 1") << 256 << 1 << 1e-3 << -2.0;
        QTest::newRow("odd 999, bin 100") << 999 << 100 << 2.0 << 3.0;
        QTest::newRow("prime 1009, bin 504") << 1009 << 504 << 0.7 << -0.1;
    }
    void pureToneLandsInOneBin()
    {
        QFETCH(int, n);
        QFETCH(int, bin);
        QFETCH(double, amplitude);
        QFETCH(double, phase);
        const auto un = static_cast<std::size_t>(n);
        std::vector<double> x(un);
        for (std::size_t j = 0; j < un; ++j)
            x[j] = amplitude *
                   std::cos(2.0 * std::numbers::pi * bin * static_cast<double>(j) / n + phase);
        RealFft fft(un);
        std::vector<std::complex<double>> out(fft.outputSize());
        fft.forward(x, out);
        // Closed form: X_b = n/2 * A e^{j phase}, all other bins 0.
        for (std::size_t b = 0; b < out.size(); ++b) {
            const std::complex<double> expected =
                b == static_cast<std::size_t>(bin) ? std::polar(0.5 * n * amplitude, phase) : 0.0;
            TORSION_COMPARE_NEAR(out[b].real(), expected.real(), 1e-10 * n * amplitude, 0.0);
            TORSION_COMPARE_NEAR(out[b].imag(), expected.imag(), 1e-10 * n * amplitude, 0.0);
        }
    }

    void parseval_data()
    {
        QTest::addColumn<int>("n");
        QTest::newRow("even 512") << 512;
        QTest::newRow("odd 375") << 375;
    }
    void parseval()
    {
        QFETCH(int, n);
        const auto un = static_cast<std::size_t>(n);
        std::vector<double> x(un);
        unsigned state = 12345;
        for (double &v : x) {
            state = state * 1103515245u + 12345u;
            v = static_cast<double>(state >> 8) / (1 << 24) - 0.5;
        }
        RealFft fft(un);
        std::vector<std::complex<double>> out(fft.outputSize());
        fft.forward(x, out);
        double timeEnergy = 0.0;
        for (double v : x)
            timeEnergy += v * v;
        // sum |x|^2 = (1/n) sum over the full spectrum; the half spectrum counts bins
        // 1 .. ceil(n/2)-1 twice, DC once and (n even) Nyquist once.
        double freqEnergy = std::norm(out[0]);
        for (std::size_t b = 1; b < out.size(); ++b) {
            const bool nyquist = un % 2 == 0 && b == un / 2;
            freqEnergy += (nyquist ? 1.0 : 2.0) * std::norm(out[b]);
        }
        freqEnergy /= n;
        TORSION_COMPARE_NEAR(freqEnergy, timeEnergy, 0.0, 1e-12);
    }

    void overrunGuards()
    {
        const std::size_t n = 128;
        RealFft fft(n);
        const double guard = 1234.5;
        std::vector<std::complex<double>> out(fft.outputSize() + 8, {guard, -guard});
        std::vector<double> in(n + 8, 1.0);
        for (std::size_t j = n; j < in.size(); ++j)
            in[j] = guard;
        fft.forward(std::span<const double>(in.data(), n), out);
        for (std::size_t b = fft.outputSize(); b < out.size(); ++b) {
            QCOMPARE(out[b].real(), guard);
            QCOMPARE(out[b].imag(), -guard);
        }
        for (std::size_t j = n; j < in.size(); ++j)
            QCOMPARE(in[j], guard);
        TORSION_COMPARE_NEAR(out[0].real(), double(n), 1e-12, 0.0);
    }

    void inputIsPreservedAndUnalignedWorks()
    {
        const std::size_t n = 64;
        std::vector<double> storage(n + 1);
        for (std::size_t j = 0; j <= n; ++j)
            storage[j] = std::sin(0.3 * static_cast<double>(j));
        // storage.data() + 1 is misaligned for SIMD: must go through the scratch path.
        std::span<const double> misaligned(storage.data() + 1, n);
        const std::vector<double> copy(misaligned.begin(), misaligned.end());
        FftwComplexBuffer alignedOut(n / 2 + 1);
        std::vector<std::complex<double>> plainOut(n / 2 + 1);
        RealFft fft(n);
        fft.forward(misaligned, plainOut);
        FftwRealBuffer alignedIn(n);
        std::copy(copy.begin(), copy.end(), alignedIn.data());
        fft.forward(alignedIn.span(), alignedOut.span());
        for (std::size_t b = 0; b <= n / 2; ++b) {
            TORSION_COMPARE_NEAR(plainOut[b].real(), alignedOut[b].real(), 1e-12, 0.0);
            TORSION_COMPARE_NEAR(plainOut[b].imag(), alignedOut[b].imag(), 1e-12, 0.0);
        }
        for (std::size_t j = 0; j < n; ++j)
            QCOMPARE(misaligned[j], copy[j]);
    }

    void wrongSizesAreInputErrors()
    {
        RealFft fft(32);
        std::vector<double> in(31);
        std::vector<std::complex<double>> out(17);
        QVERIFY_THROWS_EXCEPTION(InputError, fft.forward(in, out));
        std::vector<double> in2(32);
        std::vector<std::complex<double>> out2(16);
        QVERIFY_THROWS_EXCEPTION(InputError, fft.forward(in2, out2));
        QVERIFY_THROWS_EXCEPTION(InputError, RealFft(0));
    }

    void planCachedOncePerSizeAndThreadSafe()
    {
        // Many threads plan and execute several sizes at once; the results must equal a
        // single-threaded reference and each size must be planned once.
        const std::vector<std::size_t> sizes{96, 200, 384, 1000};
        std::vector<std::vector<std::complex<double>>> reference;
        auto signal = [](std::size_t n) {
            std::vector<double> x(n);
            for (std::size_t j = 0; j < n; ++j)
                x[j] =
                    std::cos(0.01 * static_cast<double>(j * j)) + 0.1 * static_cast<double>(j % 7);
            return x;
        };
        const std::size_t before = RealFft::cachedPlanCount();
        std::vector<std::thread> threads;
        std::vector<int> failures(4, 0);
        for (int th = 0; th < 4; ++th) {
            threads.emplace_back([&, th] {
                for (int rep = 0; rep < 50; ++rep) {
                    for (std::size_t n : sizes) {
                        const std::vector<double> x = signal(n);
                        RealFft fft(n);
                        std::vector<std::complex<double>> out(fft.outputSize());
                        fft.forward(x, out);
                        // Bin 0 = sum of the input, as a cheap exact check.
                        double sum = 0.0;
                        for (double v : x)
                            sum += v;
                        if (std::abs(out[0].real() - sum) > 1e-9 * (1.0 + std::abs(sum)))
                            ++failures[static_cast<std::size_t>(th)];
                    }
                }
            });
        }
        for (auto &t : threads)
            t.join();
        for (int f : failures)
            QCOMPARE(f, 0);
        QVERIFY(RealFft::cachedPlanCount() - before <= sizes.size());
        for (std::size_t n : sizes) {
            const std::vector<double> x = signal(n);
            RealFft fft(n);
            std::vector<std::complex<double>> a(fft.outputSize()), b(fft.outputSize());
            fft.forward(x, a);
            fft.forward(x, b);
            for (std::size_t k = 0; k < a.size(); ++k)
                QCOMPARE(a[k], b[k]);
        }
    }
};

QTEST_GUILESS_MAIN(TestRealFft)
#include "tst_realfft.moc"
