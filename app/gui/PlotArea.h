#pragma once

#include "CoreAdapters.h"

#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/widgets/DisplayUnits.h>

#include <QTabWidget>

#include <memory>
#include <string>
#include <vector>

class QComboBox;
class QPointF;
class QToolButton;

namespace torsion::widgets {
class AmplitudeCurveView;
class DynamicCharacteristicsView;
class Figure;
class FitResidualView;
class OrderMapView;
class OrderSpectrumView;
class OrderTrackView;
class WaveformView;
} // namespace torsion::widgets

namespace torsion::app {

class ComparisonTab;
class SpeedCursor;

/// The central tabbed plot area: the per-run views (waveform, spectrum, tracks, order map,
/// Campbell) and one tab per figure of the campaign result (CampaignResult::figures, the
/// paper's Figs. 3-8 unless the campaign says otherwise), each with its own small tool bar.
/// A figure's view is chosen by its FigureQuantity; nothing here knows a particular figure.
/// Works without being shown (the headless export builds one too).
/// Cursors beyond each plot's own (PlotView's A/B, the spectrum's harmonic cursor): one engine
/// speed cursor shared by the speed views and the waveform (SpeedCursor), and cuts: a
/// double-click on the order map or the Campbell diagram shows the order there (amplitude and
/// phase against speed, core cutOrder) in the order-tracks tab, or the order spectrum of the
/// block at that speed in the spectrum tab, as the tab's "Double-click cuts" chooser says.
class PlotArea final : public QTabWidget
{
    Q_OBJECT

public:
    /// An exportable figure of the area: file base name, tab title, the view.
    struct FigureEntry
    {
        QString name; ///< a per-run view's name ("waveform") or the FigureSpec id
        QString title;
        widgets::Figure *figure = nullptr;
        QWidget *tab = nullptr;
    };

    explicit PlotArea(QWidget *parent = nullptr);
    ~PlotArea() override;

    /// Shows the per-run views of one run (the current run: order map and Campbell always
    /// show it, the other views when no overlay is set).
    void setRunViews(std::shared_ptr<const RunViews> views);
    /// Overlays `runs` (two or more) in the waveform, spectrum and order-track views, in this
    /// order (seriesStyle by position); fewer runs show the current run alone again.
    void setOverlayRuns(std::vector<std::shared_ptr<const RunViews>> runs);
    [[nodiscard]] const std::vector<std::shared_ptr<const RunViews>> &overlayRuns() const
    {
        return m_overlayRuns;
    }
    /// Shows one tab per figure of `result` (null removes the figure tabs). A tab whose figure
    /// id stays keeps its place and view options.
    void setCampaignResult(std::shared_ptr<const core::CampaignResult> result);
    void setLogColourScale(bool log);
    /// Shows every view of the area (and those it makes later) in `units`; redraws at once.
    void setDisplayUnits(const widgets::DisplayUnits &units);
    [[nodiscard]] const widgets::DisplayUnits &displayUnits() const { return m_units; }

    [[nodiscard]] std::vector<FigureEntry> figures() const;
    /// The figure of the current tab (null when the tab has none).
    [[nodiscard]] widgets::Figure *currentFigure() const;
    [[nodiscard]] QString currentFigureName() const;

    [[nodiscard]] widgets::WaveformView *waveformView() const { return m_waveform; }
    [[nodiscard]] widgets::OrderSpectrumView *spectrumView() const { return m_spectrum; }
    [[nodiscard]] widgets::OrderTrackView *trackView() const { return m_tracks; }
    [[nodiscard]] widgets::OrderMapView *orderMapView() const { return m_orderMap; }
    [[nodiscard]] widgets::OrderMapView *campbellView() const { return m_campbell; }
    [[nodiscard]] SpeedCursor *speedCursor() const { return m_speedCursor; }
    /// The "Measured vs computed" tab (the window sets its source and places).
    [[nodiscard]] ComparisonTab *comparisonTab() const { return m_comparison; }

