// A pulse run CSV read block by block (PulseCsvReader) against readRunCsv: the same edges, the
// same errors with file and line; and the decoder's first two passes fed from the blocks give
// what decodePulses gives on the whole record.

#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/PulseDecoder.h>
#include <torsion/core/signal/PulseGeometryPass.h>
#include <torsion/core/signal/PulseRepairPass.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "StreamTestSupport.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <stop_token>
#include <string>
#include <vector>

using namespace torsion::core;

namespace {

using torsion::test::errorOf;
using torsion::test::readText;
using torsion::test::runUp;
using torsion::test::sameBits;
using torsion::test::writeText;

/// A few seconds of a casing and a ring tape (120 stripes), one casing edge dropped.
Run syntheticRun()
{
    SyntheticTapeOptions o;
    o.stripesPerRevolution = 120;
    o.buttJointError = 0.3;
    o.stripeWidthStd = 0.003;
    o.timingJitter_s = 5e-9;
    Run run;
    run.metadata.set("pulses_per_rev_casing", "120", 0);
    run.metadata.set("pulses_per_rev_ring", "120", 0);
    std::vector<double> casing = synthesizePulses(runUp(3.0), 0.0, 3.0, o).edges_s;
    casing.erase(casing.begin() + 4321);
    o.seed = 2;
    run.pulses.push_back({"casing", casing});
    run.pulses.push_back({"ring", synthesizePulses(runUp(3.0), 1e-5, 3.0, o).edges_s});
    return run;
}

/// Every edge of every channel read through the reader.
std::vector<std::vector<double>> readAll(PulseCsvReader &reader)
{
    std::vector<std::vector<double>> all, block;
    while (reader.next(block)) {
        all.resize(block.size());
        for (std::size_t k = 0; k < block.size(); ++k)
            all[k].insert(all[k].end(), block[k].begin(), block[k].end());
    }
    return all;
}

} // namespace

