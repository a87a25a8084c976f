#include "PlotArea.h"

#include "ComparisonTab.h"
#include "SpeedCursor.h"

#include <torsion/core/campaign/FluidFit.h>
#include <torsion/core/Error.h>
#include <torsion/widgets/AmplitudeCurveView.h>
#include <torsion/widgets/DynamicCharacteristicsView.h>
#include <torsion/widgets/FitResidualView.h>
#include <torsion/widgets/MeasuredComputedView.h>
#include <torsion/widgets/OrderMapView.h>
#include <torsion/widgets/OrderSpectrumView.h>
#include <torsion/widgets/OrderTrackView.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <algorithm>
#include <set>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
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
    m_runFigures.push_back(
        {QStringLiteral("waveform"), tr("Waveform"), m_waveform,
         addFigureTab(m_waveform, QStringLiteral("waveform"), tr("Waveform"), waveBar)});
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
        auto *hint = new QLabel(tr("Double-click: harmonic cursor"));
        hint->setToolTip(tr("Lines at the multiples of the order double-clicked and their "
                            "amplitudes; Esc clears them"));
        l->addWidget(hint);
    }
    m_runFigures.push_back({QStringLiteral("order_spectrum"), tr("Order spectrum"), m_spectrum,
                            addFigureTab(m_spectrum, QStringLiteral("order_spectrum"),
                                         tr("Order spectrum"), specBar)});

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
        // One order at a time: what overlaid runs are compared at.
        for (double o : {3.0, 4.5, 6.0, 7.5, 9.0})
            orders->addItem(tr("Order %1").arg(o), QVariant::fromValue(QList<double>{o}));
        m_trackOrders = orders;
        connect(orders, &QComboBox::currentIndexChanged, this, [this, orders](int) {
            if (!orders->currentData().isValid())
                return; // the entry of a cut
            if (m_tracksShowCut)
                return showRunTracks();
            const QList<double> o = orders->currentData().value<QList<double>>();
            m_tracks->setVisibleOrders(std::vector<double>(o.begin(), o.end()));
        });
        m_tracks->setVisibleOrders({3.0, 4.5, 6.0, 7.5, 9.0});
        l->addWidget(orders);
        auto *ring = new QCheckBox(tr("Show ring"));
        ring->setChecked(true);
        connect(ring, &QCheckBox::toggled, m_tracks, &OrderTrackView::setRingVisible);
        l->addWidget(ring);
        auto *phase = new QCheckBox(tr("Show phase"));
        phase->setObjectName(QStringLiteral("trackPhase"));
        connect(phase, &QCheckBox::toggled, m_tracks, &OrderTrackView::setPhaseVisible);
        l->addWidget(phase);
        l->addStretch();
    }
    m_runFigures.push_back(
        {QStringLiteral("order_tracks"), tr("Order tracks"), m_tracks,
         addFigureTab(m_tracks, QStringLiteral("order_tracks"), tr("Order tracks"), trackBar)});

    m_orderMap = new OrderMapView;
    m_runFigures.push_back({QStringLiteral("order_map"), tr("Order map"), m_orderMap,
                            addFigureTab(m_orderMap, QStringLiteral("order_map"), tr("Order map"),
                                         cutBar(m_orderMap, QStringLiteral("orderMapCut")))});
    m_campbell = new OrderMapView;
    m_runFigures.push_back(
        {QStringLiteral("campbell"), tr("Campbell diagram"), m_campbell,
         addFigureTab(m_campbell, QStringLiteral("campbell"), tr("Campbell diagram"),
                      cutBar(m_campbell, QStringLiteral("campbellCut")))});

    m_comparison = new ComparisonTab;
    addTab(m_comparison, tr("Measured vs computed"));
    m_runFigures.push_back({QStringLiteral("measured_computed"), tr("Measured vs computed"),
                            m_comparison->view(), m_comparison});
    connect(m_comparison->view(), &MeasuredComputedView::pointerTextChanged, this,
            &PlotArea::pointerTextChanged);

    m_speedCursor = new SpeedCursor(this);
    m_speedCursor->setWaveform(m_waveform);
    for (PlotView *v : std::initializer_list<PlotView *>{
             m_tracks, m_orderMap, m_campbell, m_comparison->view()->responsePlot(),
             m_comparison->view()->residualPlot(), m_comparison->view()->loadPlot()})
        m_speedCursor->addSpeedView(v);

    for (QWidget *w :
         std::initializer_list<QWidget *>{m_spectrum, m_tracks, m_orderMap, m_campbell})
        connect(static_cast<PlotView *>(w), &PlotView::pointerTextChanged, this,
                &PlotArea::pointerTextChanged);
    setLogColourScale(true);
}

