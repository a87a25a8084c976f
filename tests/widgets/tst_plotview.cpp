// Renders a PlotView offscreen and checks that the curve's pixels lie where the data says; the
// A/B cursors are set by Shift/Ctrl + click where the mouse is, drawn there, read out with their
// differences, left alone by views that clear their markers, and cleared by Esc.
#include <torsion/widgets/PlotView.h>

#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <QwtPlotCanvas>
#include <QwtPlotCurve>
#include <QwtPlotMarker>
#include <QwtPlotZoomer>
#include <QwtScaleMap>
#include <QwtText>

#include <algorithm>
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

/// Titles, fixed axis ranges, 500 x 400 pixels, shown (offscreen) and replotted.
void showPlot(PlotView &plot, const QString &xTitle, const QString &yTitle,
              std::pair<double, double> x, std::pair<double, double> y)
{
    plot.setAxisTitles(xTitle, yTitle);
    plot.setAxisScale(QwtAxis::XBottom, x.first, x.second);
    plot.setAxisScale(QwtAxis::YLeft, y.first, y.second);
    plot.resize(500, 400);
    plot.show();
    plot.replot();
}

} // namespace

class TestPlotView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void layoutSettlesWithLongTitles()
    {
        // Long axis titles on a small plot: if a title wrapped, its height would depend on the
        // axis length and Qwt's layout could swing between two layouts for ever (it did: a
        // full core at idle in Figs. 5-8 and the order maps). The layout must come to rest.
        struct LayoutRequests : QObject
        {
            int count = 0;
            bool eventFilter(QObject *, QEvent *e) override
            {
                count += e->type() == QEvent::LayoutRequest;
                return false;
            }
        };
        int worst = 0;
        for (int height = 180; height <= 420; height += 12) {
            PlotView plot;
            plot.setAxisTitles(QStringLiteral("Kinematic viscosity of the silicone fluid "
                                              "nu [m^2/s]"),
                               QStringLiteral("Dynamic spring constant of the damper k [N m/rad]"));
            plot.setAxisTitle(QwtAxis::YRight, QStringLiteral("Amplitude of the casing [rad]"));
            plot.setAxisVisible(QwtAxis::YRight, true);
            plot.setAxisScale(QwtAxis::XBottom, 0.01, 1000.0);
            plot.resize(260, height);
            plot.show();
            QVERIFY(QTest::qWaitForWindowExposed(&plot));
            LayoutRequests spy;
            plot.installEventFilter(&spy);
            for (int i = 0; i < 20; ++i)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
            worst = std::max(worst, spy.count);
            QVERIFY(!(plot.axisTitle(QwtAxis::YLeft).renderFlags() & Qt::TextWordWrap));
        }
        QVERIFY2(worst <= 2, qPrintable(QStringLiteral("%1 layout requests").arg(worst)));
    }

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

    void cursorsReadOutDifferences()
    {
        PlotView plot;
        showPlot(plot, QStringLiteral("Time [s]"), QStringLiteral("Angle [rad]"), {0.0, 1.0},
                 {0.0, 2.0});
        QVERIFY(plot.cursorText().isEmpty());

        // Shift + click at the pixel of (0.2 s, 0.5 rad) sets A there, Ctrl + click B.
        const QwtScaleMap xMap = plot.canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = plot.canvasMap(QwtAxis::YLeft);
        const auto pixel = [&](double x, double y) {
            return QPoint(int(std::lround(xMap.transform(x))), int(std::lround(yMap.transform(y))));
        };
        QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::ShiftModifier, pixel(0.2, 0.5));
        QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::ControlModifier, pixel(0.45, 1.5));
        const auto a = plot.cursorPosition(PlotView::Cursor::A);
        const auto b = plot.cursorPosition(PlotView::Cursor::B);
        QVERIFY(a && b);
        // One pixel is 1/~450 of the range: the clicked points within two pixels.
        QVERIFY(std::abs(a->x() - 0.2) < 0.005 && std::abs(a->y() - 0.5) < 0.01);
        QVERIFY(std::abs(b->x() - 0.45) < 0.005 && std::abs(b->y() - 1.5) < 0.01);

        // Exact positions for the read-out: dx = 0.25 s (4 Hz), dy = 1 rad, B/A = 3.
        plot.setCursorAt(PlotView::Cursor::A, {0.2, 0.5});
        plot.setCursorAt(PlotView::Cursor::B, {0.45, 1.5});
        const QString text = plot.cursorText();
        QVERIFY2(text.contains(QStringLiteral("Δx = 0.25 s")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Δy = 1 rad")));
        QVERIFY(text.contains(QStringLiteral("1/Δx = 4 Hz")));
        QVERIFY(text.contains(QStringLiteral("B/A = 3")));

        // The lines are drawn at their x, dark violet, over the full height.
        const QImage img = plot.canvas()->grab().toImage();
        const auto violet = [](QRgb c) { return qRed(c) < 150 && qGreen(c) < 80 && qBlue(c) > 70; };
        for (double y : {0.1, 1.0, 1.9}) {
            bool found = false;
            const QPoint p = pixel(0.2, y);
            for (int dx = -1; dx <= 1 && !found; ++dx)
                for (int dy = -6; dy <= 6 && !found; ++dy) // dashed: look along the line
                    found = violet(img.pixel(p.x() + dx, p.y() + dy));
            QVERIFY2(found, qPrintable(QStringLiteral("no cursor A line at y = %1").arg(y)));
        }
        const QPoint between = pixel(0.33, 0.3);
        QVERIFY(!violet(img.pixel(between)));

        // A view that clears its markers keeps the cursors; Esc clears them.
        plot.detachItems(QwtPlotItem::Rtti_PlotMarker, true);
        plot.setCursorAt(PlotView::Cursor::A, {0.3, 0.5});
        QVERIFY(!plot.cursorText().isEmpty());
        QTest::keyClick(plot.canvas(), Qt::Key_Escape);
        QVERIFY(!plot.cursorPosition(PlotView::Cursor::A));
        QVERIFY(plot.cursorText().isEmpty());
        // Nothing of the read-out stays: no empty framed box in the canvas corner.
        plot.replot();
        const QImage after = plot.canvas()->grab().toImage();
        int boxPixels = 0;
        for (int x = after.width() - 200; x < after.width(); ++x)
            for (int y = 0; y < 60; ++y)
                boxPixels += violet(after.pixel(x, y)) ? 1 : 0;
        QCOMPARE(boxPixels, 0);
    }

    void cursorsOnASpeedAxisGiveHertz()
    {
        PlotView plot;
        plot.setAxisTitles(QStringLiteral("Engine speed [r/min]"), QStringLiteral("k [N m/rad]"));
        plot.setCursorAt(PlotView::Cursor::A, {1500.0, 2.0e4});
        plot.setCursorAt(PlotView::Cursor::B, {1800.0, 3.0e4});
        const QString text = plot.cursorText();
        QVERIFY2(text.contains(QStringLiteral("Δx = 300 r/min")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Δx = 5 Hz")));
        QVERIFY(text.contains(QStringLiteral("Δy = 10000 N m/rad")));
    }

    void plainClickPicksTheSyncCursor()
    {
        PlotView plot;
        showPlot(plot, QStringLiteral("Engine speed [r/min]"), QStringLiteral("A [rad]"),
                 {1000.0, 3000.0}, {0.0, 1.0});
        const QwtScaleMap xMap = plot.canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = plot.canvasMap(QwtAxis::YLeft);
        const auto pixel = [&](double x, double y) {
            return QPoint(int(std::lround(xMap.transform(x))), int(std::lround(yMap.transform(y))));
        };
        QSignalSpy picked(&plot, &PlotView::syncCursorPicked);
        QSignalSpy doubled(&plot, &PlotView::canvasDoubleClicked);
        // Not enabled: a click picks nothing.
        QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::NoModifier, pixel(1800.0, 0.5));
        QCOMPARE(picked.count(), 0);
        plot.setSyncCursorEnabled(true);
        QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::NoModifier, pixel(1800.0, 0.5));
        QCOMPARE(picked.count(), 1);
        // One pixel is 2000 / ~450 r/min.
        QVERIFY(std::abs(picked.at(0).at(0).toDouble() - 1800.0) < 10.0);
        // Shift + click is cursor A, a drag is a zoom: neither picks.
        QTest::mouseClick(plot.canvas(), Qt::LeftButton, Qt::ShiftModifier, pixel(2000.0, 0.5));
        QTest::mousePress(plot.canvas(), Qt::LeftButton, Qt::NoModifier, pixel(1500.0, 0.8));
        QTest::mouseMove(plot.canvas(), pixel(2500.0, 0.2));
        QTest::mouseRelease(plot.canvas(), Qt::LeftButton, Qt::NoModifier, pixel(2500.0, 0.2));
        QCOMPARE(picked.count(), 1);
        QVERIFY(plot.cursorPosition(PlotView::Cursor::A));
        plot.zoomer()->zoom(0);
        plot.setAxisScale(QwtAxis::XBottom, 1000.0, 3000.0);
        plot.setAxisScale(QwtAxis::YLeft, 0.0, 1.0);
        plot.replot();
        // A double-click says where.
        QTest::mouseDClick(plot.canvas(), Qt::LeftButton, Qt::NoModifier, pixel(2200.0, 0.25));
        QCOMPARE(doubled.count(), 1);
        const QPointF at = doubled.at(0).at(0).toPointF();
        QVERIFY(std::abs(at.x() - 2200.0) < 10.0 && std::abs(at.y() - 0.25) < 0.01);

        // The cursor the application shows: a green line at its x, over the full height.
        plot.showSyncCursor({2400.0}, QStringLiteral("2400 r/min"));
        QCOMPARE(plot.syncCursor(), std::vector<double>{2400.0});
        const QImage img = plot.canvas()->grab().toImage();
        const auto green = [](QRgb c) { return qGreen(c) > 90 && qRed(c) < 60 && qBlue(c) < 110; };
        for (double y : {0.1, 0.5, 0.9}) {
            const QPoint p = pixel(2400.0, y);
            bool found = false;
            for (int dx = -1; dx <= 1; ++dx)
                found = found || green(img.pixel(p.x() + dx, p.y()));
            QVERIFY2(found, qPrintable(QStringLiteral("no speed cursor at y = %1").arg(y)));
        }
        QVERIFY(!green(img.pixel(pixel(2100.0, 0.5))));
        // Esc says the cursors went (the application removes the synchronised one everywhere).
        QSignalSpy cleared(&plot, &PlotView::cursorsCleared);
        QTest::keyClick(plot.canvas(), Qt::Key_Escape);
        QCOMPARE(cleared.count(), 1);
        plot.showSyncCursor({});
        QVERIFY(plot.syncCursor().empty());
    }
};

QTEST_MAIN(TestPlotView)
#include "tst_plotview.moc"
