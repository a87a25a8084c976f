// Display units: the scale factors against their closed forms, and the views in chosen units:
// axis titles name the unit, plotted samples are the SI data times the factor (computed here,
// not taken from DisplayUnits), read-outs and CSV headers and values follow, print copies keep
// the units. The data handed to the views stay SI.
#include "TestCompare.h"

#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/DynamicCharacteristicsView.h>
#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/OrderMapView.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ShaftLoadView.h>
#include <torsion/widgets/WaveformView.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <QwtPlotCurve>
#include <QwtPlotIntervalCurve>
#include <QwtPlotMarker>
#include <QwtPlotPicker>
#include <QwtPlotSpectrogram>
#include <QwtScaleDiv>
#include <QwtText>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

using namespace torsion::widgets;
using Angle = DisplayUnits::Angle;
using Speed = DisplayUnits::Speed;
using Frequency = DisplayUnits::Frequency;

namespace {

constexpr double pi = std::numbers::pi;
/// Degrees per radian, r/min per Hz of rotation, cycles per minute per Hz: closed forms.
constexpr double degPerRad = 180.0 / pi;
constexpr double secondsPerMinute = 60.0;

DisplayUnits degHzCpm()
{
    return {Angle::Degree, Speed::Hertz, Frequency::CyclesPerMinute};
}

QString xTitle(const QwtPlot &plot)
{
    return plot.axisTitle(QwtAxis::XBottom).text();
}

QString yTitle(const QwtPlot &plot)
{
    return plot.axisTitle(QwtAxis::YLeft).text();
}

std::vector<const QwtPlotCurve *> curves(const QwtPlot &plot)
{
    std::vector<const QwtPlotCurve *> out;
    for (const QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        out.push_back(static_cast<const QwtPlotCurve *>(item));
    return out;
}

QStringList csvLines(const QString &csv)
{
    return csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

double field(const QString &line, int column)
{
    return line.split(QLatin1Char(',')).value(column).toDouble();
}

} // namespace

class TestDisplayUnits : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QApplication::setStyle(QStringLiteral("Fusion")); }

    void factorsMatchClosedForms_data()
    {
        QTest::addColumn<double>("value");
        QTest::newRow("small") << 1.25e-3;
        QTest::newRow("one") << 1.0;
        QTest::newRow("large negative") << -2875.5;
    }

