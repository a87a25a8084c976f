#include "PlotArea.h"

#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/DynamicCharacteristicsView.h>
#include <torsion/widgets/OrderMapView.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace torsion::app {

using namespace torsion::widgets;

PlotArea::PlotArea(QWidget *parent) : QTabWidget(parent)
{
    setObjectName(QStringLiteral("plotTabs"));
    setDocumentMode(true);

    // --- per-run views
    m_waveform = new WaveformView;
    auto *waveBar = new QWidget;
    {
        auto *l = new QHBoxLayout(waveBar);
        l->setContentsMargins(4, 2, 4, 2);
        l->addWidget(new QLabel(tr("x-axis:")));
        auto *axis = new QComboBox;
        axis->setObjectName(QStringLiteral("waveformAxis"));
        axis->addItem(tr("Time [s]"));
        axis->addItem(tr("Crank angle [deg]"));
        connect(axis, &QComboBox::currentIndexChanged, this, [this](int i) {
            m_waveform->setXAxis(i == 1 ? WaveformView::XAxis::CrankAngle
                                        : WaveformView::XAxis::Time);
        });
        l->addWidget(axis);
        l->addStretch();
    }
    addFigureTab(m_waveform, QStringLiteral("waveform"), tr("Waveform"), waveBar);
    connect(m_waveform, &WaveformView::pointerTextChanged, this, &PlotArea::pointerTextChanged);

    m_spectrum = new OrderSpectrumView;
    auto *specBar = new QWidget;
    {
        auto *l = new QHBoxLayout(specBar);
        l->setContentsMargins(4, 2, 4, 2);
        auto *phase = new QCheckBox(tr("Show phase"));
        phase->setObjectName(QStringLiteral("spectrumPhase"));
        connect(phase, &QCheckBox::toggled, m_spectrum, &OrderSpectrumView::setPhaseVisible);
        l->addWidget(phase);
        l->addStretch();
    }
    addFigureTab(m_spectrum, QStringLiteral("order_spectrum"), tr("Order spectrum"), specBar);

    m_tracks = new OrderTrackView;
    auto *trackBar = new QWidget;
    {
        auto *l = new QHBoxLayout(trackBar);
        l->setContentsMargins(4, 2, 4, 2);
        l->addWidget(new QLabel(tr("Orders:")));
        auto *orders = new QComboBox;
        orders->setObjectName(QStringLiteral("trackOrders"));
        orders->addItem(tr("Major orders (3, 4.5, 6, 7.5, 9)"),
                        QVariant::fromValue(QList<double>{3.0, 4.5, 6.0, 7.5, 9.0}));
        orders->addItem(tr("Orders 4.5-9 (first mode)"),
                        QVariant::fromValue(QList<double>{4.5, 6.0, 7.5, 9.0}));
        orders->addItem(tr("All orders"), QVariant::fromValue(QList<double>{}));
        connect(orders, &QComboBox::currentIndexChanged, this, [this, orders](int) {
            const QList<double> o = orders->currentData().value<QList<double>>();
            m_tracks->setVisibleOrders(std::vector<double>(o.begin(), o.end()));
        });
        m_tracks->setVisibleOrders({3.0, 4.5, 6.0, 7.5, 9.0});
        l->addWidget(orders);
        auto *ring = new QCheckBox(tr("Show ring"));
        ring->setChecked(true);
        connect(ring, &QCheckBox::toggled, m_tracks, &OrderTrackView::setRingVisible);
        l->addWidget(ring);
        l->addStretch();
    }
    addFigureTab(m_tracks, QStringLiteral("order_tracks"), tr("Order tracks"), trackBar);

    m_orderMap = new OrderMapView;
    addFigureTab(m_orderMap, QStringLiteral("order_map"), tr("Order map"));
    m_campbell = new OrderMapView;
    addFigureTab(m_campbell, QStringLiteral("campbell"), tr("Campbell diagram"));

    // --- campaign figures (paper Figs. 3-8)
    m_fig3 = new AmplitudeCurveView;
    m_fig3->setSeriesFilter(QStringLiteral("P"));
    addFigureTab(m_fig3, QStringLiteral("fig3_amplitude_P"), tr("Fig. 3: amplitude, P series"),
                 amplitudeToolBar(m_fig3, m_fig3Order, m_fig3Viscosity, QStringLiteral("P")));
    m_fig4 = new AmplitudeCurveView;
    m_fig4->setSeriesFilter(QStringLiteral("L"));
    addFigureTab(m_fig4, QStringLiteral("fig4_amplitude_L"), tr("Fig. 4: amplitude, L series"),
                 amplitudeToolBar(m_fig4, m_fig4Order, m_fig4Viscosity, QStringLiteral("L")));

    using Q = DynamicCharacteristicsView::Quantity;
    using A = DynamicCharacteristicsView::Abscissa;
    const auto dynamicView = [](Q q, A a, const QString &title) {
        auto *v = new DynamicCharacteristicsView;
        v->setQuantity(q);
        v->setAbscissa(a);
        v->setTitle(title);
        return v;
    };
    m_fig5 = dynamicView(Q::Stiffness, A::Frequency, tr("k vs frequency near resonance, No.03-L"));
    addFigureTab(m_fig5, QStringLiteral("fig5_k_vs_frequency"), tr("Fig. 5: k vs frequency"));
    m_fig6 = dynamicView(Q::Damping, A::Viscosity, tr("c vs viscosity, P series"));
    addFigureTab(m_fig6, QStringLiteral("fig6_c_vs_viscosity_P"), tr("Fig. 6: c vs viscosity (P)"));
    m_fig7 = dynamicView(Q::Stiffness, A::Viscosity, tr("k vs viscosity, every ring"));
    addFigureTab(m_fig7, QStringLiteral("fig7_k_vs_viscosity"), tr("Fig. 7: k vs viscosity"));
    m_fig8 = dynamicView(Q::Damping, A::Viscosity, tr("c vs viscosity, every ring"));
    addFigureTab(m_fig8, QStringLiteral("fig8_c_vs_viscosity"), tr("Fig. 8: c vs viscosity"));

    for (QWidget *w :
         std::initializer_list<QWidget *>{m_spectrum, m_tracks, m_orderMap, m_campbell, m_fig3,
                                          m_fig4, m_fig5, m_fig6, m_fig7, m_fig8})
        connect(static_cast<PlotView *>(w), &PlotView::pointerTextChanged, this,
                &PlotArea::pointerTextChanged);
    setLogColourScale(true);
}

