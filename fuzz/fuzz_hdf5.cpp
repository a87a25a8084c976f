// Fuzzes the HDF5 reader (libhdf5 behind the registry's "hdf5" reader): the input bytes are
// written to a scratch .h5 file and listed, then read whole, as a user's file would be.
// Oracles: only InputError may escape; read() agrees with the catalogue (FuzzSupport.h:
// requireReadAllMatches); every channel has the catalogue's dt_s (positive and finite when set)
// and start_s (finite).
// libhdf5 itself is not instrumented (the system library): ASan sees its memory errors only
// where they pass through intercepted calls (memcpy, strlen, ...). See fuzz/README.md.

#include "FuzzSupport.h"

namespace {

void requireCatalogueTimeBase(const torsion::core::ChannelData &d,
                              const torsion::core::SourceChannel &c)
{
    using torsion::fuzz::fuzzFail;
    if (d.dt_s != c.dt_s || (d.dt_s && !(*d.dt_s > 0.0 && std::isfinite(*d.dt_s))))
        fuzzFail(d.id + ": dt_s not positive and finite or not the catalogue's");
    if (d.start_s != c.start_s)
        fuzzFail(d.id + ": start_s not the catalogue's");
    torsion::fuzz::requireFinite(d.start_s, d.id + " start_s");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("hdf5");
    const QString path = fuzz::writeScratchFile(data, size, ".h5");
    if (const auto cat = fuzz::listedChannels(reader, path))
        (void)fuzz::requireReadAllMatches(reader, path, *cat, requireCatalogueTimeBase);
    return 0;
}
