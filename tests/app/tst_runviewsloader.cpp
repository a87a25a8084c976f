// loadRunViews on a run CSV pulse file at or above the streaming size (lowered here): analysed
// from its file (core::analyseRunFile), never loaded whole into the run cache, and the views get
// the same waveform (the same samples, the same pyramids, the same picture), tracks and grids as
// the whole-run path; the entry of a run file opened alone is still described from its metadata,
// a run shown again is not read, and a stop cancels the streamed analysis.
#include "AppTestSupport.h"

#include "../widgets/PlotTestSupport.h"
#include "CampaignDocument.h"
#include "RunCache.h"
#include "RunViewsLoader.h"

#include <torsion/core/analysis/RunFileAnalysis.h>
#include <torsion/widgets/LevelOfDetailSeries.h>
#include <torsion/widgets/WaveformView.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <limits>
#include <random>

using namespace torsion;

namespace {

bool sameBits(const widgets::SharedVector &a, const widgets::SharedVector &b)
{
    return a && b && a->size() == b->size() && !a->empty() &&
           std::memcmp(a->data(), b->data(), a->size() * sizeof(double)) == 0;
}

bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// The pyramids answer alike over ranges of every size.
bool samePyramids(const widgets::LevelOfDetailPyramid &a, const widgets::LevelOfDetailPyramid &b,
                  size_t n)
{
    std::mt19937_64 rng(3);
    for (int k = 0; k < 2000; ++k) {
        size_t i = size_t(rng() % n), j = size_t(rng() % n);
        if (i > j)
            std::swap(i, j);
        if (a.rangeMinMax(i, j) != b.rangeMinMax(i, j))
            return false;
    }
    return true;
}

QImage drawn(const widgets::WaveformData &data)
{
    widgets::WaveformView view;
    view.setData(data);
    view.resize(900, 600);
    view.show();
    QApplication::processEvents();
    return view.grab().toImage();
}

} // namespace

class TestRunViewsLoader : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_run;
    std::string m_ring;

    /// The views of the run file opened alone, streamed from `streamFrom_bytes` on.
    app::RunViews views(app::CampaignDocument &doc, qint64 streamFrom_bytes,
                        std::stop_token stop = {})
    {
        app::RunViewsRequest request = app::runViewsRequest(doc, 0);
        request.streamFrom_bytes = streamFrom_bytes;
        return app::loadRunViews(request, *doc.runCache(), {}, stop);
    }

