// Run CSV v1 reader/writer: both layouts, metadata, BOM, CRLF, locale independence, and every
// kind of bad input with the location and expectation in the message.
#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunFile.h>

#include "io/PulseCsvChunks.h"
#include "TestCompare.h"

#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace torsion::core;

namespace {

std::string errorOf(const std::string &text, const std::string &name = "run.csv")
{
    try {
        (void)parseRunCsv(text, name);
    } catch (const InputError &e) {
        return e.what();
    } catch (const std::exception &e) {
        return std::string("unexpected exception type: ") + e.what();
    }
    return "no error";
}

const std::string kSampled = "# torsionbench-run: 1\n"
                             "# ring: No.03-L\n"
                             "# speed_rpm: 1500\n"
                             "# ring_inertia_kg_m2: 3.029e-2\n"
                             "# lab_operator: K. Honda\n"
                             "time_s,casing_rad,ring_rad_s,tacho_rpm\n"
                             "0.0,1.5e-3,157.0,1500\n"
                             "0.001,-2.25e-3,157.25,1500.5\n"
                             "0.002,+0.5,-1,1499\n";

} // namespace

class TestRunCsv : public QObject
{
    Q_OBJECT

private slots:
    void sampledLayout_data();
    void sampledLayout();
    void pulseLayout();
    void metadataTyped();
    void roundTripFile();
    void germanLocale();
    void badInput_data();
    void badInput();
    void missingFile();
    void mutatedInputNeverCrashes();
    void largeFile();
    void largePulseText();
    void largePulseTextErrors();
    void fileReadInPiecesEqualsTextParse_data();
    void fileReadInPiecesEqualsTextParse();
    void loneCarriageReturnAnywhere();
    void loneCarriageReturnAfterAnEarlierError();
    void rowScanHandsOverOtherRows_data();
    void rowScanHandsOverOtherRows();
    void rowScanKeepsLineNumbers();
    void chunksHeadShorterThanTheEncodingCheck();
};

void TestRunCsv::sampledLayout_data()
{
    QTest::addColumn<QByteArray>("text");
    const QByteArray plain = QByteArray::fromStdString(kSampled);
    QByteArray crlf = plain;
    crlf.replace("\n", "\r\n");
    QTest::newRow("LF") << plain;
    QTest::newRow("CRLF") << crlf;
    QTest::newRow("BOM") << QByteArray("\xEF\xBB\xBF") + plain;
    QTest::newRow("BOM+CRLF") << QByteArray("\xEF\xBB\xBF") + crlf;
    QByteArray spaced = plain;
    spaced.replace("0.001,-2.25e-3", " 0.001 , -2.25e-3 ");
    QTest::newRow("blanks around cells") << spaced;
    QTest::newRow("no trailing newline") << plain.chopped(1);
    QTest::newRow("blank and comment lines")
        << QByteArray(plain).replace("0.001,", "\n# a comment\n\n0.001,");
}

void TestRunCsv::sampledLayout()
{
    QFETCH(QByteArray, text);
    const Run run = parseRunCsv(text.toStdString(), "mem.csv");
    QCOMPARE(run.sourceFile(), std::string("mem.csv"));
    QCOMPARE(run.time_s.size(), std::size_t(3));
    QCOMPARE(run.sampled.size(), std::size_t(3));
    QVERIFY(run.pulses.empty());
    QCOMPARE(run.sampled[0].name, std::string("casing"));
    QVERIFY(run.sampled[0].quantity == SampledQuantity::Displacement_rad);
    QCOMPARE(run.sampled[1].name, std::string("ring"));
    QVERIFY(run.sampled[1].quantity == SampledQuantity::Speed_rad_s);
    QCOMPARE(run.sampled[2].name, std::string("tacho"));
    QVERIFY(run.sampled[2].quantity == SampledQuantity::Speed_rpm);
    TORSION_COMPARE_NEAR(run.time_s[1], 0.001, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[0].values[0], 1.5e-3, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[0].values[1], -2.25e-3, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[0].values[2], 0.5, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[1].values[2], -1.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[2].values[1], 1500.5, 0.0, 0.0);
    QCOMPARE(run.channelNames(), (std::vector<std::string>{"casing", "ring", "tacho"}));
    QVERIFY(run.sampledChannel("ring") != nullptr);
    QVERIFY(run.hasChannel("tacho"));
    QVERIFY(!run.hasChannel("crank"));
}

void TestRunCsv::pulseLayout()
{
    const std::string text = "# pulses_per_rev_casing: 60\n"
                             "# pulses_per_rev_ring: 60\r\n"
                             "channel,edge_s\r\n"
                             "casing,0.0001234\r\n"
                             "ring,0.0001300\r\n"
                             "casing,0.0002234\r\n"
                             "tacho,0.0002500\r\n"
                             "ring,0.0002300\r\n"
                             "casing,0.0003234\r\n"
                             "tacho,0.0402500\r\n";
    const Run run = parseRunCsv(text, "p.csv");
    QVERIFY(run.sampled.empty());
    QVERIFY(run.time_s.empty());
    QCOMPARE(run.pulses.size(), std::size_t(3));
    const PulseChannel *casing = run.pulseChannel("casing");
    const PulseChannel *ring = run.pulseChannel("ring");
    QVERIFY(casing && ring && run.pulseChannel("tacho"));
    QCOMPARE(casing->edges_s.size(), std::size_t(3));
    QCOMPARE(ring->edges_s.size(), std::size_t(2));
    TORSION_COMPARE_NEAR(casing->edges_s[2], 0.0003234, 0.0, 0.0);
    TORSION_COMPARE_NEAR(ring->edges_s[1], 0.00023, 0.0, 0.0);
    QCOMPARE(run.metadata.pulsesPerRev("casing").value_or(0), 60);
    QCOMPARE(run.metadata.pulsesPerRev("tacho").value_or(0), 1); // default for a tacho
    QVERIFY(!run.metadata.pulsesPerRev("crank").has_value());
}

