#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

#include <QColor>
#include <QStringList>

#include <map>

namespace torsion::widgets {

/// Identified dynamic characteristics of the damper (paper Figs. 5-8): stiffness k or damping
/// c against frequency or viscosity, one colour per ring, each point with a +/- 1 sigma error
/// bar (QwtPlotIntervalCurve). Ill-conditioned points (ring nearly locked, DOMAIN.md section 3)
/// are drawn as hollow red crosses and explained in the canvas tooltip. Fitted fluid laws are
/// solid lines in their ring's colour, the Newtonian reference c = K_g rho nu dashed.
class DynamicCharacteristicsView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    enum class Quantity { Stiffness, Damping };
    enum class Abscissa { Frequency, Viscosity };

    explicit DynamicCharacteristicsView(QWidget *parent = nullptr);
    ~DynamicCharacteristicsView() override;

    void setData(const DynamicCharacteristicsData &data);
    [[nodiscard]] const DynamicCharacteristicsData &data() const { return m_data; }

    void setQuantity(Quantity quantity);
    [[nodiscard]] Quantity quantity() const { return m_quantity; }
    void setAbscissa(Abscissa abscissa);
    [[nodiscard]] Abscissa abscissa() const { return m_abscissa; }
    /// Rings to draw (empty = all) and series ("P", "L", empty = all; "S" passes both).
    void setRingFilter(const QStringList &rings);
    void setSeriesFilter(const QString &series);

    /// Plot position (x, y) of a point in the current quantity/abscissa (a frequency in the
    /// frequency unit of displayUnits()).
    [[nodiscard]] QPointF position(const DynamicPoint &p) const;
    /// Tooltip text for the point nearest to canvas pixel `pos` within 8 px; empty if none.
    [[nodiscard]] QString toolTipAt(const QPoint &canvasPos) const;
    [[nodiscard]] std::vector<const DynamicPoint *> visiblePoints() const;
    /// The law lines drawn now: those of the current quantity and abscissa, rings and series.
    [[nodiscard]] std::vector<const LawLine *> visibleLines() const;

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    [[nodiscard]] QString dataCsv() const override;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();
    void addLawLines(std::map<QString, QColor> &colours, int colourIndex);

    DynamicCharacteristicsData m_data;
    Quantity m_quantity = Quantity::Stiffness;
    Abscissa m_abscissa = Abscissa::Viscosity;
    QStringList m_rings;
    QString m_series;
};

} // namespace torsion::widgets
