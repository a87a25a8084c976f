#pragma once

#include <torsion/core/campaign/Campaign.h>

#include <QDockWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;

namespace torsion::app {

/// Analysis settings of the campaign (orders, block length, overlap) and plot options, with
/// the button that starts the campaign analysis.
class SettingsDock final : public QDockWidget
{
    Q_OBJECT

public:
    explicit SettingsDock(QWidget *parent = nullptr);

    void setSettings(const core::CampaignAnalysisSettings &settings);
    /// The settings as edited; orders that do not parse are left as they were.
    [[nodiscard]] core::CampaignAnalysisSettings settings() const;
    void setLogColourScale(bool log);
    void setAnalysisRunning(bool running);

signals:
    void analyseRequested();
    void logColourScaleChanged(bool log);

private:
    core::CampaignAnalysisSettings m_settings;
    QLineEdit *m_orders;
    QDoubleSpinBox *m_block, *m_overlap, *m_band;
    QCheckBox *m_log;
    QPushButton *m_analyse;
};

} // namespace torsion::app