void TestRunCsv::metadataTyped()
{
    const Run run = parseRunCsv(kSampled, "m.csv");
    const RunMetadata &m = run.metadata;
    QCOMPARE(m.ring().value_or(""), std::string("No.03-L"));
    TORSION_COMPARE_NEAR(m.speed_rpm().value_or(0.0), 1500.0, 0.0, 0.0);
    TORSION_COMPARE_NEAR(m.ringInertia_kg_m2().value_or(0.0), 3.029e-2, 0.0, 0.0);
    QVERIFY(!m.fluid().has_value());
    QVERIFY(!m.temperature_K().has_value());
    // Unknown keys are kept verbatim, in file order, with their line.
    QCOMPARE(m.text("lab_operator").value_or(""), std::string("K. Honda"));
    QCOMPARE(m.entries().back().key, std::string("lab_operator"));
    QCOMPARE(m.entries().back().line, std::int64_t(5));
    QVERIFY(!m.contains("torsionbench-run"));
    // A computation that needs a missing key names it and the file.
    try {
        (void)m.requireNumber("temperature_K", "the viscosity shift");
        QFAIL("expected InputError");
    } catch (const InputError &e) {
        const std::string what = e.what();
        QVERIFY2(what.find("m.csv") != std::string::npos, e.what());
        QVERIFY2(what.find("temperature_K") != std::string::npos, e.what());
        QVERIFY2(what.find("the viscosity shift") != std::string::npos, e.what());
    }
}

void TestRunCsv::roundTripFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Run run;
    run.metadata.set("ring", "No.02-S");
    run.metadata.setNumber("speed_rpm", 1234.5);
    run.metadata.set("notes", "two\nlines");
    run.time_s = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
    run.sampled.push_back({"casing",
                           SampledQuantity::Displacement_rad,
                           {1e-300, -std::acos(-1.0), 0.1 + 0.2, 6.02214076e23}});
    const QString path = dir.filePath(QStringLiteral("rt.csv"));
    writeRunCsv(run, path);
    const Run back = loadRun(path);
    QCOMPARE(back.time_s.size(), run.time_s.size());
    for (std::size_t i = 0; i < run.time_s.size(); ++i) {
        TORSION_COMPARE_NEAR(back.time_s[i], run.time_s[i], 0.0, 0.0);
        TORSION_COMPARE_NEAR(back.sampled[0].values[i], run.sampled[0].values[i], 0.0, 0.0);
    }
    QCOMPARE(back.metadata.ring().value_or(""), std::string("No.02-S"));
    QCOMPARE(back.metadata.notes().value_or(""), std::string("two lines"));
    TORSION_COMPARE_NEAR(back.metadata.speed_rpm().value_or(0.0), 1234.5, 0.0, 0.0);

    // Pulse layout: channels are merged by time and read back per channel.
    Run pulses;
    pulses.pulses.push_back({"casing", {0.1, 0.2, 0.3, 0.4}});
    pulses.pulses.push_back({"ring", {0.15, 0.25, 0.35}});
    writeRunCsv(pulses, path); // atomic replacement of the previous file
    const Run p = readRunCsv(path);
    QCOMPARE(p.pulses.size(), std::size_t(2));
    QCOMPARE(p.pulseChannel("ring")->edges_s.size(), std::size_t(3));
    TORSION_COMPARE_NEAR(p.pulseChannel("ring")->edges_s[2], 0.35, 0.0, 0.0);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.startsWith("# torsionbench-run: 1\nchannel,edge_s\ncasing,0.1\nring,0.15\n"));

    // Mixed layouts do not fit CSV v1.
    Run mixed = run;
    mixed.pulses.push_back({"ring", {0.1, 0.2}});
    QVERIFY_THROWS_EXCEPTION(InputError, (void)formatRunCsv(mixed));
}

