// ModelView: the table shows and edits the shaft line (through the edit handler when set),
// mode shapes are drawn at their stations and amplitudes, the FRF on a log axis.
#include "PlotTestSupport.h"

#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ShaftModelTableModel.h>
#include <torsion/widgets/ViewStyle.h>

#include <QSignalSpy>
#include <QTest>

#include <cmath>

using namespace torsion::widgets;
using torsion::test::closeTo;
using torsion::test::colourAtData;

namespace {

ShaftModelData threeStations()
{
    ShaftModelData m;
    m.stations = {{QStringLiteral("pulley"), 0.017, 0.0},
                  {QStringLiteral("cyl 1"), 0.0467, 2.0},
                  {QStringLiteral("flywheel"), 2.075, 0.0}};
    m.shafts = {{1.106e6, 0.0}, {1.631e6, 0.0}};
    m.ringInertia_kg_m2 = 0.032;
    m.damperStiffness_Nm_per_rad = 3.0e4;
    m.damperDamping_Nms_per_rad = 2.0e3;
    m.damperStation = 0;
    m.modes = {{217.0, {1.0, 0.4, -0.02}, -0.6}, {480.0, {-0.3, 1.0, -0.001}}};
    for (double f = 10.0; f <= 1000.0; f += 10.0) {
        m.frfFrequency_Hz.push_back(f);
        m.frfAmplitude_rad_per_Nm.push_back(1e-6 /
                                            std::abs(1.0 - (f / 217.0) * (f / 217.0) + 0.05));
    }
    return m;
}

} // namespace

class TestModelView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void tableShowsAndEdits()
    {
        ModelView view;
        view.setShaftModel(threeStations());
        ShaftModelTableModel *t = view.tableModel();
        QCOMPARE(t->rowCount(), 4); // ring + 3 stations
        QCOMPARE(t->value(0, ShaftModelTableModel::StiffnessColumn), 3.0e4);
        QCOMPARE(t->value(2, ShaftModelTableModel::InertiaColumn), 0.0467);
        QVERIFY(std::isnan(t->value(3, ShaftModelTableModel::StiffnessColumn))); // last station
        QVERIFY(
            !(t->flags(t->index(3, ShaftModelTableModel::StiffnessColumn)) & Qt::ItemIsEditable));

        QSignalSpy edited(t, &ShaftModelTableModel::modelEdited);
        QVERIFY(t->setData(t->index(1, ShaftModelTableModel::InertiaColumn), 0.02, Qt::EditRole));
        QCOMPARE(edited.count(), 1);
        QCOMPARE(t->shaftModel().stations[0].inertia_kg_m2, 0.02);
        // Negative or non-numeric input is refused.
        QVERIFY(!t->setData(t->index(1, ShaftModelTableModel::InertiaColumn), -1.0, Qt::EditRole));
        // The damper row says where its k and c come from and what editing them does.
        QVERIFY(t->data(t->index(0, ShaftModelTableModel::StiffnessColumn), Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("constants")));
        ShaftModelData fluid = threeStations();
        fluid.damperFromFluidLaw = true;
        fluid.damperFrequency_Hz = 193.14;
        ShaftModelTableModel withLaw;
        withLaw.setShaftModel(fluid);
        const QString tip = withLaw
                                .data(withLaw.index(0, ShaftModelTableModel::RelativeDampingColumn),
                                      Qt::ToolTipRole)
                                .toString();
        QVERIFY2(tip.contains(QStringLiteral("193.1 Hz")) && tip.contains(QStringLiteral("Undo")),
                 qPrintable(tip));
        QVERIFY(!t->setData(t->index(1, ShaftModelTableModel::InertiaColumn), QStringLiteral("abc"),
                            Qt::EditRole));

        // With a handler (the undo stack) the edit is routed there instead.
        int calls = 0;
        t->setEditHandler([&](int row, int column, double v) {
            ++calls;
            t->setValue(row, column, v);
            return true;
        });
        QVERIFY(t->setData(t->index(0, ShaftModelTableModel::RelativeDampingColumn), 1500.0,
                           Qt::EditRole));
        QCOMPARE(calls, 1);
        QCOMPARE(t->shaftModel().damperDamping_Nms_per_rad, 1500.0);
    }

    void modeShapesAndFrfDrawn()
    {
        ModelView view;
        view.setShaftModel(threeStations());
        view.resize(600, 900);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        PlotView *modes = view.modeShapePlot();
        modes->replot();
        const QImage img = modes->canvas()->grab().toImage();
        const QColor m1 = style::seriesColour(0), m2 = style::seriesColour(1);
        QVERIFY(colourAtData(*modes, img, 0.0, 1.0, 3, closeTo(m1)));
        QVERIFY(colourAtData(*modes, img, 1.0, 0.4, 3, closeTo(m1)));
        QVERIFY(colourAtData(*modes, img, 0.5, 0.7, 2, closeTo(m1))); // on the line between
        QVERIFY(colourAtData(*modes, img, 1.0, 1.0, 3, closeTo(m2)));
        QVERIFY(!colourAtData(*modes, img, 2.0, 0.8, 3, closeTo(m1)));
        // Mode 1's ring (amplitude -0.6) beside the pulley, on a dashed line from the casing;
        // mode 2 has no ring DOF, so nothing of its colour there.
        QVERIFY(colourAtData(*modes, img, 0.3, -0.6, 5, closeTo(m1)));
        QVERIFY(colourAtData(*modes, img, 0.15, 0.2, 2, closeTo(m1))); // midway on the film
        QVERIFY(!colourAtData(*modes, img, 0.3, -0.6, 5, closeTo(m2)));
        QVERIFY(view.dataCsv().contains(QStringLiteral("1,217,damper ring,-0.6")));

        PlotView *frf = view.frfPlot();
        frf->replot();
        const QImage frfImg = frf->canvas()->grab().toImage();
        const double f = 100.0, a = 1e-6 / std::abs(1.0 - (f / 217.0) * (f / 217.0) + 0.05);
        QVERIFY(colourAtData(*frf, frfImg, f, a, 2, closeTo(style::casingColour())));
        QVERIFY(view.dataCsv().contains(QStringLiteral("flywheel")));
    }
};

QTEST_MAIN(TestModelView)
#include "tst_modelview.moc"
