#pragma once

#include <QDockWidget>

class QPlainTextEdit;

namespace torsion::app {

/// Message log: analysis progress, warnings of the core (repaired edges, skipped channels) and
/// errors with their file/line/field, time-stamped.
class LogDock final : public QDockWidget
{
    Q_OBJECT

public:
    enum class Level { Info, Warning, Error };

    explicit LogDock(QWidget *parent = nullptr);

    void append(Level level, const QString &message);
    [[nodiscard]] QString text() const;

private:
    QPlainTextEdit *m_text;
};

} // namespace torsion::app
