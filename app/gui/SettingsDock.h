#pragma once

#include "DisplayUnitChoices.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/widgets/DisplayUnits.h>

#include <QDockWidget>

#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;

namespace torsion::app {

/// Analysis settings of the campaign (orders, block length, overlap) and plot options (colour
/// scale, display units), with the button that starts the campaign analysis.
class SettingsDock final : public QDockWidget
{
    Q_OBJECT

public:
    explicit SettingsDock(QWidget *parent = nullptr);

    void setSettings(const core::CampaignAnalysisSettings &settings);
    /// The settings as edited; orders that do not parse are left as they were.
    [[nodiscard]] core::CampaignAnalysisSettings settings() const;
    void setLogColourScale(bool log);
    /// Shows `units` in the unit choosers (no signal).
    void setDisplayUnits(const widgets::DisplayUnits &units);
    [[nodiscard]] widgets::DisplayUnits displayUnits() const;
    void setAnalysisRunning(bool running);

signals:
    void analyseRequested();
    void logColourScaleChanged(bool log);
    /// The user chose other display units in one of the choosers.
    void displayUnitsChanged(const widgets::DisplayUnits &units);

private:
    core::CampaignAnalysisSettings m_settings;
    QLineEdit *m_orders;
    QDoubleSpinBox *m_block, *m_overlap, *m_band;
    QCheckBox *m_log;
    /// Per display-unit quantity its chooser (DisplayUnitChoices' order).
    std::vector<std::pair<UnitQuantity, QComboBox *>> m_unitChoosers;
    QPushButton *m_analyse;
};

} // namespace torsion::app
