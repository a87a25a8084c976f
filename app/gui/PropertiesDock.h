#pragma once

#include <QDockWidget>
#include <QStringList>

class QCheckBox;
class QLabel;
class QLineEdit;

namespace torsion::app {

class CampaignDocument;

/// Properties of the selected run: file, ring, fluid, series (read-only), include flag,
/// viscosity and ring-inertia overrides and notes (each edit an undoable command), and the
/// run's identified k and c after an analysis, and the warnings of reading and analysing it.
class PropertiesDock final : public QDockWidget
{
    Q_OBJECT

public:
    PropertiesDock(CampaignDocument *document, QWidget *parent = nullptr);

    void setRun(int row);
    /// The warnings of reading and analysing run `row` (shown while `row` is the run shown).
    void setRunWarnings(int row, const QStringList &warnings);
    [[nodiscard]] int run() const { return m_row; }

private:
    void refresh();
    void pushNumber(QLineEdit *edit, int field);

    CampaignDocument *m_document;
    int m_row = -1;
    QLabel *m_file, *m_ring, *m_fluid, *m_series, *m_result, *m_warnings;
    int m_warningsRow = -1;
    QStringList m_runWarnings; ///< of m_warningsRow
    QCheckBox *m_included;
    QLineEdit *m_viscosity, *m_inertia, *m_notes;
};

} // namespace torsion::app
