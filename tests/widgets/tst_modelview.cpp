// ModelView: the table shows the shaft line and hands each edit, as the core quantity and index
// of the cell, to the edit handler (read-only without one);
// mode shapes are drawn at their stations and amplitudes, the FRF on a log axis.
#include "PlotTestSupport.h"
#include "TestCompare.h"

#include <torsion/widgets/ModelView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ShaftLoadView.h>
#include <torsion/widgets/ShaftModelTableModel.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>
#include <QwtPlotCurve>
#include <QwtText>

#include <cmath>
#include <tuple>
#include <vector>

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

    void tableShowsTheModel()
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

        // Without an edit handler the table is a read-only view.
        QVERIFY(!(t->flags(t->index(1, ShaftModelTableModel::InertiaColumn)) & Qt::ItemIsEditable));
        QVERIFY(!t->setData(t->index(1, ShaftModelTableModel::InertiaColumn), 0.02, Qt::EditRole));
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
    }

    void editsNameTheModelQuantity_data()
    {
        using Q = torsion::core::ModelQuantity;
        QTest::addColumn<int>("row");
        QTest::addColumn<int>("column");
        QTest::addColumn<int>("quantity");
        QTest::addColumn<int>("index");
        QTest::newRow("ring inertia")
            << 0 << int(ShaftModelTableModel::InertiaColumn) << int(Q::RingInertia) << 0;
        QTest::newRow("damper k") << 0 << int(ShaftModelTableModel::StiffnessColumn)
                                  << int(Q::DamperStiffness) << 0;
        QTest::newRow("damper c") << 0 << int(ShaftModelTableModel::RelativeDampingColumn)
                                  << int(Q::DamperDamping) << 0;
        QTest::newRow("station inertia")
            << 2 << int(ShaftModelTableModel::InertiaColumn) << int(Q::StationInertia) << 1;
        QTest::newRow("station damping")
            << 3 << int(ShaftModelTableModel::AbsoluteDampingColumn) << int(Q::StationDamping) << 2;
        QTest::newRow("shaft stiffness")
            << 1 << int(ShaftModelTableModel::StiffnessColumn) << int(Q::ShaftStiffness) << 0;
        QTest::newRow("shaft damping")
            << 2 << int(ShaftModelTableModel::RelativeDampingColumn) << int(Q::ShaftDamping) << 1;
    }

    void editsNameTheModelQuantity()
    {
        QFETCH(int, row);
        QFETCH(int, column);
        QFETCH(int, quantity);
        QFETCH(int, index);
        ShaftModelTableModel t;
        t.setShaftModel(threeStations());
        std::vector<std::tuple<int, int, double>> edits;
        t.setEditHandler([&](torsion::core::ModelQuantity q, int i, double v) {
            edits.emplace_back(int(q), i, v);
            return true;
        });
        const double shown = t.value(row, column);
        QVERIFY(t.flags(t.index(row, column)) & Qt::ItemIsEditable);
        QVERIFY(t.setData(t.index(row, column), 1234.5, Qt::EditRole));
        QCOMPARE(edits.size(), size_t(1));
        QCOMPARE(std::get<0>(edits[0]), quantity);
        QCOMPARE(std::get<1>(edits[0]), index);
        TORSION_COMPARE_NEAR(std::get<2>(edits[0]), 1234.5, 0.0, 0.0);
        // The table shows the model, not the edit: it changes when the model is set again.
        TORSION_COMPARE_NEAR(t.value(row, column), shown, 0.0, 0.0);
        // Negative, non-finite or non-numeric input never reaches the handler.
        QVERIFY(!t.setData(t.index(row, column), -1.0, Qt::EditRole));
        QVERIFY(!t.setData(t.index(row, column), qInf(), Qt::EditRole));
        QVERIFY(!t.setData(t.index(row, column), QStringLiteral("abc"), Qt::EditRole));
        QCOMPARE(edits.size(), size_t(1));
    }

    void cellsWithoutValueAreNotEditable()
    {
        ShaftModelTableModel t;
        t.setShaftModel(threeStations());
        t.setEditHandler([](torsion::core::ModelQuantity, int, double) { return true; });
        for (const auto &[row, column] : {std::pair{0, int(ShaftModelTableModel::NameColumn)},
                                          {0, int(ShaftModelTableModel::AbsoluteDampingColumn)},
                                          {3, int(ShaftModelTableModel::StiffnessColumn)}}) {
            QVERIFY(!t.quantityAt(row, column));
            QVERIFY(!(t.flags(t.index(row, column)) & Qt::ItemIsEditable));
            QVERIFY(!t.setData(t.index(row, column), 1.0, Qt::EditRole));
        }
        ShaftModelData noDamper = threeStations();
        noDamper.damperStation = -1;
        t.setShaftModel(noDamper);
        QVERIFY(!t.quantityAt(0, ShaftModelTableModel::InertiaColumn)); // no ring to edit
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

    void shaftLoadsOneCurvePerShaft()
    {
        ShaftLoadData d;
        d.speed_rpm = {1000.0, 2000.0, 3000.0};
        d.shafts = {{QStringLiteral("a - b"), {10.0, 40.0, 20.0}, {1.0, 4.0, 2.0}},
                    {QStringLiteral("b - c"), {5.0, 6.0, 7.0}, {}}}; // no diameter: no stress
        ShaftLoadView view;
        view.setData(d);
        const auto samples = [&](int curve) {
            const auto *c = static_cast<const QwtPlotCurve *>(
                view.itemList(QwtPlotItem::Rtti_PlotCurve).at(curve));
            std::vector<QPointF> out;
            for (size_t i = 0; i < c->dataSize(); ++i)
                out.push_back(c->sample(i));
            return out;
        };
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotCurve).size(), 2);
        QCOMPARE(samples(0)[1], QPointF(2000.0, 40.0));
        QCOMPARE(samples(1)[2], QPointF(3000.0, 7.0));
        QVERIFY(view.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("N m")));
        view.setQuantity(ShaftLoadView::Quantity::ShearStress);
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotCurve).size(), 1); // b - c has no diameter
        QCOMPARE(samples(0)[1], QPointF(2000.0, 4.0));
        QVERIFY(view.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("MPa")));
        QVERIFY(view.dataCsv().contains(QStringLiteral("2000,4\n")));
        // Exportable: the print copy shows the same curves and quantity.
        const std::unique_ptr<QWidget> copy = view.createPrintCopy();
        auto *printed = dynamic_cast<ShaftLoadView *>(copy.get());
        QVERIFY(printed);
        QCOMPARE(printed->quantity(), ShaftLoadView::Quantity::ShearStress);
        QCOMPARE(printed->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 1);
        QCOMPARE(printed->figurePlots().size(), 1);
    }
};

QTEST_MAIN(TestModelView)
#include "tst_modelview.moc"
