#pragma once
// readPlainPulseRows(): the rows of a run CSV pulse file that are spelt the plain way, read
// ahead of the careful row parser (CsvParser, RunCsvParser.h). A plain row is a known channel
// whose name has 1 to 7 bytes, a comma, a finite number that fills the rest of the row, then LF
// or CRLF; its edge comes after the channel's last one. The rows' ends come from a scan of 64
// bytes at a time for line feeds, the channel from one masked compare of the row's first 8 bytes
// with each name and its comma (RowPrefix): a few branches per row, where the careful parser
// takes one per byte of the name and of the row's end. PulseCsvReader::countRows finds its rows
// with the same two pieces.
//
// Any other row (a comment, a blank line, a channel not seen yet, blanks or a '+' in a cell, a
// number out of range or not finite or not a number, a lone CR, an edge at or before the last)
// stops the scan at its start: the careful parser reads that row, reporting it when it is wrong,
// and the scan goes on after it. A row the scan reads, the careful parser reads to the same edge
// (both take std::from_chars' value) and line.

#include <torsion/core/io/Run.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace torsion::core::detail::runcsv {

/// A pulse channel's last edge time and its line (for the message about the next one).
struct LastEdge
{
    double time;
    std::int64_t line;
};

/// A channel's "name," compared with the start of a line: names of up to 7 bytes as one masked
/// 8-byte word (the comparison of every row), longer ones byte by byte.
struct RowPrefix
{
    std::string text;
    std::uint64_t word = 0;
    std::uint64_t mask = 0;

    explicit RowPrefix(std::string t) : text(std::move(t))
    {
        if (text.size() > 8)
            return;
        std::memcpy(&word, text.data(), text.size());
        std::memset(&mask, 0xFF, text.size());
    }
    /// Whether the bytes at p (at least 8 readable, `left` of them the file's) start with it.
    [[nodiscard]] bool starts(const char *p, std::size_t left) const
    {
        if (mask != 0) {
            std::uint64_t at = 0;
            std::memcpy(&at, p, sizeof at);
            return (at & mask) == word; // bytes past the file are 0, which no name byte is
        }
        return left >= text.size() && std::memcmp(p, text.data(), text.size()) == 0;
    }
};

/// The line feeds among the 64 bytes at p: bit i for byte i.
inline std::uint64_t lineFeeds64(const char *p) noexcept
{
#if defined(__SSE2__)
    const __m128i lf = _mm_set1_epi8('\n');
    std::uint64_t feeds = 0;
    for (int k = 0; k < 4; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(p + 16 * k));
        const auto bits = static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, lf)));
        feeds |= std::uint64_t(bits) << (16 * k);
    }
    return feeds;
#else
    std::uint64_t feeds = 0;
    for (int i = 0; i < 64; ++i)
        feeds |= std::uint64_t(p[i] == '\n') << i;
    return feeds;
#endif
}

/// Reads the plain rows of `text` from `pos` on into `channels` (their edges), `last` (one per
/// channel) and `line` (the line of the last row read). Returns the position of the first row
/// it did not read: one that is not plain, or one near the text's end, where the scan's reads
/// (64 bytes of line feeds, then 8 at a row's start in them) would pass it.
inline std::size_t readPlainPulseRows(std::string_view text, std::size_t pos,
                                      std::vector<PulseChannel> &channels,
                                      std::vector<LastEdge> &last, std::int64_t &line)
{
    // The first 8 bytes of a row of channel k, masked, are its name and the comma.
    constexpr std::size_t kMost = 4;
    std::uint64_t word[kMost] = {}, mask[kMost] = {};
    std::size_t cellOffset[kMost] = {}, channel[kMost] = {};
    std::size_t known = 0;
    for (std::size_t c = 0; c < channels.size() && known < kMost; ++c) {
        const RowPrefix prefix(channels[c].name + ",");
        if (prefix.mask == 0 || channels[c].name.empty())
            continue;
        word[known] = prefix.word;
        mask[known] = prefix.mask;
        cellOffset[known] = prefix.text.size();
        channel[known] = c;
        ++known;
    }
    if (known == 0)
        return pos;
    const char *const data = text.data();
    const char *const end = data + text.size();
    const char *row = data + pos;
    const char *next = row; // the next 64 bytes to scan for line feeds
    const char *window = row;
    std::uint64_t feeds = 0;
    constexpr std::ptrdiff_t kReach = 64 + 8;
    while (true) {
        while (feeds == 0) {
            if (end - next < kReach)
                return static_cast<std::size_t>(row - data);
            window = next;
            feeds = lineFeeds64(window);
            next += 64;
        }
        const char *const lf = window + std::countr_zero(feeds);
        feeds &= feeds - 1;
        const char *const cellEnd = lf - (lf > row && lf[-1] == '\r');
        std::uint64_t head = 0;
        std::memcpy(&head, row, sizeof head);
        std::size_t k = kMost;
        for (std::size_t j = 0; j < known; ++j)
            k = (head & mask[j]) == word[j] ? j : k;
        if (k == kMost)
            return static_cast<std::size_t>(row - data);
        double t = 0.0;
        const auto [ptr, ec] =
            std::from_chars(row + cellOffset[k], cellEnd, t, std::chars_format::general);
        const std::size_t c = channel[k];
        // (from_chars reads "inf" and "nan" too: not finite, those rows are the careful one's.)
        if (ec != std::errc() || ptr != cellEnd || !std::isfinite(t) || !(t > last[c].time))
            return static_cast<std::size_t>(row - data);
        ++line;
        channels[c].edges_s.push_back(t);
        last[c] = {t, line};
        row = lf + 1;
    }
}

} // namespace torsion::core::detail::runcsv
