#include "PropertiesDock.h"

#include "CampaignDocument.h"
#include "Commands.h"
#include "CoreAdapters.h"

#include <QCheckBox>
#include <QDoubleValidator>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>

namespace torsion::app {

PropertiesDock::PropertiesDock(CampaignDocument *document, QWidget *parent)
    : QDockWidget(tr("Run properties"), parent), m_document(document)
{
    setObjectName(QStringLiteral("propertiesDock"));
    auto *w = new QWidget(this);
    auto *form = new QFormLayout(w);
    m_file = new QLabel;
    m_file->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_ring = new QLabel;
    m_fluid = new QLabel;
    m_series = new QLabel;
    m_included = new QCheckBox(tr("Included in the campaign analysis"));
    m_included->setObjectName(QStringLiteral("includedCheck"));
    m_viscosity = new QLineEdit;
    m_viscosity->setObjectName(QStringLiteral("viscosityEdit"));
    m_viscosity->setPlaceholderText(tr("from the fluid catalogue"));
    m_inertia = new QLineEdit;
    m_inertia->setObjectName(QStringLiteral("inertiaEdit"));
    m_inertia->setPlaceholderText(tr("from the run file / ring catalogue"));
    for (QLineEdit *e : {m_viscosity, m_inertia}) {
        auto *v = new QDoubleValidator(0.0, 1e6, 12, e);
        v->setLocale(QLocale::c());
        e->setValidator(v);
    }
    m_notes = new QLineEdit;
    m_notes->setObjectName(QStringLiteral("notesEdit"));
    m_result = new QLabel;
    m_result->setWordWrap(true);
    m_warnings = new QLabel;
    m_warnings->setObjectName(QStringLiteral("runWarnings"));
    m_warnings->setWordWrap(true);
    m_warnings->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("File:"), m_file);
    form->addRow(tr("Ring:"), m_ring);
    form->addRow(tr("Fluid:"), m_fluid);
    form->addRow(tr("Series:"), m_series);
    form->addRow(QString(), m_included);
    form->addRow(tr("Viscosity ν [m²/s]:"), m_viscosity);
    form->addRow(tr("Ring inertia I [kg m²]:"), m_inertia);
    form->addRow(tr("Notes:"), m_notes);
    form->addRow(tr("Identified:"), m_result);
    form->addRow(tr("Warnings:"), m_warnings);
    setWidget(w);
    w->setEnabled(false);

    connect(m_included, &QCheckBox::toggled, this, [this](bool on) {
        if (m_row >= 0 && on != m_document->run(m_row).included)
            m_document->push(std::make_unique<SetRunFieldCommand>(
                m_document, m_row, CampaignDocument::RunField::Included, on));
    });
    connect(m_viscosity, &QLineEdit::editingFinished, this, [this] {
        pushNumber(m_viscosity, int(CampaignDocument::RunField::ViscosityOverride));
    });
    connect(m_inertia, &QLineEdit::editingFinished, this,
            [this] { pushNumber(m_inertia, int(CampaignDocument::RunField::InertiaOverride)); });
    connect(m_notes, &QLineEdit::textEdited, this, [this](const QString &text) {
        if (m_row >= 0)
            m_document->push(std::make_unique<SetRunFieldCommand>(
                m_document, m_row, CampaignDocument::RunField::Notes, text));
    });
    connect(m_document, &CampaignDocument::runChanged, this, [this](int row) {
        if (row == m_row)
            refresh();
    });
    connect(m_document, &CampaignDocument::resultChanged, this, &PropertiesDock::refresh);
    connect(m_document, &CampaignDocument::campaignOpened, this, [this] { setRun(-1); });
    connect(m_document, &CampaignDocument::runsChanged, this, [this] { setRun(-1); });
    connect(m_document, &CampaignDocument::readOnlyChanged, this, [this] { setRun(m_row); });
}

void PropertiesDock::pushNumber(QLineEdit *edit, int field)
{
    if (m_row < 0)
        return;
    const auto f = static_cast<CampaignDocument::RunField>(field);
    bool ok = false;
    const double v = QLocale::c().toDouble(edit->text(), &ok);
    const QVariant value = edit->text().trimmed().isEmpty() ? QVariant() : QVariant(v);
    if ((!ok && value.isValid()) || (value.isValid() && !(v > 0.0)))
        return refresh(); // refuse; show the stored value again
    if (value == m_document->runField(m_row, f))
        return;
    m_document->push(std::make_unique<SetRunFieldCommand>(m_document, m_row, f, value));
}

void PropertiesDock::setRun(int row)
{
    m_row = row;
    widget()->setEnabled(row >= 0 && row < m_document->runCount() && !m_document->isReadOnly());
    refresh();
}

void PropertiesDock::refresh()
{
    if (m_row < 0 || m_row >= m_document->runCount()) {
        for (QLabel *l : {m_file, m_ring, m_fluid, m_series, m_result, m_warnings})
            l->clear();
        return;
    }
    const core::CampaignRun &r = m_document->run(m_row);
    m_file->setText(QFileInfo(m_document->runPath(m_row)).fileName());
    m_file->setToolTip(m_document->runPath(m_row));
    m_ring->setText(QString::fromStdString(r.ring));
    m_fluid->setText(QString::fromStdString(r.fluid));
    m_series->setText(seriesLetter(r.series));
    const QSignalBlocker b1(m_included), b2(m_viscosity), b3(m_inertia), b4(m_notes);
    m_included->setChecked(r.included);
    m_viscosity->setText(r.kinematicViscosity_m2_s
                             ? QLocale::c().toString(*r.kinematicViscosity_m2_s, 'g', 6)
                             : QString());
    m_inertia->setText(r.ringInertia_kg_m2 ? QLocale::c().toString(*r.ringInertia_kg_m2, 'g', 6)
                                           : QString());
    if (m_notes->text() != QString::fromStdString(r.notes))
        m_notes->setText(QString::fromStdString(r.notes));
    if (const core::CampaignRunResult *res = m_document->runResult(m_row))
        m_result->setText(tr("k = %1 N m/rad\nc = %2 N m s/rad\nfit RMS %3 %")
                              .arg(formatWithUncertainty(res->stiffness_Nm_per_rad,
                                                         res->stiffnessStdErr_Nm_per_rad),
                                   formatWithUncertainty(res->damping_Nms_per_rad,
                                                         res->dampingStdErr_Nms_per_rad))
                              .arg(100.0 * res->fitRmsRelative, 0, 'f', 1));
    else
        m_result->setText(tr("not analysed"));
    QStringList warnings = m_warningsRow == m_row ? m_runWarnings : QStringList();
    if (const core::CampaignRunResult *res = m_document->runResult(m_row))
        for (const std::string &w : res->warnings)
            if (!warnings.contains(QString::fromStdString(w)))
                warnings.push_back(QString::fromStdString(w));
    m_warnings->setText(warnings.isEmpty()
                            ? tr("none")
                            : QStringLiteral("• ") + warnings.join(QStringLiteral("\n• ")));
}

void PropertiesDock::setRunWarnings(int row, const QStringList &warnings)
{
    m_warningsRow = row;
    m_runWarnings = warnings;
    if (row == m_row)
        refresh();
}

} // namespace torsion::app
