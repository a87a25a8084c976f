// FigureExporter: PNG at the size the DPI implies, SVG that parses as XML, PDF with its magic
// bytes, for one-plot and stacked figures; the live widget is not restyled; CSV written.
#include "PlotTestSupport.h"

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/WaveformView.h>

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using namespace torsion::widgets;

namespace {

OrderSpectrumData spectrum()
{
    OrderSpectrumData d;
    d.order = {3.0, 6.0, 9.0};
    d.casingAmplitude_rad = {1e-3, 3e-3, 2e-3};
    d.ringAmplitude_rad = {2e-3, 1e-3, 1e-3};
    return d;
}

WaveformData waveform()
{
    auto t = std::make_shared<std::vector<double>>();
    auto a = std::make_shared<std::vector<double>>();
    auto b = std::make_shared<std::vector<double>>();
    for (int i = 0; i < 500; ++i) {
        t->push_back(i * 1e-3);
        a->push_back(std::sin(i * 0.05));
        b->push_back(std::cos(i * 0.05));
    }
    WaveformData d;
    d.time_s = t;
    d.casing_rad = a;
    d.ring_rad = b;
    return d;
}

QByteArray head(const QString &path, int n)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.read(n);
}

} // namespace

class TestFigureExporter : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void writesValidFiles_data()
    {
        QTest::addColumn<bool>("stacked");
        QTest::addColumn<QString>("format");
        QTest::addColumn<int>("dpi");
        for (bool stacked : {false, true})
            for (const char *format : {"png", "svg", "pdf"})
                for (int dpi : {150, 300})
                    QTest::addRow("%s %s %d dpi", stacked ? "stacked" : "single", format, dpi)
                        << stacked << QString::fromLatin1(format) << dpi;
    }

    void writesValidFiles()
    {
        QFETCH(bool, stacked);
        QFETCH(QString, format);
        QFETCH(int, dpi);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        OrderSpectrumView spectrumView;
        spectrumView.setData(spectrum());
        WaveformView waveformView;
        waveformView.setData(waveform());
        const Figure &figure = stacked ? static_cast<const Figure &>(waveformView)
                                       : static_cast<const Figure &>(spectrumView);
        const ExportOptions options =
            ExportOptions::preset(ExportOptions::SizePreset::SingleColumn, format, dpi);
        const QString path = dir.filePath(QStringLiteral("figure"));
        FigureExporter::exportFigure(figure, path, options);
        const QString file = path + QLatin1Char('.') + format;
        QVERIFY(QFile::exists(file));
        if (format == QLatin1String("png")) {
            QCOMPARE(head(file, 8), QByteArray("\x89PNG\r\n\x1a\n", 8));
            const QImage img(file);
            // 90 x 65 mm at `dpi`.
            QCOMPARE(img.width(), int(std::lround(90.0 / 25.4 * dpi)));
            QCOMPARE(img.height(), int(std::lround(65.0 / 25.4 * dpi)));
            // Something drawn, on a white background.
            QCOMPARE(QColor(img.pixel(1, 1)), QColor(Qt::white));
            int dark = 0;
            for (int y = 0; y < img.height(); y += 3)
                for (int x = 0; x < img.width(); x += 3)
                    dark += qGray(img.pixel(x, y)) < 100;
            QVERIFY(dark > 50);
        } else if (format == QLatin1String("svg")) {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&f);
            bool sawSvg = false;
            int elements = 0;
            while (!xml.atEnd()) {
                if (xml.readNext() == QXmlStreamReader::StartElement) {
                    ++elements;
                    sawSvg = sawSvg || xml.name() == QLatin1String("svg");
                }
            }
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY(sawSvg);
            QVERIFY(elements > 20);
        } else {
            QCOMPARE(head(file, 5), QByteArray("%PDF-"));
            QVERIFY(QFile(file).size() > 1000);
        }
    }

    void liveWidgetIsNotRestyled()
    {
        OrderSpectrumView view;
        view.setData(spectrum());
        view.setCanvasBackground(QColor(10, 20, 30));
        const QFont before = view.axisFont(QwtAxis::XBottom);
        view.setAxisScale(QwtAxis::XBottom, 2.0, 7.0); // zoomed: the copy keeps it
        view.replot();
        QTemporaryDir dir;
        FigureExporter::exportFigure(view, dir.filePath(QStringLiteral("a.png")),
                                     ExportOptions::preset(ExportOptions::SizePreset::DoubleColumn,
                                                           QStringLiteral("png"), 100));
        QCOMPARE(view.canvasBackground().color(), QColor(10, 20, 30));
        QCOMPARE(view.axisFont(QwtAxis::XBottom), before);
        auto copy = view.createPrintCopy();
        auto *copyPlot = dynamic_cast<OrderSpectrumView *>(copy.get());
        QVERIFY(copyPlot);
        QCOMPARE(copyPlot->axisScaleDiv(QwtAxis::XBottom).lowerBound(), 2.0);
        QCOMPARE(copyPlot->axisScaleDiv(QwtAxis::XBottom).upperBound(), 7.0);
    }

    void csvAndErrors()
    {
        OrderSpectrumView view;
        view.setData(spectrum());
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("data.csv"));
        FigureExporter::exportCsv(view, csv);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines.front(), QByteArray("order [-],casing amplitude [rad],ring amplitude "
                                           "[rad],casing phase [rad],ring phase [rad]"));
        QVERIFY(lines[2].startsWith("6,0.003,0.001"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 FigureExporter::exportFigure(
                                     view, dir.filePath(QStringLiteral("x")),
                                     ExportOptions::preset(ExportOptions::SizePreset::SingleColumn,
                                                           QStringLiteral("bmp"))));
        QVERIFY_THROWS_EXCEPTION(
            std::runtime_error,
            FigureExporter::exportCsv(view, QStringLiteral("/nonexistent-dir/x.csv")));
    }
};

QTEST_MAIN(TestFigureExporter)
#include "tst_figureexporter.moc"
