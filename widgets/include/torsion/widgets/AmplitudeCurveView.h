#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

#include <QColor>

#include <QStringList>

namespace torsion::widgets {

/// Casing amplitude against engine speed per ring, as in the paper's Figs. 3/4: measured values
/// as markers, transfer-matrix predictions as lines in the same colour. Filtered by series
/// ("P" peripheral-gap, "L" lateral-gap; the standard ring "S" belongs to both) and viscosity.
class AmplitudeCurveView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    explicit AmplitudeCurveView(QWidget *parent = nullptr);
    ~AmplitudeCurveView() override;

    void setData(const AmplitudeCurveData &data);
    [[nodiscard]] const AmplitudeCurveData &data() const { return m_data; }

    /// "P", "L" or empty for all.
    void setSeriesFilter(const QString &series);
    [[nodiscard]] QString seriesFilter() const { return m_series; }
    /// Kinematic viscosity to show [m^2/s]; 0 shows all.
    void setViscosityFilter(double viscosity_m2_per_s);
    [[nodiscard]] double viscosityFilter() const { return m_viscosity; }

    /// The distinct viscosities of the data, ascending [m^2/s] (for a selector).
    [[nodiscard]] std::vector<double> viscosities() const;
    /// The curves that pass the filters, in drawing order.
    [[nodiscard]] std::vector<const AmplitudeCurve *> visibleCurves() const;

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();
    void addBands(const AmplitudeCurve &curve, const QColor &colour);

    AmplitudeCurveData m_data;
    QString m_series;
    double m_viscosity = 0.0;
};

} // namespace torsion::widgets
