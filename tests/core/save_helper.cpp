// Helper process for the crash-safety tests (tst_safesave, tst_documentautosave): it is killed
// with SIGKILL at random moments by the test, which then checks what is left on disk.
//
//   save_helper save-loop TARGET A_FILE B_FILE   saves the contents of B, A, B, ... to TARGET
//                                                 through writeFileAtomically, forever; prints
//                                                 "saving" once the loop runs
//   save_helper hold-autosave DOCUMENT BYTES_FILE locks DOCUMENT, autosaves the bytes of
//                                                 BYTES_FILE beside it, prints "ready", then
//                                                 waits (holding the lock) until killed or stdin
//                                                 closes

#include <torsion/core/project/DocumentAutosave.h>
#include <torsion/core/project/SafeSave.h>

#include <QCoreApplication>
#include <QFile>

#include <cstdio>
#include <exception>

namespace {

QByteArray readAll(const char *path)
{
    QFile f(QString::fromLocal8Bit(path));
    if (!f.open(QIODevice::ReadOnly)) {
        std::fprintf(stderr, "save_helper: cannot read %s\n", path);
        std::exit(3);
    }
    return f.readAll();
}

int saveLoop(const char *target, const char *aFile, const char *bFile)
{
    const QByteArray contents[2] = {readAll(bFile), readAll(aFile)};
    const QString path = QString::fromLocal8Bit(target);
    for (unsigned long i = 0;; ++i) {
        torsion::core::writeFileAtomically(path, contents[i % 2], "test file");
        if (i == 0) {
            std::puts("saving");
            std::fflush(stdout);
        }
    }
}

int holdAutosave(const char *document, const char *bytesFile)
{
    const QByteArray bytes = readAll(bytesFile);
    torsion::core::DocumentAutosave autosave(
        QString::fromLocal8Bit(document), [&] { return bytes; }, std::chrono::milliseconds(0));
    if (!autosave.lock()) {
        std::fprintf(stderr, "save_helper: locked by %s\n", qPrintable(autosave.lockOwner()));
        return 4;
    }
    if (!autosave.autosaveNow()) {
        std::fprintf(stderr, "save_helper: %s\n", qPrintable(autosave.lastError()));
        return 5;
    }
    std::puts("ready");
    std::fflush(stdout);
    // Hold the lock until killed (the test's "crash") or until the test closes our stdin.
    while (std::getchar() != EOF) {
    }
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    try {
        if (argc == 5 && QByteArray(argv[1]) == "save-loop")
            return saveLoop(argv[2], argv[3], argv[4]);
        if (argc == 4 && QByteArray(argv[1]) == "hold-autosave")
            return holdAutosave(argv[2], argv[3]);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "save_helper: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "usage: save_helper save-loop TARGET A B | hold-autosave DOC BYTES\n");
    return 2;
}