PlotArea::~PlotArea() = default;

QWidget *PlotArea::cutBar(OrderMapView *view, const QString &name)
{
    auto *bar = new QWidget;
    auto *l = new QHBoxLayout(bar);
    l->setContentsMargins(4, 2, 4, 2);
    l->addWidget(new QLabel(tr("Double-click cuts:")));
    auto *mode = new QComboBox;
    mode->setObjectName(name);
    mode->addItem(tr("the order → Order tracks"), int(Cut::Order));
    mode->addItem(tr("the speed → Order spectrum"), int(Cut::Speed));
    mode->setToolTip(tr("A double-click on the map cuts the order there (amplitude and phase vs "
                        "speed) into Order tracks, or the order spectrum of the analysis block "
                        "at that speed into Order spectrum. A click sets the speed cursor."));
    l->addWidget(mode);
    l->addStretch();
    connect(view, &PlotView::canvasDoubleClicked, this, [this, view, mode](QPointF pos) {
        cutAt(view, pos, Cut(mode->currentData().toInt()));
    });
    return bar;
}

void PlotArea::cutAt(OrderMapView *view, QPointF pos, Cut cut)
{
    if (!m_runViews || !m_runViews->result)
        return;
    const bool campbell = view == m_campbell;
    const QString source = campbell ? tr("Campbell diagram") : tr("order map");
    const auto tabOf = [this](const QString &name) {
        for (const FigureEntry &e : m_runFigures)
            if (e.name == name)
                return e.tab;
        return static_cast<QWidget *>(nullptr);
    };
    try {
        // The maps show speed and frequency in the display units; the cuts work in r/min and Hz.
        const double speed_rpm = m_units.speedTo_rpm(pos.x());
        if (cut == Cut::Speed) {
            const OrderSpectrumData d = spectrumAtSpeed(*m_runViews, speed_rpm);
            m_spectrum->setOverlay({}); // a cut is of the current run: it replaces an overlay
            m_spectrum->setData(d);
            m_spectrumCutSource = source;
            showSpectrumTitle();
            setCurrentWidget(tabOf(QStringLiteral("order_spectrum")));
            return;
        }
        // On the Campbell diagram the point (N, f) lies on order n = 60 f / N.
        const double order =
            campbell ? 60.0 * m_units.frequencyTo_Hz(pos.y()) / speed_rpm : pos.y();
        const OrderTrackData d = orderCut(*m_runViews, order);
        {
            const QSignalBlocker block(m_trackOrders);
            if (m_tracksShowCut)
                m_trackOrders->removeItem(m_trackOrders->count() - 1);
            else
                m_tracksChoiceBeforeCut = m_trackOrders->currentIndex();
            m_trackOrders->addItem(tr("Cut: order %1").arg(d.tracks.front().order));
            m_trackOrders->setCurrentIndex(m_trackOrders->count() - 1);
        }
        m_tracksShowCut = true;
        m_tracks->setOverlay({}); // a cut is of the current run: it replaces an overlay
        m_tracks->setVisibleOrders({});
        m_tracks->setData(d);
        if (auto *phase = findChild<QCheckBox *>(QStringLiteral("trackPhase")))
            phase->setChecked(true);
        m_tracks->setTitle(
            tr("Order %1 cut from the %2: %3").arg(d.tracks.front().order).arg(source, d.runName));
        setCurrentWidget(tabOf(QStringLiteral("order_tracks")));
    } catch (const core::InputError &e) {
        emit pointerTextChanged(tr("Nothing to cut there: %1").arg(QString::fromUtf8(e.what())));
    }
}

void PlotArea::showRunTracks()
{
    if (m_tracksShowCut) {
        const QSignalBlocker block(m_trackOrders);
        const int cutItem = m_trackOrders->count() - 1;
        if (m_trackOrders->currentIndex() == cutItem) // a new run: back to the choice before
            m_trackOrders->setCurrentIndex(m_tracksChoiceBeforeCut);
        m_trackOrders->removeItem(cutItem);
        m_tracksShowCut = false;
    }
    const QList<double> o = m_trackOrders->currentData().value<QList<double>>();
    m_tracks->setVisibleOrders(std::vector<double>(o.begin(), o.end()));
    if (!m_runViews)
        return;
    m_tracks->setData(m_runViews->tracks);
    m_tracks->setTitle(m_runViews->tracks.runName);
}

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
    return tab;
}

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

