#pragma once

#include "CoreAdapters.h"

#include <QObject>
#include <QPointer>

#include <memory>
#include <optional>
#include <vector>

namespace torsion::widgets {
class PlotView;
class WaveformView;
} // namespace torsion::widgets

namespace torsion::app {

/// The one engine-speed cursor of the plot area: a plain click in any view whose x-axis is
/// engine speed (order tracks, order map, Campbell diagram, amplitude curves) or on the waveform
/// sets it, and every registered view shows it at that speed: a vertical line at the speed, on
/// the waveform at each instant the run's speed trace passes it (core timesAtSpeed; a click on
/// the waveform is turned into a speed by core speedAtTime). Esc in a view removes it
/// everywhere. Views are held weakly (a campaign figure's tab may go).
class SpeedCursor final : public QObject
{
    Q_OBJECT

public:
    explicit SpeedCursor(QObject *parent = nullptr);

    /// A view whose bottom axis is engine speed, shown in the view's display units (the cursor
    /// is kept in r/min and converted both ways).
    void addSpeedView(widgets::PlotView *view);
    void setWaveform(widgets::WaveformView *view);
    /// The run whose speed trace maps the waveform's time (null: no lines on the waveform).
    void setRunViews(std::shared_ptr<const RunViews> views);

    /// Shows the cursor at `speed_rpm` in every view (nullopt removes it).
    void setSpeed(std::optional<double> speed_rpm);
    [[nodiscard]] std::optional<double> speed() const { return m_speed; }
    /// Draws the cursor again (after the views' display units changed).
    void refresh() { show(); }

signals:
    void speedChanged(std::optional<double> speed_rpm);

private:
    void show();

    std::vector<QPointer<widgets::PlotView>> m_views;
    QPointer<widgets::WaveformView> m_waveform;
    std::shared_ptr<const RunViews> m_run;
    std::optional<double> m_speed;
};

} // namespace torsion::app
