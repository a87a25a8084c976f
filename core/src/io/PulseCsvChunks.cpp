#include "PulseCsvChunks.h"

#include <torsion/core/Error.h>

#include "RunCsvParser.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <memory>
#include <string_view>
#include <thread>
#include <vector>

#include <unistd.h>

namespace torsion::core::detail {

using runcsv::CsvParser;

namespace {

/// A read that did not give the bytes the file's size promised.
struct ReadFailed
{};

/// `n` bytes at `offset`, or ReadFailed.
void readAt(int fd, char *to, std::size_t n, std::size_t offset)
{
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd, to + got, n - got, static_cast<off_t>(offset + got));
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            throw ReadFailed{};
        got += static_cast<std::size_t>(r);
    }
}

/// The rows of bytes [from, to) of the file into `part`, piece by piece: whole lines go to the
/// parser, the part of a line at a piece's end moves to the buffer's front for the next read.
void readChunk(int fd, std::size_t from, std::size_t to, std::size_t pieceBytes, CsvParser &part)
{
    std::size_t capacity = std::max<std::size_t>(pieceBytes, 1), held = 0, at = from;
    std::unique_ptr<char[]> buffer(new char[capacity]);
    while (at < to) {
        const std::size_t n = std::min(capacity - held, to - at);
        readAt(fd, buffer.get() + held, n, at);
        at += n;
        held += n;
        const std::string_view text(buffer.get(), held);
        const std::size_t whole = at == to ? held : text.rfind('\n') + 1; // npos + 1 == 0
        if (whole == 0) { // a line longer than the buffer
            std::unique_ptr<char[]> larger(new char[2 * capacity]);
            std::memcpy(larger.get(), buffer.get(), held);
            buffer = std::move(larger);
            capacity *= 2;
            continue;
        }
        part.appendPulsePiece(text.substr(0, whole));
        std::memmove(buffer.get(), buffer.get() + whole, held - whole);
        held -= whole;
    }
}

/// The offset after the first line end at or after `target`, or `size` when there is none in
/// the next `within` bytes (the chunk before then goes to the end of the file).
std::size_t lineStartAfter(int fd, std::size_t target, std::size_t size, std::size_t within)
{
    char window[4096];
    for (std::size_t at = target; at < size; at += sizeof window) {
        const std::size_t n = std::min(sizeof window, size - at);
        readAt(fd, window, n, at);
        if (const void *nl = std::memchr(window, '\n', n))
            return at + static_cast<std::size_t>(static_cast<const char *>(nl) - window) + 1;
        if (at - target > within)
            break;
    }
    return size;
}

} // namespace

std::optional<Run> readPulseCsvInChunks(int fd, std::size_t size, const std::string &source,
                                        const PulseChunkSizes &sizes)
{
    try {
        const std::size_t headBytes = std::min(size, sizes.head);
        const std::unique_ptr<char[]> head(new char[headBytes]);
        readAt(fd, head.get(), headBytes, 0);
        const std::string_view headText(head.get(), headBytes);
        const std::size_t headWhole = headBytes == size ? size : headText.rfind('\n') + 1;
        CsvParser header(headText.substr(0, headWhole), source);
        // The head's whole lines hold what the whole text's encoding check looks at (only the
        // fuzzer's heads are that short).
        if (headWhole < std::min(size, runcsv::kEncodingProbeBytes) || !header.beginPulseBlocks())
            return std::nullopt;

        // Rows to reserve for, from the mean length of the rows in the head (plus 10 %).
        const std::size_t first = header.position();
        const std::string_view sample = headText.substr(first, headWhole - first);
        const auto lines = static_cast<std::size_t>(std::count(sample.begin(), sample.end(), '\n'));
        const double perLine =
            lines > 0 ? static_cast<double>(sample.size()) / static_cast<double>(lines) : 16.0;
        const auto rowsIn = [&](std::size_t bytes) {
            return static_cast<std::size_t>(1.1 * static_cast<double>(bytes) / perLine) + 16;
        };

        const std::size_t data = size - first;
        const std::size_t chunks = std::clamp<std::size_t>(
            data / std::max<std::size_t>(sizes.chunk, 1), 1,
            std::min<std::size_t>(8, std::max(1u, std::thread::hardware_concurrency())));
        std::vector<std::size_t> bounds{first};
        for (std::size_t c = 1; c < chunks; ++c) {
            const std::size_t at = lineStartAfter(fd, first + data * c / chunks, size, sizes.head);
            if (at > bounds.back() && at < size)
                bounds.push_back(at);
        }
        bounds.push_back(size);

        std::vector<CsvParser> parts;
        parts.reserve(bounds.size() - 1);
        for (std::size_t c = 0; c + 1 < bounds.size(); ++c) {
            parts.push_back(header.pulseBlockPart());
            // The first part's channels hold the whole file's edges in the end (address space
            // only until written); the others' are appended to them without reallocating.
            parts.back().setRowsHint(rowsIn(c == 0 ? data : bounds[c + 1] - bounds[c]));
        }
        std::vector<char> failed(parts.size(), 0);
        std::vector<std::exception_ptr> errors(parts.size()); // other than the file's problems
        {
            const auto read = [&](std::size_t c) {
                try {
                    readChunk(fd, bounds[c], bounds[c + 1], sizes.piece, parts[c]);
                } catch (const InputError &) {
                    failed[c] = 1;
                } catch (const ReadFailed &) {
                    failed[c] = 1;
                } catch (...) {
                    errors[c] = std::current_exception();
                }
            };
            std::vector<std::jthread> threads;
            for (std::size_t c = 1; c < parts.size(); ++c)
                threads.emplace_back(read, c);
            read(0);
        }
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
        if (std::find(failed.begin(), failed.end(), 1) != failed.end() ||
            !header.joinParts(parts) || header.run().pulses.empty())
            return std::nullopt;
        header.run().validate();
        return std::move(header.run());
    } catch (const InputError &) {
        return std::nullopt;
    } catch (const ReadFailed &) {
        return std::nullopt;
    }
}

} // namespace torsion::core::detail