void TestRunCsv::germanLocale()
{
    // The C library locale and Qt's default locale both set to German (',' decimal point):
    // the reader must still read '.' decimals, and refuse ',' decimals instead of mis-reading.
    QTemporaryDir dir;
    const char *applied = std::setlocale(LC_ALL, "de_DE.UTF-8");
    if (!applied) {
        // Not installed on this machine: compile one into a private folder (glibc's LOCPATH).
        const QString localedef = QStandardPaths::findExecutable(QStringLiteral("localedef"));
        if (localedef.isEmpty())
            QSKIP("no de_DE locale installed and no localedef to build one");
        const int rc = QProcess::execute(localedef, {QStringLiteral("-i"), QStringLiteral("de_DE"),
                                                     QStringLiteral("-f"), QStringLiteral("UTF-8"),
                                                     dir.filePath(QStringLiteral("de_DE.UTF-8"))});
        if (rc != 0)
            QSKIP("localedef could not build de_DE.UTF-8 (locale sources missing)");
        qputenv("LOCPATH", dir.path().toLocal8Bit());
        applied = std::setlocale(LC_ALL, "de_DE.UTF-8");
    }
    QVERIFY2(applied, "setlocale(de_DE.UTF-8) failed");
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    // Proof that the locale is active: strtod now reads a decimal comma.
    TORSION_COMPARE_NEAR(std::strtod("1,5", nullptr), 1.5, 0.0, 0.0);

    const Run run = parseRunCsv(kSampled, "de.csv");
    TORSION_COMPARE_NEAR(run.sampled[0].values[1], -2.25e-3, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.sampled[2].values[1], 1500.5, 0.0, 0.0);
    TORSION_COMPARE_NEAR(run.metadata.ringInertia_kg_m2().value_or(0.0), 3.029e-2, 0.0, 0.0);
    // Writing is locale-independent too.
    const std::string text = formatRunCsv(run);
    QVERIFY(text.find("1500.5") != std::string::npos);
    QVERIFY(text.find("1500,5") == std::string::npos);
    // A German-formatted number is not silently read as something else.
    const std::string err = errorOf("time_s,casing_rad\n0,1\n0.1,\"1,5\"\n");
    QVERIFY2(err.find("run.csv:3") != std::string::npos, err.c_str());

    std::setlocale(LC_ALL, "C");
    QLocale::setDefault(QLocale::c());
    qunsetenv("LOCPATH");
}

void TestRunCsv::badInput_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QStringList>("fragments");
    const auto row = [](const char *name, const QByteArray &text, const QStringList &frags) {
        QTest::newRow(name) << text << frags;
    };
    row("empty", "", {"run.csv", "empty file"});
    row("only blanks", "\n  \n", {"run.csv", "empty file"});
    row("only metadata", "# ring: No.01-L\n", {"empty file"});
    row("header only", "time_s,casing_rad\n", {"run.csv:1", "header only"});
    row("header only pulses", "# a: b\nchannel,edge_s\r\n", {"run.csv:2", "header only"});
    row("text in number", "time_s,casing_rad\n0,1\n0.1,abc\n",
        {"run.csv:3:2 (casing_rad)", "expected a number", "'abc'"});
    row("text in time", "time_s,casing_rad\n0,1\nzero,1\n",
        {"run.csv:3:1 (time_s)", "expected a number"});
    row("number with unit", "time_s,casing_rad\n0,1\n0.1,2rad\n",
        {"run.csv:3:2 (casing_rad)", "'2rad'"});
    row("decimal comma", "time_s,casing_rad\n0,1\n0,5;1\n", {"run.csv:3:1 (time_s)"});
    row("empty cell", "time_s,casing_rad\n0,1\n0.1,\n", {"run.csv:3:2 (casing_rad)", "empty cell"});
    row("NaN", "time_s,casing_rad\n0,1\n0.1,NaN\n",
        {"run.csv:3:2 (casing_rad)", "finite number", "'NaN'"});
    row("nan lower", "time_s,casing_rad\n0,nan\n0.1,1\n", {"run.csv:2:2", "finite"});
    row("Inf", "time_s,casing_rad\n0,1\n0.1,-inf\n", {"run.csv:3:2", "finite", "'-inf'"});
    row("Infinity time", "time_s,casing_rad\n0,1\ninfinity,1\n", {"run.csv:3:1", "finite"});
    row("overflow", "time_s,casing_rad\n0,1\n0.1,1e999\n", {"run.csv:3:2", "out of range"});
    row("ragged short", "time_s,casing_rad,ring_rad\n0,1,2\n0.1,1\n",
        {"run.csv:3:3 (ring_rad)", "expected 3 columns", "found 2"});
    row("ragged long", "time_s,casing_rad\n0,1\n0.1,1,7\n",
        {"run.csv:3:3", "expected 2 columns", "found more"});
    row("time backwards", "time_s,casing_rad\n0,1\n0.2,1\n0.1,1\n",
        {"run.csv:4:1 (time_s)", "before 0.2 on line 3", "strictly increasing"});
    row("time duplicated", "time_s,casing_rad\r\n0,1\r\n0.1,1\r\n0.1,2\r\n",
        {"run.csv:4:1 (time_s)", "duplicated time stamp 0.1", "line 3"});
    row("edge backwards", "channel,edge_s\ncasing,0.1\nring,0.05\ncasing,0.09\n",
        {"run.csv:4:2 (edge_s)", "'casing'", "before 0.1 on line 2"});
    row("edge duplicated", "channel,edge_s\ncasing,0.1\ncasing,0.1\n",
        {"run.csv:3:2 (edge_s)", "duplicated edge time"});
    row("edge text", "channel,edge_s\ncasing,0.1\ncasing,x\n",
        {"run.csv:3:2 (edge_s)", "expected a number", "'x'"});
    row("edge missing column", "channel,edge_s\ncasing,0.1\ncasing\n",
        {"run.csv:3:2", "expected 2 columns"});
    row("edge numeric channel", "channel,edge_s\n0.1,0.2\n",
        {"run.csv:2:1 (channel)", "expected a channel name"});
    row("edge extra column", "channel,edge_s\ncasing,0.1,3\n", {"run.csv:2:3", "found more"});
    row("unknown unit", "time_s,casing_deg\n0,1\n0.1,1\n",
        {"run.csv:1:2 (casing_deg)", "unit rad", "rad_s", "rpm"});
    row("missing time_s", "t,casing_rad\n0,1\n", {"run.csv:1:1 (t)", "unknown column"});
    row("missing time_s column", "casing_rad,ring_rad\n0,1\n",
        {"run.csv:1 (time_s)", "missing time_s"});
    row("duplicate column", "time_s,casing_rad,casing_rad\n0,1,1\n0.1,1,1\n",
        {"run.csv:1:3 (casing_rad)", "duplicated column"});
    row("channel twice", "time_s,casing_rad,casing_rpm\n0,1,1\n0.1,1,1\n",
        {"run.csv:1:3 (casing_rpm)", "appears twice"});
    row("empty column name", "time_s,,casing_rad\n0,1,1\n", {"run.csv:1:2", "empty column name"});
    row("one row", "time_s,casing_rad\n0,1\n", {"run.csv:2", "at least 2 samples"});
    row("UTF-16 LE BOM", QByteArray("\xFF\xFEt\0i\0", 6), {"run.csv", "UTF-16"});
    row("UTF-16 BE BOM", QByteArray("\xFE\xFF\0t\0i", 6), {"run.csv", "UTF-16"});
    row("UTF-16 no BOM", QByteArray("t\0i\0m\0e\0", 8), {"run.csv", "UTF-16"});
    row("bad version", "# torsionbench-run: 2\ntime_s,casing_rad\n0,1\n",
        {"run.csv:1 (torsionbench-run)", "unsupported run CSV version"});
    row("bad metadata number", "# speed_rpm: fast\ntime_s,casing_rad\n0,1\n0.1,1\n",
        {"run.csv:1 (speed_rpm)", "expected a number", "'fast'"});
    row("metadata NaN", "# ring_inertia_kg_m2: nan\ntime_s,casing_rad\n0,1\n",
        {"run.csv:1 (ring_inertia_kg_m2)", "finite"});
    row("metadata negative", "\n# density_kg_m3: -970\ntime_s,casing_rad\n0,1\n",
        {"run.csv:2 (density_kg_m3)", "positive"});
    row("pulses per rev fraction", "# pulses_per_rev_ring: 60.5\nchannel,edge_s\nring,1\n",
        {"run.csv:1 (pulses_per_rev_ring)", "whole number"});
}

