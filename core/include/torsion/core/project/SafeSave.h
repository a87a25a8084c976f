#pragma once
// Crash-safe file writing: the one way TorsionBench replaces a file on disk.

#include <QByteArray>
#include <QString>

#include <string_view>

namespace torsion::core {

/// Replaces the file at `path` with `bytes` atomically: the data go to a temporary file in the
/// same folder (QSaveFile), are flushed to disk (fsync) and renamed over the target only when
/// every byte was written. On any failure (disk full, file size limit, read-only folder, a
/// directory in the way) the previous file stays byte-identical, the temporary file is removed
/// and InputError (file = path) is thrown; its message names `what` ("campaign file") and the
/// system's reason. A process killed during the call leaves the old or the new file whole (at
/// worst a stray temporary "<name>.XXXXXX" beside it). Never falls back to writing in place.
/// Thread-safe for distinct paths.
void writeFileAtomically(const QString &path, const QByteArray &bytes,
                         std::string_view what = "file");

} // namespace torsion::core
