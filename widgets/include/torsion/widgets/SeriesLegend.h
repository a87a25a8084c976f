#pragma once

#include <QString>
#include <QwtPlot>

#include <functional>
#include <set>

class QwtPlotItem;

namespace torsion::widgets {

/// Names of the series a user hid through a legend, kept by a view across rebuilds and handed
/// to its print copies (a hidden series stays hidden in exports). Keyed by the series' title.
using HiddenSeries = std::set<QString>;

/// Gives `plot` a legend at `position` whose entries are check boxes: unchecking an entry hides
/// its series, checking shows it again; then `hidden` is updated and `plot` replotted. A series
/// is the entry's curve and its companions: curves without a legend entry whose title is the
/// entry's or starts with it and a space ("Order 3 ring" follows "Order 3", a phase drawn under
/// its amplitude's title follows the amplitude).
/// `toggled` (optional) is called after with the title and the new visibility (views that
/// draw one series on several plots follow it there). The view owns `hidden`.
void installSeriesLegend(QwtPlot &plot, QwtPlot::LegendPosition position, HiddenSeries &hidden,
                         std::function<void(const QString &title, bool visible)> toggled = {});

/// Hides every series of `plot` named in `hidden` (with its companions) and sets each legend
/// entry's check mark from its item's visibility. Call after the curves were (re)built.
void applyHiddenSeries(QwtPlot &plot, const HiddenSeries &hidden);

} // namespace torsion::widgets
