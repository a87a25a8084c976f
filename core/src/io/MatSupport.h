#pragma once
// Private helpers shared by the MAT readers (readRunMat in RunMat.cpp and the registry's "mat"
// reader in readers/MatReader.cpp): libmatio ownership, its log routed into messages, class and
// size helpers, and the checks that every read path runs before libmatio sees a file.
//
// libmatio trusts the sizes written in a file: a truncated uncompressed v5 file comes back with
// whatever the buffer held, a corrupt size field makes it allocate gigabytes, and a file without
// the 128-byte MAT header makes it guess the v4 format. openMatChecked() therefore refuses a
// file whose v5 element structure does not fit (checkMat5Structure), whose header is not v5 /
// v7.3, and checkMatDeclaredSize() refuses a variable that declares more data than the file can
// hold, before anything is read.

#include <QFile>
#include <QString>

#include <matio.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core::detail {

/// Routes libmatio's log into a per-thread buffer (once per process; nothing is printed).
void installMatioLog();
/// Forgets the last libmatio message of this thread.
void clearMatioMessage();
/// " (libmatio: <last message>)" or empty.
[[nodiscard]] std::string matioDetail();

struct MatCloser
{
    void operator()(mat_t *m) const { Mat_Close(m); }
};
struct VarFreer
{
    void operator()(matvar_t *v) const { Mat_VarFree(v); }
};
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

/// MATLAB's name of a class ("double", "cell", ...).
[[nodiscard]] std::string matClassName(matio_classes c);
/// "50x3" (dimensions as MATLAB shows them), "?" without dimensions.
[[nodiscard]] std::string matSizeText(const matvar_t &v);
/// Number of elements, false on overflow or missing dimensions.
[[nodiscard]] bool matElementCount(const matvar_t &v, std::size_t &n);
/// The first `n` characters of a char variable's data (libmatio gives 1-, 2- or 4-byte code
/// units: UTF-8, UTF-16, UCS-4); nullopt for another character width. The caller checked that
/// `v.data` holds `n` characters of `v.data_size` bytes (1 when 0).
[[nodiscard]] std::optional<QString> matCharData(const matvar_t &v, std::size_t n);
/// Bytes per element of a numeric class, 0 for every other class.
[[nodiscard]] std::size_t matClassElementSize(matio_classes c);
/// Converts `n` elements of numeric class `c` at `data` (possibly unaligned) to double.
/// False (and `out` untouched) when `c` is not numeric.
[[nodiscard]] bool matToDoubles(matio_classes c, const void *data, std::size_t n,
                                std::vector<double> &out);

/// Walks the data elements of a v5 file (recursively through uncompressed matrices): empty when
/// every declared size fits its parent, else what is wrong. v7.3 and other files: empty.
[[nodiscard]] std::string checkMat5Structure(QFile &file);

/// Inflates the zlib-compressed top-level variables of a v5 file: empty when all is well, else
/// what is wrong. A variable that inflates to at most 32 MiB is walked like an uncompressed one
/// (checkMat5Structure: libmatio allocates nested struct / cell elements from those headers).
/// With `verifyWhole` every stream is inflated to its end and must pass zlib's Adler-32 check:
/// libmatio inflates only the bytes it needs and never reaches the checksum, so a corrupted
/// stream would otherwise give wrong numbers silently (costs one decompression of the file).
/// Without it, inflation stops at 32 MiB per variable (listing stays fast on large files).
[[nodiscard]] std::string checkMat5CompressedStreams(QFile &file, bool verifyWhole);

/// Opens a MAT file for reading after the checks above (exists, not empty, v5 structure, v5 /
/// v7.3 header; with `verifyCompressed` also the zlib streams, for reads of data). InputError
/// with file = `source` and no field otherwise.
[[nodiscard]] MatPtr openMatChecked(const QString &path, const std::string &source,
                                    bool verifyCompressed);

/// InputError (file `source`, field `field`) when `v` declares more data than a file of
/// `fileSize` bytes can hold (best zlib ratio), or invalid dimensions. Structs and cells count
/// their declared fields recursively as far as libmatio has listed them.
void checkMatDeclaredSize(const matvar_t &v, std::uint64_t fileSize, const std::string &source,
                          const std::string &field);

/// Bytes of numeric and char data `v` declares, recursively through struct fields and cells
/// listed by libmatio (saturating; elements of unknown size count 8 bytes).
[[nodiscard]] double matDeclaredBytes(const matvar_t &v);

} // namespace torsion::core::detail
