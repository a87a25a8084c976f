// Headless export: every figure of a campaign as valid PNG (right size for the DPI), SVG
// (well-formed XML) and PDF (magic bytes), plus CSV; also through the torsionbench binary.
#include "AppTestSupport.h"

#include "HeadlessExport.h"

#include <torsion/core/campaign/Campaign.h>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using namespace torsion;

namespace {

QByteArray head(const QString &path, int n)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(n) : QByteArray();
}

} // namespace

class TestHeadlessExport : public QObject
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

    void writesEveryFigureInEveryFormat()
    {
        app::HeadlessExportRequest request;
        request.outputDir = m_dir.filePath(QStringLiteral("out"));
        request.campaignPath = m_campaign;
        request.options.dpi = 150;
        const QStringList files = app::exportFiguresHeadless(request);
        // The per-run views, then one figure per FigureSpec of the campaign (named by its id),
        // the residuals of the fitted fluid laws, then the model (modes and FRF, shaft torque vs
        // speed).
        QStringList figures{QStringLiteral("waveform"),     QStringLiteral("order_spectrum"),
                            QStringLiteral("order_tracks"), QStringLiteral("order_map"),
                            QStringLiteral("campbell"),     QStringLiteral("measured_computed")};
        for (const core::FigureSpec &spec : core::loadCampaign(m_campaign).figures)
            figures.push_back(QString::fromStdString(spec.id));
        figures.push_back(QStringLiteral("fluid_law_residuals"));
        figures.push_back(QStringLiteral("model_modes_frf"));
        figures.push_back(QStringLiteral("model_shaft_torque"));
        QCOMPARE(figures.size(), 15);
        QCOMPARE(files.size(), figures.size() * 4);
        // The measured vs computed figure of the shown run, not an empty frame: its data.
        QFile comparison(QDir(request.outputDir).filePath(QStringLiteral("measured_computed.csv")));
        QVERIFY(comparison.open(QIODevice::ReadOnly));
        QVERIFY(comparison.readAll().count('\n') > 10);
        const QDir out(request.outputDir);
        for (const QString &name : figures) {
            const QString png = out.filePath(name + QStringLiteral(".png"));
            QCOMPARE(head(png, 8), QByteArray("\x89PNG\r\n\x1a\n", 8));
            const QImage img(png);
            QCOMPARE(img.width(), int(std::lround(90.0 / 25.4 * 150)));
            QCOMPARE(img.height(), int(std::lround(65.0 / 25.4 * 150)));
            QFile svg(out.filePath(name + QStringLiteral(".svg")));
            QVERIFY(svg.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&svg);
            while (!xml.atEnd())
                xml.readNext();
            QVERIFY2(!xml.hasError(), qPrintable(name + QLatin1Char(' ') + xml.errorString()));
            QCOMPARE(head(out.filePath(name + QStringLiteral(".pdf")), 5), QByteArray("%PDF-"));
            QVERIFY(QFile(out.filePath(name + QStringLiteral(".csv"))).size() > 20);
        }
    }

    void commandLine()
    {
        const QString exe = QStringLiteral(TORSION_BINARY_DIR "/app/torsionbench");
        if (!QFile::exists(exe))
            QSKIP("torsionbench binary not built");
        QProcess p;
        const QString out = m_dir.filePath(QStringLiteral("cli"));
        p.start(exe, {QStringLiteral("--export-figures"), out, QStringLiteral("--campaign"),
                      m_campaign, QStringLiteral("--formats"), QStringLiteral("svg")});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(
            QFile::exists(QDir(out).filePath(QStringLiteral("fig7_stiffness_vs_viscosity.svg"))));
        QVERIFY(
            !QFile::exists(QDir(out).filePath(QStringLiteral("fig7_stiffness_vs_viscosity.png"))));
        // A bad format is an error with exit code 2, not a crash.
        QProcess bad;
        bad.start(exe, {QStringLiteral("--export-figures"), out, QStringLiteral("--campaign"),
                        m_campaign, QStringLiteral("--formats"), QStringLiteral("bmp")});
        QVERIFY(bad.waitForFinished(60000));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(bad.readAllStandardError().contains("bmp"));
    }
};

QTEST_MAIN(TestHeadlessExport)
#include "tst_headlessexport.moc"