class TestPulseCsvReader : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_path = m_dir.filePath("run.csv");
        writeRunCsv(syntheticRun(), m_path);
    }

    void blocksGiveTheFileEdges_data()
    {
        QTest::addColumn<int>("blockBytes");
        QTest::addColumn<int>("threads");
        QTest::newRow("4 KiB") << 4096 << 1;
        QTest::newRow("64 KiB") << 65536 << 1;
        QTest::newRow("default") << 0 << 1;
        // Parsed ahead on workers: blocks far smaller than a line's worth of a run (seams in
        // every few rows), blocks of many rows, more workers than cores.
        QTest::newRow("40 B, 2 threads") << 40 << 2;
        QTest::newRow("4 KiB, 2 threads") << 4096 << 2;
        QTest::newRow("4 KiB, 5 threads") << 4096 << 5;
        QTest::newRow("default, 2 threads") << 0 << 2;
    }
    void blocksGiveTheFileEdges()
    {
        QFETCH(int, blockBytes);
        QFETCH(int, threads);
        const Run whole = readRunCsv(m_path);
        QVERIFY(PulseCsvReader::isPulseCsv(m_path));
        PulseCsvReader reader =
            blockBytes > 0 ? PulseCsvReader(m_path, static_cast<std::size_t>(blockBytes), threads)
                           : PulseCsvReader(m_path, std::size_t(4) << 20, threads);
        QCOMPARE(reader.metadata().entries().size(), whole.metadata.entries().size());
        QCOMPARE(reader.metadata().sourceFile(), whole.sourceFile());
        const std::vector<std::vector<double>> edges = readAll(reader);
        QCOMPARE(reader.channels(), (std::vector<std::string>{"casing", "ring"}));
        QCOMPARE(edges.size(), whole.pulses.size());
        for (std::size_t k = 0; k < edges.size(); ++k)
            QVERIFY(sameBits(edges[k], whole.pulses[k].edges_s));
    }

    void badLinesAreReportedAsReadRunCsvDoes_data()
    {
        QTest::addColumn<QString>("replace");
        QTest::addColumn<QString>("with");
        QTest::newRow("decimal comma") << "ring,1.5"
                                       << "ring,1,5";
        QTest::newRow("not a number") << "casing,2."
                                      << "casing,x2.";
        QTest::newRow("time going back") << "ring,2."
                                         << "ring,0.5\nring,2.";
        QTest::newRow("lone carriage return") << "casing,2.5"
                                              << "casing,2.5\rcasing,2.6";
        QTest::newRow("lone carriage return in a comment row") << "casing,2.5"
                                                               << "# a note\rcasing,2.5";
        QTest::newRow("lone carriage return after a bad number")
            << "casing,2.5"
            << "casing,x2.5\ncasing,2.6\n# many rows on\ncasing,2.7\rcasing,2.8";
        QTest::newRow("too few edges") << "channel,edge_s\n"
                                       << "channel,edge_s\ntacho,0.1\n";
        QTest::newRow("duplicated time") << "casing,2."
                                         << "casing,2\ncasing,2\ncasing,2.";
    }
    void badLinesAreReportedAsReadRunCsvDoes()
    {
        QFETCH(QString, replace);
        QFETCH(QString, with);
        // 40-byte blocks on two workers: nearly every row is the first of its block, so a time
        // going back or a duplicate is found when a block is carried on from the one before.
        for (const auto &[blockBytes, threads] : {std::pair{4096, 1}, {4096, 2}, {40, 2}}) {
            reportsAsReadRunCsv(replace, with, static_cast<std::size_t>(blockBytes), threads);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void rowCountsAreTheEdges_data()
    {
        QTest::addColumn<int>("blockBytes");
        QTest::addColumn<int>("threads");
        QTest::newRow("default") << 0 << 1;
        QTest::newRow("7 B, 1 thread") << 7 << 1;
        QTest::newRow("7 B, 3 threads") << 7 << 3;
        QTest::newRow("4 KiB, 2 threads") << 4096 << 2;
        QTest::newRow("100 KiB, 2 threads") << 100 * 1024 << 2;
    }
    void rowCountsAreTheEdges()
    {
        QFETCH(int, blockBytes);
        QFETCH(int, threads);
        const Run whole = readRunCsv(m_path);
        const std::vector<std::uint64_t> counts = PulseCsvReader::countRows(
            m_path, {"ring", "casing", "tacho"}, threads,
            blockBytes > 0 ? static_cast<std::size_t>(blockBytes) : std::size_t(4) << 20);
        QCOMPARE(counts.size(), std::size_t(3));
        QCOMPARE(counts[0], whole.pulseChannel("ring")->edges_s.size());
        QCOMPARE(counts[1], whole.pulseChannel("casing")->edges_s.size());
        QCOMPARE(counts[2], std::uint64_t(0));
        // A comment line, a blank line and a row that only starts like a channel are not rows.
        const QString other = m_dir.filePath("counted.csv");
        QVERIFY(writeText(other, "# pulses_per_rev_casing: 1\nchannel,edge_s\ncasing,1\n"
                                 "# casing,2\n\ncasings,3\ncasing,4"));
        QCOMPARE(PulseCsvReader::countRows(other, {"casing"}, threads,
                                           static_cast<std::size_t>(std::max(blockBytes, 1))),
                 (std::vector<std::uint64_t>{2}));
        QVERIFY_THROWS_EXCEPTION(
            InputError, (void)PulseCsvReader::countRows(m_dir.filePath("missing.csv"), {"casing"}));
        // A stop request ends the count between blocks (here before the first).
        std::stop_source stop;
        stop.request_stop();
        QCOMPARE(
            PulseCsvReader::countRows(m_path, {"ring", "casing"}, threads, 4096, stop.get_token()),
            (std::vector<std::uint64_t>{0, 0}));
    }

private:
    /// The file with `replace` (its first occurrence past a third of the file) replaced by
    /// `with`, read through the reader in blocks of `blockBytes` on `threads`: the same message
    /// as readRunCsv().
    void reportsAsReadRunCsv(const QString &replace, const QString &with, std::size_t blockBytes,
                             int threads)
    {
        std::string text = readText(m_path);
        const std::size_t at = text.find(replace.toStdString(), text.size() / 3);
        const std::size_t head = text.find(replace.toStdString());
        const std::size_t where = replace.startsWith("channel") ? head : at;
        QVERIFY(where != std::string::npos);
        text.replace(where, static_cast<std::size_t>(replace.size()), with.toStdString());
        const QString bad = m_dir.filePath("bad.csv");
        QVERIFY(writeText(bad, text));
        const std::string expected = errorOf([&] { (void)readRunCsv(bad); });
        QVERIFY(!expected.empty());
        const std::string streamed = errorOf([&] {
            PulseCsvReader reader(bad, blockBytes, threads);
            (void)readAll(reader);
        });
        QCOMPARE(streamed, expected);
        QVERIFY2(expected.find("bad.csv") != std::string::npos, expected.c_str());
    }

private slots:
    void notAPulseFile()
    {
        const QString sampled = m_dir.filePath("sampled.csv");
        QVERIFY(writeText(sampled, "time_s,casing_rad\n0,0\n1,0\n"));
        QVERIFY(!PulseCsvReader::isPulseCsv(sampled));
        QVERIFY_THROWS_EXCEPTION(InputError, PulseCsvReader reader(sampled));
        QVERIFY(!PulseCsvReader::isPulseCsv(m_dir.filePath("missing.csv")));
    }

    void decodingPassesFromBlocksEqualDecodePulses()
    {
        // Pass 1 (repairs) and pass 2 (joint, geometry) over the file read twice in blocks.
        const Run whole = readRunCsv(m_path);
        for (std::size_t k = 0; k < whole.pulses.size(); ++k) {
            PulseDecoderOptions o;
            o.stripesPerRevolution = 120;
            const PulseDecodeResult expected = decodePulses(whole.pulses[k].edges_s, o);
            PulseRepairPass repair(o, 0);
            {
                PulseCsvReader reader(m_path, 8192);
                std::vector<std::vector<double>> block;
                while (reader.next(block))
                    if (k < block.size()) {
                        repair.push(block[k]);
                        repair.repaired().clear();
                    }
            }
            repair.finish();
            PulseRepairPass again(o, repair.summary().rawEdges);
            PulseGeometryPass geometry(o, repair.summary());
            std::vector<double> train;
            {
                PulseCsvReader reader(m_path, 8192);
                std::vector<std::vector<double>> block;
                while (reader.next(block)) {
                    if (k >= block.size())
                        continue;
                    again.push(block[k]);
                    geometry.push(again.repaired());
                    train.insert(train.end(), again.repaired().begin(), again.repaired().end());
                    again.repaired().clear();
                }
            }
            again.finish();
            geometry.push(again.repaired());
            train.insert(train.end(), again.repaired().begin(), again.repaired().end());
            geometry.finish();
            QVERIFY(geometry.complete());
            QVERIFY(sameBits(train, expected.track.time_s));
            const PulseDecodeResult r = geometry.result();
            QCOMPARE(r.missingEdgesInserted, k == 0 ? 1 : 0);
            QVERIFY(sameBits(r.geometry.width_rad, expected.geometry.width_rad));
            QCOMPARE(r.revolutions, expected.revolutions);
            QCOMPARE(r.track.warnings.size(), expected.track.warnings.size());
        }
    }

private:
    QTemporaryDir m_dir;
    QString m_path;
};

QTEST_GUILESS_MAIN(TestPulseCsvReader)
#include "tst_pulsecsvreader.moc"
