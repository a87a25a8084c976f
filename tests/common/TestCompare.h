#pragma once
// The one numeric comparison of the test suite: |actual - expected| <= atol + rtol * |expected|.

#include <QTest>

#include <cmath>

namespace torsion::test {

[[nodiscard]] inline bool closeTo(double actual, double expected, double atol, double rtol)
{
    if (!std::isfinite(actual) || !std::isfinite(expected))
        return false;
    return std::abs(actual - expected) <= atol + rtol * std::abs(expected);
}

} // namespace torsion::test

/// QVERIFY-style check that prints both numbers and the tolerance on failure.
#define TORSION_COMPARE_NEAR(actual, expected, atol, rtol)                                         \
    do {                                                                                           \
        const double tb_a_ = (actual);                                                             \
        const double tb_e_ = (expected);                                                           \
        if (!::torsion::test::closeTo(tb_a_, tb_e_, (atol), (rtol))) {                             \
            QFAIL(qPrintable(QStringLiteral("%1 = %2, expected %3 (atol %4, rtol %5)")             \
                                 .arg(QStringLiteral(#actual))                                     \
                                 .arg(tb_a_, 0, 'g', 17)                                           \
                                 .arg(tb_e_, 0, 'g', 17)                                           \
                                 .arg(double(atol), 0, 'g', 3)                                     \
                                 .arg(double(rtol), 0, 'g', 3)));                                  \
        }                                                                                          \
    } while (false)
