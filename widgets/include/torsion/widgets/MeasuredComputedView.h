#pragma once

#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/ShaftLoadView.h>
#include <torsion/widgets/ViewData.h>

#include <QWidget>

namespace torsion::widgets {

class PlotView;
class XAxisLink;

/// Measured against computed for one run, order and place of the shaft line, in three stacked
/// plots over engine speed whose x-axes are linked: the amplitude (measured markers with 1-sigma
/// bars, the computed line with its 1- and 2-sigma bands), the residual measured - computed
/// (markers with the combined 1-sigma, a zero line; hidden when the place is not measured) and,
/// on demand, every shaft's vibratory torque or shear stress at the order (a ShaftLoadView). Shows
/// what setData was given (core computes it). Each plot has the synchronised cursor enabled (its x
/// is engine speed): the application registers them with its speed cursor.
class MeasuredComputedView final : public QWidget, public Figure
{
    Q_OBJECT

public:
    explicit MeasuredComputedView(QWidget *parent = nullptr);
    ~MeasuredComputedView() override;

    void setData(const MeasuredComputedData &data);
    [[nodiscard]] const MeasuredComputedData &data() const { return m_data; }

    void setLoadQuantity(ShaftLoadView::Quantity quantity);
    /// Shows the shaft-load plot (hidden at first: three stacked plots do not fit a laptop's
    /// height).
    void setLoadsVisible(bool visible);
    [[nodiscard]] bool loadsVisible() const { return m_loadsVisible; }
    void setDisplayUnits(const DisplayUnits &units);
    [[nodiscard]] const DisplayUnits &displayUnits() const { return m_units; }

    [[nodiscard]] PlotView *responsePlot() const { return m_response; }
    [[nodiscard]] PlotView *residualPlot() const { return m_residual; }
    [[nodiscard]] ShaftLoadView *loadPlot() const { return m_loads; }

    /// The visible plots, top to bottom (the residual only when the place is measured, the
    /// loads only when shown).
    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    /// One row per block: speed, measured, its sigma, computed, its sigma, residual, its sigma
    /// (in the display units; empty cells where the place is not measured).
    [[nodiscard]] QString dataCsv() const override;

signals:
    void pointerTextChanged(const QString &text);

private:
    void rebuild();
    void drawResponse();
    void drawResidual();

    MeasuredComputedData m_data;
    DisplayUnits m_units;
    PlotView *m_response = nullptr;
    PlotView *m_residual = nullptr;
    ShaftLoadView *m_loads = nullptr;
    XAxisLink *m_link = nullptr;
    bool m_loadsVisible = false;
};

} // namespace torsion::widgets
