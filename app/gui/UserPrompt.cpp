#include "UserPrompt.h"

#include <QPointer>

namespace torsion::app {

AskUser messageBoxAskUser(QWidget *parent)
{
    return [window = QPointer<QWidget>(parent)](const UserQuestion &q) {
        QMessageBox::Icon icon = QMessageBox::Question;
        switch (q.topic) {
        case UserQuestion::Topic::Error:
        case UserQuestion::Topic::LockedElsewhere:
        case UserQuestion::Topic::LargeFile:
            icon = QMessageBox::Warning;
            break;
        case UserQuestion::Topic::Information:
            icon = QMessageBox::Information;
            break;
        case UserQuestion::Topic::RestoreAutosave:
        case UserQuestion::Topic::UnsavedChanges:
            break;
        }
        QMessageBox box(icon, q.title, q.text, q.buttons, window.data());
        box.setDefaultButton(q.defaultButton);
        return static_cast<QMessageBox::StandardButton>(box.exec());
    };
}

} // namespace torsion::app
