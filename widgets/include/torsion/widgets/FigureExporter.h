#pragma once

#include <QSizeF>
#include <QString>
#include <QStringList>

class QImage;
class QPainter;
class QRectF;
class QWidget;
class QwtPlot;

namespace torsion::widgets {

class Figure;

/// How a figure is written: format, physical size and raster resolution.
struct ExportOptions
{
    enum class SizePreset { SingleColumn, DoubleColumn, Custom };
    QString format = QStringLiteral("png"); ///< "png", "svg" or "pdf"
    QSizeF size_mm{90.0, 65.0};             ///< printed size [mm]
    int dpi = 300;                          ///< resolution of PNG output [dots per inch]
    double fontSize_pt = 8.0;               ///< tick labels; titles are 1 pt larger

    /// Report column presets: single column about 90 mm wide, double column about 190 mm.
    [[nodiscard]] static ExportOptions preset(SizePreset preset, const QString &format,
                                              int dpi = 300);
    /// The formats the exporter writes, lower case.
    [[nodiscard]] static QStringList supportedFormats();
};

/// Writes figures to files and the clipboard. Every export restyles a *print copy* of the view
/// (Figure::createPrintCopy), so the live widget is never touched. GUI thread only.
class FigureExporter
{
public:
    /// Renders `figure` to `fileName` (suffix added when missing). Throws std::runtime_error
    /// with the file name when the format is unknown or the file cannot be written.
    static void exportFigure(const Figure &figure, const QString &fileName,
                             const ExportOptions &options);

    /// Paints a print-styled copy of `figure` (its plots stacked) into `rect` of `painter`: as
    /// vectors on a vector device (a report page of a QPdfWriter). Throws std::runtime_error
    /// when the figure has no plot.
    static void paintFigure(const Figure &figure, QPainter &painter, const QRectF &rect,
                            const ExportOptions &options);

    /// Writes Figure::dataCsv() to `fileName` as UTF-8. Throws std::runtime_error on failure.
    static void exportCsv(const Figure &figure, const QString &fileName);

    /// Renders `figure` at `options` size and DPI into an image.
    [[nodiscard]] static QImage renderImage(const Figure &figure, const ExportOptions &options);

    /// Puts the rendered image (at `options` size and DPI) and the CSV text on the clipboard.
    static void copyToClipboard(const Figure &figure, const ExportOptions &options);

    /// Print styling applied to a copy: white background, no canvas frame, fonts in points;
    /// items hidden in the view lose their legend entry.
    static void applyPrintStyle(QwtPlot &plot, const ExportOptions &options);

    /// Default CSV of a plot: every curve and interval curve in long format
    /// ("series,<x title>,<y title>[,<y upper>]").
    [[nodiscard]] static QString curvesToCsv(const QwtPlot &plot);
};

} // namespace torsion::widgets
