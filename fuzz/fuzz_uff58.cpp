// Fuzzes the UFF dataset 58 / 58b reader through the registry (listChannels, then read all):
// the input bytes are written to a scratch file, as a user's file would be.
// Oracles: only InputError may escape; read() gives one ChannelData per catalogue channel, in
// catalogue order, with exactly the catalogue's number of values (and of abscissa values when
// the channel has its own abscissa); every value is finite.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const core::RunReader *reader = core::ReaderRegistry::instance().find("uff58");
    if (!reader)
        fuzz::fuzzFail("uff58 reader not registered");
    const QString path = fuzz::writeScratchFile(data, size, ".uff");
    (void)reader->sniff(std::span<const std::byte>(reinterpret_cast<const std::byte *>(data),
                                                   std::min(size, core::kSniffBytes)),
                        "fuzz.uff");
    core::ChannelCatalogue cat;
    try {
        cat = reader->listChannels(path, {});
    } catch (const core::InputError &) {
        return 0;
    }
    for (const core::SourceChannel &c : cat.channels) {
        if (c.samples < 0)
            fuzz::fuzzFail(c.id + ": negative sample count");
        if (c.dt_s) {
            fuzz::requireFinite(*c.dt_s, c.id + " dt_s");
            fuzz::requireFinite(c.start_s, c.id + " start_s");
        }
    }
    // Each channel alone: complex channels are refused with InputError, the others read.
    for (const core::SourceChannel &c : cat.channels) {
        std::vector<core::ChannelData> got;
        try {
            got = reader->read(path, std::vector<std::string>{c.id}, {});
        } catch (const core::InputError &) {
            continue;
        }
        if (got.size() != 1 || got[0].id != c.id)
            fuzz::fuzzFail("read(" + c.id + ") did not return that channel");
        const core::ChannelData &d = got[0];
        if (static_cast<std::int64_t>(d.values.size()) != c.samples)
            fuzz::fuzzFail(c.id + ": " + std::to_string(d.values.size()) +
                           " values read, catalogue says " + std::to_string(c.samples));
        if (c.hasOwnAbscissa != !d.abscissa_s.empty() && c.samples > 0)
            fuzz::fuzzFail(c.id + ": abscissa presence differs from the catalogue");
        if (!d.abscissa_s.empty() && d.abscissa_s.size() != d.values.size())
            fuzz::fuzzFail(c.id + ": abscissa and values differ in length");
        fuzz::requireFinite(d.values, c.id);
        fuzz::requireFinite(d.abscissa_s, c.id + " abscissa");
    }
    return 0;
}
