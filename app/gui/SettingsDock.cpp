#include "SettingsDock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>

namespace torsion::app {

SettingsDock::SettingsDock(QWidget *parent) : QDockWidget(tr("Analysis settings"), parent)
{
    setObjectName(QStringLiteral("settingsDock"));
    auto *w = new QWidget(this);
    auto *form = new QFormLayout(w);
    m_orders = new QLineEdit;
    m_orders->setObjectName(QStringLiteral("ordersEdit"));
    m_orders->setToolTip(tr("Engine orders identified per block, e.g. 4.5, 6, 7.5, 9"));
    m_block = new QDoubleSpinBox;
    m_block->setRange(2.0, 256.0);
    m_block->setSingleStep(2.0);
    m_block->setDecimals(0);
    m_block->setSuffix(tr(" rev"));
    m_overlap = new QDoubleSpinBox;
    m_overlap->setRange(0.0, 0.9);
    m_overlap->setSingleStep(0.25);
    m_band = new QDoubleSpinBox;
    m_band->setRange(0.0, 1000.0);
    m_band->setSuffix(tr(" Hz"));
    m_band->setSpecialValueText(tr("all points"));
    m_log = new QCheckBox(tr("Logarithmic colour scale"));
    m_analyse = new QPushButton(tr("Analyse campaign"));
    m_analyse->setObjectName(QStringLiteral("analyseButton"));
    form->addRow(tr("Orders:"), m_orders);
    form->addRow(tr("Block length:"), m_block);
    form->addRow(tr("Block overlap:"), m_overlap);
    form->addRow(tr("Band around f₁:"), m_band);
    form->addRow(QString(), m_log);
    // Display units: the item data are the unit labels (DisplayUnits' settings spelling).
    for (const UnitQuantity &q : DisplayUnitChoices::quantities()) {
        auto *box = new QComboBox;
        box->setObjectName(q.name);
        box->setToolTip(q.toolTip);
        for (const UnitChoice &c : q.choices)
            box->addItem(c.label, c.unit);
        connect(box, &QComboBox::activated, this,
                [this] { emit displayUnitsChanged(displayUnits()); });
        form->addRow(q.rowLabel, box);
        m_unitChoosers.push_back({q, box});
    }
    form->addRow(QString(), m_analyse);
    setWidget(w);
    connect(m_analyse, &QPushButton::clicked, this, &SettingsDock::analyseRequested);
    setSettings(core::CampaignAnalysisSettings{});
    connect(m_log, &QCheckBox::toggled, this, &SettingsDock::logColourScaleChanged);
}

void SettingsDock::setSettings(const core::CampaignAnalysisSettings &settings)
{
    m_settings = settings;
    QStringList orders;
    for (double o : settings.orders)
        orders.push_back(QLocale::c().toString(o, 'g', 4));
    m_orders->setText(orders.join(QStringLiteral(", ")));
    m_block->setValue(settings.blockRevolutions);
    m_overlap->setValue(settings.overlap);
    m_band->setValue(settings.nearNaturalBand_Hz);
}

core::CampaignAnalysisSettings SettingsDock::settings() const
{
    core::CampaignAnalysisSettings s = m_settings;
    std::vector<double> orders;
    bool allOk = true;
    for (const QString &part : m_orders->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double o = QLocale::c().toDouble(part.trimmed(), &ok);
        allOk = allOk && ok && o > 0.0;
        orders.push_back(o);
    }
    if (allOk && !orders.empty())
        s.orders = orders;
    s.blockRevolutions = m_block->value();
    s.overlap = m_overlap->value();
    s.nearNaturalBand_Hz = m_band->value();
    return s;
}

void SettingsDock::setLogColourScale(bool log)
{
    m_log->setChecked(log);
}

void SettingsDock::setDisplayUnits(const widgets::DisplayUnits &units)
{
    for (const auto &[quantity, box] : m_unitChoosers)
        box->setCurrentIndex(box->findData(quantity.unitOf(units)));
}

widgets::DisplayUnits SettingsDock::displayUnits() const
{
    widgets::DisplayUnits units;
    for (const auto &[quantity, box] : m_unitChoosers)
        units = quantity.with(units, box->currentData().toString());
    return units;
}

void SettingsDock::setAnalysisRunning(bool running)
{
    m_analyse->setEnabled(!running);
}

} // namespace torsion::app
