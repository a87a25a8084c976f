// The order tracks of a run CSV pulse file streamed in three passes (analyseRunFile) against
// analyseRun(readRunCsv(file)): the same tracks, maps, identification, grids and warnings bit for
// bit, and the same errors; files it does not stream are left to analyseRun.

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/signal/SyntheticPulses.h>

#include "ScopedEnvironment.h"
#include "StreamTestSupport.h"
#include "TestCompare.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numbers>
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

/// Casing and ring at 360 stripes: `casing` seed 1, joint 0.3; `ring` as given.
Run runUpRun(double duration_s, std::uint64_t ringSeed, double ringJoint, bool dropEdge)
{
    SyntheticTapeOptions o;
    o.stripesPerRevolution = 360;
    o.buttJointError = 0.3;
    o.stripeWidthStd = 0.002;
    o.timingJitter_s = 5e-9;
    Run run;
    run.metadata.set("pulses_per_rev_casing", "360", 0);
    run.metadata.set("pulses_per_rev_ring", "360", 0);
    run.metadata.set("ring_inertia_kg_m2", "0.03", 0);
    std::vector<double> casing =
        synthesizePulses(runUp(duration_s, 1e-3, 0.0), 0.0, duration_s, o).edges_s;
    if (dropEdge)
        casing.erase(casing.begin() + 50001);
    o.seed = ringSeed;
    o.buttJointError = ringJoint;
    run.pulses.push_back({"casing", casing});
    run.pulses.push_back(
        {"ring", synthesizePulses(runUp(duration_s, 1.1e-3, -0.1), 0.002, duration_s, o).edges_s});
    return run;
}

/// Six seconds of a 1000 -> 3000 r/min run-up, casing and ring at 360 stripes, a dropped casing
/// edge and a tacho.
Run syntheticRun()
{
    Run run = runUpRun(6.0, 2, -0.2, true);
    SyntheticTapeOptions tacho;
    tacho.stripesPerRevolution = 4;
    run.pulses.push_back(
        {"tacho", synthesizePulses(runUp(6.0, 0.0, 0.0), 0.0, 6.0, tacho).edges_s});
    return run;
}

/// A run-up of `duration_s` seconds, casing and ring at 360 stripes (the ring starting 2 ms
/// later), no tacho.
Run runUpOf(double duration_s)
{
    return runUpRun(duration_s, 3, 0.3, false);
}

/// What `track` asks (no harmonics), with the identification and the maps or without.
RunOutputs tracksWith(bool identify, bool maps)
{
    RunOutputs outputs;
    outputs.harmonics = false;
    outputs.identification = identify;
    outputs.requireIdentification = identify;
    outputs.orderMap = maps;
    outputs.campbell = maps;
    return outputs;
}

void compare(const RunResult &s, const RunResult &w)
{
    QCOMPARE(s.file, w.file);
    QCOMPARE(s.warnings, w.warnings);
    QCOMPARE(s.tracks.warnings, w.tracks.warnings);
    QCOMPARE(s.tracks.channels.size(), w.tracks.channels.size());
    for (std::size_t c = 0; c < s.tracks.channels.size(); ++c) {
        const ChannelTracks &a = s.tracks.channels[c], &b = w.tracks.channels[c];
        QCOMPARE(a.channel, b.channel);
        QCOMPARE(a.tracks.size(), b.tracks.size());
        for (std::size_t k = 0; k < a.tracks.size(); ++k) {
            QVERIFY(sameBits(a.tracks[k].order, b.tracks[k].order));
            QVERIFY(sameBits(a.tracks[k].speed_rpm, b.tracks[k].speed_rpm));
            QVERIFY(sameBits(a.tracks[k].amplitude_rad, b.tracks[k].amplitude_rad));
            QVERIFY(sameBits(a.tracks[k].phase_rad, b.tracks[k].phase_rad));
            QVERIFY(sameBits(a.tracks[k].amplitudeStdErr_rad, b.tracks[k].amplitudeStdErr_rad));
        }
        QVERIFY(sameBits(a.map.orders, b.map.orders));
        QVERIFY(sameBits(a.map.amplitude_rad, b.map.amplitude_rad));
        QVERIFY(sameBits(a.map.phase_rad, b.map.phase_rad));
        QVERIFY(sameBits(a.map.speed_rpm, b.map.speed_rpm));
    }
    QCOMPARE(s.identified.size(), w.identified.size());
    for (std::size_t k = 0; k < s.identified.size(); ++k) {
        QCOMPARE(s.identified[k].points.size(), w.identified[k].points.size());
        for (std::size_t b = 0; b < s.identified[k].points.size(); ++b) {
            const DamperPoint &p = s.identified[k].points[b], &q = w.identified[k].points[b];
            QVERIFY(sameBits(p.stiffness_Nm_per_rad, q.stiffness_Nm_per_rad));
            QVERIFY(sameBits(p.damping_Nms_per_rad, q.damping_Nms_per_rad));
            QVERIFY(sameBits(p.stiffnessStdErr_Nm_per_rad, q.stiffnessStdErr_Nm_per_rad));
            QCOMPARE(p.illConditioned, q.illConditioned);
            QCOMPARE(p.conditioningNote, q.conditioningNote);
        }
    }
    QCOMPARE(s.ringInertia.has_value(), w.ringInertia.has_value());
    QCOMPARE(s.peakBlock, w.peakBlock);
    QVERIFY(sameBits(s.orderMap.amplitude_rad, w.orderMap.amplitude_rad));
    QVERIFY(sameBits(s.campbell.amplitude_rad, w.campbell.amplitude_rad));
}

} // namespace