void TestRunCsv::badInput()
{
    QFETCH(QByteArray, text);
    QFETCH(QStringList, fragments);
    const std::string message = errorOf(text.toStdString());
    for (const QString &f : fragments)
        QVERIFY2(
            message.find(f.toStdString()) != std::string::npos,
            qPrintable(QStringLiteral("'%1' not in: %2").arg(f, QString::fromStdString(message))));
}

void TestRunCsv::missingFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("nope.csv"));
    try {
        (void)readRunCsv(path);
        QFAIL("expected InputError");
    } catch (const InputError &e) {
        QVERIFY2(std::string(e.what()).find("nope.csv") != std::string::npos, e.what());
    }
    QFile empty(dir.filePath(QStringLiteral("empty.csv")));
    QVERIFY(empty.open(QIODevice::WriteOnly));
    empty.close();
    try {
        (void)loadRun(empty.fileName());
        QFAIL("expected InputError");
    } catch (const InputError &e) {
        QVERIFY2(std::string(e.what()).find("empty file") != std::string::npos, e.what());
    }
}

void TestRunCsv::mutatedInputNeverCrashes()
{
    // Deterministic mutation fuzzing: random byte edits, insertions and truncations of valid
    // files either parse into a run that satisfies the run invariants or throw InputError.
    const std::string pulses = "# pulses_per_rev_casing: 60\nchannel,edge_s\ncasing,0.001\n"
                               "ring,0.0015\ncasing,0.002\nring,0.0025\ncasing,0.003\n";
    const std::string bases[] = {kSampled, pulses};
    const char alphabet[] = "0123456789.,-+eE#:\r\n \tnaifx\xEF\xBB\xBF\xFF\0";
    std::mt19937_64 rng(12345);
    int parsed = 0;
    int refused = 0;
    for (int i = 0; i < 4000; ++i) {
        std::string text = bases[i % 2];
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t at = rng() % text.size();
            const char c = alphabet[rng() % (sizeof alphabet - 1)];
            switch (rng() % 4) {
            case 0:
                text[at] = c;
                break;
            case 1:
                text.insert(at, 1, c);
                break;
            case 2:
                text.erase(at, 1);
                break;
            default:
                text.resize(at);
                break;
            }
        }
        try {
            const Run run = parseRunCsv(text, "fuzz.csv");
            run.validate(); // whatever was accepted is a valid run
            ++parsed;
        } catch (const InputError &e) {
            QVERIFY2(std::string(e.what()).rfind("fuzz.csv", 0) == 0, e.what());
            ++refused;
        }
    }
    QVERIFY(parsed > 100);
    QVERIFY(refused > 100);
}

void TestRunCsv::largeFile()
{
    // Half a million pulse rows through the file path (memory-mapped); the content is known in
    // closed form, so every value is checked. (The 28 MB / 10 M row timings are in bench/.)
    constexpr std::size_t edges = 250000;
    Run run;
    run.metadata.set("pulses_per_rev_casing", "360");
    run.pulses.push_back({"casing", {}});
    run.pulses.push_back({"ring", {}});
    for (std::size_t i = 0; i < edges; ++i) {
        run.pulses[0].edges_s.push_back(1e-4 * static_cast<double>(i) + 1e-9);
        run.pulses[1].edges_s.push_back(1e-4 * static_cast<double>(i) + 5e-5);
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("large.csv"));
    writeRunCsv(run, path);
    QElapsedTimer timer;
    timer.start();
    const Run back = readRunCsv(path);
    qInfo("read %zu edges in %lld ms (debug build)", 2 * edges,
          static_cast<long long>(timer.elapsed()));
    QCOMPARE(back.pulses.size(), std::size_t(2));
    for (std::size_t k = 0; k < 2; ++k) {
        const auto &got = back.pulseChannel(run.pulses[k].name)->edges_s;
        QCOMPARE(got.size(), edges);
        for (std::size_t i = 0; i < edges; ++i)
            if (!torsion::test::closeTo(got[i], run.pulses[k].edges_s[i], 0.0, 0.0))
                QFAIL(qPrintable(QStringLiteral("edge %1 of %2 differs").arg(i).arg(k)));
    }
}

