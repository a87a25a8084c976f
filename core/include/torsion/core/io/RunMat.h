#pragma once
// MATLAB .mat runs (v5 and v7.3 through libmatio).
//
// Variables carry the CSV column names: `time_s` with `<channel>_rad|_rad_s|_rpm` vectors of the
// same length (sampled layout), and/or `<channel>_edge_s` vectors (pulse layout). Metadata come
// from a struct `meta` (field = key, char or numeric scalar value) and/or from top-level char
// variables (variable name = key); `meta` wins on conflicts. Numeric classes are converted to
// double; complex, sparse, cell, empty (0x0) and non-vector data are refused with an InputError
// naming the variable. Truncated or corrupt files give InputError, never a crash: v5 files are
// structure-checked (every element size and array dimension against its container) before
// libmatio reads them, because libmatio trusts those fields. v7.3 (HDF5) files rely on libhdf5's
// own checks: truncation is detected, but deliberately corrupted HDF5 internals can hit memory
// errors inside libhdf5 1.10 (found with AddressSanitizer); treat v7.3 files from untrusted
// sources with that in mind.

#include <torsion/core/io/Run.h>

#include <QString>

namespace torsion::core {

/// Reads a .mat run file. Throws InputError (file, field = variable) on any problem.
/// Thread-safe for distinct files (libmatio keeps no global state for reading).
[[nodiscard]] Run readRunMat(const QString &path);

/// MAT file version for writeRunMat().
enum class MatVersion { V5, V73 };

/// Writes a run as .mat (the layout readRunMat reads; metadata as a `meta` struct of char
/// fields). Throws InputError when the file cannot be created (e.g. v7.3 without HDF5 support in
/// libmatio: message says so) or written.
void writeRunMat(const Run &run, const QString &path, MatVersion version = MatVersion::V5);

/// True when this libmatio can create v7.3 (HDF5) files.
[[nodiscard]] bool matV73Supported();

} // namespace torsion::core
