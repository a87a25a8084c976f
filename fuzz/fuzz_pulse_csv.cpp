// Fuzzes the streaming run CSV pulse reader (PulseCsvReader: a file read block by block, as a
// streamed track reads it) and the reader of a large file's chunks (readPulseCsvInChunks, with
// pieces and chunks as small as the blocks) against the whole-file parse (readRunCsv of a small
// file). Oracles: only InputError may escape the readers; a pulse-layout file is accepted by the
// streaming reader and the whole-file parse or by neither; an accepted file gives the same
// channels with bit-identical edge times; the chunks' reader gives a run only for a file the
// whole-file parse accepts, and then the same channels, edges and metadata. The first byte
// chooses the block size (1 to 128 bytes), so that lines, numbers and metadata values are cut
// at every place a block can end.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>

#include "io/PulseCsvChunks.h"

#include <QFile>

#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace torsion;

/// Edge times per channel name; nullopt when the reader refused the file (InputError).
std::optional<std::map<std::string, std::vector<double>>> streamed(const QString &path,
                                                                   std::size_t block, int threads)
{
    try {
        core::PulseCsvReader reader(path, block, threads);
        std::map<std::string, std::vector<double>> out;
        std::vector<std::vector<double>> edges;
        while (reader.next(edges)) {
            const std::vector<std::string> names = reader.channels();
            for (std::size_t k = 0; k < names.size() && k < edges.size(); ++k)
                out[names[k]].insert(out[names[k]].end(), edges[k].begin(), edges[k].end());
        }
        return out;
    } catch (const core::InputError &) {
        return std::nullopt;
    }
}

bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    // The first byte: the block size (1-128 bytes, so that lines meet seams) and whether the
    // blocks are parsed on two workers (carried on from block to block) or in turn.
    const std::size_t block = 1 + (data[0] >> 1);
    const int threads = 1 + (data[0] & 1);
    const QString path = fuzz::writeScratchFile(data + 1, size - 1, ".csv");
    if (!core::PulseCsvReader::isPulseCsv(path))
        return 0;
    std::optional<core::Run> whole;
    try {
        whole = core::readRunCsv(path);
    } catch (const core::InputError &) {
    }
    const auto stream = streamed(path, block, threads);
    if (whole.has_value() != stream.has_value())
        fuzz::fuzzFail(whole ? "the streaming reader refuses a file readRunCsv accepts"
                             : "the streaming reader accepts a file readRunCsv refuses");
    // The chunks' reader with pieces of the block size, chunks of twice it and a head of 16
    // blocks: a line meets a piece's end or a seam at every place.
    std::optional<core::Run> pieces;
    {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            fuzz::fuzzFail("cannot reopen the scratch file");
        pieces =
            core::detail::readPulseCsvInChunks(file.handle(), static_cast<std::size_t>(file.size()),
                                               path.toStdString(), {16 * block, block, 2 * block});
    }
    if (pieces && !whole)
        fuzz::fuzzFail("the chunks' reader accepts a file readRunCsv refuses");
    if (pieces) {
        if (pieces->channelNames() != whole->channelNames())
            fuzz::fuzzFail("the chunks' reader gives other channels or another order");
        for (std::size_t k = 0; k < whole->pulses.size(); ++k)
            if (!sameBits(pieces->pulses[k].edges_s, whole->pulses[k].edges_s))
                fuzz::fuzzFail("channel '" + whole->pulses[k].name +
                               "': the edges differ between the chunks' reader and readRunCsv");
        if (pieces->metadata.entries().size() != whole->metadata.entries().size())
            fuzz::fuzzFail("the chunks' reader gives other metadata");
    }
    if (!whole)
        return 0;
    if (whole->pulses.size() != stream->size())
        fuzz::fuzzFail("the readers give different channel counts");
    for (const core::PulseChannel &c : whole->pulses) {
        const auto it = stream->find(c.name);
        if (it == stream->end())
            fuzz::fuzzFail("channel '" + c.name + "' missing from the stream");
        if (!sameBits(c.edges_s, it->second))
            fuzz::fuzzFail("channel '" + c.name + "': the edges differ between the readers");
    }
    return 0;
}