namespace {

/// A pulse file of about 24 MB (read in chunks on a machine with two or more cores): casing and
/// ring alternate, a third channel first appears three quarters in. Edge k of a channel is
/// k * 1e-5 s plus an offset, written with 17 digits so that it reads back exactly.
struct ChunkedPulses
{
    static constexpr std::size_t rows = 900000;
    static constexpr std::size_t headerLines = 3; // two metadata lines and the header
    std::string text = "# pulses_per_rev_casing: 360\n# pulses_per_rev_ring: 360\nchannel,edge_s\n";

    static double edge(std::size_t k, double offset)
    {
        return 1e-5 * static_cast<double>(k) + offset;
    }
    /// The channel of row r and its edge index.
    static std::pair<int, std::size_t> slot(std::size_t r)
    {
        if (r >= 3 * rows / 4 && r % 4 == 3)
            return {2, (r - 3 * rows / 4) / 4};
        return {static_cast<int>(r % 2), r / 2};
    }
    static double offset(int channel) { return channel == 0 ? 1e-9 : channel == 1 ? 3e-6 : 7e-6; }

    /// Row r as text; `bad` replaces the edge time of that row.
    static std::string row(std::size_t r, const char *bad = nullptr)
    {
        static const char *names[] = {"casing", "ring", "tacho"};
        const auto [c, k] = slot(r);
        char buf[64];
        if (bad)
            std::snprintf(buf, sizeof buf, "%s,%s\n", names[c], bad);
        else
            std::snprintf(buf, sizeof buf, "%s,%.17g\n", names[c], edge(k, offset(c)));
        return buf;
    }
    std::string build(std::size_t badRow = rows, const char *bad = nullptr) const
    {
        std::string out = text;
        out.reserve(rows * 28);
        for (std::size_t r = 0; r < rows; ++r)
            out += row(r, r == badRow ? bad : nullptr);
        return out;
    }
};

} // namespace

void TestRunCsv::largePulseText()
{
    const ChunkedPulses f;
    const std::string text = f.build();
    QVERIFY(text.size() > 20u << 20);
    const Run run = parseRunCsv(text, "chunks.csv");
    QCOMPARE(run.channelNames(), (std::vector<std::string>{"casing", "ring", "tacho"}));
    std::vector<std::vector<double>> expected(3);
    for (std::size_t r = 0; r < ChunkedPulses::rows; ++r) {
        const auto [c, k] = ChunkedPulses::slot(r);
        expected[static_cast<std::size_t>(c)].push_back(
            ChunkedPulses::edge(k, ChunkedPulses::offset(c)));
    }
    for (std::size_t c = 0; c < 3; ++c) {
        const std::vector<double> &got = run.pulses[c].edges_s;
        QCOMPARE(got.size(), expected[c].size());
        for (std::size_t k = 0; k < got.size(); ++k)
            if (got[k] != expected[c][k])
                QFAIL(qPrintable(QStringLiteral("channel %1 edge %2 differs").arg(c).arg(k)));
    }
}

void TestRunCsv::largePulseTextErrors()
{
    // Problems far into a large file and a time that goes back across the middle (where a file
    // read in chunks has a seam) are reported with the file's own line numbers; the file read
    // reports them as this parse does (fileReadInPiecesEqualsTextParse).
    const ChunkedPulses f;
    const std::size_t late = 3 * ChunkedPulses::rows / 4 + 10; // a casing row
    QCOMPARE(ChunkedPulses::slot(late).first, 0);
    const auto lineOf = [](std::size_t row) { return ChunkedPulses::headerLines + row + 1; };
    QString e = QString::fromStdString(errorOf(f.build(late, "1.2.3"), "chunks.csv"));
    QVERIFY2(e.startsWith(QStringLiteral("chunks.csv:%1:2").arg(lineOf(late))), qPrintable(e));
    QVERIFY2(e.contains(QStringLiteral("expected a number")), qPrintable(e));

    e = QString::fromStdString(errorOf(f.build(late, "0.5e-5"), "chunks.csv"));
    QVERIFY2(e.startsWith(QStringLiteral("chunks.csv:%1:2").arg(lineOf(late))), qPrintable(e));
    QVERIFY2(e.contains(QStringLiteral("on line %1").arg(lineOf(late - 2))), qPrintable(e));

    // The casing row in the middle goes back to t = 0: found whichever chunk holds it.
    const std::size_t middle = ChunkedPulses::rows / 2;
    e = QString::fromStdString(errorOf(f.build(middle, "0"), "chunks.csv"));
    QVERIFY2(e.startsWith(QStringLiteral("chunks.csv:%1:2").arg(lineOf(middle))), qPrintable(e));
    QVERIFY2(e.contains(QStringLiteral("on line %1").arg(lineOf(middle - 2))), qPrintable(e));
}

