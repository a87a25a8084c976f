#pragma once
// Shared helpers of the plot tests: a deterministic rendering set-up (Fusion style, fixed
// palette, bundled DejaVu font, fixed size) and colour probes in canvas pixel coordinates.

#include <QApplication>
#include <QFont>
#include <QImage>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>
#include <QwtPlot>
#include <QwtPlotCanvas>
#include <QwtScaleDiv>
#include <QwtScaleMap>
#include <QwtText>

#include <cmath>
#include <functional>

namespace torsion::test {

/// Call from initTestCase(): Fusion style, its standard palette, DejaVu Sans 9 pt.
inline void setUpDeterministicRendering()
{
    QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    QApplication::setPalette(QApplication::style()->standardPalette());
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSize(9);
    QApplication::setFont(font);
}

/// Lays out and replots `plot` at a fixed size and returns the canvas image.
inline QImage renderCanvas(QwtPlot &plot, QSize size = {600, 450})
{
    plot.resize(size);
    plot.show(); // offscreen platform: lays the widget out without a display
    plot.replot();
    QApplication::processEvents();
    plot.replot();
    return plot.canvas()->grab().toImage();
}

using ColourTest = std::function<bool(QRgb)>;

/// True when a pixel within `radius` of canvas point (x, y) passes `test`.
inline bool colourNear(const QImage &img, double x, double y, int radius, const ColourTest &test)
{
    const int cx = int(std::lround(x)), cy = int(std::lround(y));
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (img.valid(cx + dx, cy + dy) && test(img.pixel(cx + dx, cy + dy)))
                return true;
    return false;
}

/// True when the data point (x, y) of `plot` has a pixel passing `test` within `radius`.
inline bool colourAtData(const QwtPlot &plot, const QImage &img, double x, double y, int radius,
                         const ColourTest &test, QwtAxisId yAxis = QwtAxis::YLeft)
{
    const double px = plot.canvasMap(QwtAxis::XBottom).transform(x);
    const double py = plot.canvasMap(yAxis).transform(y);
    return colourNear(img, px, py, radius, test);
}

/// A colour test: within `tolerance` of `target` in every channel.
inline ColourTest closeTo(const QColor &target, int tolerance = 40)
{
    return [target, tolerance](QRgb c) {
        return std::abs(qRed(c) - target.red()) <= tolerance &&
               std::abs(qGreen(c) - target.green()) <= tolerance &&
               std::abs(qBlue(c) - target.blue()) <= tolerance;
    };
}

} // namespace torsion::test
