// The scratch copy of pulse edges (io/EdgeScratch.h): the same doubles back, bit for bit, in the
// pieces and order appended, pass after pass; the format's size; a payload that does not hold
// its edges refused; no copy where no temporary file can be made.

#include "io/EdgeScratch.h"

#include "ScopedEnvironment.h"
#include "StreamTestSupport.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using torsion::core::detail::decodeEdges;
using torsion::core::detail::EdgeScratch;
using torsion::core::detail::encodeEdges;
using torsion::test::sameBits;

namespace {

/// A 360-stripe train at 3000 r/min from `t0_s`: widths varying by 0.2 %, 5 ns jitter.
std::vector<double> train(double t0_s, std::size_t edges, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> t(edges);
    const double period_s = 60.0 / 3000.0 / 360.0;
    double stripes_s = 0.0;
    for (std::size_t i = 0; i < edges; ++i) {
        t[i] = t0_s + stripes_s + 5e-9 * noise(rng);
        stripes_s += period_s * (1.0 + 0.002 * noise(rng));
    }
    for (std::size_t i = 1; i < edges; ++i) // keep it increasing
        t[i] = std::max(t[i], std::nextafter(t[i - 1], 1e300));
    return t;
}

/// Values no train has: signs, zeros, subnormals, the largest and smallest, NaN, infinities and
/// random bit patterns (the format keeps any double).
std::vector<double> oddValues()
{
    std::vector<double> v = {-1.5e-3,
                             -0.0,
                             0.0,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(),
                             1e-300,
                             3599.999999,
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(),
                             1.0};
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200; ++i)
        v.push_back(std::bit_cast<double>(rng()));
    return v;
}

} // namespace

class TestEdgeScratch : public QObject
{
    Q_OBJECT

private slots:
    void piecesComeBackAsAppended()
    {
        const std::vector<std::vector<double>> pieces = {
            train(0.0, 50000, 1), train(0.0005, 40000, 2), oddValues(), {42.0},
            train(1.0, 30000, 3), train(-2.0, 20000, 4)};
        const std::vector<std::uint32_t> channel = {0, 1, 0, 1, 0, 7};
        EdgeScratch scratch(8, 150000);
        QVERIFY(scratch.usable());
        for (std::size_t k = 0; k < pieces.size(); ++k)
            scratch.append(channel[k], pieces[k]);
        scratch.append(3, {}); // nothing to keep
        QVERIFY(scratch.usable());
        QVERIFY(scratch.finish());
        // Every later pass reads the same pieces from the first.
        for (int pass = 0; pass < 3; ++pass) {
            std::uint32_t c = 99;
            std::vector<double> edges;
            for (std::size_t k = 0; k < pieces.size(); ++k) {
                QVERIFY(scratch.next(c, edges));
                QCOMPARE(c, channel[k]);
                QVERIFY2(sameBits(edges, pieces[k]), qPrintable(QString::number(k)));
            }
            QVERIFY(!scratch.next(c, edges));
        }
    }

    void aTrainTakesAWordAnEdge()
    {
        // After a piece's first two edges (their second differences are the bit patterns
        // themselves), a 20 us step that changes by well under 2^31 ulps fits a word.
        const std::vector<double> t = train(3000.0, 100000, 5);
        std::vector<std::uint32_t> words;
        encodeEdges(t, words);
        QCOMPARE(words.size(), t.size() + 4);
        EdgeScratch scratch(1, t.size());
        scratch.append(0, t);
        QVERIFY(scratch.finish());
        QCOMPARE(scratch.bytes(), std::uint64_t(4 * (3 + t.size() + 4)));
    }

    void payloadThatDoesNotHoldItsEdgesIsRefused()
    {
        const std::vector<double> t = train(10.0, 1000, 6);
        std::vector<std::uint32_t> words;
        encodeEdges(t, words);
        std::vector<double> out;
        QVERIFY(decodeEdges(words, t.size(), out));
        QVERIFY(sameBits(out, t));
        // One edge more or less than the payload holds.
        QVERIFY(!decodeEdges(words, t.size() + 1, out));
        QVERIFY(!decodeEdges(words, t.size() - 1, out));
        QVERIFY(!decodeEdges(words, std::size_t(1) << 40, out)); // without making room for them
        // The first edge's escape cut after its first word.
        QCOMPARE(words[0], 0xFFFFFFFFu);
        QVERIFY(!decodeEdges(std::span(words).first(2), 1, out));
        QVERIFY(decodeEdges(std::span(words).first(3), 1, out));
        QVERIFY(sameBits(out, std::span(t).first(1)));
    }

    void noCopyWhereNoTemporaryFileCanBeMade()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath("a-file");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        for (const QString &tmp : {file, dir.filePath("none")}) {
            const torsion::test::ScopedEnvironment env("TMPDIR", tmp.toLocal8Bit());
            EdgeScratch scratch(1, 100);
            QVERIFY(!scratch.usable());
            scratch.append(0, train(0.0, 100, 8));
            QVERIFY(!scratch.finish());
            QCOMPARE(scratch.bytes(), std::uint64_t(0));
        }
        // A copy that would leave less free space than it takes is not made.
        QVERIFY(!EdgeScratch(1, std::uint64_t(1) << 60).usable());
        // Nor is a piece of a channel the copy is not for kept.
        EdgeScratch two(2, 100);
        QVERIFY(two.usable());
        two.append(2, train(0.0, 100, 9));
        QVERIFY(!two.usable());
        // Nothing was written where the analysis runs either.
        QVERIFY(QDir().entryList({"torsionbench-edges-*"}).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestEdgeScratch)
#include "tst_edgescratch.moc"