PlotArea::~PlotArea() = default;

QWidget *PlotArea::addFigureTab(QWidget *view, const QString &name, const QString &title,
                                QWidget *toolBar)
{
    auto *tab = new QWidget;
    auto *layout = new QVBoxLayout(tab);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    if (toolBar)
        layout->addWidget(toolBar);
    layout->addWidget(view, 1);
    view->setObjectName(name);
    addTab(tab, title);
    m_figures.push_back({name, title, dynamic_cast<Figure *>(view), tab});
    return tab;
}

QWidget *PlotArea::amplitudeToolBar(AmplitudeCurveView *view, QComboBox *&order,
                                    QComboBox *&viscosity, const QString &series)
{
    auto *bar = new QWidget;
    auto *l = new QHBoxLayout(bar);
    l->setContentsMargins(4, 2, 4, 2);
    l->addWidget(new QLabel(tr("Series:")));
    auto *seriesBox = new QComboBox;
    seriesBox->addItem(tr("Peripheral gap (P)"), QStringLiteral("P"));
    seriesBox->addItem(tr("Lateral gap (L)"), QStringLiteral("L"));
    seriesBox->addItem(tr("All rings"), QString());
    seriesBox->setCurrentIndex(series == QLatin1String("L") ? 1 : 0);
    connect(seriesBox, &QComboBox::currentIndexChanged, view,
            [view, seriesBox](int) { view->setSeriesFilter(seriesBox->currentData().toString()); });
    l->addWidget(seriesBox);
    l->addWidget(new QLabel(tr("Viscosity:")));
    viscosity = new QComboBox;
    viscosity->setObjectName(QStringLiteral("viscosity"));
    QComboBox *v = viscosity;
    connect(viscosity, &QComboBox::activated, view,
            [view, v](int) { view->setViscosityFilter(v->currentData().toDouble()); });
    l->addWidget(viscosity);
    l->addWidget(new QLabel(tr("Order:")));
    order = new QComboBox;
    order->setObjectName(QStringLiteral("order"));
    connect(order, &QComboBox::activated, this, [this](int) { refreshAmplitudeFigures(); });
    l->addWidget(order);
    l->addStretch();
    return bar;
}

