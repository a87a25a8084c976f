#include "BackgroundTask.h"

#include <torsion/core/analysis/RunAnalysis.h>

#include <QCoreApplication>
#include <QPointer>
#include <QtConcurrent>

namespace torsion::app {

BackgroundTask::BackgroundTask(QObject *parent) : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &BackgroundTask::onFinished);
}

BackgroundTask::~BackgroundTask()
{
    m_stop.request_stop();
    m_watcher.disconnect(this);
    m_watcher.waitForFinished();
}

void BackgroundTask::start(Work work)
{
    if (isRunning()) {
        m_stop.request_stop();
        m_watcher.disconnect(this);
        m_watcher.waitForFinished(); // the work polls stop: this is short
        connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &BackgroundTask::onFinished);
    }
    m_stop = std::stop_source();
    const int generation = ++*m_generation;
    QPointer<BackgroundTask> self(this);
    auto generations = m_generation;
    const Progress progress = [self, generations, generation](double f, const QString &text) {
        // Queued to the GUI thread; dropped when the task is gone or has been restarted.
        QMetaObject::invokeMethod(
            QCoreApplication::instance(),
            [self, generations, generation, f, text] {
                if (self && generations->load() == generation)
                    emit self->progressChanged(f, text);
            },
            Qt::QueuedConnection);
    };
    const std::stop_token token = m_stop.get_token();
    m_watcher.setFuture(QtConcurrent::run([work = std::move(work), token, progress]() {
        Outcome out;
        try {
            out.value = work(token, progress);
            out.cancelled = token.stop_requested() && !out.value.has_value();
        } catch (const core::AnalysisCancelled &) {
            out.cancelled = true;
        } catch (const std::exception &e) {
            if (token.stop_requested())
                out.cancelled = true;
            else
                out.error = QString::fromUtf8(e.what());
        }
        return out;
    }));
}

void BackgroundTask::cancel()
{
    m_stop.request_stop();
}

bool BackgroundTask::isRunning() const
{
    return m_watcher.isRunning();
}

void BackgroundTask::waitForFinished()
{
    if (!m_watcher.isRunning() && m_watcher.isFinished())
        return;
    m_watcher.waitForFinished();
    QCoreApplication::processEvents(); // deliver finished()
}

void BackgroundTask::onFinished()
{
    Outcome out = m_watcher.result();
    if (out.cancelled)
        emit cancelled();
    else if (!out.error.isEmpty())
        emit failed(out.error);
    else
        emit finished(out.value);
}

} // namespace torsion::app
