// Fuzzes the NI TDMS reader ("tdms" in the registry): the input bytes are written to a scratch
// file and listed, read and previewed through the registry's reader, as a user's file would be.
// Oracles: only InputError may escape; read() of all channels and of each one alone agrees with
// the catalogue (FuzzSupport.h: requireReadAllMatches, requireEachReadMatches; a channel that
// cannot give finite values is refused with InputError, never returned); preview() gives one
// entry per listed channel with finite first, last and mean values.

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("tdms");
    const QString path = fuzz::writeScratchFile(data, size, ".tdms");
    const auto cat = fuzz::listedChannels(reader, path);
    if (!cat)
        return 0;
    (void)fuzz::requireReadAllMatches(reader, path, *cat);
    fuzz::requireEachReadMatches(reader, path, *cat);
    try {
        const auto previews = reader.preview(path, *cat, {}, 4, 1 << 16);
        if (previews.size() != cat->channels.size())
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
