#include <torsion/widgets/FigureExporter.h>

#include <torsion/widgets/Figure.h>

#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QMimeData>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>
#include <QwtLegend>
#include <QwtPlot>
#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtPlotLayout>
#include <QwtPlotRenderer>
#include <QwtSymbol>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace torsion::widgets {

namespace {

constexpr double mmPerInch = 25.4;

[[noreturn]] void fail(const QString &message)
{
    throw std::runtime_error(message.toStdString());
}

void configurePrintRenderer(QwtPlotRenderer &renderer)
{
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.setLayoutFlag(QwtPlotRenderer::FrameWithScales, true);
}

/// Paints the plots of a multi-plot figure stacked top to bottom into `rect`.
void paintStacked(const QList<QwtPlot *> &plots, QPainter &painter, const QRectF &rect)
{
    QwtPlotRenderer renderer;
    configurePrintRenderer(renderer);
    painter.fillRect(rect, Qt::white);
    const double h = rect.height() / double(plots.size());
    for (qsizetype i = 0; i < plots.size(); ++i)
        renderer.render(plots[i], &painter,
                        QRectF(rect.x(), rect.y() + h * double(i), rect.width(), h));
}

QSize pixelSize(const ExportOptions &o)
{
    return {qRound(o.size_mm.width() / mmPerInch * o.dpi),
            qRound(o.size_mm.height() / mmPerInch * o.dpi)};
}

/// The print copy of `figure`, restyled; the returned widget owns the plots.
std::unique_ptr<QWidget> styledCopy(const Figure &figure, const ExportOptions &options,
                                    QList<QwtPlot *> &plots)
{
    std::unique_ptr<QWidget> copy = figure.createPrintCopy();
    auto *copyFigure = dynamic_cast<Figure *>(copy.get());
    if (!copyFigure)
        fail(QStringLiteral("internal error: the print copy of a figure is not a figure"));
    plots = copyFigure->figurePlots();
    for (QwtPlot *plot : std::as_const(plots))
        FigureExporter::applyPrintStyle(*plot, options);
    return copy;
}

/// `text` with the unit in brackets kept on one line: its spaces non-breaking and a word joiner
/// after each slash, so that a wrapped axis title never splits "[N m/rad]".
QString unbreakableUnits(const QString &text)
{
    QString out;
    out.reserve(text.size() + 4);
    int depth = 0;
    for (const QChar ch : text) {
        if (ch == QLatin1Char('['))
            ++depth;
        else if (ch == QLatin1Char(']') && depth > 0)
            --depth;
        if (depth > 0 && ch == QLatin1Char(' ')) {
            out += QChar(0x00A0);
        } else {
            out += ch;
            if (depth > 0 && ch == QLatin1Char('/'))
                out += QChar(0x2060);
        }
    }
    return out;
}

} // namespace

ExportOptions ExportOptions::preset(SizePreset preset, const QString &format, int dpi)
{
    ExportOptions o;
    o.format = format.toLower();
    o.dpi = dpi;
    switch (preset) {
    case SizePreset::SingleColumn:
        o.size_mm = {90.0, 65.0};
        o.fontSize_pt = 7.0;
        break;
    case SizePreset::DoubleColumn:
        o.size_mm = {190.0, 110.0};
        o.fontSize_pt = 8.0;
        break;
    case SizePreset::Custom:
        break;
    }
    return o;
}

