// Fuzzes the UFF dataset 58 / 58b reader through the registry (sniff, listChannels, then read of
// each listed channel): the input bytes are written to a scratch file, as a user's file would be.
// Oracles: only InputError may escape; the catalogue's dt_s and start_s are finite; each channel
// read alone (complex channels are refused with InputError) agrees with the catalogue: its id,
// exactly the listed number of values and of abscissa values, all finite (FuzzSupport.h:
// requireEachReadMatches).

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("uff58");
    const QString path = fuzz::writeScratchFile(data, size, ".uff");
    fuzz::sniffHead(reader, data, size, "fuzz.uff");
    if (const auto cat = fuzz::listedChannels(reader, path))
        fuzz::requireEachReadMatches(reader, path, *cat);
    return 0;
}
