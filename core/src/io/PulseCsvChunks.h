#pragma once
// A pulse run CSV file read whole without mapping it (io area, not installed).

#include <torsion/core/io/Run.h>

#include <cstddef>
#include <optional>
#include <string>

namespace torsion::core::detail {

/// Files from this size on are read by readPulseCsvInChunks() (a smaller one is mapped).
inline constexpr std::size_t kChunkedReadFrom_bytes = std::size_t(1) << 20;

/// The sizes readPulseCsvInChunks() works with (smaller ones only to test and fuzz it).
struct PulseChunkSizes
{
    /// The bytes that hold the metadata and header; also how far past a chunk's planned start
    /// a line end is looked for.
    std::size_t head = std::size_t(256) << 10;
    std::size_t piece = std::size_t(2) << 20; ///< a chunk's buffer: one huge page
    std::size_t chunk = std::size_t(8) << 20; ///< the least a chunk (and a core) is given
};

/// The run of a pulse-layout run CSV file (the first `size` bytes of the open file `fd`): its
/// rows parsed in chunks, one per core (8 MB or more each), each chunk read piece by piece with
/// pread(2) into a buffer of its own. A copy from the page cache through a small buffer costs
/// less than touching a mapping of the file, which faults once per 4 KiB page (on a virtual
/// machine, several times the copy) and is torn down afterwards. nullopt when the file is not
/// in the pulse layout or any problem is met: the caller then parses the whole file, which
/// reports the problem with its line.
[[nodiscard]] std::optional<Run> readPulseCsvInChunks(int fd, std::size_t size,
                                                      const std::string &source,
                                                      const PulseChunkSizes &sizes = {});

} // namespace torsion::core::detail
