#pragma once

#include <QDockWidget>

namespace torsion::widgets {
class ModelView;
}

namespace torsion::app {

class CampaignDocument;

/// The shaft-line model: table editor (each cell edit an undoable command), mode shapes and
/// FRF, recomputed by core after every edit.
class ModelDock final : public QDockWidget
{
    Q_OBJECT

public:
    ModelDock(CampaignDocument *document, QWidget *parent = nullptr);

    [[nodiscard]] widgets::ModelView *modelView() const { return m_view; }

private:
    void showModel();

    CampaignDocument *m_document;
    widgets::ModelView *m_view;
    bool m_applying = false;
};

} // namespace torsion::app
