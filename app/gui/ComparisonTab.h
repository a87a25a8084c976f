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

/// The "Measured vs computed" tab of the plot area: choosers for the order (the orders tracked in
/// the current run; at first the one the casing responds most at), the place (every station of
/// the shaft-line model, the damper casing first chosen, and the inertia ring) and the shaft-load
/// quantity, over a MeasuredComputedView. What it shows comes from a source the window sets (it
/// calls core through measuredComputedData); the tab only asks again when a choice, the run, the
/// model or the analysis changes.
class ComparisonTab final : public QWidget
{
    Q_OBJECT

public:
    using Source =
        std::function<widgets::MeasuredComputedData(const core::MeasuredVsComputedRequest &)>;

    explicit ComparisonTab(QWidget *parent = nullptr);
    ~ComparisonTab() override;

    /// Where the data come from; asks it at once.
    void setSource(Source source);
    /// The places: the model's station names (`casing` = the damper casing's index, -1 without
    /// damper) and, with a damper, the inertia ring. Keeps the chosen place when it is still
    /// there. Asks again.
    void setPlaces(const QStringList &stations, int casing);
    /// Orders chosen first for a new run when it has them (the campaign's analysis orders, the
    /// first one it has), before the order the casing responds most at.
    void setPreferredOrders(std::vector<double> orders) { m_preferred = std::move(orders); }
    /// The run whose tracks are compared: fills the order chooser (keeping the chosen order when
    /// the run has it). Asks again.
    void setRunViews(const std::shared_ptr<const RunViews> &views);
    /// Asks the source again with the current choices (the analysis or the model changed).
    void refresh();

    [[nodiscard]] widgets::MeasuredComputedView *view() const { return m_view; }
    [[nodiscard]] QComboBox *orderChooser() const { return m_order; }
    [[nodiscard]] QComboBox *placeChooser() const { return m_place; }
    [[nodiscard]] QComboBox *loadChooser() const { return m_load; }

private:
    [[nodiscard]] core::MeasuredVsComputedRequest request() const;

    Source m_source;
    std::vector<double> m_preferred;
    QComboBox *m_order = nullptr;
    QComboBox *m_place = nullptr;
    QComboBox *m_load = nullptr;
    widgets::MeasuredComputedView *m_view = nullptr;
};

} // namespace torsion::app