/// The view of a k/c figure: quantity and abscissa from the figure's quantity.
void configurePointsView(DynamicCharacteristicsView *view, core::FigureQuantity quantity)
{
    using Q = DynamicCharacteristicsView::Quantity;
    using A = DynamicCharacteristicsView::Abscissa;
    view->setQuantity(quantity == core::FigureQuantity::DampingVsViscosity ? Q::Damping
                                                                           : Q::Stiffness);
    view->setAbscissa(quantity == core::FigureQuantity::StiffnessVsFrequency ? A::Frequency
                                                                             : A::Viscosity);
}

} // namespace

PlotArea::CampaignTab PlotArea::makeCampaignTab(const core::FigureData &figure)
{
    CampaignTab t;
    t.id = qs(figure.spec.id);
    t.quantity = figure.spec.quantity;
    auto *bar = new QWidget;
    auto *l = new QHBoxLayout(bar);
    l->setContentsMargins(4, 2, 4, 2);
    QWidget *view = nullptr;
    if (t.quantity == core::FigureQuantity::CasingAmplitudeVsSpeed) {
        t.curves = new AmplitudeCurveView;
        t.curves->setDisplayUnits(m_units);
        view = t.curves;
        l->addWidget(new QLabel(tr("Order:")));
        t.order = new QComboBox;
        t.order->setObjectName(QStringLiteral("order"));
        l->addWidget(t.order);
        const QString id = t.id;
        connect(t.order, &QComboBox::activated, this, [this, id](int) {
            for (const CampaignTab &c : m_campaignTabs)
                if (c.id == id)
                    showAmplitudeOrder(c);
        });
    } else {
        t.points = new DynamicCharacteristicsView;
        t.points->setDisplayUnits(m_units);
        configurePointsView(t.points, t.quantity);
        view = t.points;
    }
    t.rings = new QToolButton;
    t.rings->setObjectName(QStringLiteral("ringChooser"));
    t.rings->setText(tr("Rings"));
    t.rings->setToolTip(tr("Choose the rings this figure shows (saved with the campaign)"));
    t.rings->setPopupMode(QToolButton::InstantPopup);
    t.rings->setMenu(new QMenu(t.rings));
    l->addWidget(t.rings);
    l->addStretch();
    connect(static_cast<PlotView *>(view), &PlotView::pointerTextChanged, this,
            &PlotArea::pointerTextChanged);
    if (t.curves)
        m_speedCursor->addSpeedView(t.curves);
    t.tab = addFigureTab(view, t.id, qs(figure.spec.title), bar);
    return t;
}

void PlotArea::fillRingChooser(const CampaignTab &tab, const core::FigureSpec &spec)
{
    // Every ring of the campaign the figure's series filter lets in; checked = shown.
    std::set<std::string> rings;
    for (const core::CampaignRunResult &r : m_result->runs)
        if (spec.series.empty() ||
            std::find(spec.series.begin(), spec.series.end(), r.run.series) != spec.series.end())
            rings.insert(r.run.ring);
    QMenu *menu = tab.rings->menu();
    menu->clear();
    const QString id = tab.id;
    for (const std::string &ring : rings) {
        QAction *a = menu->addAction(qs(ring));
        a->setCheckable(true);
        a->setChecked(spec.rings.empty() ||
                      std::find(spec.rings.begin(), spec.rings.end(), ring) != spec.rings.end());
        // Queued: the figure is rebuilt (and this menu refilled, its actions deleted) after the
        // action's own signal has returned.
        connect(a, &QAction::toggled, this, [this, id] {
            QMetaObject::invokeMethod(
                this,
                [this, id] {
                    for (const CampaignTab &c : m_campaignTabs)
                        if (c.id == id)
                            return ringToggled(c);
                },
                Qt::QueuedConnection);
        });
    }
    tab.rings->setText(spec.rings.empty()
                           ? tr("Rings: all")
                           : tr("Rings: %1 of %2").arg(spec.rings.size()).arg(rings.size()));
}

void PlotArea::ringToggled(const CampaignTab &tab)
{
    std::vector<std::string> chosen;
    const QList<QAction *> actions = tab.rings->menu()->actions();
    for (const QAction *a : actions)
        if (a->isChecked())
            chosen.push_back(a->text().toStdString());
    if (chosen.empty()) // a figure shows at least one ring: keep the spec as it is
        return fillRingChooser(tab, figureData(tab.id)->spec);
    if (chosen.size() == size_t(actions.size()))
        chosen.clear(); // every ring, also those a later analysis adds
    emit figureRingsChosen(tab.id, chosen);
}

