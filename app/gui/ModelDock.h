#pragma once

#include <torsion/core/crankshaft/ModelEdit.h>

#include <QDockWidget>

class QLabel;

namespace torsion::widgets {
class ModelView;
}

namespace torsion::app {

class CampaignDocument;

/// The shaft-line model of the document: table editor, mode shapes and FRF. The table is a
/// view of the document's model: each cell edit is pushed as a SetModelValueCommand onto the
/// document, and every modelChanged shows the model (and what core computes from it) again.
class ModelDock final : public QDockWidget
{
    Q_OBJECT

public:
    ModelDock(CampaignDocument *document, QWidget *parent = nullptr);

    [[nodiscard]] widgets::ModelView *modelView() const { return m_view; }
    /// Why the last edit was refused or the model cannot be shown; empty when all is well.
    [[nodiscard]] QString message() const;

private:
    /// The table's edit: an undo command on the document. False when refused (read-only
    /// document, invalid value); the reason goes to message().
    bool edit(core::ModelQuantity quantity, int index, double value);
    void showModel();
    void showMessage(const QString &text);

    CampaignDocument *m_document;
    widgets::ModelView *m_view;
    QLabel *m_message;
};

} // namespace torsion::app
