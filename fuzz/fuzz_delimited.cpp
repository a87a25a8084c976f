// Fuzzes the delimited-text reader (layout detection, preamble, quoted fields, decimal comma,
// date-time cells, the row parser and the fast row count).
// Oracles: only InputError may escape; read() gives every listed channel with exactly the
// catalogue's sample count, all values finite; the seeking preview agrees with read() on the
// first values and the last one.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const core::RunReader *reader = core::ReaderRegistry::instance().find("delimited");
    if (!reader)
        fuzz::fuzzFail("no delimited reader registered");
    const QString path = fuzz::writeScratchFile(data, size, ".csv");
    (void)reader->sniff(std::span(reinterpret_cast<const std::byte *>(data),
                                  std::min<std::size_t>(size, core::kSniffBytes)),
                        "fuzz.csv");
    core::ChannelCatalogue cat;
    std::vector<core::ChannelData> values;
    try {
        cat = reader->listChannels(path, {});
        values = reader->read(path, {}, {});
    } catch (const core::InputError &) {
        return 0;
    }
    if (values.size() != cat.channels.size())
        fuzz::fuzzFail("read() gave " + std::to_string(values.size()) +
                       " channels, the catalogue " + std::to_string(cat.channels.size()));
    for (std::size_t k = 0; k < values.size(); ++k) {
        const core::SourceChannel &c = cat.channels[k];
        if (values[k].id != c.id)
            fuzz::fuzzFail("read() order differs from the catalogue at '" + c.id + "'");
        if (static_cast<std::int64_t>(values[k].values.size()) != c.samples)
            fuzz::fuzzFail("channel '" + c.id + "': read " +
                           std::to_string(values[k].values.size()) + " values, catalogue says " +
                           std::to_string(c.samples));
        fuzz::requireFinite(values[k].values, c.id);
    }
    std::vector<core::ChannelPreview> preview;
    try {
        preview = reader->preview(path, cat, {}, 4, 0);
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("preview refuses a file read() accepts: ") + e.what());
    }
    for (std::size_t k = 0; k < preview.size(); ++k) {
        const std::vector<double> &v = values[k].values;
        for (std::size_t i = 0; i < preview[k].first.size(); ++i)
            if (i >= v.size() || preview[k].first[i] != v[i])
                fuzz::fuzzFail("preview first values differ from read() in '" + preview[k].id +
                               "'");
        if (!v.empty() && (!preview[k].last || *preview[k].last != v.back()))
            fuzz::fuzzFail("preview last value differs from read() in '" + preview[k].id + "'");
    }
    return 0;
}
