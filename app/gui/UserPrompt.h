#pragma once
// The questions and notices the window puts to the user, behind one replaceable function so that
// tests answer them headless (no modal QMessageBox::exec blocking a test).

#include <QMessageBox>
#include <QString>

#include <functional>

class QWidget;

namespace torsion::app {

/// One question or notice for the user.
struct UserQuestion
{
    /// What is asked; tests answer by topic.
    enum class Topic {
        RestoreAutosave, ///< Yes = restore the autosaved edits, No = discard them
        LockedElsewhere, ///< notice: another instance edits the file, opened read-only (Ok)
        LargeFile,       ///< Yes = load the file above the size limit, No = cancel the load
        UnsavedChanges,  ///< Save / Discard / Cancel before the campaign is closed or replaced
        Error,           ///< notice: an operation failed (Ok)
        Information,     ///< notice (Ok)
    };

    Topic topic = Topic::Error;
    QString title;
    QString text;
    QMessageBox::StandardButtons buttons = QMessageBox::Ok;
    QMessageBox::StandardButton defaultButton = QMessageBox::Ok;
};

/// Shows `question` and returns the button chosen (one of `question.buttons`).
using AskUser = std::function<QMessageBox::StandardButton(const UserQuestion &question)>;

/// The interactive implementation: a modal QMessageBox on `parent` (warning icon for
/// Error/LockedElsewhere/LargeFile, information icon for Information, question icon otherwise).
/// GUI thread only.
[[nodiscard]] AskUser messageBoxAskUser(QWidget *parent);

} // namespace torsion::app
