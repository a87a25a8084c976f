// Property tests of the run readers (seeded, deterministic):
//  - any valid run, with values anywhere in the finite double range (subnormals, -0, 1e308),
//    survives write -> read exactly, in run CSV v1 (both layouts) and MAT v5;
//  - mutated run files (random byte flips, insertions, truncations of a valid file) are either
//    read into a valid, finite run or refused with InputError: never another exception, never a
//    NaN/Inf reaching the caller;
//  - the mean a preview shows is finite and within the values' range for any finite values,
//    also where their plain sum overflows, and agrees with a sum in extended precision.

#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunMat.h>
#include <torsion/core/io/RunReader.h>

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace torsion::core;

namespace {

/// A finite double from anywhere in the range: random bit patterns (all exponents, subnormals),
/// a few special finite values, and "ordinary" measurement-sized numbers.
double randomFinite(std::mt19937_64 &rng)
{
    switch (rng() % 4) {
    case 0: {
        double x = 0.0;
        do
            x = std::bit_cast<double>(rng());
        while (!std::isfinite(x));
        return x;
    }
    case 1: {
        static const double specials[] = {0.0,
                                          -0.0,
                                          std::numeric_limits<double>::denorm_min(),
                                          -std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::min(),
                                          std::numeric_limits<double>::max(),
                                          -std::numeric_limits<double>::max(),
                                          1.0 / 3.0,
                                          0.1};
        return specials[rng() % std::size(specials)];
    }
    default:
        return std::uniform_real_distribution<double>(-1e-2, 1e-2)(rng);
    }
}

Run randomSampledRun(std::mt19937_64 &rng)
{
    Run run;
    const std::size_t n = 2 + rng() % 200;
    double t = std::uniform_real_distribution<double>(-10.0, 10.0)(rng);
    for (std::size_t i = 0; i < n; ++i) {
        run.time_s.push_back(t);
        t = std::nextafter(t, 1e300) + std::uniform_real_distribution<double>(0.0, 1e-3)(rng);
    }
    const char *names[] = {"casing", "ring", "tacho"};
    const SampledQuantity quantities[] = {SampledQuantity::Displacement_rad,
                                          SampledQuantity::Speed_rad_s, SampledQuantity::Speed_rpm};
    const std::size_t channels = 1 + rng() % 3;
    for (std::size_t c = 0; c < channels; ++c) {
        SampledChannel ch{names[c], quantities[rng() % 3], {}};
        for (std::size_t i = 0; i < n; ++i)
            ch.values.push_back(randomFinite(rng));
        run.sampled.push_back(std::move(ch));
    }
    run.metadata.set("ring", "No.03-L");
    run.metadata.setNumber("ring_inertia_kg_m2",
                           std::uniform_real_distribution<double>(0.02, 0.04)(rng));
    return run;
}

Run randomPulseRun(std::mt19937_64 &rng)
{
    Run run;
    for (const char *name : {"casing", "ring"}) {
        PulseChannel ch{name, {}};
        double t = std::uniform_real_distribution<double>(0.0, 1e-3)(rng);
        const std::size_t n = 2 + rng() % 300;
        for (std::size_t i = 0; i < n; ++i) {
            ch.edges_s.push_back(t);
            t = std::nextafter(t, 1e300) + std::uniform_real_distribution<double>(0.0, 1e-3)(rng);
        }
        run.pulses.push_back(std::move(ch));
    }
    run.metadata.set("pulses_per_rev_casing", "60");
    return run;
}

/// Exact comparison (bit patterns, so -0 and 0 differ): the readers must not round.
bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]))
            return false;
    return true;
}

void requireSame(const Run &a, const Run &b)
{
    QVERIFY(sameBits(a.time_s, b.time_s));
    QCOMPARE(b.sampled.size(), a.sampled.size());
    for (const SampledChannel &c : a.sampled) {
        const SampledChannel *d = b.sampledChannel(c.name);
        QVERIFY(d);
        QVERIFY(d->quantity == c.quantity);
        QVERIFY2(sameBits(c.values, d->values), c.name.c_str());
    }
    QCOMPARE(b.pulses.size(), a.pulses.size());
    for (const PulseChannel &c : a.pulses) {
        const PulseChannel *d = b.pulseChannel(c.name);
        QVERIFY(d);
        QVERIFY2(sameBits(c.edges_s, d->edges_s), c.name.c_str());
    }
}

bool allFinite(const Run &run)
{
    const auto finite = [](const std::vector<double> &v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!finite(run.time_s))
        return false;
    for (const SampledChannel &c : run.sampled)
        if (!finite(c.values))
            return false;
    for (const PulseChannel &c : run.pulses)
        if (!finite(c.edges_s))
            return false;
    return true;
}

std::string mutate(std::string text, std::mt19937_64 &rng)
{
    static const std::string_view tokens[] = {",",     "\n", "\r\n", "#",     "nan",
                                              "1e400", "-",  ".",    "e",     "\xef\xbb\xbf",
                                              "\xb0",  " ",  "0",    "time_s"};
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !text.empty(); ++k) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 4) {
        case 0:
            text[at] = static_cast<char>(rng() & 0xFF);
            break;
        case 1:
            text.insert(at, tokens[rng() % std::size(tokens)]);
            break;
        case 2:
            text.erase(at, 1 + rng() % 8);
            break;
        default:
            text.resize(at);
            break;
        }
    }
    return text;
}

} // namespace