void PlotArea::showAmplitudeOrder(const CampaignTab &tab)
{
    if (const core::FigureData *f = figureData(tab.id))
        tab.curves->setData(amplitudeCurves(*f, tab.order->currentData().toDouble()));
}

void PlotArea::showFigure(CampaignTab &tab, const core::FigureData &figure)
{
    setTabText(indexOf(tab.tab), qs(figure.spec.title));
    fillRingChooser(tab, figure.spec);
    if (tab.points) {
        tab.points->setTitle(qs(figure.spec.title));
        tab.points->setData(figurePoints(figure));
        return;
    }
    const std::vector<double> orders = figureOrders(figure);
    const double current = tab.order->currentData().toDouble();
    const QSignalBlocker block(tab.order);
    tab.order->clear();
    for (double o : orders)
        tab.order->addItem(QString::number(o), o);
    // Keep the order the user chose; else the spec's, else the lowest identified one.
    const double wanted = tab.order->findData(current) >= 0 ? current
                          : figure.spec.order               ? *figure.spec.order
                                              : (orders.empty() ? 0.0 : orders.front());
    tab.order->setCurrentIndex(std::max(0, tab.order->findData(wanted)));
    showAmplitudeOrder(tab);
}

const core::FigureData *PlotArea::figureData(const QString &id) const
{
    if (!m_result)
        return nullptr;
    for (const core::FigureData &f : m_result->figures)
        if (qs(f.spec.id) == id)
            return &f;
    return nullptr;
}

void PlotArea::setRunViews(std::shared_ptr<const RunViews> views)
{
    m_runViews = std::move(views);
    if (!m_runViews)
        return;
    m_waveform->setData(m_runViews->waveform);
    m_spectrum->setData(m_runViews->spectrum);
    m_spectrumCutSource.clear();
    showRunTracks();
    updateRunTitles();
    m_speedCursor->setRunViews(m_runViews);
    m_orderMap->setData(m_runViews->orderMap);
    m_orderMap->setTitle(tr("Order map, casing: %1").arg(m_runViews->orderMap.runName));
    m_campbell->setData(m_runViews->campbell);
    m_campbell->setTitle(tr("Campbell diagram, casing: %1").arg(m_runViews->campbell.runName));
    m_comparison->setRunViews(m_runViews);
    emit runViewsShown(m_runViews->waveform.runName);
}

void PlotArea::setOverlayRuns(std::vector<std::shared_ptr<const RunViews>> runs)
{
    if (runs.size() < 2 && m_overlayRuns.empty())
        return; // nothing overlaid, nothing to take away
    m_overlayRuns = runs.size() >= 2 ? std::move(runs) : decltype(runs){};
    std::vector<WaveformData> waveforms;
    std::vector<OrderSpectrumData> spectra;
    std::vector<OrderTrackData> tracks;
    for (const std::shared_ptr<const RunViews> &v : m_overlayRuns) {
        waveforms.push_back(v->waveform);
        spectra.push_back(v->spectrum);
        tracks.push_back(v->tracks);
    }
    m_waveform->setOverlay(std::move(waveforms));
    m_spectrum->setOverlay(std::move(spectra));
    m_tracks->setOverlay(std::move(tracks));
    updateRunTitles();
}

void PlotArea::updateRunTitles()
{
    if (!m_overlayRuns.empty()) {
        const auto n = static_cast<int>(m_overlayRuns.size());
        m_spectrum->setTitle(tr("%1 runs, each at its peak speed").arg(n));
        m_tracks->setTitle(tr("%1 runs overlaid").arg(n));
        return;
    }
    showSpectrumTitle();
    if (m_runViews && !m_tracksShowCut)
        m_tracks->setTitle(m_runViews->tracks.runName);
}

void PlotArea::setCampaignResult(std::shared_ptr<const core::CampaignResult> result)
{
    m_result = std::move(result);
    QWidget *current = currentWidget();
    std::vector<CampaignTab> kept;
    const auto wanted = [this](const CampaignTab &t) -> const core::FigureData * {
        const core::FigureData *f = figureData(t.id);
        return f && f->spec.quantity == t.quantity ? f : nullptr;
    };
    for (CampaignTab &t : m_campaignTabs) {
        if (wanted(t)) {
            kept.push_back(t);
        } else {
            removeTab(indexOf(t.tab));
            t.tab->deleteLater();
        }
    }
    m_campaignTabs.clear();
    if (m_result) {
        // In the result's order: kept tabs move to their figure's place.
        for (const core::FigureData &f : m_result->figures) {
            const QString id = qs(f.spec.id);
            auto it = std::find_if(kept.begin(), kept.end(),
                                   [&id](const CampaignTab &t) { return t.id == id; });
            CampaignTab t = it != kept.end() ? *it : makeCampaignTab(f);
            tabBar()->moveTab(indexOf(t.tab), int(m_runFigures.size() + m_campaignTabs.size()));
            m_campaignTabs.push_back(t);
        }
        for (CampaignTab &t : m_campaignTabs)
            showFigure(t, *figureData(t.id));
    }
    showFitResiduals();
    if (current && indexOf(current) >= 0)
        setCurrentWidget(current);
}