namespace {

/// Where the first CR not followed by LF is in `text` (a CR as the last byte is harmless), as
/// "line:column", or empty when there is none: the truth the reader's report is checked against.
std::string firstLoneCrAt(const std::string &text)
{
    std::size_t line = 1, lineStart = 0;
    for (std::size_t i = 0; i + 1 < text.size(); ++i) {
        if (text[i] == '\r' && text[i + 1] != '\n')
            return std::to_string(line) + ":" + std::to_string(i - lineStart + 1);
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    }
    return {};
}

} // namespace

namespace {

/// A pulse text of 400 alternating casing and ring rows (casing edge k at 0.001 (k + 1) s, the
/// ring's 0.0004 s later), row r on line 5 + r, with `lines` put in place of row `at` (which
/// is dropped when `replace`); the rows the plain-row scan reads (PulseRowScan.h) around the
/// ones it hands to the careful parser.
std::string scannedPulses(std::size_t at, const std::string &lines, bool replace = true)
{
    std::string text = "# torsionbench-run: 1\n# pulses_per_rev_casing: 360\n"
                       "# pulses_per_rev_ring: 360\nchannel,edge_s\n";
    for (std::size_t r = 0; r < 400; ++r) {
        if (r == at) {
            text += lines;
            if (replace)
                continue;
        }
        char buffer[32];
        const double t = 0.001 * static_cast<double>(r / 2 + 1) + (r % 2 ? 0.0004 : 0.0);
        text += r % 2 ? "ring," : "casing,";
        text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, t).ptr);
        text += '\n';
    }
    return text;
}

} // namespace

void TestRunCsv::rowScanHandsOverOtherRows_data()
{
    // Row 200, casing edge 100 (line 205), spelt every way the scan leaves to the careful
    // parser: accepted with its value, or refused with the message of that line.
    QTest::addColumn<QString>("row");
    QTest::addColumn<double>("edge");     // casing edge 100 when read
    QTest::addColumn<QString>("message"); // the error's start and a part of it, when refused
    const QString none;
    QTest::newRow("blank before") << "casing, 0.1015\n" << 0.1015 << none;
    QTest::newRow("blank after") << "casing,0.1015 \n" << 0.1015 << none;
    QTest::newRow("blank after name") << "casing ,0.1015\n" << 0.1015 << none;
    QTest::newRow("plus") << "casing,+0.1015\n" << 0.1015 << none;
    QTest::newRow("exponent") << "casing,1.015e-1\n" << 0.1015 << none;
    QTest::newRow("CRLF") << "casing,0.1015\r\n" << 0.1015 << none;
    QTest::newRow("inf") << "casing,inf\n" << 0.0 << "run.csv:205:2|finite number";
    QTest::newRow("nan") << "casing,nan\n" << 0.0 << "run.csv:205:2|finite number";
    QTest::newRow("out of range") << "casing,1e400\n" << 0.0 << "run.csv:205:2|out of range";
    QTest::newRow("same as before") << "casing,0.1\n" << 0.0 << "run.csv:205:2|also on line 203";
    QTest::newRow("before") << "casing,0.05\n" << 0.0 << "run.csv:205:2|on line 203";
    QTest::newRow("empty cell") << "casing,\n" << 0.0 << "run.csv:205:2|empty cell";
    QTest::newRow("third cell") << "casing,0.1015,1\n" << 0.0 << "run.csv:205:3|found more";
    QTest::newRow("lone CR") << "casing,0.1015\rring,0.1\n" << 0.0 << "run.csv:205:14|line feed";
    QTest::newRow("decimal comma") << "casing,1,5\n" << 0.0 << "run.csv:205:3|decimal comma";
}

void TestRunCsv::rowScanHandsOverOtherRows()
{
    QFETCH(QString, row);
    QFETCH(double, edge);
    QFETCH(QString, message);
    const std::string text = scannedPulses(200, row.toStdString());
    if (message.isEmpty()) {
        const Run run = parseRunCsv(text, "run.csv");
        QCOMPARE(run.pulses.size(), std::size_t(2));
        QCOMPARE(run.pulses[0].edges_s.size(), std::size_t(200));
        QCOMPARE(run.pulses[0].edges_s[100], edge);
        QCOMPARE(run.pulses[0].edges_s[101], 0.102); // the scan reads on after it
        QCOMPARE(run.pulses[1].edges_s[199], 0.2004);
        return;
    }
    const QString e = QString::fromStdString(errorOf(text));
    const QStringList parts = message.split('|');
    QVERIFY2(e.startsWith(parts[0] + ":") || e.startsWith(parts[0] + " "), qPrintable(e));
    QVERIFY2(e.contains(parts[1]), qPrintable(e));
}

void TestRunCsv::rowScanKeepsLineNumbers()
{
    // A comment, a blank line and the rows of a channel whose name is too long for the scan
    // go through the careful parser before row 200: the lines the scan counts after them still
    // name the right rows. Row 300 (casing edge 150, line 309 with the four lines in) repeats
    // the casing edge of line 307.
    const std::string extra = "# note\n\nencoder_b,0.5\nencoder_b,0.6\n";
    std::string text = scannedPulses(200, extra, false);
    const Run run = parseRunCsv(text, "run.csv");
    QCOMPARE(run.channelNames(), (std::vector<std::string>{"casing", "ring", "encoder_b"}));
    QCOMPARE(run.pulses[0].edges_s.size(), std::size_t(200));
    QCOMPARE(run.pulses[2].edges_s, (std::vector<double>{0.5, 0.6}));
    const std::string row300 = "casing,0.151\n";
    const std::size_t at = text.find(row300);
    QVERIFY(at != std::string::npos);
    text.replace(at, row300.size(), "casing,0.15\n");
    const QString e = QString::fromStdString(errorOf(text));
    QVERIFY2(e.startsWith("run.csv:309:2"), qPrintable(e));
    QVERIFY2(e.contains("also on line 307"), qPrintable(e));
}