QStringList ExportOptions::supportedFormats()
{
    return {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
}

void FigureExporter::applyPrintStyle(QwtPlot &plot, const ExportOptions &options)
{
    QFont tickFont(QStringLiteral("DejaVu Sans"));
    tickFont.setPointSizeF(options.fontSize_pt);
    QFont titleFont = tickFont;
    titleFont.setPointSizeF(options.fontSize_pt + 1.0);

    plot.setCanvasBackground(Qt::white);
    QPalette palette = plot.palette();
    palette.setColor(QPalette::Window, Qt::white);
    palette.setColor(QPalette::WindowText, Qt::black);
    palette.setColor(QPalette::Text, Qt::black);
    plot.setPalette(palette);
    plot.setAutoFillBackground(true);

    for (QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::XTop, QwtAxis::YLeft, QwtAxis::YRight}) {
        plot.setAxisFont(axis, tickFont);
        QwtText t = plot.axisTitle(axis);
        t.setText(unbreakableUnits(t.text()));
        t.setRenderFlags(t.renderFlags() | Qt::TextWordWrap); // a 90 mm figure wraps long titles
        t.setFont(titleFont);
        plot.setAxisTitle(axis, t);
    }
    QwtText title = plot.title();
    title.setFont(titleFont);
    plot.setTitle(title);
    QFont legendFont = tickFont;
    legendFont.setPointSizeF(std::max(5.0, options.fontSize_pt - 1.0));
    if (auto *legend = qobject_cast<QwtLegend *>(plot.legend())) {
        legend->setFont(legendFont);
        legend->setPalette(palette);
        // A figure of many rings needs more than the default third of the height for its
        // legend: entries that do not fit are not drawn at all.
        plot.plotLayout()->setLegendPosition(plot.plotLayout()->legendPosition(), 0.5);
    }
    // A series hidden in the view (its legend entry unchecked) is neither drawn nor listed.
    for (QwtPlotItem *item : plot.itemList())
        if (!item->isVisible() && item->testItemAttribute(QwtPlotItem::Legend))
            item->setItemAttribute(QwtPlotItem::Legend, false);
    // The renderer lays the plot out in points: screen-sized markers (in pixels) would become
    // as large as the lettering, hairlines would vanish at 600 dpi.
    for (QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve)) {
        auto *curve = static_cast<QwtPlotCurve *>(item);
        if (const QwtSymbol *sym = curve->symbol()) {
            const QSize size(std::max(3, int(std::lround(sym->size().width() * 0.6))),
                             std::max(3, int(std::lround(sym->size().height() * 0.6))));
            QPen pen = sym->pen();
            pen.setWidthF(std::max(0.5, pen.widthF() * 0.6));
            curve->setSymbol(new QwtSymbol(sym->style(), sym->brush(), pen, size));
            // The legend draws the symbol scaled into its icon, which Qwt sizes for the screen:
            // an icon a little larger than the symbol (wider when it shows the line too) draws
            // legend markers about the size of the plot's.
            const bool line = curve->testLegendAttribute(QwtPlotCurve::LegendShowLine);
            const QSize icon(size.width() * 3 / 2, size.height() * 3 / 2);
            curve->setLegendIconSize(QSize(line ? 3 * icon.width() : icon.width(), icon.height()));
        }
        QPen pen = curve->pen();
        pen.setWidthF(pen.widthF() <= 0.0 ? 0.5 : pen.widthF() * 0.6);
        curve->setPen(pen);
    }
    plot.replot();
}

