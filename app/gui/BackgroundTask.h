#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <any>
#include <functional>
#include <memory>
#include <stop_token>

namespace torsion::app {

/// Runs one piece of long work on the Qt thread pool (QtConcurrent::run) and reports back on
/// the GUI thread: progress (queued), then exactly one of finished / failed / cancelled.
/// Starting again cancels the running work first (its result is dropped). Destruction requests
/// a stop and waits for the worker, so a callback never outlives its task.
class BackgroundTask final : public QObject
{
    Q_OBJECT

public:
    /// Progress report from the worker thread: (fraction 0..1, text). Thread-safe.
    using Progress = std::function<void(double fraction, const QString &text)>;
    /// The work: poll `stop` and report through `progress`; return the result or throw.
    using Work = std::function<std::any(std::stop_token stop, const Progress &progress)>;

    explicit BackgroundTask(QObject *parent = nullptr);
    ~BackgroundTask() override;

    void start(Work work);
    /// Requests a stop; the work decides when it is safe to stop (cancelled() follows).
    void cancel();
    [[nodiscard]] bool isRunning() const;
    /// Blocks until the current work is done and its signal was emitted (tests, headless).
    void waitForFinished();

signals:
    void progressChanged(double fraction, const QString &text);
    void finished(const std::any &result);
    void failed(const QString &message);
    void cancelled();

private:
    struct Outcome
    {
        std::any value;
        QString error;
        bool cancelled = false;
    };
    void onFinished();

    QFutureWatcher<Outcome> m_watcher;
    std::stop_source m_stop;
    /// Bumped per start; progress of older work is ignored.
    std::shared_ptr<std::atomic<int>> m_generation = std::make_shared<std::atomic<int>>(0);
};

} // namespace torsion::app
