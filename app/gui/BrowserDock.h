#pragma once

#include <QDockWidget>

class QStandardItem;
class QStandardItemModel;
class QTreeView;

namespace torsion::app {

class CampaignDocument;

/// Campaign browser: runs grouped by ring series and fluid, with metadata and result columns
/// and an include/exclude check box per run (an undoable edit). Emits the current run (the one
/// the per-run views show) and the selected runs (extended selection: Ctrl/Shift + click; two
/// or more are overlaid).
class BrowserDock final : public QDockWidget
{
    Q_OBJECT

public:
    enum Column {
        RunColumn,
        RingColumn,
        FluidColumn,
        ViscosityColumn,
        KColumn,
        CColumn,
        StatusColumn,
        ColumnCount
    };

    BrowserDock(CampaignDocument *document, QWidget *parent = nullptr);

    [[nodiscard]] QTreeView *view() const { return m_view; }
    /// Selects run `row` of the campaign (emits runSelected).
    void selectRun(int row);
    /// Selects runs `rows` (the first becomes current; emits runSelected and runsSelected).
    void selectRuns(const QList<int> &rows);
    /// The selected runs' rows, ascending.
    [[nodiscard]] QList<int> selectedRuns() const;
    /// Marks a run as analysed / failed while the campaign analysis runs.
    void setRunStatus(const QString &runPathOrName, const QString &status);

signals:
    void runSelected(int row);
    /// The selection changed: the selected runs' rows, ascending (empty after a rebuild).
    void runsSelected(const QList<int> &rows);

private:
    void rebuild();
    void updateRun(int row);
    [[nodiscard]] QStandardItem *runItem(int row) const;

    CampaignDocument *m_document;
    QStandardItemModel *m_model;
    QTreeView *m_view;
    bool m_updating = false;
};

} // namespace torsion::app