void FigureExporter::exportFigure(const Figure &figure, const QString &fileName,
                                  const ExportOptions &options)
{
    const QString format = options.format.toLower();
    if (!ExportOptions::supportedFormats().contains(format))
        fail(QStringLiteral("%1: unknown figure format '%2' (expected png, svg or pdf)")
                 .arg(fileName, options.format));
    QString path = fileName;
    if (QFileInfo(path).suffix().toLower() != format)
        path += QLatin1Char('.') + format;
    QFile::remove(path);

    QList<QwtPlot *> plots;
    const std::unique_ptr<QWidget> copy = styledCopy(figure, options, plots);
    if (plots.isEmpty())
        fail(QStringLiteral("%1: the figure has no plot").arg(path));

    if (plots.size() == 1) {
        QwtPlotRenderer renderer;
        configurePrintRenderer(renderer);
        renderer.renderDocument(plots.front(), path, format, options.size_mm, options.dpi);
    } else if (format == QLatin1String("png")) {
        QImage image = renderImage(figure, options);
        if (!image.save(path, "PNG"))
            fail(QStringLiteral("%1: cannot write the PNG file").arg(path));
    } else if (format == QLatin1String("svg")) {
        const QSize size = pixelSize(options);
        QSvgGenerator generator;
        generator.setFileName(path);
        generator.setResolution(options.dpi);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        QPainter painter(&generator);
        paintStacked(plots, painter, QRectF(QPointF(0, 0), QSizeF(size)));
    } else {
        QPdfWriter writer(path);
        writer.setPageSize(QPageSize(options.size_mm, QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setResolution(options.dpi);
        writer.setCreator(QStringLiteral("TorsionBench"));
        QPainter painter(&writer);
        paintStacked(plots, painter, QRectF(0, 0, writer.width(), writer.height()));
    }
    // QwtPlotRenderer reports no errors: check that the file is really there.
    if (QFileInfo(path).size() <= 0)
        fail(QStringLiteral("%1: cannot write the %2 file").arg(path, format.toUpper()));
}

void FigureExporter::paintFigure(const Figure &figure, QPainter &painter, const QRectF &rect,
                                 const ExportOptions &options)
{
    QList<QwtPlot *> plots;
    const std::unique_ptr<QWidget> copy = styledCopy(figure, options, plots);
    if (plots.isEmpty())
        fail(QStringLiteral("the figure has no plot"));
    paintStacked(plots, painter, rect);
}

QImage FigureExporter::renderImage(const Figure &figure, const ExportOptions &options)
{
    QList<QwtPlot *> plots;
    const std::unique_ptr<QWidget> copy = styledCopy(figure, options, plots);
    QImage image(pixelSize(options), QImage::Format_ARGB32);
    const int dotsPerMeter = qRound(options.dpi / mmPerInch * 1000.0);
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(Qt::white);
    QPainter painter(&image);
    paintStacked(plots, painter, QRectF(QPointF(0, 0), QSizeF(image.size())));
    return image;
}

void FigureExporter::exportCsv(const Figure &figure, const QString &fileName)
{
    QSaveFile file(fileName);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        fail(QStringLiteral("%1: cannot open for writing (%2)").arg(fileName, file.errorString()));
    file.write(figure.dataCsv().toUtf8());
    if (!file.commit())
        fail(QStringLiteral("%1: cannot write (%2)").arg(fileName, file.errorString()));
}

void FigureExporter::copyToClipboard(const Figure &figure, const ExportOptions &options)
{
    auto *mime = new QMimeData; // the clipboard takes ownership
    mime->setImageData(renderImage(figure, options));
    mime->setText(figure.dataCsv());
    QApplication::clipboard()->setMimeData(mime);
}

QString FigureExporter::curvesToCsv(const QwtPlot &plot)
{
    const QString xTitle = plot.axisTitle(QwtAxis::XBottom).text();
    QString out;
    bool header = false;
    for (const QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto *curve = static_cast<const QwtPlotCurve *>(item);
        if (!header) {
            out +=
                QStringLiteral("series,%1,%2\n").arg(xTitle, plot.axisTitle(curve->yAxis()).text());
            header = true;
        }
        QString name = curve->title().text();
        name.replace(QLatin1Char('"'), QStringLiteral("\"\""));
        for (size_t i = 0; i < curve->dataSize(); ++i) {
            const QPointF p = curve->sample(i);
            out += QStringLiteral("\"%1\",%2,%3\n")
                       .arg(name)
                       .arg(p.x(), 0, 'g', 10)
                       .arg(p.y(), 0, 'g', 10);
        }
    }
    bool intervalHeader = false;
    for (const QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotIntervalCurve)) {
        const auto *curve = static_cast<const QwtPlotIntervalCurve *>(item);
        if (!intervalHeader) {
            out += QStringLiteral("series,%1,lower,upper\n").arg(xTitle);
            intervalHeader = true;
        }
        for (size_t i = 0; i < curve->dataSize(); ++i) {
            const QwtIntervalSample s = curve->sample(i);
            out += QStringLiteral("\"%1\",%2,%3,%4\n")
                       .arg(curve->title().text())
                       .arg(s.value, 0, 'g', 10)
                       .arg(s.interval.minValue(), 0, 'g', 10)
                       .arg(s.interval.maxValue(), 0, 'g', 10);
        }
    }
    return out;
}

} // namespace torsion::widgets
