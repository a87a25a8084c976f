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
};

QTEST_GUILESS_MAIN(TestSettings)
#include "tst_settings.moc"
