#pragma once
// Loading a run from any supported file format.

#include <torsion/core/io/Run.h>

#include <QString>

namespace torsion::core {

/// Loads a run through the reader registry: loadRunFile(path) without a profile (native files
/// directly, foreign ones through their complete suggested profile), its warnings dropped. Use
/// loadRunFile() (ImportProfile.h) to pass a profile or to see the warnings. Throws InputError.
/// Thread-safe.
[[nodiscard]] Run loadRun(const QString &path);

} // namespace torsion::core