void PlotArea::showFitResiduals()
{
    if (!m_result || !m_result->fluidFit || !m_result->fluidFit->anyFitted()) {
        if (m_residualTab) {
            removeTab(indexOf(m_residualTab));
            m_residualTab->deleteLater();
            m_residualTab = nullptr;
            m_residuals = nullptr;
        }
        return;
    }
    if (!m_residualTab) {
        m_residuals = new widgets::FitResidualView;
        m_residuals->setDisplayUnits(m_units);
        connect(m_residuals, &widgets::PlotView::pointerTextChanged, this,
                &PlotArea::pointerTextChanged);
        m_residualTab =
            addFigureTab(m_residuals, QStringLiteral("fluid_law_residuals"), tr("Fluid-law fit"));
        m_residualTab->setToolTip(tr("Residuals of the fitted fluid laws: (observed - fitted) / "
                                     "stated error of k and c"));
    }
    tabBar()->moveTab(indexOf(m_residualTab), count() - 1);
    m_residuals->setData(fitResiduals(*m_result->fluidFit));
}

void PlotArea::setLogColourScale(bool log)
{
    m_orderMap->setLogScale(log);
    m_campbell->setLogScale(log);
}

void PlotArea::showSpectrumTitle()
{
    if (!m_runViews)
        return;
    const OrderSpectrumData &d = m_spectrum->data();
    const QString title = tr("%1 at %2").arg(d.runName, m_units.speedText(d.meanSpeed_rpm));
    m_spectrum->setTitle(m_spectrumCutSource.isEmpty()
                             ? title
                             : tr("%1 (cut from the %2)").arg(title, m_spectrumCutSource));
}

void PlotArea::setDisplayUnits(const widgets::DisplayUnits &units)
{
    m_units = units;
    m_waveform->setDisplayUnits(units);
    for (PlotView *view : std::initializer_list<PlotView *>{m_spectrum, m_tracks, m_orderMap,
                                                            m_campbell, m_residuals})
        if (view)
            view->setDisplayUnits(units);
    for (const CampaignTab &t : m_campaignTabs)
        (t.curves ? static_cast<PlotView *>(t.curves) : t.points)->setDisplayUnits(units);
    m_comparison->view()->setDisplayUnits(units);
    updateRunTitles();
    m_speedCursor->refresh();
}

std::vector<PlotArea::FigureEntry> PlotArea::figures() const
{
    std::vector<FigureEntry> out = m_runFigures;
    for (const CampaignTab &t : m_campaignTabs) {
        Figure *figure = t.curves ? static_cast<Figure *>(t.curves) : t.points;
        out.push_back({t.id, tabText(indexOf(t.tab)), figure, t.tab});
    }
    if (m_residualTab)
        out.push_back({QStringLiteral("fluid_law_residuals"), tabText(indexOf(m_residualTab)),
                       m_residuals, m_residualTab});
    return out;
}

Figure *PlotArea::currentFigure() const
{
    for (const FigureEntry &e : figures())
        if (e.tab == currentWidget())
            return e.figure;
    return nullptr;
}

QString PlotArea::currentFigureName() const
{
    for (const FigureEntry &e : figures())
        if (e.tab == currentWidget())
            return e.name;
    return {};
}

AmplitudeCurveView *PlotArea::amplitudeView(const QString &id) const
{
    for (const CampaignTab &t : m_campaignTabs)
        if (t.id == id)
            return t.curves;
    return nullptr;
}

DynamicCharacteristicsView *PlotArea::pointsView(const QString &id) const
{
    for (const CampaignTab &t : m_campaignTabs)
        if (t.id == id)
            return t.points;
    return nullptr;
}

QToolButton *PlotArea::ringChooser(const QString &id) const
{
    for (const CampaignTab &t : m_campaignTabs)
        if (t.id == id)
            return t.rings;
    return nullptr;
}

} // namespace torsion::app
