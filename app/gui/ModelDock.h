#pragma once

#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/widgets/DisplayUnits.h>

#include <QDockWidget>

class QComboBox;
class QLabel;
class QTabWidget;

namespace torsion::widgets {
class ModelView;
class ShaftLoadView;
} // namespace torsion::widgets

namespace torsion::app {

class BackgroundTask;
class CampaignDocument;
class DesignPanel;

/// The shaft-line model of the document: one tab with the table editor, mode shapes and FRF,
/// one with the predicted shaft torque or stress against speed (core predictResponse of the
/// model with its excitation, shaftLoadData), one with the damper design search (DesignPanel). The
/// table is a view of the document's model: each cell edit is pushed as a SetModelValueCommand onto
/// the document, and every modelChanged shows the model (and what core computes from it) again.
class ModelDock final : public QDockWidget
{
    Q_OBJECT

public:
    ModelDock(CampaignDocument *document, QWidget *parent = nullptr);

    [[nodiscard]] widgets::ModelView *modelView() const { return m_view; }
    [[nodiscard]] widgets::ShaftLoadView *shaftLoadView() const { return m_loads; }
    [[nodiscard]] QTabWidget *tabs() const { return m_tabs; }
    /// The Design tab (damper design search).
    [[nodiscard]] DesignPanel *designPanel() const { return m_design; }
    /// Why the last edit was refused or the model cannot be shown; empty when all is well.
    [[nodiscard]] QString message() const;
    /// Shows the model's plots and the shaft loads in `units`.
    void setDisplayUnits(const widgets::DisplayUnits &units);
    /// Blocks until the shaft-load prediction of the current model is drawn (tests, export):
    /// it runs off the GUI thread (about half a second for the default engine in a debug build).
    void waitForLoads();

private:
    /// The table's edit: an undo command on the document. False when refused (read-only
    /// document, invalid value); the reason goes to message().
    bool edit(core::ModelQuantity quantity, int index, double value);
    void showModel();
    void showMessage(const QString &text);

    [[nodiscard]] QWidget *createLoadsPage();

    CampaignDocument *m_document;
    widgets::ModelView *m_view;
    widgets::ShaftLoadView *m_loads = nullptr;
    DesignPanel *m_design = nullptr;
    QComboBox *m_loadQuantity = nullptr;
    QTabWidget *m_tabs;
    QLabel *m_message;
    BackgroundTask *m_loadTask;
};

} // namespace torsion::app
