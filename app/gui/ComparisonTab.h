#pragma once

#include "CoreAdapters.h"

#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/widgets/ViewData.h>

#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QComboBox;

namespace torsion::widgets {
class DisplayUnits;
class MeasuredComputedView;
} // namespace torsion::widgets

namespace torsion::app {

class CampaignDocument;

/// The "Measured vs computed" tab of the plot area: choosers for the order (the orders tracked in
/// the current run; at first the campaign's first analysis order, else the one the casing
/// responds most at), the place (every station of the shaft-line model, the damper casing first
/// chosen, and the inertia ring) and the shaft loads (not shown, torque or stress), over a
/// MeasuredComputedView. What it shows is core's (measuredComputedData); it is made again when a
/// choice, the run, the model or the analysis changes.
class ComparisonTab final : public QWidget
{
    Q_OBJECT

public:
    explicit ComparisonTab(QWidget *parent = nullptr);
    ~ComparisonTab() override;

    /// Compares with `document`: its campaign (fluid laws, analysis orders), its shaft-line model
    /// and its analysis result of the row `shownRow` returns (the run of setRunViews). Calls
    /// documentChanged().
    void setDocument(const CampaignDocument *document, std::function<int()> shownRow);
    /// The document's campaign, model or result changed: the places (every station of the model,
    /// then the inertia ring; the chosen one kept when it is still there) and the orders chosen
    /// first for a new run (the campaign's analysis orders) follow, and the view is made again.
    void documentChanged();
    /// The run whose tracks are compared: fills the order chooser (keeping the chosen order when
    /// the run has it) and makes the view again.
    void setRunViews(const std::shared_ptr<const RunViews> &views);
    /// Makes the view again with the current choices.
    void refresh();

    [[nodiscard]] widgets::MeasuredComputedView *view() const { return m_view; }
    [[nodiscard]] QComboBox *orderChooser() const { return m_order; }
    [[nodiscard]] QComboBox *placeChooser() const { return m_place; }
    [[nodiscard]] QComboBox *loadChooser() const { return m_load; }

private:
    [[nodiscard]] core::MeasuredVsComputedRequest request() const;

    const CampaignDocument *m_document = nullptr;
    std::function<int()> m_shownRow;
    std::shared_ptr<const RunViews> m_views;
    std::vector<double> m_preferred;
    QComboBox *m_order = nullptr;
    QComboBox *m_place = nullptr;
    QComboBox *m_load = nullptr;
    widgets::MeasuredComputedView *m_view = nullptr;
};

} // namespace torsion::app
