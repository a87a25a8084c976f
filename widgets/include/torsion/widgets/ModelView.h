#pragma once

#include <torsion/widgets/DisplayUnits.h>
#include <torsion/widgets/Figure.h>
#include <torsion/widgets/ViewData.h>

#include <QWidget>

class QTableView;

namespace torsion::widgets {

class PlotView;
class ShaftModelTableModel;

/// The shaft-line model: station/shaft/damper table editor over a ShaftModelTableModel, the
/// mode shapes (relative amplitude per station, one curve per mode) and the receptance FRF at
/// the pulley (log amplitude vs frequency). The plots show what setShaftModel was given: the
/// application recomputes modes and FRF in core after an edit and sets them again.
class ModelView final : public QWidget, public Figure
{
    Q_OBJECT

public:
    explicit ModelView(QWidget *parent = nullptr);
    ~ModelView() override;

    /// Shows `model` in the table and its modes/FRF in the plots.
    void setShaftModel(const ShaftModelData &model);
    /// Updates only the plots (modes and FRF of `model`), keeping the table as edited.
    void setResults(const ShaftModelData &model);

    /// Frequencies (receptance axis, mode legends, CSV) in `units.frequency`, the receptance
    /// in `units.angle` per N m; rebuilds the plots.
    void setDisplayUnits(const DisplayUnits &units);
    [[nodiscard]] const DisplayUnits &displayUnits() const { return m_units; }

    [[nodiscard]] ShaftModelTableModel *tableModel() const { return m_table; }
    [[nodiscard]] QTableView *tableView() const { return m_tableView; }
    [[nodiscard]] PlotView *modeShapePlot() const { return m_modePlot; }
    [[nodiscard]] PlotView *frfPlot() const { return m_frfPlot; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

signals:
    void pointerTextChanged(const QString &text);

private:
    void rebuildPlots();

    ShaftModelData m_results;
    ShaftModelTableModel *m_table = nullptr;
    QTableView *m_tableView = nullptr;
    PlotView *m_modePlot = nullptr;
    PlotView *m_frfPlot = nullptr;
    DisplayUnits m_units;
};

} // namespace torsion::widgets