void PlotArea::refreshViscosityChoices(AmplitudeCurveView *view, QComboBox *combo)
{
    const double current = view->viscosityFilter();
    combo->clear();
    combo->addItem(tr("All"), 0.0);
    for (double nu : view->viscosities())
        combo->addItem(tr("%1 m²/s").arg(nu, 0, 'g', 3), nu);
    // The paper's Figs. 3/4 are at the standard fluid, 0.10 m^2/s.
    const double wanted = current > 0.0 ? current : 0.1;
    for (int i = 0; i < combo->count(); ++i)
        if (std::abs(combo->itemData(i).toDouble() - wanted) < 1e-9) {
            combo->setCurrentIndex(i);
            view->setViscosityFilter(wanted);
            return;
        }
    view->setViscosityFilter(0.0);
}

void PlotArea::refreshAmplitudeFigures()
{
    if (!m_result) {
        m_fig3->setData({});
        m_fig4->setData({});
        return;
    }
    const std::vector<double> orders = resultOrders(*m_result);
    for (auto [view, orderBox, viscosityBox] : {std::tuple{m_fig3, m_fig3Order, m_fig3Viscosity},
                                                std::tuple{m_fig4, m_fig4Order, m_fig4Viscosity}}) {
        double order = orderBox->currentData().toDouble();
        if (orderBox->count() != int(orders.size())) {
            orderBox->clear();
            for (double o : orders)
                orderBox->addItem(QString::number(o), o);
            // Default: the order with the largest measured casing amplitude (the resonance the
            // damper fights), like the paper's plots of the main order.
            order = 0.0;
            double largest = -1.0;
            for (const core::CampaignRunResult &r : m_result->runs)
                for (const core::CampaignOrderPoint &p : r.orders)
                    if (p.casingAmplitude_rad > largest) {
                        largest = p.casingAmplitude_rad;
                        order = p.order;
                    }
            orderBox->setCurrentIndex(orderBox->findData(order));
        }
        view->setData(amplitudeCurves(*m_result, order));
        refreshViscosityChoices(view, viscosityBox);
    }
}

void PlotArea::setRunViews(std::shared_ptr<const RunViews> views)
{
    m_runViews = std::move(views);
    if (!m_runViews)
        return;
    m_waveform->setData(m_runViews->waveform);
    m_spectrum->setData(m_runViews->spectrum);
    m_spectrum->setTitle(tr("%1 at %2 r/min")
                             .arg(m_runViews->spectrum.runName)
                             .arg(m_runViews->spectrum.meanSpeed_rpm, 0, 'f', 0));
    m_tracks->setData(m_runViews->tracks);
    m_tracks->setTitle(m_runViews->tracks.runName);
    m_orderMap->setData(m_runViews->orderMap);
    m_orderMap->setTitle(tr("Order map, casing: %1").arg(m_runViews->orderMap.runName));
    m_campbell->setData(m_runViews->campbell);
    m_campbell->setTitle(tr("Campbell diagram, casing: %1").arg(m_runViews->campbell.runName));
    emit runViewsShown(m_runViews->waveform.runName);
}

void PlotArea::setCampaignResult(std::shared_ptr<const core::CampaignResult> result)
{
    m_result = std::move(result);
    refreshAmplitudeFigures();
    if (!m_result) {
        for (auto *v : {m_fig5, m_fig6, m_fig7, m_fig8})
            v->setData({});
        return;
    }
    const auto points = [this](const char *id) {
        const core::FigureData *f = m_result->figure(id);
        return f ? f->points : std::vector<core::FigurePoint>{};
    };
    m_fig5->setData(
        figurePoints(points("fig5_stiffness_vs_frequency_No03L"), *m_result, true, true));
    m_fig6->setData(figurePoints(points("fig6_damping_vs_viscosity_peripheral_series"), *m_result,
                                 false, false));
    m_fig7->setData(figurePoints(points("fig7_stiffness_vs_viscosity"), *m_result, true, false));
    m_fig8->setData(figurePoints(points("fig8_damping_vs_viscosity"), *m_result, false, false));
}

void PlotArea::setLogColourScale(bool log)
{
    m_orderMap->setLogScale(log);
    m_campbell->setLogScale(log);
}

std::vector<PlotArea::FigureEntry> PlotArea::figures() const
{
    return m_figures;
}

Figure *PlotArea::currentFigure() const
{
    for (const FigureEntry &e : m_figures)
        if (e.tab == currentWidget())
            return e.figure;
    return nullptr;
}

QString PlotArea::currentFigureName() const
{
    for (const FigureEntry &e : m_figures)
        if (e.tab == currentWidget())
            return e.name;
    return {};
}

} // namespace torsion::app
