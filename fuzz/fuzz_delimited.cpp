// Fuzzes the delimited-text reader (layout detection, preamble, quoted fields, decimal comma,
// date-time cells, the row parser and the fast row count).
// Oracles: only InputError may escape; read() agrees with the catalogue (FuzzSupport.h:
// requireReadAllMatches); the seeking preview accepts what read() accepts and agrees with it on
// the first values and the last one.

#include "FuzzSupport.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("delimited");
    const QString path = fuzz::writeScratchFile(data, size, ".csv");
    fuzz::sniffHead(reader, data, size, "fuzz.csv");
    const auto cat = fuzz::listedChannels(reader, path);
    if (!cat)
        return 0;
    const auto values = fuzz::requireReadAllMatches(reader, path, *cat);
    if (!values)
        return 0;
    std::vector<core::ChannelPreview> preview;
    try {
        preview = reader.preview(path, *cat, {}, 4, 0);
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("preview refuses a file read() accepts: ") + e.what());
    }
    for (std::size_t k = 0; k < preview.size(); ++k) {
        const std::vector<double> &v = (*values)[k].values;
        for (std::size_t i = 0; i < preview[k].first.size(); ++i)
            if (i >= v.size() || preview[k].first[i] != v[i])
                fuzz::fuzzFail("preview first values differ from read() in '" + preview[k].id +
                               "'");
        if (!v.empty() && (!preview[k].last || *preview[k].last != v.back()))
            fuzz::fuzzFail("preview last value differs from read() in '" + preview[k].id + "'");
    }
    return 0;
}
