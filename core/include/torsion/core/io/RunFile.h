#pragma once
// Loading a run from any supported file format.

#include <torsion/core/io/Run.h>

#include <QString>

namespace torsion::core {

/// Loads a run: `.mat` files (or files starting with a MATLAB/HDF5 signature) through
/// readRunMat(), everything else as run CSV v1. Throws InputError. Thread-safe.
[[nodiscard]] Run loadRun(const QString &path);

} // namespace torsion::core
