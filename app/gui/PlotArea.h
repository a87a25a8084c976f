#pragma once

#include "CoreAdapters.h"

#include <torsion/core/campaign/CampaignAnalysis.h>

#include <QTabWidget>

#include <memory>

class QComboBox;

namespace torsion::widgets {
class AmplitudeCurveView;
class DynamicCharacteristicsView;
class Figure;
class OrderMapView;
class OrderSpectrumView;
class OrderTrackView;
class WaveformView;
} // namespace torsion::widgets

namespace torsion::app {

/// The central tabbed plot area: per-run views (waveform, spectrum, tracks, order map,
/// Campbell) and the campaign figures of the paper (Figs. 3-8), each tab a view with its own
/// small tool bar of selectors. Works without being shown (headless export builds one too).
class PlotArea final : public QTabWidget
{
    Q_OBJECT

public:
    /// An exportable figure of the area: file base name, tab title, the view.
    struct FigureEntry
    {
        QString name; ///< e.g. "fig3_amplitude_P"
        QString title;
        widgets::Figure *figure = nullptr;
        QWidget *tab = nullptr;
    };

    explicit PlotArea(QWidget *parent = nullptr);
    ~PlotArea() override;

    /// Shows the per-run views of one run.
    void setRunViews(std::shared_ptr<const RunViews> views);
    /// Shows the campaign figures (null clears them).
    void setCampaignResult(std::shared_ptr<const core::CampaignResult> result);
    void setLogColourScale(bool log);

    [[nodiscard]] std::vector<FigureEntry> figures() const;
    /// The figure of the current tab (null when the tab has none).
    [[nodiscard]] widgets::Figure *currentFigure() const;
    [[nodiscard]] QString currentFigureName() const;

    [[nodiscard]] widgets::WaveformView *waveformView() const { return m_waveform; }
    [[nodiscard]] widgets::OrderSpectrumView *spectrumView() const { return m_spectrum; }
    [[nodiscard]] widgets::OrderMapView *orderMapView() const { return m_orderMap; }
    [[nodiscard]] widgets::AmplitudeCurveView *amplitudeView(bool lateral) const
    {
        return lateral ? m_fig4 : m_fig3;
    }
    [[nodiscard]] std::shared_ptr<const RunViews> runViews() const { return m_runViews; }

signals:
    void pointerTextChanged(const QString &text);
    /// The per-run views show a new run (after setRunViews).
    void runViewsShown(const QString &runName);

private:
    QWidget *addFigureTab(QWidget *view, const QString &name, const QString &title,
                          QWidget *toolBar = nullptr);
    QWidget *amplitudeToolBar(widgets::AmplitudeCurveView *view, QComboBox *&order,
                              QComboBox *&viscosity, const QString &series);
    void refreshAmplitudeFigures();
    void refreshViscosityChoices(widgets::AmplitudeCurveView *view, QComboBox *combo);

    std::shared_ptr<const RunViews> m_runViews;
    std::shared_ptr<const core::CampaignResult> m_result;
    std::vector<FigureEntry> m_figures;

    widgets::WaveformView *m_waveform = nullptr;
    widgets::OrderSpectrumView *m_spectrum = nullptr;
    widgets::OrderTrackView *m_tracks = nullptr;
    widgets::OrderMapView *m_orderMap = nullptr;
    widgets::OrderMapView *m_campbell = nullptr;
    widgets::AmplitudeCurveView *m_fig3 = nullptr;
    widgets::AmplitudeCurveView *m_fig4 = nullptr;
    widgets::DynamicCharacteristicsView *m_fig5 = nullptr;
    widgets::DynamicCharacteristicsView *m_fig6 = nullptr;
    widgets::DynamicCharacteristicsView *m_fig7 = nullptr;
    widgets::DynamicCharacteristicsView *m_fig8 = nullptr;
    QComboBox *m_fig3Order = nullptr, *m_fig3Viscosity = nullptr;
    QComboBox *m_fig4Order = nullptr, *m_fig4Viscosity = nullptr;
};

} // namespace torsion::app
