#pragma once
// Carriage returns without a line feed in a text file's buffer (io area, not installed): classic
// Mac OS line ends, or a CR inside a line, which a reader would otherwise take into a cell or a
// metadata value. A CR as the buffer's last byte is harmless.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <thread>
#include <vector>

namespace torsion::core::detail::runcsv {

/// The first CR in [from, to) (within `text`) that is followed by a byte other than LF.
[[nodiscard]] inline const char *firstLoneCr(std::string_view text, const char *from,
                                             const char *to)
{
    const char *const end = text.data() + text.size();
    for (const char *p = from; p < to; ++p) {
        p = static_cast<const char *>(std::memchr(p, '\r', static_cast<std::size_t>(to - p)));
        if (!p)
            return nullptr;
        if (p + 1 < end && p[1] != '\n')
            return p;
    }
    return nullptr;
}

/// The first lone CR of the whole text; a text of several `rangeBytes` is scanned in ranges on
/// several threads.
[[nodiscard]] inline const char *firstLoneCr(std::string_view text, std::size_t rangeBytes)
{
    const char *const begin = text.data();
    const std::size_t bytes = text.size();
    const std::size_t ranges = std::clamp<std::size_t>(
        bytes / rangeBytes, 1, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<const char *> found(ranges, nullptr);
    const auto scan = [&](std::size_t r) {
        found[r] = firstLoneCr(text, begin + bytes * r / ranges, begin + bytes * (r + 1) / ranges);
    };
    {
        std::vector<std::jthread> threads;
        for (std::size_t r = 1; r < ranges; ++r)
            threads.emplace_back(scan, r);
        scan(0);
    }
    for (const char *p : found)
        if (p)
            return p;
    return nullptr;
}

struct LoneCr
{
    std::int64_t line;   ///< of the file, the text's first line being `firstLine`
    std::int64_t column; ///< 1-based byte column
};

[[nodiscard]] inline LoneCr locateLoneCr(std::string_view text, const char *p,
                                         std::int64_t firstLine)
{
    const char *lineStart = p;
    while (lineStart > text.data() && lineStart[-1] != '\n')
        --lineStart;
    return {firstLine + std::count(text.data(), p, '\n'),
            static_cast<std::int64_t>(p - lineStart) + 1};
}

} // namespace torsion::core::detail::runcsv