private slots:
    void initTestCase()
    {
        test::setUpDeterministicRendering();
        QVERIFY(m_dir.isValid());
        app::CampaignDocument campaign;
        campaign.openCampaign(test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")), 1));
        m_run = campaign.runPath(0);
        m_ring = campaign.run(0).ring;
        QVERIFY(!m_ring.empty());
    }

    void streamedViewsEqualTheWholeRunsViews()
    {
        app::CampaignDocument whole;
        whole.openRun(m_run);
        const app::RunViews w = views(whole, std::numeric_limits<qint64>::max());
        QCOMPARE(whole.runCache()->reads(), 1);

        app::CampaignDocument doc;
        QSignalSpy described(&doc, &app::CampaignDocument::runChanged);
        doc.openRun(m_run);
        const app::RunViews s = views(doc, 0);
        // Analysed from the file: nothing read whole, nothing of the run kept but its result
        // and metadata.
        const std::shared_ptr<app::RunCache> cache = doc.runCache();
        QCOMPARE(cache->reads(), 0);
        QVERIFY(!cache->find(doc.runSource(0)));
        QCOMPARE(cache->result(doc.runSource(0)).get(), s.result.get());
        QVERIFY(cache->metadata(doc.runSource(0)));

        QVERIFY(w.waveform.time_s && w.waveform.time_s->size() > 10000);
        QVERIFY(sameBits(s.waveform.time_s, w.waveform.time_s));
        QVERIFY(s.waveform.crankAngle_deg && w.waveform.crankAngle_deg);
        QVERIFY(*s.waveform.crankAngle_deg == *w.waveform.crankAngle_deg);
        QVERIFY(sameBits(s.waveform.casing_rad, w.waveform.casing_rad));
        QVERIFY(sameBits(s.waveform.ring_rad, w.waveform.ring_rad));
        QCOMPARE(s.waveform.cycleMeanRemoved, w.waveform.cycleMeanRemoved);
        // The pyramids were built while the waveform grew, for the result's own vectors.
        QVERIFY(s.waveform.casingPyramid && s.waveform.ringPyramid);
        QCOMPARE(s.waveform.casingPyramid->y().get(), s.waveform.casing_rad.get());
        QCOMPARE(s.waveform.ringPyramid->y().get(), s.waveform.ring_rad.get());
        const size_t n = s.waveform.time_s->size();
        QVERIFY(samePyramids(*s.waveform.casingPyramid, *w.waveform.casingPyramid, n));
        QVERIFY(samePyramids(*s.waveform.ringPyramid, *w.waveform.ringPyramid, n));
        // The other views too.
        QCOMPARE(s.tracks.tracks.size(), w.tracks.tracks.size());
        for (size_t k = 0; k < s.tracks.tracks.size(); ++k)
            QVERIFY(sameBits(s.tracks.tracks[k].casingAmplitude_rad,
                             w.tracks.tracks[k].casingAmplitude_rad));
        QVERIFY(sameBits(s.orderMap.amplitude, w.orderMap.amplitude));
        QVERIFY(sameBits(s.campbell.amplitude, w.campbell.amplitude));
        QCOMPARE(s.warnings, w.warnings);
        // The same picture (and one with curves in it).
        const QImage picture = drawn(s.waveform);
        QCOMPARE(picture, drawn(w.waveform));
        QVERIFY(picture != drawn(widgets::WaveformData{}));

        // The entry is described from the metadata, as from a read.
        QVERIFY(described.count() > 0 || described.wait(5000));
        QCOMPARE(doc.run(0).ring, m_ring);
        QCOMPARE(doc.run(0).ring, whole.run(0).ring);
        QCOMPARE(doc.run(0).fluid, whole.run(0).fluid);

        // Shown again: the kept result, still no read.
        const app::RunViews again = views(doc, 0);
        QCOMPARE(again.result.get(), s.result.get());
        QCOMPARE(cache->reads(), 0);
    }

    void aStopCancelsTheStreamedAnalysis()
    {
        app::CampaignDocument doc;
        doc.openRun(m_run);
        std::stop_source stop;
        stop.request_stop();
        QVERIFY_THROWS_EXCEPTION(core::AnalysisCancelled, (void)views(doc, 0, stop.get_token()));
        QVERIFY(!doc.runCache()->result(doc.runSource(0)));
        QCOMPARE(doc.runCache()->reads(), 0);
    }

    void theSizeComesFromCoreOrTheEnvironment()
    {
        app::CampaignDocument doc;
        doc.openRun(m_run);
        qunsetenv("TORSIONBENCH_STREAM_FROM_BYTES");
        QCOMPARE(app::runViewsRequest(doc, 0).streamFrom_bytes, core::kStreamFrom_bytes);
        qputenv("TORSIONBENCH_STREAM_FROM_BYTES", "1000");
        QCOMPARE(app::runViewsRequest(doc, 0).streamFrom_bytes, qint64(1000));
        qputenv("TORSIONBENCH_STREAM_FROM_BYTES", "lots");
        QCOMPARE(app::runViewsRequest(doc, 0).streamFrom_bytes, core::kStreamFrom_bytes);
        qunsetenv("TORSIONBENCH_STREAM_FROM_BYTES");
    }
};

QTEST_MAIN(TestRunViewsLoader)
#include "tst_runviewsloader.moc"
