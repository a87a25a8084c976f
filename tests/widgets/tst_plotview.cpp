// Renders a PlotView offscreen and checks that the curve's pixels lie where the data says.
#include <torsion/widgets/PlotView.h>

#include <QApplication>
#include <QImage>
#include <QTest>
#include <QwtPlotCanvas>
#include <QwtPlotCurve>
#include <QwtScaleMap>

#include <cmath>
#include <memory>

using torsion::widgets::PlotView;

namespace {

bool isCurveColour(QRgb c)
{
    return qRed(c) > 180 && qGreen(c) < 90 && qBlue(c) < 90;
}

/// True when any pixel within `radius` of (x, y) has the curve colour.
bool curveNear(const QImage &img, double x, double y, int radius)
{
    const int cx = int(std::lround(x)), cy = int(std::lround(y));
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int px = cx + dx, py = cy + dy;
            if (img.valid(px, py) && isCurveColour(img.pixel(px, py)))
                return true;
        }
    return false;
}

} // namespace

class TestPlotView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void curvePixelsFollowData()
    {
        // A parabola y = x^2 / 10 on 0..10: not a straight line, so a wrong mapping shows.
        auto x = std::make_shared<std::vector<double>>();
        auto y = std::make_shared<std::vector<double>>();
        for (int i = 0; i <= 1000; ++i) {
            const double xv = i * 0.01;
            x->push_back(xv);
            y->push_back(xv * xv / 10.0);
        }
        PlotView plot;
        plot.setAxisTitles(QStringLiteral("x [s]"), QStringLiteral("y [rad]"));
        plot.setAxisScale(QwtAxis::XBottom, 0.0, 10.0);
        plot.setAxisScale(QwtAxis::YLeft, 0.0, 10.0);
        auto *curve = new QwtPlotCurve(QStringLiteral("parabola"));
        curve->setPen(QColor(220, 0, 0), 2.0);
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
        curve->setSamples(QVector<double>(x->begin(), x->end()),
                          QVector<double>(y->begin(), y->end()));
        curve->attach(&plot);
        plot.resize(500, 400);
        plot.replot();

        const QImage img = plot.canvas()->grab().toImage();
        QVERIFY(!img.isNull());
        const QwtScaleMap xMap = plot.canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = plot.canvasMap(QwtAxis::YLeft);

        for (double xv : {1.0, 3.0, 5.0, 7.0, 9.0}) {
            const double px = xMap.transform(xv), py = yMap.transform(xv * xv / 10.0);
            QVERIFY2(curveNear(img, px, py, 2),
                     qPrintable(QStringLiteral("no curve at x=%1").arg(xv)));
        }
        // Where the data is not, nothing red: above the curve at x = 2 and below it at x = 8.
        for (auto [xv, yv] : {std::pair{2.0, 8.0}, std::pair{8.0, 2.0}, std::pair{5.0, 9.0}}) {
            QVERIFY2(!curveNear(img, xMap.transform(xv), yMap.transform(yv), 3),
                     qPrintable(QStringLiteral("stray curve pixels at (%1, %2)").arg(xv).arg(yv)));
        }
    }
};

QTEST_MAIN(TestPlotView)
#include "tst_plotview.moc"
