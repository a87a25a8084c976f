// Fuzzes the HDF5 reader (libhdf5 behind the registry's "hdf5" reader): the input bytes are
// written to a scratch .h5 file and listed, then read whole, as a user's file would be.
// Oracles: only InputError may escape; every channel read has exactly the catalogue's sample
// count, dt_s and start_s; every value, dt_s and start_s is finite.
// libhdf5 itself is not instrumented (the system library): ASan sees its memory errors only
// where they pass through intercepted calls (memcpy, strlen, ...). See fuzz/README.md.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader *reader = core::ReaderRegistry::instance().find("hdf5");
    if (!reader)
        fuzz::fuzzFail("no reader 'hdf5' registered");
    const QString path = fuzz::writeScratchFile(data, size, ".h5");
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
            if (d.dt_s != c.dt_s || (d.dt_s && !(*d.dt_s > 0.0 && std::isfinite(*d.dt_s))))
                fuzz::fuzzFail(d.id + ": dt_s not positive and finite or not the catalogue's");
            if (d.start_s != c.start_s)
                fuzz::fuzzFail(d.id + ": start_s not the catalogue's");
            fuzz::requireFinite(d.start_s, d.id + " start_s");
            fuzz::requireFinite(d.values, d.id);
        }
    } catch (const core::InputError &) {
    }
    return 0;
}
