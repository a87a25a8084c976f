// Fuzzes the audio reader (libsndfile behind the registry's "audio" reader): the input bytes are
// written to a scratch .wav file (libsndfile decides the format from the content, not the name)
// and listed, then read whole, as a user's file would be.
// Oracles: only InputError may escape; read() agrees with the catalogue (FuzzSupport.h:
// requireReadAllMatches); every channel has the catalogue's dt_s, and it is positive.

#include "FuzzSupport.h"

namespace {

void requireCatalogueSampleRate(const torsion::core::ChannelData &d,
                                const torsion::core::SourceChannel &c)
{
    if (!d.dt_s || !c.dt_s || *d.dt_s != *c.dt_s || !(*d.dt_s > 0.0))
        torsion::fuzz::fuzzFail(d.id + ": dt_s missing, not positive or not the catalogue's");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("audio");
    const QString path = fuzz::writeScratchFile(data, size, ".wav");
    if (const auto cat = fuzz::listedChannels(reader, path))
        (void)fuzz::requireReadAllMatches(reader, path, *cat, requireCatalogueSampleRate);
    return 0;
}
