#pragma once
// EdgeScratch: a scratch copy, in a temporary file, of pulse edges as a streamed analysis reads
// them from their text the first time, so that its later passes read them back (about 1 ns an
// edge) instead of parsing the text again (about 20 ns). The copy gives back the same doubles,
// bit for bit, in the pieces and the order they were appended.
//
// A piece is a record: three 32-bit words (its channel, its edges, its payload words), then the
// payload: each edge's bit pattern as the second difference from the piece's edges before it
// (modulo 2^64, zigzag-coded), in one word when it is below 0xFFFFFFFF, else the word 0xFFFFFFFF
// and the difference in two more (low word first). Edges a few tens of microseconds apart take
// one word each after the first two of a piece: 4 bytes an edge, half of what the doubles take
// and a sixth of the text. The file lives as long as the object; it is of this process only
// (native byte order, no version).
//
// Appending never throws: a file that cannot be made or written makes the copy unusable, and
// its owner reads the text again instead. Reading back a usable copy throws std::runtime_error
// (naming the file) when what comes back is not what was written.
// Thread-safety: one object per thread.

#include <QTemporaryFile>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace torsion::core::detail {

class EdgeScratch
{
public:
    /// A new copy of the edges of channels 0 .. channels - 1, about `expectedEdges` in all, in
    /// the temporary directory (QDir::tempPath(), $TMPDIR). Unusable when the file cannot be
    /// made there, or when the copy would leave less free space on its disk than it takes.
    EdgeScratch(std::uint32_t channels, std::uint64_t expectedEdges);

    /// Whether every piece appended so far is in the file.
    [[nodiscard]] bool usable() const { return m_usable; }

    /// The next piece of `channel`'s edges (below the constructor's `channels`). The copy
    /// becomes unusable when it cannot be written.
    void append(std::uint32_t channel, std::span<const double> edges) noexcept;
    /// After the last append(): the file written out, to be read from its first piece; usable().
    bool finish() noexcept;

    /// The next piece, in the order appended (after finish() or a read to the end, again from
    /// the first); false after the last. Throws std::runtime_error on a short or inconsistent
    /// read.
    bool next(std::uint32_t &channel, std::vector<double> &edges);

    /// Bytes the file holds.
    [[nodiscard]] std::uint64_t bytes() const { return m_bytes; }

private:
    void rewind();
    [[noreturn]] void fail(const char *what) const;

    QTemporaryFile m_file;
    std::uint32_t m_channels = 0;
    bool m_usable = false;
    bool m_reading = false;
    std::uint64_t m_bytes = 0;
    std::vector<std::uint32_t> m_words; ///< a piece's encoding, reused
};

/// The payload of `edges` (the header's format) appended to `out`.
void encodeEdges(std::span<const double> edges, std::vector<std::uint32_t> &out);
/// The edges of a payload into `out` (resized to `count`); false when the payload does not hold
/// exactly `count` edges.
[[nodiscard]] bool decodeEdges(std::span<const std::uint32_t> payload, std::size_t count,
                               std::vector<double> &out);

} // namespace torsion::core::detail
