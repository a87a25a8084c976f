// Fuzzes the NI TDMS reader ("tdms" in the registry): the input bytes are written to a scratch
// file and listed, read and previewed through the registry's reader, as a user's file would be.
// Oracles: only InputError may escape; read() returns one entry per listed channel, each with the
// catalogue's sample count, and finite values only (a channel that cannot give finite values is
// refused with InputError, never returned).

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const QString path = fuzz::writeScratchFile(data, size, ".tdms");
    const core::RunReader *reader = core::ReaderRegistry::instance().find("tdms");
    if (!reader)
        fuzz::fuzzFail("no reader 'tdms' registered");
    core::ChannelCatalogue cat;
    try {
        cat = reader->listChannels(path, {});
    } catch (const core::InputError &) {
        return 0;
    }
    try {
        const std::vector<core::ChannelData> all = reader->read(path, {}, {});
        if (all.size() != cat.channels.size())
            fuzz::fuzzFail("read() returned " + std::to_string(all.size()) + " channels, the " +
                           "catalogue lists " + std::to_string(cat.channels.size()));
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all[i].id != cat.channels[i].id)
                fuzz::fuzzFail("read() order differs from the catalogue at " + all[i].id);
            if (static_cast<std::int64_t>(all[i].values.size()) != cat.channels[i].samples)
                fuzz::fuzzFail("channel " + all[i].id + ": read " +
                               std::to_string(all[i].values.size()) + " values, catalogue says " +
                               std::to_string(cat.channels[i].samples));
            fuzz::requireFinite(all[i].values, all[i].id);
        }
    } catch (const core::InputError &) {
    }
    // Channel by channel: one refused channel must not hide the others' sizes.
    for (const core::SourceChannel &c : cat.channels) {
        try {
            const std::vector<std::string> ids{c.id};
            const std::vector<core::ChannelData> one = reader->read(path, ids, {});
            if (one.size() != 1 || static_cast<std::int64_t>(one[0].values.size()) != c.samples)
                fuzz::fuzzFail("channel " + c.id + " read alone has the wrong size");
            fuzz::requireFinite(one[0].values, c.id);
        } catch (const core::InputError &) {
        }
    }
    try {
        const auto previews = reader->preview(path, cat, {}, 4, 1 << 16);
        if (previews.size() != cat.channels.size())
            fuzz::fuzzFail("preview() size differs from the catalogue");
        for (const core::ChannelPreview &p : previews) {
            fuzz::requireFinite(p.first, p.id);
            if (p.last)
                fuzz::requireFinite(*p.last, p.id + " last");
            if (p.mean)
                fuzz::requireFinite(*p.mean, p.id + " mean");
        }
    } catch (const core::InputError &) {
    }
    return 0;
}
