// Fuzzes the audio reader (libsndfile behind the registry's "audio" reader): the input bytes are
// written to a scratch .wav file (libsndfile decides the format from the content, not the name)
// and listed, then read whole, as a user's file would be.
// Oracles: only InputError may escape; every channel read has exactly the catalogue's sample
// count and dt_s; every value is finite.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader *reader = core::ReaderRegistry::instance().find("audio");
    if (!reader)
        fuzz::fuzzFail("no reader 'audio' registered");
    const QString path = fuzz::writeScratchFile(data, size, ".wav");
    try {
        const core::ChannelCatalogue cat = reader->listChannels(path, {});
        const std::vector<core::ChannelData> channels = reader->read(path, {}, {});
        if (channels.size() != cat.channels.size())
            fuzz::fuzzFail("read() returned " + std::to_string(channels.size()) +
                           " channels, the catalogue lists " + std::to_string(cat.channels.size()));
        for (std::size_t k = 0; k < channels.size(); ++k) {
            const core::ChannelData &d = channels[k];
            const core::SourceChannel &c = cat.channels[k];
            if (d.id != c.id)
                fuzz::fuzzFail("channel " + std::to_string(k) + " read as " + d.id +
                               ", listed as " + c.id);
            if (static_cast<std::int64_t>(d.values.size()) != c.samples)
                fuzz::fuzzFail(d.id + ": read " + std::to_string(d.values.size()) +
                               " values, the catalogue lists " + std::to_string(c.samples));
            if (!d.dt_s || !c.dt_s || *d.dt_s != *c.dt_s || !(*d.dt_s > 0.0))
                fuzz::fuzzFail(d.id + ": dt_s missing, not positive or not the catalogue's");
            fuzz::requireFinite(d.values, d.id);
        }
    } catch (const core::InputError &) {
    }
    return 0;
}
