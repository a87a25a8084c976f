// FitResidualView (fluid-law fit residuals): k and c residuals of each fluid drawn where the data
// says, in the fluid's colour, with the 0 and +-2 sigma reference lines, and the CSV behind it.
#include "PlotTestSupport.h"

#include <torsion/widgets/FitResidualView.h>
#include <torsion/widgets/ViewStyle.h>

#include <QTest>
#include <QwtPlotMarker>

using namespace torsion::widgets;
using torsion::test::closeTo;
using torsion::test::colourAtData;

class TestFitResidualView : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { torsion::test::setUpDeterministicRendering(); }

    void residualsWhereTheDataSays()
    {
        FitResidualData d;
        d.fluids = {QStringLiteral("No.01"), QStringLiteral("No.02")};
        d.points = {{QStringLiteral("No.01"), QStringLiteral("No.03-L"), 4.5, 150.0, 1.5, -0.5},
                    {QStringLiteral("No.02"), QStringLiteral("No.03-L"), 7.5, 300.0, -1.0, 2.5}};
        FitResidualView view;
        view.setData(d);
        view.setAxisScale(QwtAxis::XBottom, 100.0, 350.0);
        view.setAxisScale(QwtAxis::YLeft, -3.0, 3.0);
        const QImage img = torsion::test::renderCanvas(view);
        const QColor first = style::seriesColour(0), second = style::seriesColour(1);
        QVERIFY(colourAtData(view, img, 150.0, 1.5, 1, closeTo(first))); // k: filled
        QVERIFY(colourAtData(view, img, 300.0, -1.0, 1, closeTo(second)));
        QVERIFY(colourAtData(view, img, 300.0, 2.5, 3, closeTo(second))); // c: open square
        QVERIFY(!colourAtData(view, img, 200.0, 1.0, 3, closeTo(first)));
        // The reference lines at 0 and +-2 sigma.
        QList<double> lines;
        for (const QwtPlotItem *item : view.itemList(QwtPlotItem::Rtti_PlotMarker))
            lines << static_cast<const QwtPlotMarker *>(item)->yValue();
        std::sort(lines.begin(), lines.end());
        QCOMPARE(lines, (QList<double>{-2.0, 0.0, 2.0}));
        // Two legend entries per fluid (k and c).
        QCOMPARE(view.itemList(QwtPlotItem::Rtti_PlotCurve).size(), 4);
        const QStringList csv = view.dataCsv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(csv.size(), 3);
        QCOMPARE(csv.at(2), QStringLiteral("No.02,No.03-L,7.5,300,-1,2.5"));
    }
};

QTEST_MAIN(TestFitResidualView)
#include "tst_fitresidualview.moc"
