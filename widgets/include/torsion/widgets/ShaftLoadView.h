#pragma once

#include <torsion/widgets/Figure.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ViewData.h>

namespace torsion::widgets {

/// Vibratory torque or nominal shear stress of every shaft of the shaft line against engine
/// speed: one curve per shaft (colour, then line style, by shaft), the quantity chosen with
/// setQuantity. Shows what setData was given (the prediction is computed in core).
class ShaftLoadView final : public PlotView, public Figure
{
    Q_OBJECT

public:
    enum class Quantity {
        Torque,     ///< ShaftLoadData::Shaft::vibratoryTorque_Nm [N m]
        ShearStress ///< ShaftLoadData::Shaft::shearStress_MPa [MPa]; shafts without it are left out
    };

    explicit ShaftLoadView(QWidget *parent = nullptr);
    ~ShaftLoadView() override;

    void setData(const ShaftLoadData &data);
    [[nodiscard]] const ShaftLoadData &data() const { return m_data; }

    void setQuantity(Quantity quantity);
    [[nodiscard]] Quantity quantity() const { return m_quantity; }

    [[nodiscard]] QList<QwtPlot *> figurePlots() override;
    [[nodiscard]] std::unique_ptr<QWidget> createPrintCopy() const override;
    /// speed and one column per drawn shaft, in the unit of the quantity shown.
    [[nodiscard]] QString dataCsv() const override;

protected:
    void displayUnitsChanged() override { rebuild(); }

private:
    void rebuild();
    /// The values of `shaft` for the current quantity (may be empty).
    [[nodiscard]] const std::vector<double> &valuesOf(const ShaftLoadData::Shaft &shaft) const;

    ShaftLoadData m_data;
    Quantity m_quantity = Quantity::Torque;
};

} // namespace torsion::widgets
