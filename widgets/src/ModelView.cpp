#include <torsion/widgets/ModelView.h>

#include <torsion/widgets/FigureExporter.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/ShaftModelTableModel.h>
#include <torsion/widgets/ViewStyle.h>

#include <QHeaderView>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <QwtLogScaleEngine>
#include <QwtPlotCurve>
#include <QwtPlotMarker>
#include <QwtScaleDraw>
#include <QwtSymbol>
#include <QwtText>

#include <algorithm>
#include <cmath>

namespace torsion::widgets {

namespace {

/// Where the ring is drawn: this far right of its casing station on the station axis.
constexpr double ringOffset = 0.3;

/// Labels integer ticks of the station axis with the station names.
class StationScaleDraw final : public QwtScaleDraw
{
public:
    explicit StationScaleDraw(QStringList names) : m_names(std::move(names)) {}

    QwtText label(double value) const override
    {
        const double r = std::round(value);
        if (std::abs(value - r) > 1e-6 || r < 0.0 || r >= double(m_names.size()))
            return {};
        return m_names[static_cast<qsizetype>(r)];
    }

private:
    QStringList m_names;
};

} // namespace

ModelView::ModelView(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *splitter = new QSplitter(Qt::Vertical, this);
    layout->addWidget(splitter);

    m_table = new ShaftModelTableModel(this);
    m_tableView = new QTableView(splitter);
    m_tableView->setObjectName(QStringLiteral("shaftModelTable"));
    m_tableView->setModel(m_table);
    m_tableView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tableView->verticalHeader()->setVisible(false);
    m_tableView->setAlternatingRowColors(true);

    m_modePlot = new PlotView(splitter);
    m_modePlot->setObjectName(QStringLiteral("modeShapePlot"));
    m_modePlot->setTitle(tr("Mode shapes"));
    m_modePlot->setAxisTitles(QString(), tr("Relative amplitude [-]"));
    m_frfPlot = new PlotView(splitter);
    m_frfPlot->setObjectName(QStringLiteral("frfPlot"));
    m_frfPlot->setTitle(tr("Receptance at the pulley"));
    m_frfPlot->setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine);
    for (PlotView *p : {m_modePlot, m_frfPlot})
        connect(p, &PlotView::pointerTextChanged, this, &ModelView::pointerTextChanged);
    // The table shows a few stations at once; the plots share the rest.
    m_tableView->setMinimumHeight(5 * m_tableView->verticalHeader()->defaultSectionSize());
    // The mode shapes need the most: their station names stand below the axis.
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 4);
    splitter->setStretchFactor(2, 3);
    splitter->setSizes({250, 400, 300});
}

ModelView::~ModelView() = default;

void ModelView::setShaftModel(const ShaftModelData &model)
{
    m_table->setShaftModel(model);
    setResults(model);
}

void ModelView::setResults(const ShaftModelData &model)
{
    m_results = model;
    rebuildPlots();
}

void ModelView::setDisplayUnits(const DisplayUnits &units)
{
    if (units == m_units)
        return;
    m_units = units;
    m_table->setDisplayUnits(units);
    for (PlotView *p : {m_modePlot, m_frfPlot})
        p->setDisplayUnits(units);
    rebuildPlots();
}

