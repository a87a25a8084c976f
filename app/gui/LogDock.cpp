#include "LogDock.h"

#include <QPlainTextEdit>
#include <QTime>

namespace torsion::app {

LogDock::LogDock(QWidget *parent) : QDockWidget(tr("Messages"), parent)
{
    setObjectName(QStringLiteral("logDock"));
    m_text = new QPlainTextEdit(this);
    m_text->setReadOnly(true);
    m_text->setMaximumBlockCount(5000);
    setWidget(m_text);
}

void LogDock::append(Level level, const QString &message)
{
    const QString prefix = level == Level::Error     ? tr("error")
                           : level == Level::Warning ? tr("warning")
                                                     : tr("info");
    const QString colour = level == Level::Error     ? QStringLiteral("#b00000")
                           : level == Level::Warning ? QStringLiteral("#a06000")
                                                     : QStringLiteral("#404040");
    m_text->appendHtml(QStringLiteral("<span style='color:%1'>%2 %3: %4</span>")
                           .arg(colour, QTime::currentTime().toString(QStringLiteral("HH:mm:ss")),
                                prefix, message.toHtmlEscaped()));
}

QString LogDock::text() const
{
    return m_text->toPlainText();
}

} // namespace torsion::app
