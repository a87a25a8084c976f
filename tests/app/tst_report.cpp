// The campaign report (File > Export report, torsionbench --export-report): a multi-page vector
// PDF whose page count pdfinfo confirms, whose text (pdftotext, poppler-utils) holds the title
// page, the SYNTHETIC banner, every figure's caption, each ring's k/c table with the values the
// core's points give, the conditioning notes and the fluid-law fit; an unwritable target leaves
// nothing behind, and the binary writes the same report headless.
#include "AppTestSupport.h"

#include "CampaignDocument.h"
#include "CampaignReport.h"
#include "HeadlessExport.h"
#include "MainWindow.h"
#include "Settings.h"

#include <torsion/core/campaign/CampaignAnalysis.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace torsion;

namespace {

/// Output of a poppler tool on `pdf`; fails the test when the tool is missing.
QString poppler(const QString &tool, const QStringList &args)
{
    if (QStandardPaths::findExecutable(tool).isEmpty()) {
        QTest::qFail(qPrintable(tool + " not found: ./scripts/setup installs poppler-utils"),
                     __FILE__, __LINE__);
        return {};
    }
    QProcess p;
    p.start(tool, args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

int pdfPages(const QString &pdf)
{
    static const QRegularExpression pages(QStringLiteral("Pages:\\s+(\\d+)"));
    const QRegularExpressionMatch m = pages.match(poppler(QStringLiteral("pdfinfo"), {pdf}));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// The PDF's text; typographic ligatures (the fi of "fit") are decomposed into their letters.
QString pdfText(const QString &pdf)
{
    QString text =
        poppler(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    for (const auto &[ligature, letters] :
         {std::pair{u'\uFB00', "ff"}, {u'\uFB01', "fi"}, {u'\uFB02', "fl"}})
        text.replace(QChar(ligature), QLatin1String(letters));
    return text;
}

} // namespace

class TestReport : public QObject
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
    }

    void reportHoldsEverySection()
    {
        app::CampaignDocument document;
        app::openAndAnalyse(document, m_campaign, {});
        const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
        const int pages = app::writeCampaignReport(document, {pdf, -1, {}});
        QVERIFY(pages >= 6);
        QCOMPARE(pdfPages(pdf), pages);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.read(5), QByteArray("%PDF-"));
        file.close();

        const QString text = pdfText(pdf);
        QVERIFY(text.contains(QStringLiteral("TorsionBench campaign report")));
        QVERIFY(text.contains(QStringLiteral("SYNTHETIC DATA")));
        QVERIFY(text.contains(QStringLiteral("Assumptions of the model")));
        for (const char *caption : {"Fig. 3", "Fig. 4", "Fig. 5", "Fig. 6", "Fig. 7", "Fig. 8",
                                    "Order map of run", "Campbell diagram of run", "mode shapes"})
            QVERIFY2(text.contains(QString::fromLatin1(caption)), caption);
        QVERIFY(text.contains(QStringLiteral("Conditioning notes")));
        QVERIFY(text.contains(QStringLiteral("Fluid-law fit")));

        // Each ring's table, with the k of each order as the core's points give it (the
        // inverse-variance mean of the qualifying points, computed here again).
        const core::CampaignResult &result = *document.result();
        QCOMPARE(result.runs.size(), std::size_t(2));
        for (const core::CampaignRunResult &r : result.runs) {
            const QString heading =
                QStringLiteral("Ring %1 (series").arg(QString::fromStdString(r.run.ring));
            QVERIFY2(text.contains(heading), qPrintable(heading));
            for (double order : {4.5, 7.5}) {
                double sw = 0.0, swk = 0.0;
                for (const core::CampaignOrderPoint &p : r.orders)
                    if (std::abs(p.order - order) < 1e-9 && p.nearNaturalFrequency &&
                        !p.illConditioned && !p.tapeLimited && p.stiffnessStdErr_Nm_per_rad > 0) {
                        const double w =
                            1.0 / (p.stiffnessStdErr_Nm_per_rad * p.stiffnessStdErr_Nm_per_rad);
                        sw += w;
                        swk += w * p.stiffness_Nm_per_rad;
                    }
                QVERIFY(sw > 0.0);
                const double k = swk / sw;
                // The table prints k to the digit of its error: its integer part, rounded or not.
                const QString down = QString::number(std::floor(k), 'f', 0);
                const QString nearest = QString::number(std::round(k), 'f', 0);
                QVERIFY2(text.contains(down + QStringLiteral(" \u00b1")) ||
                             text.contains(down + QLatin1Char('.')) ||
                             text.contains(nearest + QStringLiteral(" \u00b1")),
                         qPrintable(QStringLiteral("%1 order %2: k %3 not in the table")
                                        .arg(QString::fromStdString(r.run.ring))
                                        .arg(order)
                                        .arg(k)));
            }
        }
    }

    void reportUsesTheChosenUnits()
    {
        app::CampaignDocument document;
        app::openAndAnalyse(document, m_campaign, {});
        const QString pdf = m_dir.filePath(QStringLiteral("report-units.pdf"));
        using widgets::DisplayUnits;
        const DisplayUnits units{DisplayUnits::Angle::Degree, DisplayUnits::Speed::Hertz,
                                 DisplayUnits::Frequency::CyclesPerMinute};
        QVERIFY(app::writeCampaignReport(document, {pdf, -1, units}) >= 6);
        const QString text = pdfText(pdf);
        // The figures' axes and the k/c tables' frequency column.
        QVERIFY(text.contains(QStringLiteral("Engine speed [Hz]")));
        QVERIFY(text.contains(QStringLiteral("Frequency [cpm]")));
        QVERIFY(text.contains(QStringLiteral("f [cpm]")));
        QVERIFY(!text.contains(QStringLiteral("Engine speed [r/min]")));
        // A table frequency: the order summary's f [Hz] times 60, to 5 digits (4 in Hz).
        const core::CampaignRunResult &run = document.result()->runs.front();
        bool found = false;
        for (const core::OrderSummary &s : core::orderSummaries(run))
            if (s.points > 0)
                found = found || text.contains(QString::number(s.frequency_Hz * 60.0, 'g', 5));
        QVERIFY(found);
    }

    void unwritableTargetLeavesNothing()
    {
        app::CampaignDocument document;
        app::openAndAnalyse(document, m_campaign, {});
        const QString pdf = m_dir.filePath(QStringLiteral("no/such/folder/report.pdf"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 app::writeCampaignReport(document, {pdf, -1, {}}));
        QVERIFY(!QFile::exists(pdf));
        app::CampaignDocument unanalysed;
        unanalysed.openCampaign(m_campaign);
        QVERIFY_THROWS_EXCEPTION(
            std::runtime_error,
            app::writeCampaignReport(unanalysed, {m_dir.filePath("x.pdf"), -1, {}}));
    }

    void windowExportsTheReport()
    {
        app::Settings settings(m_dir.filePath(QStringLiteral("settings.ini")));
        app::MainWindow window(settings);
        const QString pdf = m_dir.filePath(QStringLiteral("window.pdf"));
        QVERIFY(!window.exportReport(pdf)); // nothing analysed yet
        QVERIFY(!QFile::exists(pdf));
    }

    void commandLine()
    {
        const QString exe = QStringLiteral(TORSION_BINARY_DIR "/app/torsionbench");
        QVERIFY(QFile::exists(exe));
        const QString pdf = m_dir.filePath(QStringLiteral("cli.pdf"));
        QProcess p;
        p.start(exe,
                {QStringLiteral("--export-report"), pdf, QStringLiteral("--campaign"), m_campaign});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const int pages = pdfPages(pdf);
        QVERIFY(pages >= 6);
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput())
                    .contains(QStringLiteral("%1 pages written").arg(pages)));
        QVERIFY(pdfText(pdf).contains(QStringLiteral("Ring No.03-L (series L)")));
    }
};

QTEST_MAIN(TestReport)
#include "tst_report.moc"