void TestRunCsv::chunksHeadShorterThanTheEncodingCheck()
{
    // A NUL byte among the first 64 bytes, after the last whole line of a 32-byte head: the
    // whole text's parse refuses the file, so the chunks' reader must leave it to that parse.
    using namespace std::string_literals; // (a literal with a NUL in it)
    const std::string text = "channel,edge_s\ncasing,0.5\n# a comment \0b\n"s +
                             "casing,0.6\n# padding past the 64 bytes the check reads\n";
    QVERIFY(text.find('\0') < 64 && text.find('\0') > 32);
    QVERIFY(errorOf(text).find("NUL bytes") != std::string::npos);
    QTemporaryDir dir;
    QFile out(dir.filePath("nul.csv"));
    QVERIFY(out.open(QIODevice::WriteOnly));
    QCOMPARE(out.write(text.data(), static_cast<qint64>(text.size())),
             static_cast<qint64>(text.size()));
    out.close();
    QVERIFY(out.open(QIODevice::ReadOnly));
    const std::optional<Run> run =
        detail::readPulseCsvInChunks(out.handle(), text.size(), "nul.csv", {32, 4, 8});
    QVERIFY(!run.has_value());
}

void TestRunCsv::loneCarriageReturnAnywhere()
{
    // A CR put at every place of a pulse file (metadata, header, rows, comment rows, a blank
    // line) and of a sampled file, or put over every byte: where it is not followed by LF, the
    // error is the CR's, at its line and column, whatever else of its line the CR broke.
    const std::string pulses = "# torsionbench-run: 1\n# pulses_per_rev_casing: 2\n"
                               "# pulses_per_rev_ring: 2\nchannel,edge_s\ncasing,0.001\n"
                               "ring, 0.0015\n# a comment row\n\ncasing,0.002\nring,0.0025\n";
    int loneCrs = 0;
    for (const std::string &text : {pulses, kSampled + "# note\n0.003,1,2,3\n"}) {
        QVERIFY(errorOf(text) == "no error");
        for (std::size_t i = 0; i <= text.size(); ++i) {
            for (const bool over : {false, true}) {
                if (over && i == text.size())
                    continue;
                std::string bad = text;
                if (over)
                    bad[i] = '\r';
                else
                    bad.insert(i, 1, '\r');
                const std::string at = firstLoneCrAt(bad);
                const std::string e = errorOf(bad);
                if (at.empty()) {
                    QVERIFY2(e.find("carriage return") == std::string::npos, e.c_str());
                    continue;
                }
                ++loneCrs;
                QVERIFY2(e.rfind("run.csv:" + at + ": ", 0) == 0, (at + " / " + e).c_str());
                QVERIFY2(e.find("carriage return (CR) without a line feed") != std::string::npos,
                         e.c_str());
            }
        }
    }
    QVERIFY(loneCrs > 500);
}

void TestRunCsv::loneCarriageReturnAfterAnEarlierError()
{
    // A large file parsed in chunks, with a bad number and a lone CR ("cas\ring,...") far
    // apart: whichever comes first in the file is reported, with the file's own line number, as
    // a reader that sees the file block by block reports it.
    const ChunkedPulses f;
    const std::size_t early = 10, late = 3 * ChunkedPulses::rows / 4 + 10;
    const auto lineOf = [](std::size_t row) { return ChunkedPulses::headerLines + row + 1; };
    const auto withCrIn = [](std::string text, std::size_t row) {
        std::size_t at = 0;
        for (std::size_t line = 0; line < ChunkedPulses::headerLines + row; ++line)
            at = text.find('\n', at) + 1;
        text.insert(at + 3, 1, '\r');
        return text;
    };
    std::string text = withCrIn(f.build(early, "1.2.3"), late);
    QCOMPARE(firstLoneCrAt(text), std::to_string(lineOf(late)) + ":4");
    std::string e = errorOf(text, "chunks.csv");
    QVERIFY2(e.rfind("chunks.csv:" + std::to_string(lineOf(early)) + ":2 (edge_s): ", 0) == 0,
             e.c_str());
    QVERIFY2(e.find("expected a number") != std::string::npos, e.c_str());

    text = withCrIn(f.build(late, "1.2.3"), early);
    QCOMPARE(firstLoneCrAt(text), std::to_string(lineOf(early)) + ":4");
    e = errorOf(text, "chunks.csv");
    QVERIFY2(e.rfind("chunks.csv:" + firstLoneCrAt(text) + ": ", 0) == 0, e.c_str());
    QVERIFY2(e.find("carriage return") != std::string::npos, e.c_str());
}

void TestRunCsv::fileReadInPiecesEqualsTextParse_data()
{
    // readRunCsv reads a pulse file of 1 MiB or more in chunks through small buffers (no
    // mapping); every layout detail and every problem must come out as the parse of the text.
    QTest::addColumn<int>("variant");
    QTest::newRow("24 MB, three channels") << 0;
    QTest::newRow("CRLF, comment rows, blank lines, no final line end") << 1;
    QTest::newRow("a 5 MB comment row (longer than a piece)") << 2;
    QTest::newRow("300 KB of metadata (longer than the head)") << 3;
    QTest::newRow("bad number three quarters in") << 4;
    QTest::newRow("time going back across the middle") << 5;
    QTest::newRow("lone CR far in") << 6;
    QTest::newRow("sampled layout, 2 MB") << 7;
    QTest::newRow("1 MiB exactly, header only") << 8;
    QTest::newRow("header, then 2 MB of comment rows") << 9;
}