    /// What a double-click on the order map / Campbell diagram cuts.
    enum class Cut { Order, Speed };
    /// Cuts `view` (the order map or the Campbell diagram) at `pos` (speed [r/min], order or
    /// frequency [Hz]) as `cut` says and shows the result's tab; what the mouse does.
    void cutAt(widgets::OrderMapView *view, QPointF pos, Cut cut);
    /// The amplitude-curve view of campaign figure `id`, null when there is none.
    [[nodiscard]] widgets::AmplitudeCurveView *amplitudeView(const QString &id) const;
    /// The k/c view of campaign figure `id`, null when there is none.
    [[nodiscard]] widgets::DynamicCharacteristicsView *pointsView(const QString &id) const;
    /// The ring chooser of campaign figure `id` (its menu holds one checkable action per ring).
    [[nodiscard]] QToolButton *ringChooser(const QString &id) const;
    /// The residual plot of the result's fluid-law fit (tab "fluid_law_residuals", after the
    /// figures); null when the result has no fitted law.
    [[nodiscard]] widgets::FitResidualView *residualView() const { return m_residuals; }
    [[nodiscard]] std::shared_ptr<const RunViews> runViews() const { return m_runViews; }

signals:
    void pointerTextChanged(const QString &text);
    /// The per-run views show a new run (after setRunViews).
    void runViewsShown(const QString &runName);
    /// The user chose the rings of figure `id` in its ring chooser (empty = every ring).
    void figureRingsChosen(const QString &id, const std::vector<std::string> &rings);

private:
    struct CampaignTab
    {
        QString id;
        core::FigureQuantity quantity{};
        QWidget *tab = nullptr;
        widgets::AmplitudeCurveView *curves = nullptr;
        widgets::DynamicCharacteristicsView *points = nullptr;
        QComboBox *order = nullptr;
        QToolButton *rings = nullptr;
    };

    QWidget *addFigureTab(QWidget *view, const QString &name, const QString &title,
                          QWidget *toolBar = nullptr);
    CampaignTab makeCampaignTab(const core::FigureData &figure);
    void showFigure(CampaignTab &tab, const core::FigureData &figure);
    void showAmplitudeOrder(const CampaignTab &tab);
    void fillRingChooser(const CampaignTab &tab, const core::FigureSpec &spec);
    void ringToggled(const CampaignTab &tab);
    [[nodiscard]] const core::FigureData *figureData(const QString &id) const;
    void showFitResiduals();
    void showSpectrumTitle();
    QWidget *cutBar(widgets::OrderMapView *view, const QString &name);
    void showRunTracks();
    void updateRunTitles();

    std::shared_ptr<const RunViews> m_runViews;
    std::vector<std::shared_ptr<const RunViews>> m_overlayRuns;
    std::shared_ptr<const core::CampaignResult> m_result;
    std::vector<FigureEntry> m_runFigures; ///< the per-run views, always there
    std::vector<CampaignTab> m_campaignTabs;

    widgets::WaveformView *m_waveform = nullptr;
    widgets::OrderSpectrumView *m_spectrum = nullptr;
    widgets::OrderTrackView *m_tracks = nullptr;
    widgets::OrderMapView *m_orderMap = nullptr;
    widgets::OrderMapView *m_campbell = nullptr;
    widgets::FitResidualView *m_residuals = nullptr;
    QWidget *m_residualTab = nullptr;
    widgets::DisplayUnits m_units;
    QString m_spectrumCutSource; ///< where the spectrum was cut from; empty: the run's own
    QComboBox *m_trackOrders = nullptr;
    bool m_tracksShowCut = false; ///< the tracks view shows a cut, not the run's tracks
    int m_tracksChoiceBeforeCut = 0;
    SpeedCursor *m_speedCursor = nullptr;
    ComparisonTab *m_comparison = nullptr;
};

} // namespace torsion::app
