// Two internal kernels that stand in for slower standard code and must give its results bit for
// bit: exactFmod against std::fmod, and the vectorised finiteAndIncreasing against a plain loop
// (on this processor, whichever copy the loader picked).

#include "FiniteIncreasing.h"
#include "signal/ExactFmod.h"

#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using torsion::core::detail::exactFmod;
using torsion::core::detail::finiteAndIncreasing;

namespace {

bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// The plain definition: every value finite, each above the one before, the first above
/// `previous`.
bool plainFiniteAndIncreasing(const std::vector<double> &t, double previous)
{
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i]))
            return false;
        if (!(t[i] > (i == 0 ? previous : t[i - 1])))
            return false;
    }
    return true;
}

} // namespace

class TestNumericKernels : public QObject
{
    Q_OBJECT

private slots:
    void exactFmodIsStdFmod()
    {
        const double turn = 2.0 * std::numbers::pi;
        std::mt19937_64 rng(20261224);
        std::uniform_real_distribution<double> exponent(-3.0, 17.0), unit(0.0, 1.0);
        std::uniform_int_distribution<std::uint64_t> bits;
        std::size_t checked = 0;
        QString mismatch; // the first one
        const auto check = [&](double x, double y) {
            const double want = std::fmod(x, y), got = exactFmod(x, y);
            ++checked;
            if (mismatch.isEmpty() && !sameBits(got, want))
                mismatch = QStringLiteral("fmod(%1, %2): %3, expected %4")
                               .arg(x, 0, 'g', 17)
                               .arg(y, 0, 'g', 17)
                               .arg(got, 0, 'g', 17)
                               .arg(want, 0, 'g', 17);
        };
        // Angles as the order analysis reduces them (order x start angle, up to ~10^17 rad so
        // that quotients above 2^52 are passed on too), either sign, and other divisors.
        for (int i = 0; i < 1'000'000; ++i) {
            const double x = std::pow(10.0, exponent(rng)) * (i % 2 ? -1.0 : 1.0);
            check(x, turn);
            check(x, 0.5 + 10.0 * unit(rng));
        }
        // Just around multiples of the divisor, where the rounded quotient is off by one.
        for (int i = 0; i < 100'000; ++i) {
            const double k = std::floor(std::pow(2.0, 52.0 * unit(rng)));
            const double x = k * turn;
            for (double v = std::nextafter(std::nextafter(x, 0.0), 0.0), e = 0; e < 5;
                 ++e, v = std::nextafter(v, HUGE_VAL)) {
                check(v, turn);
                check(-v, turn);
            }
        }
        // Arbitrary finite bit patterns.
        for (int i = 0; i < 1'000'000; ++i) {
            const double x = std::bit_cast<double>(bits(rng));
            if (std::isfinite(x))
                check(x, turn);
        }
        check(0.0, turn);
        check(-0.0, turn);
        check(turn, turn);
        check(-turn, turn);
        check(std::nextafter(turn, 0.0), turn);
        check(std::numeric_limits<double>::max(), turn);
        check(std::numeric_limits<double>::denorm_min(), turn);
        QVERIFY(std::isnan(exactFmod(std::numeric_limits<double>::quiet_NaN(), turn)));
        QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
        QVERIFY(checked > 3'900'000);
    }

    void finiteAndIncreasingIsThePlainCheck()
    {
        // Records of every length up to 40 (the vector loop's tails) with one value spoilt in
        // each way at each place, and long ones spoilt at random places.
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        const double spoils[] = {nan, inf, -inf, -nan, 0.0, -1.0, 1e300};
        std::size_t checked = 0, mismatches = 0;
        const auto check = [&](const std::vector<double> &t, double previous) {
            ++checked;
            if (finiteAndIncreasing(t, previous) != plainFiniteAndIncreasing(t, previous))
                ++mismatches;
        };
        for (std::size_t n = 0; n <= 40; ++n) {
            std::vector<double> t(n);
            for (std::size_t i = 0; i < n; ++i)
                t[i] = 0.5 + static_cast<double>(i);
            check(t, -inf);
            check(t, 0.5);
            check(t, nan);
            for (std::size_t at = 0; at < n; ++at)
                for (const double s : spoils) {
                    std::vector<double> bad = t;
                    bad[at] = s;
                    check(bad, -inf);
                    bad[at] = at > 0 ? t[at - 1] : bad[at]; // equal to the one before
                    check(bad, -inf);
                }
        }
        std::mt19937_64 rng(7);
        std::vector<double> t(1'000'003);
        for (std::size_t i = 0; i < t.size(); ++i)
            t[i] = 1e-4 * static_cast<double>(i) - 3.0;
        check(t, -inf);
        for (int k = 0; k < 40; ++k) {
            std::vector<double> bad = t;
            const std::size_t at = rng() % t.size();
            bad[at] = spoils[k % std::size(spoils)];
            check(bad, -inf);
        }
        QCOMPARE(mismatches, std::size_t(0));
        QVERIFY(checked > 10'000);
    }
};

QTEST_GUILESS_MAIN(TestNumericKernels)
#include "tst_numerickernels.moc"