class TestRunFileAnalysis : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_path = m_dir.filePath("runup.csv");
        writeRunCsv(syntheticRun(), m_path);
    }

    void streamedEqualsLoaded_data()
    {
        QTest::addColumn<bool>("identify");
        QTest::addColumn<bool>("maps");
        QTest::addColumn<int>("threads");
        QTest::addColumn<bool>("scratch");
        QTest::newRow("tracks") << false << false << 1 << true;
        QTest::newRow("tracks, identification, order map and Campbell")
            << true << true << 1 << true;
        // The file parsed on the reader's workers (and the analysis on every core).
        QTest::newRow("tracks, every core") << false << false << 0 << true;
        // No temporary file can be made ($TMPDIR a file): the later passes read the text again.
        QTest::newRow("no scratch copy of the edges") << true << true << 1 << false;
        QTest::newRow("no scratch copy, every core") << false << false << 0 << false;
    }
    void streamedEqualsLoaded()
    {
        QFETCH(bool, identify);
        QFETCH(bool, maps);
        QFETCH(int, threads);
        QFETCH(bool, scratch);
        RunAnalysisSettings settings;
        settings.computeOrderMap = maps;
        const RunOutputs outputs = tracksWith(identify, maps);
        const RunResult loaded = analyseRun(readRunCsv(m_path), settings, outputs);
        AnalysisControl control;
        control.threads = threads;
        std::optional<torsion::test::ScopedEnvironment> noTemporaryFiles;
        if (!scratch)
            noTemporaryFiles.emplace("TMPDIR", m_path.toLocal8Bit());
        const std::optional<RunResult> streamed =
            analyseRunFile(m_path, settings, outputs, control);
        QVERIFY(streamed.has_value());
        QVERIFY(loaded.tracks.channels.at(0).tracks.at(0).speed_rpm.size() > 20);
        compare(*streamed, loaded);
        bool repaired = false;
        for (const std::string &w : streamed->warnings)
            repaired = repaired || w.find("missing edge") != std::string::npos;
        QVERIFY(repaired);
    }

    void handedRunEqualsKept_data()
    {
        QTest::addColumn<bool>("repaired");
        QTest::newRow("a dropped casing edge, a tacho") << true;
        QTest::newRow("nothing repaired") << false;
    }
    void handedRunEqualsKept()
    {
        // analyseRun(Run &&) lets the decoder take the edges (the CLI's way): the same result,
        // bit for bit, as the run kept; the run keeps its metadata and names, not its edges.
        QFETCH(bool, repaired);
        const Run run = repaired ? syntheticRun() : runUpOf(4.0);
        RunAnalysisSettings settings;
        settings.computeOrderMap = true;
        RunOutputs outputs = tracksWith(true, true);
        outputs.waveform = true;
        const RunResult kept = analyseRun(run, settings, outputs);
        Run handed = run;
        AnalysisControl control;
        control.threads = 0;
        const RunResult taken = analyseRun(std::move(handed), settings, outputs, control);
        compare(taken, kept);
        QVERIFY(sameBits(taken.waveform.casing_rad, kept.waveform.casing_rad));
        QVERIFY(sameBits(taken.waveform.ring_rad, kept.waveform.ring_rad));
        QVERIFY(sameBits(taken.waveform.time_s, kept.waveform.time_s));
        bool missing = false;
        for (const std::string &w : kept.warnings)
            missing = missing || w.find("missing edge") != std::string::npos;
        QCOMPARE(missing, repaired);
        // NOLINTNEXTLINE(bugprone-use-after-move): the documented state of a handed run
        QCOMPARE(handed.channelNames(), run.channelNames());
        for (const PulseChannel &c : handed.pulses)
            QVERIFY(c.edges_s.empty());
        QCOMPARE(handed.metadata.entries().size(), run.metadata.entries().size());
    }

    void streamedWaveformEqualsLoaded_data()
    {
        QTest::addColumn<double>("duration_s");
        QTest::addColumn<int>("samplesPerRevolution");
        QTest::addColumn<int>("expectedPerCycle");
        // The analysis' automatic density for order 12 is 256 a cycle, the waveform's 512
        // (order 24): the waveform resamples on its own. At 256 a revolution the analysis has
        // the waveform's density and the waveform takes its samples.
        // Under the 64 revolutions the repair pass holds back: every edge comes at its end.
        QTest::newRow("1.5 s, own resampling") << 1.5 << 0 << 512;
        QTest::newRow("2.5 s, own resampling") << 2.5 << 0 << 512;
        QTest::newRow("4 s, own resampling") << 4.0 << 0 << 512;
        QTest::newRow("9 s, own resampling") << 9.0 << 0 << 512;
        QTest::newRow("4 s, the analysis' samples") << 4.0 << 256 << 512;
        QTest::newRow("9 s, the analysis' samples") << 9.0 << 256 << 512;
        QTest::newRow("4 s, finer analysis") << 4.0 << 512 << 1024;
    }
    void streamedWaveformEqualsLoaded()
    {
        QFETCH(double, duration_s);
        QFETCH(int, samplesPerRevolution);
        QFETCH(int, expectedPerCycle);
        const QString path = m_dir.filePath(QString("wave%1.csv").arg(duration_s));
        if (!QFile::exists(path))
            writeRunCsv(runUpOf(duration_s), path);
        RunAnalysisSettings settings;
        settings.samplesPerRevolution = samplesPerRevolution;
        RunOutputs outputs; // what the GUI's run views ask
        outputs.harmonics = false;
        outputs.waveform = true;
        outputs.orderMap = true;
        outputs.campbell = true;
        const RunResult loaded = analyseRun(readRunCsv(path), settings, outputs);
        // The waveform as it grows: casing and ring by the same samples, appended only.
        std::vector<double> casing, ring;
        std::size_t calls = 0;
        bool inStep = true;
        AnalysisControl control;
        control.waveformGrown = [&](const RunWaveform &w) {
            ++calls;
            inStep = inStep && w.casing_rad.size() == w.ring_rad.size() &&
                     w.casing_rad.size() <= w.time_s.size() &&
                     w.time_s.size() <= w.casing_rad.size() + std::size_t(expectedPerCycle);
            casing.insert(casing.end(), w.casing_rad.begin() + std::ptrdiff_t(casing.size()),
                          w.casing_rad.end());
            ring.insert(ring.end(), w.ring_rad.begin() + std::ptrdiff_t(ring.size()),
                        w.ring_rad.end());
        };
        const std::optional<RunResult> streamed = analyseRunFile(path, settings, outputs, control);
        QVERIFY(streamed.has_value());
        compare(*streamed, loaded);
        const RunWaveform &s = streamed->waveform, &w = loaded.waveform;
        // Whole cycles of the expected density, from a cycle boundary.
        QVERIFY(w.time_s.size() >= std::size_t(2 * expectedPerCycle));
        QCOMPARE(w.time_s.size() % std::size_t(expectedPerCycle), std::size_t(0));
        TORSION_COMPARE_NEAR(w.crankAngle_rad(std::size_t(expectedPerCycle)) - w.crankAngle_rad(0),
                             4.0 * std::numbers::pi, 1e-9, 0.0);
        QVERIFY(sameBits(s.time_s, w.time_s));
        QVERIFY(sameBits(s.startAngle_rad, w.startAngle_rad));
        QVERIFY(sameBits(s.angleStep_rad, w.angleStep_rad));
        QVERIFY(sameBits(s.casing_rad, w.casing_rad));
        QVERIFY(sameBits(s.ring_rad, w.ring_rad));
        QCOMPARE(s.cycleMeanRemoved, w.cycleMeanRemoved);
        QVERIFY(calls >= 2); // while the file was read, and at its end
        QVERIFY(inStep);
        QVERIFY(sameBits(casing, w.casing_rad));
        QVERIFY(sameBits(ring, w.ring_rad));
    }

    void stopsWhileTheWaveformGrows()
    {
        // Thirty seconds: several blocks of the reader, the waveform grows after the first.
        const QString path = m_dir.filePath("long.csv");
        writeRunCsv(runUpOf(30.0), path);
        std::stop_source stop;
        AnalysisControl control;
        control.stop = stop.get_token();
        std::size_t calls = 0;
        bool complete = false;
        control.waveformGrown = [&](const RunWaveform &w) {
            ++calls;
            complete = w.casing_rad.size() == w.time_s.size();
            stop.request_stop();
        };
        RunOutputs outputs;
        outputs.harmonics = false;
        outputs.waveform = true;
        QVERIFY_THROWS_EXCEPTION(AnalysisCancelled,
                                 (void)analyseRunFile(path, {}, outputs, control));
        QCOMPARE(calls, std::size_t(1)); // it stopped at the next block
        QVERIFY(!complete);
    }

    void sameErrors_data()
    {
        QTest::addColumn<QString>("replace");
        QTest::addColumn<QString>("with");
        QTest::newRow("bad line") << "ring,3."
                                  << "ring,3.x";
        QTest::newRow("no stripes of the ring") << "# pulses_per_rev_ring: 360\n"
                                                << "";
        QTest::newRow("unrepairable casing") << "casing,4."
                                             << "";
    }
    void sameErrors()
    {
        QFETCH(QString, replace);
        QFETCH(QString, with);
        std::string text = readText(m_path);
        const std::size_t at = text.find(replace.toStdString());
        QVERIFY(at != std::string::npos);
        if (replace.startsWith("casing") && with.isEmpty()) {
            // Moves that edge by 60 % of its interval: 1.6 + 0.4 stripes, which no repair
            // explains.
            const std::size_t end = text.find('\n', at);
            const double x = std::stod(text.substr(at + 7, end - at - 7));
            const std::size_t next = text.find("casing,", end);
            const double y = std::stod(text.substr(next + 7, text.find('\n', next) - next - 7));
            text.replace(at + 7, end - at - 7, std::to_string(x + 0.6 * (y - x)));
        } else {
            text.replace(at, static_cast<std::size_t>(replace.size()), with.toStdString());
        }
        const QString bad = m_dir.filePath("bad.csv");
        QVERIFY(writeText(bad, text));
        RunAnalysisSettings settings;
        RunOutputs outputs;
        outputs.harmonics = false;
        const std::string expected =
            errorOf([&] { (void)analyseRun(readRunCsv(bad), settings, outputs); });
        QVERIFY(!expected.empty());
        QCOMPARE(errorOf([&] { (void)analyseRunFile(bad, settings, outputs); }), expected);
    }

    void notStreamed()
    {
        RunAnalysisSettings settings;
        RunOutputs outputs; // harmonics asked
        QVERIFY(!analyseRunFile(m_path, settings, outputs).has_value());
        outputs.harmonics = false;
        settings.ringChannel = "damper"; // not in the file
        QVERIFY(!analyseRunFile(m_path, settings, outputs).has_value());
        const QString sampled = m_dir.filePath("sampled.csv");
        QVERIFY(writeText(sampled, "time_s,casing_rad\n0,0\n1,0\n"));
        settings.ringChannel = "ring";
        QVERIFY(!analyseRunFile(sampled, settings, outputs).has_value());
    }

private:
    QTemporaryDir m_dir;
    QString m_path;
};

QTEST_GUILESS_MAIN(TestRunFileAnalysis)
#include "tst_runfileanalysis.moc"
