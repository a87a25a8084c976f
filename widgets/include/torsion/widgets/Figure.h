#pragma once

#include <QList>
#include <QString>

#include <memory>

class QWidget;
class QwtPlot;

namespace torsion::widgets {

/// What every exportable view offers the exporter. A view is a QWidget that also implements
/// Figure; its plots are stacked top to bottom in the exported figure.
class Figure
{
public:
    virtual ~Figure() = default;

    /// The Qwt plots of the figure, top to bottom (one for most views).
    [[nodiscard]] virtual QList<QwtPlot *> figurePlots() = 0;

    /// A new, unparented view of the same type showing the same (shared) data and the same
    /// visible ranges and options. The exporter restyles and renders this copy, never the live
    /// widget. The returned widget implements Figure.
    [[nodiscard]] virtual std::unique_ptr<QWidget> createPrintCopy() const = 0;

    /// The data behind the plot as CSV text (header line with units, then one row per value).
    [[nodiscard]] virtual QString dataCsv() const = 0;
};

} // namespace torsion::widgets