class TestReaderProperties : public QObject
{
    Q_OBJECT

private slots:
    void csvRoundTripIsExact_data();
    void csvRoundTripIsExact();
    void matRoundTripIsExact();
    void mutatedCsvIsReadOrRefusedNeverNonFinite();
    void previewMeanIsFiniteWhereTheSumOverflows();
};

void TestReaderProperties::csvRoundTripIsExact_data()
{
    QTest::addColumn<bool>("pulses");
    QTest::newRow("sampled layout") << false;
    QTest::newRow("pulse layout") << true;
}

void TestReaderProperties::csvRoundTripIsExact()
{
    QFETCH(bool, pulses);
    std::mt19937_64 rng(pulses ? 7 : 11);
    for (int i = 0; i < 200; ++i) {
        const Run run = pulses ? randomPulseRun(rng) : randomSampledRun(rng);
        const Run back = parseRunCsv(formatRunCsv(run), "property.csv");
        requireSame(run, back);
        if (QTest::currentTestFailed())
            QFAIL(qPrintable(QString("run %1 changed in the round trip").arg(i)));
        QCOMPARE(back.metadata.text("ring"), run.metadata.text("ring"));
    }
}

void TestReaderProperties::matRoundTripIsExact()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::mt19937_64 rng(13);
    for (int i = 0; i < 40; ++i) {
        Run run = (i % 2) ? randomPulseRun(rng) : randomSampledRun(rng);
        const QString path = dir.filePath(QString("p%1.mat").arg(i));
        writeRunMat(run, path, MatVersion::V5);
        const Run back = readRunMat(path);
        requireSame(run, back);
        if (QTest::currentTestFailed())
            QFAIL(qPrintable(QString("run %1 changed in the MAT round trip").arg(i)));
    }
}

void TestReaderProperties::mutatedCsvIsReadOrRefusedNeverNonFinite()
{
    std::mt19937_64 rng(20261213);
    int accepted = 0;
    int refused = 0;
    for (int i = 0; i < 3000; ++i) {
        const Run base = (i % 2) ? randomPulseRun(rng) : randomSampledRun(rng);
        const std::string text = mutate(formatRunCsv(base), rng);
        try {
            const Run run = parseRunCsv(text, "mutated.csv");
            run.validate();
            QVERIFY2(allFinite(run),
                     qPrintable(QString("mutation %1 let a NaN/Inf through").arg(i)));
            ++accepted;
        } catch (const InputError &e) {
            QVERIFY2(std::string(e.what()).find("mutated.csv") == 0, e.what());
            ++refused;
        }
    }
    qInfo("3000 mutated files: %d read, %d refused with InputError", accepted, refused);
    QVERIFY(refused > 0);
}

void TestReaderProperties::previewMeanIsFiniteWhereTheSumOverflows()
{
    constexpr double kMax = std::numeric_limits<double>::max();
    // Means known in closed form.
    QCOMPARE(previewMean(std::vector<double>{1.0, 2.0, 4.0}), 7.0 / 3.0);
    QCOMPARE(previewMean(std::vector<double>{kMax, kMax}), kMax);
    QCOMPARE(previewMean(std::vector<double>{kMax, kMax, kMax}), kMax);
    QCOMPARE(previewMean(std::vector<double>{-kMax, -kMax, -kMax}), -kMax);
    QCOMPARE(previewMean(std::vector<double>{1e308, 1e308, -1e308, 1e308}), 5e307);
    // Random finite values from the whole range, against a sum in long double (whose exponent
    // range holds any sum of doubles on x86-64 and AArch64).
    static_assert(std::numeric_limits<long double>::max_exponent >
                  std::numeric_limits<double>::max_exponent + 20);
    std::mt19937_64 rng(20261224);
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<double> v(1 + rng() % 300);
        double largest = 0.0;
        for (double &x : v) {
            x = trial % 2 ? randomFinite(rng) : (rng() % 2 ? kMax : 0.9 * kMax);
            largest = std::max(largest, std::abs(x));
        }
        long double sum = 0.0L;
        for (const double x : v)
            sum += x;
        const auto truth = static_cast<double>(sum / static_cast<long double>(v.size()));
        const double mean = previewMean(v);
        QVERIFY2(std::isfinite(mean), qPrintable(QString::number(trial)));
        QVERIFY(mean >= *std::min_element(v.begin(), v.end()));
        QVERIFY(mean <= *std::max_element(v.begin(), v.end()));
        const double tolerance =
            4.0 * static_cast<double>(v.size()) * std::numeric_limits<double>::epsilon() * largest;
        QVERIFY2(std::abs(mean - truth) <= tolerance,
                 qPrintable(QStringLiteral("trial %1: %2 vs %3")
                                .arg(trial)
                                .arg(mean, 0, 'g', 17)
                                .arg(truth, 0, 'g', 17)));
    }
}

QTEST_GUILESS_MAIN(TestReaderProperties)
#include "tst_readerproperties.moc"
