// RunCache: a run is read from its file once, whoever asks (threads asking together share one
// read), a failed read is not kept, a stop before the read reads nothing; the document opens a
// run file without reading it on the GUI thread and takes the entry's metadata from the read.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "RunCache.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>

#include <QSignalSpy>
#include <QtConcurrent>
#include <QTemporaryDir>
#include <QTest>

#include <set>

using namespace torsion;

class TestRunCache : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_campaign = test::writeSmallCampaign(m_dir.filePath(QStringLiteral("c")));
        QVERIFY(!m_campaign.isEmpty());
    }

    void readsOnceAndSharesTheData()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const std::shared_ptr<app::RunCache> cache = doc.runCache();
        QCOMPARE(cache->reads(), 0);
        QVERIFY(!doc.loadedRun(0));
        const app::LoadedRun first = cache->load(doc.runSource(0));
        const app::LoadedRun again = cache->load(doc.runSource(0));
        QCOMPARE(cache->reads(), 1);
        QCOMPARE(again.run.get(), first.run.get()); // the same data, not a copy
        QCOMPARE(doc.loadedRun(0).get(), first.run.get());
        // What was read is what the file holds (an independent read).
        const core::Run direct = core::loadRunFile(doc.runPath(0)).run;
        QCOMPARE(first.run->pulses.size(), direct.pulses.size());
        QCOMPARE(first.run->pulses.front().edges_s, direct.pulses.front().edges_s);
        QVERIFY(!doc.loadedRun(1));
    }

    void concurrentCallersShareOneRead()
    {
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        const std::shared_ptr<app::RunCache> cache = doc.runCache();
        const app::RunSource source = doc.runSource(1);
        QList<int> callers{0, 1, 2, 3, 4, 5};
        const QList<const core::Run *> runs = QtConcurrent::blockingMapped(
            callers, [&](int) -> const core::Run * { return cache->load(source).run.get(); });
        QCOMPARE(cache->reads(), 1);
        QCOMPARE(std::set<const core::Run *>(runs.begin(), runs.end()).size(), size_t(1));
    }

    void failedReadIsNotKeptAndStopReadsNothing()
    {
        app::RunCache cache;
        const app::RunSource missing{m_dir.filePath(QStringLiteral("nope.csv")), std::nullopt, {}};
        QVERIFY_THROWS_EXCEPTION(core::InputError, (void)cache.load(missing));
        QVERIFY_THROWS_EXCEPTION(core::InputError, (void)cache.load(missing));
        QCOMPARE(cache.reads(), 2); // tried again: nothing was kept
        QVERIFY(!cache.find(missing));

        std::stop_source stop;
        stop.request_stop();
        app::CampaignDocument doc;
        doc.openCampaign(m_campaign);
        QVERIFY_THROWS_EXCEPTION(core::AnalysisCancelled,
                                 (void)cache.load(doc.runSource(0), stop.get_token()));
        QCOMPARE(cache.reads(), 2);
    }

    void keyNamesFileAndProfile()
    {
        app::RunSource a{QStringLiteral("/x/run.csv"), std::nullopt, {}};
        app::RunSource b = a;
        b.profilePath = QStringLiteral("/x/p.json");
        QVERIFY(app::RunCache::keyOf(a) != app::RunCache::keyOf(b));
        app::RunSource c = a;
        c.profile = core::ImportProfile{};
        QVERIFY(app::RunCache::keyOf(a) != app::RunCache::keyOf(c));
        QCOMPARE(app::RunCache::keyOf(a), app::RunCache::keyOf(app::RunSource(a)));
    }

    void openingARunFileReadsItOffTheGuiThread()
    {
        app::CampaignDocument campaign;
        campaign.openCampaign(m_campaign);
        const QString file = campaign.runPath(1);
        const std::string ring = campaign.run(1).ring;
        QVERIFY(!ring.empty());

        app::CampaignDocument doc;
        QSignalSpy described(&doc, &app::CampaignDocument::runChanged);
        doc.openRun(file);
        QCOMPARE(doc.runCount(), 1);
        QCOMPARE(doc.runCache()->reads(), 0); // opening read nothing
        QVERIFY(doc.run(0).ring.empty());     // known once the file is read
        // The views' task reads it on a worker thread; the entry then names ring and fluid.
        QFuture<void> read = QtConcurrent::run(
            [cache = doc.runCache(), source = doc.runSource(0)] { (void)cache->load(source); });
        read.waitForFinished();
        QVERIFY(described.wait(5000));
        QCOMPARE(doc.runCache()->reads(), 1);
        QCOMPARE(doc.run(0).ring, ring);
        QCOMPARE(doc.run(0).fluid, campaign.run(1).fluid);
        QCOMPARE(doc.run(0).series, campaign.run(1).series);

        QVERIFY_THROWS_EXCEPTION(core::InputError,
                                 doc.openRun(m_dir.filePath(QStringLiteral("missing.csv"))));
        QCOMPARE(doc.run(0).ring, ring); // unchanged
    }
};

QTEST_GUILESS_MAIN(TestRunCache)
#include "tst_runcache.moc"
