#include <torsion/widgets/ShaftLoadView.h>

#include <torsion/widgets/ViewStyle.h>

#include <QPen>
#include <QwtPlotCurve>

#include <algorithm>

namespace torsion::widgets {

ShaftLoadView::ShaftLoadView(QWidget *parent) : PlotView(parent)
{
    rebuild();
}

ShaftLoadView::~ShaftLoadView() = default;

void ShaftLoadView::setData(const ShaftLoadData &data)
{
    m_data = data;
    rebuild();
}

void ShaftLoadView::setQuantity(Quantity quantity)
{
    m_quantity = quantity;
    rebuild();
}

const std::vector<double> &ShaftLoadView::valuesOf(const ShaftLoadData::Shaft &shaft) const
{
    return m_quantity == Quantity::Torque ? shaft.vibratoryTorque_Nm : shaft.shearStress_MPa;
}

void ShaftLoadView::rebuild()
{
    const bool torque = m_quantity == Quantity::Torque;
    const double xs = displayUnits().speedScale();
    setAxisTitles(tr("Engine speed [%1]").arg(displayUnits().speedUnit()),
                  torque ? tr("Vibratory torque [N m]") : tr("Nominal shear stress [MPa]"));
    setTitle(torque ? tr("Shaft vibratory torque") : tr("Shaft nominal shear stress"));
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    int drawn = 0;
    for (size_t i = 0; i < m_data.shafts.size(); ++i) {
        const ShaftLoadData::Shaft &shaft = m_data.shafts[i];
        const std::vector<double> &values = valuesOf(shaft);
        if (values.empty())
            continue;
        const auto n =
            static_cast<std::ptrdiff_t>(std::min(values.size(), m_data.speed_rpm.size()));
        const int k = static_cast<int>(i);
        auto *curve = new QwtPlotCurve(shaft.name);
        const style::SeriesStyle look = style::seriesStyle(k);
        curve->setPen(QPen(look.colour, 1.5, look.line));
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->setSamples(DisplayUnits::scaled(m_data.speed_rpm, xs, size_t(n)),
                          QVector<double>(values.begin(), values.begin() + n));
        curve->attach(this);
        ++drawn;
    }
    QString footer = m_data.note;
    if (drawn == 0 && !m_data.shafts.empty() && !torque)
        footer = tr("No shaft of the model has a diameter: no nominal shear stress.");
    setFooter(footer);
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
    replot();
    resetZoomBase();
}

QList<QwtPlot *> ShaftLoadView::figurePlots()
{
    return {this};
}

std::unique_ptr<QWidget> ShaftLoadView::createPrintCopy() const
{
    auto copy = std::make_unique<ShaftLoadView>();
    copy->setDisplayUnits(displayUnits());
    copy->m_quantity = m_quantity;
    copy->setData(m_data);
    copy->copyViewStateFrom(*this);
    return copy;
}

QString ShaftLoadView::dataCsv() const
{
    const QString unit = m_quantity == Quantity::Torque ? QStringLiteral("vibratory torque [N m]")
                                                        : QStringLiteral("shear stress [MPa]");
    QString out = QStringLiteral("speed [%1]").arg(displayUnits().speedUnit());
    std::vector<const std::vector<double> *> columns;
    for (const ShaftLoadData::Shaft &shaft : m_data.shafts)
        if (!valuesOf(shaft).empty()) {
            out += QStringLiteral(",%1 %2").arg(shaft.name, unit);
            columns.push_back(&valuesOf(shaft));
        }
    out += QLatin1Char('\n');
    for (size_t s = 0; s < m_data.speed_rpm.size(); ++s) {
        out += QString::number(displayUnits().speedFrom_rpm(m_data.speed_rpm[s]), 'g', 8);
        for (const std::vector<double> *c : columns)
            out +=
                QLatin1Char(',') + (s < c->size() ? QString::number((*c)[s], 'g', 8) : QString());
        out += QLatin1Char('\n');
    }
    return out;
}

} // namespace torsion::widgets
