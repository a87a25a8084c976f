// Translations: the embedded Japanese catalogue loads and translates known strings of the
// widgets and the application; English falls back to the source strings.
#include "Translations.h"

#include <QApplication>
#include <QTest>
#include <QTranslator>

class TestTranslations : public QObject
{
    Q_OBJECT

private slots:
    void japaneseCatalogueIsEmbeddedAndComplete()
    {
        QTranslator ja;
        QVERIFY(ja.load(QStringLiteral(":/i18n/torsionbench_ja.qm")));
        QCOMPARE(ja.translate("torsion::app::PlotArea", "Waveform"), QStringLiteral("波形"));
        QCOMPARE(ja.translate("torsion::widgets::WaveformView", "Time [s]"),
                 QStringLiteral("時間 [s]"));
        QCOMPARE(ja.translate("torsion::app::MainWindow", "&File"), QStringLiteral("ファイル(&F)"));
        QVERIFY(ja.translate("torsion::widgets::DynamicCharacteristicsView",
                             "Torsional stiffness k [N m/rad]")
                    .contains(QStringLiteral("ねじり剛性")));
    }

    void installFollowsTheOverride()
    {
        QCOMPARE(torsion::app::installTranslations(*qApp, QStringLiteral("ja")),
                 QStringLiteral("ja"));
        QCOMPARE(QCoreApplication::translate("torsion::app::PlotArea", "Order map"),
                 QStringLiteral("次数マップ"));
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
