#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

namespace torsion::widgets {

/// Residuals of the fluid-law fit: (observed - fitted) / stated error of k (filled circles) and of
/// c (open squares) against frequency, one colour per fluid, with the 0 and +-2 sigma lines. A
/// fit whose errors are honest scatters about 0 with about 95 % of the points inside +-2.
class FitResidualView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    explicit FitResidualView(QWidget *parent = nullptr);
    ~FitResidualView() override;

    void setData(const FitResidualData &data);
    [[nodiscard]] const FitResidualData &data() const { return m_data; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();

    FitResidualData m_data;
};

} // namespace torsion::widgets
