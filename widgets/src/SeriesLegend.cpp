#include <torsion/widgets/SeriesLegend.h>

#include <QwtLegend>
#include <QwtLegendLabel>
#include <QwtPlotCurve>
#include <QwtPlotItem>

namespace torsion::widgets {

namespace {

/// True when `item` is the series `title` or one of its companions.
bool belongsTo(const QwtPlotItem &item, const QString &title)
{
    const QString own = item.title().text();
    return own == title || (!item.testItemAttribute(QwtPlotItem::Legend) &&
                            own.startsWith(title + QLatin1Char(' ')));
}

void setCurvesVisible(QwtPlot &plot, const QString &title, bool visible)
{
    for (QwtPlotItem *item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (belongsTo(*item, title))
            item->setVisible(visible);
}

void syncChecks(QwtPlot &plot)
{
    auto *legend = qobject_cast<QwtLegend *>(plot.legend());
    if (!legend)
        return;
    for (QwtPlotItem *item : plot.itemList())
        if (item->testItemAttribute(QwtPlotItem::Legend))
            for (QWidget *w : legend->legendWidgets(plot.itemToInfo(item)))
                if (auto *label = qobject_cast<QwtLegendLabel *>(w))
                    label->setChecked(item->isVisible());
}

} // namespace

void installSeriesLegend(QwtPlot &plot, QwtPlot::LegendPosition position, HiddenSeries &hidden,
                         std::function<void(const QString &, bool)> toggled)
{
    auto *legend = new QwtLegend;
    legend->setDefaultItemMode(QwtLegendData::Checkable);
    plot.insertLegend(legend, position);
    QObject::connect(legend, &QwtLegend::checked, &plot,
                     [&plot, &hidden, toggled](const QVariant &info, bool on, int) {
                         QwtPlotItem *item = plot.infoToItem(info);
                         if (!item)
                             return;
                         const QString title = item->title().text();
                         if (on)
                             hidden.erase(title);
                         else
                             hidden.insert(title);
                         item->setVisible(on);
                         setCurvesVisible(plot, title, on);
                         plot.replot();
                         if (toggled)
                             toggled(title, on);
                     });
    syncChecks(plot);
}

void applyHiddenSeries(QwtPlot &plot, const HiddenSeries &hidden)
{
    for (const QString &title : hidden)
        setCurvesVisible(plot, title, false);
    syncChecks(plot);
}

} // namespace torsion::widgets
