#include "SpeedCursor.h"

#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <algorithm>
#include <cmath>

namespace torsion::app {

SpeedCursor::SpeedCursor(QObject *parent) : QObject(parent) {}

void SpeedCursor::addSpeedView(widgets::PlotView *view)
{
    m_views.erase(std::remove_if(m_views.begin(), m_views.end(),
                                 [](const QPointer<widgets::PlotView> &v) { return v.isNull(); }),
                  m_views.end());
    m_views.emplace_back(view);
    connect(view, &widgets::PlotView::syncCursorPicked, this,
            [this, view](double shown) { setSpeed(view->displayUnits().speedTo_rpm(shown)); });
    connect(view, &widgets::PlotView::cursorsCleared, this, [this] { setSpeed(std::nullopt); });
    show();
}

void SpeedCursor::setWaveform(widgets::WaveformView *view)
{
    m_waveform = view;
    connect(view, &widgets::WaveformView::timeCursorPicked, this, [this](double time_s) {
        if (!m_run)
            return;
        const double speed_rpm = speedAtTime(*m_run, time_s);
        if (std::isfinite(speed_rpm))
            setSpeed(speed_rpm);
    });
    connect(view, &widgets::WaveformView::cursorsCleared, this, [this] { setSpeed(std::nullopt); });
    show();
}

void SpeedCursor::setRunViews(std::shared_ptr<const RunViews> views)
{
    m_run = std::move(views);
    show();
}

void SpeedCursor::setSpeed(std::optional<double> speed_rpm)
{
    m_speed = speed_rpm;
    show();
    emit speedChanged(m_speed);
}

void SpeedCursor::show()
{
    for (const QPointer<widgets::PlotView> &v : m_views) {
        if (!v)
            continue;
        const widgets::DisplayUnits &units = v->displayUnits();
        v->showSyncCursor(m_speed ? std::vector<double>{units.speedFrom_rpm(*m_speed)}
                                  : std::vector<double>{},
                          m_speed ? units.speedText(*m_speed) : QString());
    }
    if (m_waveform)
        m_waveform->showTimeCursor(
            m_speed && m_run ? timesAtSpeed(*m_run, *m_speed) : std::vector<double>(),
            m_speed ? m_waveform->displayUnits().speedText(*m_speed) : QString());
}

} // namespace torsion::app
