#pragma once
// The curves of a plot that have a legend entry (the series a user sees and can toggle).

#include <QList>
#include <QwtPlot>
#include <QwtPlotCurve>

namespace torsion::test {

inline QList<QwtPlotCurve *> legendCurves(const QwtPlot &plot)
{
    QList<QwtPlotCurve *> out;
    for (QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->testItemAttribute(QwtPlotItem::Legend))
            out.push_back(static_cast<QwtPlotCurve *>(item));
    return out;
}

} // namespace torsion::test
