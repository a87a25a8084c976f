// Helper process for tst_windowautosave: a second TorsionBench instance that edits a campaign
// in a real MainWindow and then either crashes (the test SIGKILLs it) or keeps the file open.
//
//   window_helper SETTINGS_INI CAMPAIGN   opens CAMPAIGN in a window, excludes run 1 and sets the
//                                         notes of run 0 to "edited before the crash" (through
//                                         the undo stack), autosaves, prints "ready", then waits
//                                         (holding the lock) until killed or stdin closes

#include "CampaignDocument.h"
#include "Commands.h"
#include "MainWindow.h"
#include "Settings.h"

#include <QApplication>

#include <cstdio>
#include <memory>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("window_helper"));
    if (argc != 3) {
        std::fprintf(stderr, "usage: window_helper SETTINGS_INI CAMPAIGN\n");
        return 2;
    }
    torsion::app::Settings settings(QString::fromLocal8Bit(argv[1]));
    settings.setAutosaveInterval_s(0); // only the explicit autosave below
    torsion::app::MainWindow window(settings);
    window.setAskUser([](const torsion::app::UserQuestion &q) {
        std::fprintf(stderr, "window_helper: unexpected question: %s\n", qPrintable(q.text));
        return QMessageBox::Cancel;
    });
    if (!window.openFile(QString::fromLocal8Bit(argv[2])))
        return 3;
    window.cancelAnalysis();
    using Field = torsion::app::CampaignDocument::RunField;
    torsion::app::CampaignDocument *doc = window.document();
    if (doc->runCount() < 2 ||
        !doc->push(
            std::make_unique<torsion::app::SetRunFieldCommand>(doc, 1, Field::Included, false)) ||
        !doc->push(std::make_unique<torsion::app::SetRunFieldCommand>(
            doc, 0, Field::Notes, QStringLiteral("edited before the crash"))))
        return 4;
    if (!window.autosaveNow())
        return 5;
    std::puts("ready");
    std::fflush(stdout);
    while (std::getchar() != EOF) {
    }
    return 0; // the window is destroyed without closing: the autosave stays, like after a crash
}