    void factorsMatchClosedForms()
    {
        QFETCH(double, value);
        const DisplayUnits si;
        TORSION_COMPARE_NEAR(si.angleFrom_rad(value), value, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(si.speedFrom_rpm(value), value, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(si.frequencyFrom_Hz(value), value, 0.0, 1e-15);
        const DisplayUnits mrad{Angle::Milliradian, {}, {}};
        TORSION_COMPARE_NEAR(mrad.angleFrom_rad(value), value * 1000.0, 0.0, 1e-15);
        const DisplayUnits other = degHzCpm();
        TORSION_COMPARE_NEAR(other.angleFrom_rad(value), value * 180.0 / pi, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(other.speedFrom_rpm(value), value / 60.0, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(other.frequencyFrom_Hz(value), value * 60.0, 0.0, 1e-15);
        // The inverses give the SI value back.
        TORSION_COMPARE_NEAR(other.speedTo_rpm(other.speedFrom_rpm(value)), value, 0.0, 1e-14);
        TORSION_COMPARE_NEAR(other.frequencyTo_Hz(other.frequencyFrom_Hz(value)), value, 0.0,
                             1e-14);
        // 1 r/min is 1/60 Hz of rotation: shown in Hz and cpm, 1 Hz of speed is 60 cpm.
        TORSION_COMPARE_NEAR(si.frequencyPerSpeed(), 1.0 / 60.0, 0.0, 1e-15);
        TORSION_COMPARE_NEAR(other.frequencyPerSpeed(), 60.0, 0.0, 1e-15);
        TORSION_COMPARE_NEAR((DisplayUnits{{}, {}, Frequency::CyclesPerMinute}.frequencyPerSpeed()),
                             1.0, 0.0, 1e-15);
    }

    void labelsAndParsing()
    {
        QCOMPARE(DisplayUnits{}.angleUnit(), QStringLiteral("rad"));
        QCOMPARE(DisplayUnits{}.speedUnit(), QStringLiteral("r/min"));
        QCOMPARE(DisplayUnits{}.frequencyUnit(), QStringLiteral("Hz"));
        QCOMPARE((DisplayUnits{Angle::Milliradian, {}, {}}.angleUnit()), QStringLiteral("mrad"));
        QCOMPARE(degHzCpm().angleUnit(), QStringLiteral("deg"));
        QCOMPARE(degHzCpm().speedUnit(), QStringLiteral("Hz"));
        QCOMPARE(degHzCpm().frequencyUnit(), QStringLiteral("cpm"));
        for (const Angle a : {Angle::Radian, Angle::Milliradian, Angle::Degree})
            QVERIFY(DisplayUnits::parseAngle(DisplayUnits{a, {}, {}}.angleUnit()) == a);
        QVERIFY(DisplayUnits::parseSpeed(QStringLiteral("Hz")) == Speed::Hertz);
        QVERIFY(DisplayUnits::parseFrequency(QStringLiteral("cpm")) == Frequency::CyclesPerMinute);
        QVERIFY(!DisplayUnits::parseAngle(QStringLiteral("grad")));
        QVERIFY(!DisplayUnits::parseSpeed(QStringLiteral("rpm")));
        QCOMPARE(DisplayUnits::fromUnits(QStringLiteral("deg"), QStringLiteral("Hz"),
                                         QStringLiteral("cpm")),
                 degHzCpm());
        // Unknown labels leave their quantity SI.
        const DisplayUnits partly = DisplayUnits::fromUnits(
            QStringLiteral("mrad"), QStringLiteral("furlongs"), QStringLiteral(""));
        QCOMPARE(partly,
                 (DisplayUnits{Angle::Milliradian, Speed::RevolutionsPerMinute, Frequency::Hertz}));
    }

    void cursorReadOutInChosenUnits()
    {
        PlotView plot;
        plot.setDisplayUnits(degHzCpm());
        // A time axis: dt = 0.25 s is 4 Hz = 240 cycles per minute.
        plot.setAxisTitles(QStringLiteral("Time [s]"), QStringLiteral("φ [deg]"));
        plot.setCursorAt(PlotView::Cursor::A, {0.2, 1.0});
        plot.setCursorAt(PlotView::Cursor::B, {0.45, 3.0});
        QString text = plot.cursorText();
        QVERIFY2(text.contains(QStringLiteral("1/Δx = 240 cpm")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Δy = 2 deg")));
        QVERIFY(!text.contains(QStringLiteral("Hz")));
        // A speed axis in Hz (rev/s): 5 Hz of speed is 300 cycles per minute of order 1.
        plot.setAxisTitles(QStringLiteral("Engine speed [Hz]"), QStringLiteral("A [deg]"));
        plot.setCursorAt(PlotView::Cursor::A, {25.0, 1.0});
        plot.setCursorAt(PlotView::Cursor::B, {30.0, 2.0});
        text = plot.cursorText();
        QVERIFY2(text.contains(QStringLiteral("Δx = 5 Hz")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("Δx = 300 cpm")));
        // New units clear the cursors (they stood at values of the old units).
        plot.setDisplayUnits({});
        QVERIFY(!plot.cursorPosition(PlotView::Cursor::A));
        QVERIFY(plot.cursorText().isEmpty());
        // r/min with cpm: the speed difference is its own frequency, no second line.
        plot.setDisplayUnits({{}, {}, Frequency::CyclesPerMinute});
        plot.setAxisTitles(QStringLiteral("Engine speed [r/min]"), QStringLiteral("A [rad]"));
        plot.setCursorAt(PlotView::Cursor::A, {1500.0, 1.0});
        plot.setCursorAt(PlotView::Cursor::B, {1800.0, 2.0});
        text = plot.cursorText();
        QCOMPARE(text.count(QStringLiteral("Δx =")), 1);
        QVERIFY(text.contains(QStringLiteral("Δx = 300 r/min")));
    }

    void waveformInDegrees()
    {
        auto t = std::make_shared<std::vector<double>>();
        auto casing = std::make_shared<std::vector<double>>();
        auto ring = std::make_shared<std::vector<double>>();
        for (int i = 0; i < 20000; ++i) {
            t->push_back(i * 1e-4);
            casing->push_back(0.004 * std::sin(2.0 * pi * 37.0 * t->back()));
            ring->push_back(0.009 * std::cos(2.0 * pi * 37.0 * t->back()) + 0.001);
        }
        WaveformView view;
        view.setData({QStringLiteral("run"), t, std::nullopt, casing, ring, false});
        view.setDisplayUnits({Angle::Degree, {}, {}});
        QCOMPARE(yTitle(*view.casingPlot()), QStringLiteral("φ casing [deg]"));
        QCOMPARE(yTitle(*view.ringPlot()), QStringLiteral("φ ring [deg]"));
        QCOMPARE(xTitle(*view.casingPlot()), QStringLiteral("Time [s]"));
        // Every exposed sample is a real one, in degrees: find it by its time.
        for (auto [curve, si] :
             {std::pair{view.casingCurve(), casing}, std::pair{view.ringCurve(), ring}}) {
            QVERIFY(curve->dataSize() > 100);
            for (size_t i = 0; i < curve->dataSize(); i += 7) {
                const QPointF p = curve->sample(i);
                const auto j = size_t(std::lround(p.x() / 1e-4));
                TORSION_COMPARE_NEAR(p.y(), (*si)[j] * degPerRad, 1e-12, 1e-12);
            }
            const double peak = *std::max_element(si->begin(), si->end());
            TORSION_COMPARE_NEAR(curve->boundingRect().bottom(), peak * degPerRad, 1e-12, 1e-9);
        }
        // The axis follows the scaled signal.
        const QwtScaleDiv &y = view.casingPlot()->axisScaleDiv(QwtAxis::YLeft);
        QVERIFY(y.upperBound() >= 0.004 * degPerRad && y.upperBound() < 0.5);
        const QStringList csv = csvLines(view.dataCsv());
        QCOMPARE(csv.front(), QStringLiteral("time [s],casing [deg],ring [deg]"));
        TORSION_COMPARE_NEAR(field(csv[101], 1), (*casing)[100] * degPerRad, 1e-10, 1e-7);
        TORSION_COMPARE_NEAR(field(csv[101], 2), (*ring)[100] * degPerRad, 1e-10, 1e-7);
        // The print copy draws in the same units.
        const auto copy = view.createPrintCopy();
        QCOMPARE(yTitle(*static_cast<WaveformView *>(copy.get())->casingPlot()),
                 QStringLiteral("φ casing [deg]"));
    }

    void spectrumAmplitudeInMilliradians()
    {
        OrderSpectrumData d;
        d.order = {1.5, 3.0, 4.5};
        d.casingAmplitude_rad = {1e-4, 2e-4, 5e-4};
        d.ringAmplitude_rad = {3e-4, 1e-4, 9e-4};
        d.casingPhase_rad = {0.5, -1.0, 2.0};
        d.ringPhase_rad = {-0.25, 1.5, 3.0};
        OrderSpectrumView view;
        view.setDisplayUnits({Angle::Milliradian, {}, {}});
        view.setData(d);
        view.setPhaseVisible(true);
        QCOMPARE(yTitle(view), QStringLiteral("Amplitude [mrad]"));
        // Phases keep degrees (a position on the cycle), whatever the amplitudes' unit.
        QCOMPARE(view.axisTitle(QwtAxis::YRight).text(), QStringLiteral("Phase [deg]"));
        for (size_t i = 0; i < d.order.size(); ++i) {
            TORSION_COMPARE_NEAR(view.casingCurve()->sample(i).y(),
                                 d.casingAmplitude_rad[i] * 1000.0, 1e-12, 1e-12);
            TORSION_COMPARE_NEAR(view.ringCurve()->sample(i).y(), d.ringAmplitude_rad[i] * 1000.0,
                                 1e-12, 1e-12);
        }
        const auto phases = curves(view);
        bool phaseSeen = false;
        for (const QwtPlotCurve *c : phases)
            if (c->yAxis() == QwtAxis::YRight && c->dataSize() == 3 &&
                std::abs(c->sample(0).y() - 0.5 * degPerRad) < 1e-9)
                phaseSeen = true;
        QVERIFY(phaseSeen);
        const QStringList csv = csvLines(view.dataCsv());
        QCOMPARE(csv.front(), QStringLiteral("order [-],casing amplitude [mrad],ring amplitude "
                                             "[mrad],casing phase [rad],ring phase [rad]"));
        TORSION_COMPARE_NEAR(field(csv[2], 1), 0.2, 1e-12, 1e-9);
        TORSION_COMPARE_NEAR(field(csv[2], 4), 1.5, 1e-12, 1e-9);
    }

    void trackAndFig3SpeedInHertz()
    {
        OrderTrackData tracks;
        tracks.tracks.push_back({6.0, {1200.0, 1500.0, 2400.0}, {1e-3, 4e-3, 2e-3}, {}, {}, {}});
        OrderTrackView trackView;
        trackView.setDisplayUnits(degHzCpm());
        trackView.setData(tracks);
        QCOMPARE(xTitle(trackView), QStringLiteral("Engine speed [Hz]"));
        QCOMPARE(yTitle(trackView), QStringLiteral("Amplitude [deg]"));
        const auto drawn = curves(trackView);
        QCOMPARE(drawn.size(), size_t(1));
        for (size_t i = 0; i < 3; ++i) {
            TORSION_COMPARE_NEAR(drawn[0]->sample(i).x(), tracks.tracks[0].speed_rpm[i] / 60.0,
                                 1e-12, 1e-12);
            TORSION_COMPARE_NEAR(drawn[0]->sample(i).y(),
                                 tracks.tracks[0].casingAmplitude_rad[i] * degPerRad, 1e-12, 1e-12);
        }
        // Its CSV is the drawn curves under the axis titles.
        QVERIFY(trackView.dataCsv().startsWith(
            QStringLiteral("series,Engine speed [Hz],Amplitude [deg]\n")));

        AmplitudeCurveData fig3;
        fig3.order = 6.0;
        AmplitudeCurve c;
        c.ring = QStringLiteral("No.01-P");
        c.series = QStringLiteral("P");
        c.viscosity_m2_per_s = 0.01;
        c.measuredSpeed_rpm = {1500.0, 1800.0};
        c.measuredAmplitude_rad = {2e-3, 5e-3};
        c.computedSpeed_rpm = {1500.0, 1650.0, 1800.0};
        c.computedAmplitude_rad = {2.1e-3, 3e-3, 4.9e-3};
        c.computedStdErr_rad = {1e-4, 2e-4, 3e-4};
        fig3.curves.push_back(c);
        AmplitudeCurveView view;
        view.setData(fig3);
        QCOMPARE(xTitle(view), QStringLiteral("Engine speed [r/min]"));
        view.setDisplayUnits({Angle::Degree, Speed::Hertz, {}}); // redraws at once
        QCOMPARE(xTitle(view), QStringLiteral("Engine speed [Hz]"));
        QCOMPARE(yTitle(view), QStringLiteral("Casing amplitude [deg]"));
        const auto all = curves(view);
        QCOMPARE(all.size(), size_t(2)); // measured markers, computed line
        const QwtPlotCurve *measured = all[0]->dataSize() == 2 ? all[0] : all[1];
        const QwtPlotCurve *computed = measured == all[0] ? all[1] : all[0];
        for (size_t i = 0; i < 2; ++i) {
            TORSION_COMPARE_NEAR(measured->sample(i).x(), c.measuredSpeed_rpm[i] / 60.0, 1e-12,
                                 1e-12);
            TORSION_COMPARE_NEAR(measured->sample(i).y(), c.measuredAmplitude_rad[i] * degPerRad,
                                 1e-12, 1e-12);
        }
        for (size_t i = 0; i < 3; ++i)
            TORSION_COMPARE_NEAR(computed->sample(i).y(), c.computedAmplitude_rad[i] * degPerRad,
                                 1e-12, 1e-12);
        // The 1-sigma band: computed +- sigma, in degrees.
        bool oneSigma = false;
        for (const QwtPlotItem *item : view.itemList(QwtPlotItem::Rtti_PlotIntervalCurve)) {
            const auto *band = static_cast<const QwtPlotIntervalCurve *>(item);
            const QwtIntervalSample s = band->sample(1);
            if (std::abs(s.interval.width() - 2.0 * 2e-4 * degPerRad) < 1e-9) {
                oneSigma = true;
                TORSION_COMPARE_NEAR(s.value, 1650.0 / 60.0, 1e-12, 1e-12);
                TORSION_COMPARE_NEAR(s.interval.maxValue(), (3e-3 + 2e-4) * degPerRad, 1e-12,
                                     1e-12);
            }
        }
        QVERIFY(oneSigma);
        const QStringList csv = csvLines(view.dataCsv());
        QCOMPARE(csv.front(), QStringLiteral("ring,series,viscosity [m^2/s],kind,speed [Hz],"
                                             "casing amplitude [deg]"));
        QVERIFY(csv[1].contains(QStringLiteral("measured")));
        TORSION_COMPARE_NEAR(field(csv[1], 4), 25.0, 1e-12, 1e-9);
        TORSION_COMPARE_NEAR(field(csv[1], 5), 2e-3 * degPerRad, 1e-12, 1e-7);
    }

    void campbellInHertzAndCyclesPerMinute()
    {
        OrderMapData d;
        d.yKind = OrderMapData::YKind::Frequency_Hz;
        for (int i = 0; i <= 20; ++i)
            d.speed_rpm.push_back(1000.0 + 100.0 * i);
        d.yMin = 0.0;
        d.yMax = 500.0;
        d.rows = 101; // 5 Hz rows
        auto a = std::make_shared<std::vector<double>>(d.rows * d.speed_rpm.size());
        for (size_t iy = 0; iy < d.rows; ++iy)
            for (size_t ix = 0; ix < d.speed_rpm.size(); ++ix)
                (*a)[iy * d.speed_rpm.size() + ix] = 1e-5 * double(1 + ix + 3 * iy);
        d.amplitude = a;
        d.orders = {6.0};
        d.naturalFrequencies_Hz = {210.0};
        OrderMapView view;
        view.setDisplayUnits(degHzCpm());
        view.setData(d);
        QCOMPARE(xTitle(view), QStringLiteral("Engine speed [Hz]"));
        QCOMPARE(yTitle(view), QStringLiteral("Frequency [cpm]"));
        QCOMPARE(view.axisTitle(QwtAxis::YRight).text(), QStringLiteral("Amplitude [deg]"));
        // Cell (ix = 5: 1500 r/min, iy = 40: 200 Hz) at its shown position: 25 Hz, 12000 cpm.
        const double cell =
            view.spectrogram()->data()->value(1500.0 / secondsPerMinute, 200.0 * secondsPerMinute);
        TORSION_COMPARE_NEAR(cell, 1e-5 * (1 + 5 + 3 * 40) * degPerRad, 1e-15, 1e-12);
        TORSION_COMPARE_NEAR(view.axisScaleDiv(QwtAxis::XBottom).upperBound(), 3050.0 / 60.0, 1e-9,
                             1e-9);
        // The order-6 line: f = 6 N / 60 [Hz] with N [r/min]; shown x = N / 60, y = 60 f.
        bool line = false;
        for (const QwtPlotCurve *curve : curves(view)) {
            if (curve->dataSize() != 2)
                continue;
            line = true;
            for (size_t i = 0; i < 2; ++i) {
                const double speed_rpm = curve->sample(i).x() * secondsPerMinute;
                TORSION_COMPARE_NEAR(curve->sample(i).y(),
                                     6.0 * speed_rpm / 60.0 * secondsPerMinute, 1e-9, 1e-12);
            }
        }
        QVERIFY(line);
        bool mode = false;
        for (const QwtPlotItem *item : view.itemList(QwtPlotItem::Rtti_PlotMarker)) {
            const auto *m = static_cast<const QwtPlotMarker *>(item);
            if (m->lineStyle() == QwtPlotMarker::HLine) {
                mode = true;
                TORSION_COMPARE_NEAR(m->yValue(), 210.0 * 60.0, 1e-9, 1e-12);
                QCOMPARE(m->label().text(), QStringLiteral("f1 = 12600 cpm"));
            }
        }
        QVERIFY(mode);
        // The status-bar read-out of the pointer.
        QSignalSpy pointer(&view, &PlotView::pointerTextChanged);
        emit view.picker()->moved(QPointF(1500.0 / 60.0, 12000.0));
        QCOMPARE(pointer.size(), 1);
        const QString text = pointer.front().front().toString();
        QVERIFY2(text.startsWith(QStringLiteral("Speed 25.00 Hz, frequency 12000 cpm, amplitude ")),
                 qPrintable(text));
        QVERIFY(text.endsWith(QStringLiteral(" deg")));
        // CSV: the grid in the shown units.
        const QStringList csv = csvLines(view.dataCsv());
        QCOMPARE(csv.front(), QStringLiteral("speed [Hz],frequency [cpm],amplitude [deg]"));
        const QString row = csv[1 + 40 * 21 + 5];
        TORSION_COMPARE_NEAR(field(row, 0), 25.0, 1e-12, 1e-9);
        TORSION_COMPARE_NEAR(field(row, 1), 12000.0, 1e-9, 1e-9);
        TORSION_COMPARE_NEAR(field(row, 2), 1e-5 * 126 * degPerRad, 1e-12, 1e-7);
        // The SI data are untouched.
        QCOMPARE(view.data().speed_rpm.front(), 1000.0);
        QCOMPARE((*view.data().amplitude)[0], 1e-5);
    }

    void frequencyAndSpeedAxesOfTheOtherViews()
    {
        DynamicCharacteristicsData points;
        DynamicPoint p;
        p.ring = QStringLiteral("No.01-P");
        p.series = QStringLiteral("P");
        p.viscosity_m2_per_s = 0.01;
        p.order = 6.0;
        p.frequency_Hz = 180.0;
        p.speed_rpm = 1800.0;
        p.k_Nm_per_rad = 2e5;
        p.c_Nms_per_rad = 300.0;
        points.points.push_back(p);
        DynamicCharacteristicsView fig5;
        fig5.setAbscissa(DynamicCharacteristicsView::Abscissa::Frequency);
        fig5.setData(points);
        fig5.setDisplayUnits(degHzCpm());
        QCOMPARE(xTitle(fig5), QStringLiteral("Frequency [cpm]"));
        // k stays per radian (an identification result), the abscissa is in cpm.
        QCOMPARE(yTitle(fig5), QStringLiteral("Torsional stiffness k [N m/rad]"));
        TORSION_COMPARE_NEAR(fig5.position(p).x(), 180.0 * 60.0, 1e-9, 1e-12);
        TORSION_COMPARE_NEAR(fig5.position(p).y(), 2e5, 1e-9, 1e-12);
        const QStringList csv = csvLines(fig5.dataCsv());
        QVERIFY(csv.front().contains(QStringLiteral("frequency [cpm],speed [Hz],k [N m/rad]")));
        TORSION_COMPARE_NEAR(field(csv[1], 4), 10800.0, 1e-9, 1e-9);
        TORSION_COMPARE_NEAR(field(csv[1], 5), 30.0, 1e-9, 1e-9);

        ShaftLoadData loads;
        loads.speed_rpm = {600.0, 1200.0};
        loads.shafts.push_back({QStringLiteral("A - B"), {10.0, 20.0}, {}});
        ShaftLoadView loadView;
        loadView.setDisplayUnits(degHzCpm());
        loadView.setData(loads);
        QCOMPARE(xTitle(loadView), QStringLiteral("Engine speed [Hz]"));
        TORSION_COMPARE_NEAR(curves(loadView).front()->sample(1).x(), 20.0, 1e-12, 1e-12);
        QVERIFY(loadView.dataCsv().startsWith(QStringLiteral("speed [Hz],")));

        ShaftModelData model;
        model.stations = {{QStringLiteral("A"), 1.0, 0.0}, {QStringLiteral("B"), 2.0, 0.0}};
        model.shafts = {{1e5, 0.0}};
        model.damperStation = -1;
        model.modes.push_back({50.0, {1.0, -0.5}});
        model.frfFrequency_Hz = {10.0, 20.0, 40.0};
        model.frfAmplitude_rad_per_Nm = {1e-6, 2e-6, 5e-7};
        ModelView modelView;
        modelView.setShaftModel(model);
        modelView.setDisplayUnits(degHzCpm());
        QCOMPARE(xTitle(*modelView.frfPlot()), QStringLiteral("Frequency [cpm]"));
        QCOMPARE(yTitle(*modelView.frfPlot()), QStringLiteral("|Θ/T| [deg/(N m)]"));
        const auto frf = curves(*modelView.frfPlot());
        QCOMPARE(frf.size(), size_t(1));
        TORSION_COMPARE_NEAR(frf[0]->sample(2).x(), 40.0 * 60.0, 1e-9, 1e-12);
        TORSION_COMPARE_NEAR(frf[0]->sample(2).y(), 5e-7 * degPerRad, 1e-18, 1e-12);
        const auto modes = curves(*modelView.modeShapePlot());
        QCOMPARE(modes.front()->title().text(), QStringLiteral("Mode 1: 3000.0 cpm"));
        QVERIFY(modelView.dataCsv().contains(QStringLiteral("mode,frequency [cpm],station")));
    }
};

QTEST_MAIN(TestDisplayUnits)
#include "tst_displayunits.moc"
