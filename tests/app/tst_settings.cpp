// Settings: defaults, round trips, recent-file list rules, corrupt values fall back.
#include "Settings.h"

#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using torsion::app::Settings;
using torsion::widgets::ExportOptions;

class TestSettings : public QObject
{
    Q_OBJECT

private slots:
    void defaultsAndRoundTrip()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("s.ini"));
        {
            Settings s(file);
            QVERIFY(s.recentFiles().isEmpty());
            QCOMPARE(s.language(), QString());
            QCOMPARE(s.lastExportOptions().format, QStringLiteral("png"));
            QCOMPARE(s.lastExportOptions().dpi, 300);
            QCOMPARE(s.lastExportOptions().size_mm.width(), 90.0);
            QVERIFY(s.logColourScale());
            ExportOptions o = ExportOptions::preset(ExportOptions::SizePreset::DoubleColumn,
                                                    QStringLiteral("pdf"), 600);
            s.setLastExportOptions(o);
            s.setLanguage(QStringLiteral("ja"));
            s.setWindowGeometry(QByteArray("geometry"));
            s.setLogColourScale(false);
        }
        Settings s(file);
        QCOMPARE(s.lastExportOptions().format, QStringLiteral("pdf"));
        QCOMPARE(s.lastExportOptions().dpi, 600);
        QCOMPARE(s.lastExportOptions().size_mm.width(), 190.0);
        QCOMPARE(s.language(), QStringLiteral("ja"));
        QCOMPARE(s.windowGeometry(), QByteArray("geometry"));
        QVERIFY(!s.logColourScale());
    }

    void recentFilesAreMostRecentFirstAndBounded()
    {
        QTemporaryDir dir;
        Settings s(dir.filePath(QStringLiteral("s.ini")));
        for (int i = 0; i < 12; ++i)
            s.addRecentFile(QStringLiteral("/data/run%1.csv").arg(i));
        s.addRecentFile(QStringLiteral("/data/run5.csv"));
        const QStringList files = s.recentFiles();
        QCOMPARE(files.size(), Settings::maxRecentFiles);
        QCOMPARE(files.front(), QStringLiteral("/data/run5.csv"));
        QCOMPARE(files.count(QStringLiteral("/data/run5.csv")), 1);
        QCOMPARE(files[1], QStringLiteral("/data/run11.csv"));
    }

    void corruptExportOptionsFallBack()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("s.ini"));
        {
            QSettings raw(file, QSettings::IniFormat);
            raw.setValue(QStringLiteral("export/format"), QStringLiteral("bmp"));
            raw.setValue(QStringLiteral("export/dpi"), -5);
        }
        Settings s(file);
        QCOMPARE(s.lastExportOptions().format, QStringLiteral("png"));
        QCOMPARE(s.lastExportOptions().dpi, 300);
    }

    void autosaveAndLargeFileLimits_data()
    {
        QTest::addColumn<QVariant>("storedInterval");
        QTest::addColumn<QVariant>("storedLimit");
        QTest::addColumn<int>("interval_s");
        QTest::addColumn<qint64>("limit_MiB");
        QTest::newRow("defaults") << QVariant() << QVariant() << 60 << qint64(512);
        QTest::newRow("disabled") << QVariant(0) << QVariant(0) << 0 << qint64(0);
        QTest::newRow("custom") << QVariant(15) << QVariant(2048) << 15 << qint64(2048);
        QTest::newRow("negative") << QVariant(-3) << QVariant(-1) << 60 << qint64(512);
        QTest::newRow("garbage") << QVariant(QStringLiteral("soon"))
                                 << QVariant(QStringLiteral("big")) << 60 << qint64(512);
    }

    void autosaveAndLargeFileLimits()
    {
        QFETCH(QVariant, storedInterval);
        QFETCH(QVariant, storedLimit);
        QFETCH(int, interval_s);
        QFETCH(qint64, limit_MiB);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("s.ini"));
        {
            QSettings raw(file, QSettings::IniFormat);
            if (storedInterval.isValid())
                raw.setValue(QStringLiteral("files/autosaveInterval_s"), storedInterval);
            if (storedLimit.isValid())
                raw.setValue(QStringLiteral("files/largeFileThreshold_MiB"), storedLimit);
        }
        Settings s(file);
        QCOMPARE(s.autosaveInterval_s(), interval_s);
        QCOMPARE(s.largeFileThreshold_MiB(), limit_MiB);
        s.setAutosaveInterval_s(7);
        s.setLargeFileThreshold_MiB(3);
        QCOMPARE(Settings(file).autosaveInterval_s(), 7);
        QCOMPARE(Settings(file).largeFileThreshold_MiB(), qint64(3));
    }

    void displayUnitsPersist()
    {
        using torsion::widgets::DisplayUnits;
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("s.ini"));
        QCOMPARE(Settings(file).displayUnits(), DisplayUnits{}); // SI by default
        const DisplayUnits chosen{DisplayUnits::Angle::Degree, DisplayUnits::Speed::Hertz,
                                  DisplayUnits::Frequency::CyclesPerMinute};
        Settings(file).setDisplayUnits(chosen);
        QCOMPARE(Settings(file).displayUnits(), chosen);
        {
            QSettings raw(file, QSettings::IniFormat);
            QCOMPARE(raw.value(QStringLiteral("plots/angleUnit")).toString(),
                     QStringLiteral("deg"));
            QCOMPARE(raw.value(QStringLiteral("plots/speedUnit")).toString(), QStringLiteral("Hz"));
            QCOMPARE(raw.value(QStringLiteral("plots/frequencyUnit")).toString(),
                     QStringLiteral("cpm"));
            raw.setValue(QStringLiteral("plots/angleUnit"), QStringLiteral("gradians"));
        }
        // An unknown stored unit reads as SI, the others stay.
        const DisplayUnits read = Settings(file).displayUnits();
        QCOMPARE(read.angle, DisplayUnits::Angle::Radian);
        QCOMPARE(read.speed, DisplayUnits::Speed::Hertz);
        QCOMPARE(read.frequency, DisplayUnits::Frequency::CyclesPerMinute);
    }
};

QTEST_GUILESS_MAIN(TestSettings)
#include "tst_settings.moc"