void TestRunCsv::fileReadInPiecesEqualsTextParse()
{
    QFETCH(int, variant);
    const ChunkedPulses f;
    const std::size_t middle = ChunkedPulses::rows / 2, late = 3 * ChunkedPulses::rows / 4 + 10;
    std::string text;
    switch (variant) {
    case 0:
        text = f.build();
        break;
    case 1: {
        const std::string lf = f.build();
        for (std::size_t i = 0, line = 0; i < lf.size(); ++i) {
            if (lf[i] != '\n') {
                text += lf[i];
                continue;
            }
            text += "\r\n";
            if (++line % 1000 == 0)
                text +=
                    line % 2000 == 0 ? "# a comment, row " + std::to_string(line) + "\r\n" : "\n";
        }
        text.resize(text.size() - 2); // no line end after the last row
        break;
    }
    case 2:
        text = f.build();
        text.insert(text.find('\n', text.size() / 3) + 1, "# " + std::string(5u << 20, 'x') + "\n");
        break;
    case 3:
        text = "# description: " + std::string(300u << 10, 'd') + "\n" + f.build();
        break;
    case 4:
        text = f.build(late, "1.2.3");
        break;
    case 5:
        text = f.build(middle, "0");
        break;
    case 6:
        text = f.build();
        text.insert(text.find('\n', 3 * text.size() / 4) + 4, 1, '\r');
        break;
    case 7:
        text = "time_s,casing_rad\n";
        for (int i = 0; text.size() < (2u << 20); ++i)
            text += std::to_string(i) + "e-4," + std::to_string(i % 97) + "e-3\n";
        break;
    case 8:
        text = "# pulses_per_rev_casing: 360\n# pad: ";
        text += std::string((1u << 20) - text.size() - 16, 'p') + "\nchannel,edge_s\n";
        QCOMPARE(text.size(), std::size_t(1) << 20);
        break;
    case 9: // no chunk has a row (a crash of the join, found by fuzz_pulse_csv)
        text = "# pulses_per_rev_casing: 360\nchannel,edge_s\n";
        while (text.size() < (2u << 20))
            text += "# a comment row that is not a pulse\n";
        break;
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pieces.csv"));
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    QCOMPARE(out.write(text.data(), static_cast<qint64>(text.size())),
             static_cast<qint64>(text.size()));
    out.close();
    QVERIFY(text.size() >= (1u << 20));

    const std::string source = path.toStdString();
    std::string expectedError, gotError;
    Run expected, got;
    try {
        expected = parseRunCsv(text, source);
    } catch (const InputError &e) {
        expectedError = e.what();
    }
    try {
        got = readRunCsv(path);
    } catch (const InputError &e) {
        gotError = e.what();
    }
    QCOMPARE(gotError, expectedError);
    QCOMPARE(variant >= 4 && variant != 7, !expectedError.empty());
    // The pieces' reader itself: a run for a good pulse file, none (the parse of the whole file
    // then reports) for a problem or another layout.
    QVERIFY(out.open(QIODevice::ReadOnly));
    const bool read = detail::readPulseCsvInChunks(out.handle(), text.size(), source).has_value();
    // Pieces of 4093 bytes and 1 MiB chunks: lines meet a piece's end all through the file.
    const std::optional<Run> small = detail::readPulseCsvInChunks(out.handle(), text.size(), source,
                                                                  {64u << 10, 4093, 1u << 20});
    out.close();
    QCOMPARE(read, variant <= 2);
    QCOMPARE(small.has_value(), variant <= 2);
    if (small) {
        QCOMPARE(small->channelNames(), expected.channelNames());
        for (std::size_t k = 0; k < expected.pulses.size(); ++k)
            QVERIFY(small->pulses[k].edges_s == expected.pulses[k].edges_s);
    }
    if (!expectedError.empty())
        return;
    QCOMPARE(got.channelNames(), expected.channelNames());
    QCOMPARE(got.metadata.entries().size(), expected.metadata.entries().size());
    for (std::size_t k = 0; k < expected.metadata.entries().size(); ++k) {
        QCOMPARE(got.metadata.entries()[k].key, expected.metadata.entries()[k].key);
        QCOMPARE(got.metadata.entries()[k].value, expected.metadata.entries()[k].value);
    }
    QCOMPARE(got.sourceFile(), expected.sourceFile());
    QVERIFY(got.time_s == expected.time_s);
    QCOMPARE(got.sampled.size(), expected.sampled.size());
    for (std::size_t k = 0; k < expected.sampled.size(); ++k)
        QVERIFY(got.sampled[k].values == expected.sampled[k].values);
    QCOMPARE(got.pulses.size(), expected.pulses.size());
    for (std::size_t k = 0; k < expected.pulses.size(); ++k) {
        QCOMPARE(got.pulses[k].name, expected.pulses[k].name);
        QVERIFY(got.pulses[k].edges_s == expected.pulses[k].edges_s);
    }
}

QTEST_GUILESS_MAIN(TestRunCsv)
#include "tst_runcsv.moc"