void ModelView::rebuildPlots()
{
    m_frfPlot->setAxisTitles(tr("Frequency [%1]").arg(m_units.frequencyUnit()),
                             tr("|Θ/T| [%1/(N m)]").arg(m_units.angleUnit()));
    m_modePlot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    m_modePlot->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    m_frfPlot->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    QStringList names;
    for (const auto &s : m_results.stations)
        names.push_back(s.name);
    auto *stationDraw = new StationScaleDraw(names);
    stationDraw->setLabelRotation(-35.0);
    stationDraw->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    m_modePlot->setAxisScaleDraw(QwtAxis::XBottom, stationDraw);
    const double xMax =
        std::max({1.0, double(names.size()) - 0.75, m_results.damperStation + ringOffset + 0.25});
    m_modePlot->setAxisScale(QwtAxis::XBottom, -0.25, xMax, 1.0);
    m_modePlot->setAxisScale(QwtAxis::YLeft, m_results.damperStation >= 0 ? -1.28 : -1.1, 1.1);
    for (size_t m = 0; m < m_results.modes.size(); ++m) {
        const auto &mode = m_results.modes[m];
        const QColor c = style::seriesColour(static_cast<int>(m));
        auto *curve =
            new QwtPlotCurve(tr("Mode %1: %2 %3")
                                 .arg(m + 1)
                                 .arg(m_units.frequencyFrom_Hz(mode.frequency_Hz), 0, 'f', 1)
                                 .arg(m_units.frequencyUnit()));
        curve->setPen(c, 1.5);
        curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(c), QPen(c), QSize(6, 6)));
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        QVector<double> x, y;
        for (size_t i = 0; i < mode.shape.size(); ++i) {
            x.push_back(double(i));
            y.push_back(mode.shape[i]);
        }
        curve->setSamples(x, y);
        curve->attach(m_modePlot);
        // The inertia ring: an open diamond beside its casing station, joined to it by a dashed
        // line (the fluid film between them), so the ring's motion relative to the casing reads
        // at a glance.
        const int casing = m_results.damperStation;
        if (std::isfinite(mode.ringAmplitude) && casing >= 0 &&
            size_t(casing) < mode.shape.size()) {
            const double xRing = casing + ringOffset;
            auto *film = new QwtPlotCurve(tr("Mode %1: damper ring").arg(m + 1));
            film->setPen(c, 1.0, Qt::DashLine);
            film->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            film->setItemAttribute(QwtPlotItem::Legend, false);
            film->setSamples(QVector<double>{double(casing), xRing},
                             QVector<double>{mode.shape[size_t(casing)], mode.ringAmplitude});
            film->attach(m_modePlot);
            auto *ring = new QwtPlotMarker(tr("Mode %1: damper ring").arg(m + 1));
            ring->setSymbol(
                new QwtSymbol(QwtSymbol::Diamond, QBrush(Qt::white), QPen(c, 1.5), QSize(9, 9)));
            ring->setValue(xRing, mode.ringAmplitude);
            ring->attach(m_modePlot);
        }
    }
    if (m_results.damperStation >= 0) {
        auto *label = new QwtPlotMarker(tr("damper ring"));
        QwtText text(tr("ring"));
        text.setColor(palette().color(QPalette::Text));
        label->setLabel(text);
        label->setLabelAlignment(Qt::AlignTop | Qt::AlignHCenter);
        label->setValue(m_results.damperStation + ringOffset, -1.27); // below every amplitude
        label->attach(m_modePlot);
    }
    QVector<double> f, a;
    for (size_t i = 0;
         i < std::min(m_results.frfFrequency_Hz.size(), m_results.frfAmplitude_rad_per_Nm.size());
         ++i)
        if (m_results.frfAmplitude_rad_per_Nm[i] > 0.0) { // log axis: positive values only
            f.push_back(m_units.frequencyFrom_Hz(m_results.frfFrequency_Hz[i]));
            a.push_back(m_units.angleFrom_rad(m_results.frfAmplitude_rad_per_Nm[i]));
        }
    auto *frf = new QwtPlotCurve(tr("Pulley receptance"));
    frf->setPen(style::casingColour(), 1.5);
    frf->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    frf->setSamples(f, a);
    frf->attach(m_frfPlot);
    m_frfPlot->setAxisAutoScale(QwtAxis::XBottom, true);
    m_frfPlot->setAxisAutoScale(QwtAxis::YLeft, true);
    for (PlotView *p : {m_modePlot, m_frfPlot}) {
        p->replot();
        p->resetZoomBase();
    }
}

QList<QwtPlot *> ModelView::figurePlots()
{
    return {m_modePlot, m_frfPlot};
}

std::unique_ptr<QWidget> ModelView::createPrintCopy() const
{
    auto copy = std::make_unique<ModelView>();
    copy->setDisplayUnits(m_units);
    copy->setResults(m_results);
    copy->m_modePlot->copyViewStateFrom(*m_modePlot);
    copy->m_frfPlot->copyViewStateFrom(*m_frfPlot);
    return copy;
}

QString ModelView::dataCsv() const
{
    QString out =
        QStringLiteral("# mode shapes\nmode,frequency [%1],station,relative amplitude [-]\n")
            .arg(m_units.frequencyUnit());
    for (size_t m = 0; m < m_results.modes.size(); ++m)
        for (size_t i = 0; i < m_results.modes[m].shape.size(); ++i)
            out += QStringLiteral("%1,%2,%3,%4\n")
                       .arg(m + 1)
                       .arg(m_units.frequencyFrom_Hz(m_results.modes[m].frequency_Hz), 0, 'g', 8)
                       .arg(i < m_results.stations.size() ? m_results.stations[i].name
                                                          : QString::number(i))
                       .arg(m_results.modes[m].shape[i], 0, 'g', 8);
    for (size_t m = 0; m < m_results.modes.size(); ++m)
        if (std::isfinite(m_results.modes[m].ringAmplitude))
            out += QStringLiteral("%1,%2,damper ring,%3\n")
                       .arg(m + 1)
                       .arg(m_units.frequencyFrom_Hz(m_results.modes[m].frequency_Hz), 0, 'g', 8)
                       .arg(m_results.modes[m].ringAmplitude, 0, 'g', 8);
    out += FigureExporter::curvesToCsv(*m_frfPlot);
    return out;
}

} // namespace torsion::widgets
