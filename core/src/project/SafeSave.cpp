#include <torsion/core/Error.h>
#include <torsion/core/project/SafeSave.h>

#include <QFileInfo>
#include <QSaveFile>

#include <string>

namespace torsion::core {

void writeFileAtomically(const QString &path, const QByteArray &bytes, std::string_view what)
{
    const std::string file = path.toStdString();
    const auto failure = [&](const char *doing, const QString &reason) {
        return InputError({file, 0, 0, {}}, std::string("cannot ") + doing + " " +
                                                std::string(what) + ": " + reason.toStdString() +
                                                " (the previous file is unchanged)");
    };
    if (QFileInfo(path).isDir())
        throw failure("write", QStringLiteral("a folder of that name is in the way"));
    QSaveFile out(path);
    // Writing in place when the folder is read-only would defeat the point.
    out.setDirectWriteFallback(false);
    if (!out.open(QIODevice::WriteOnly))
        throw failure("create", out.errorString());
    qint64 written = 0;
    while (written < bytes.size()) {
        const qint64 n = out.write(bytes.constData() + written, bytes.size() - written);
        if (n <= 0) {
            const QString reason = out.errorString();
            out.cancelWriting();
            throw failure("write", reason);
        }
        written += n;
    }
    // commit() flushes, syncs to disk and renames; on failure it removes the temporary file.
    if (!out.commit())
        throw failure("save", out.errorString());
}

} // namespace torsion::core
