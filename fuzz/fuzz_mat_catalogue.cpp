// Fuzzes the registry's MATLAB reader ("mat", core/src/io/readers/MatReader.cpp) the way an
// import does: list the channels of any .mat, then read them all.
// Oracles: only InputError may escape; every listed channel is read, in catalogue order, with as
// many values as the catalogue says, all finite (FuzzSupport.h: requireReadAllMatches).
// v7.3 inputs (header version 0x0200) are skipped: they go to libhdf5, whose robustness against
// corrupted internals is out of our hands (RunMat.h; mutants leak and crash inside libhdf5
// 1.10). The v7.3 layouts are covered by tst_matreader on h5py-written files.

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader &reader = fuzz::registeredReader("mat");
    if (size >= 128 &&
        ((data[124] == 0x00 && data[125] == 0x02) || (data[124] == 0x02 && data[125] == 0x00)))
        return 0;
    const QString path = fuzz::writeScratchFile(data, size, ".mat");
    if (const auto cat = fuzz::listedChannels(reader, path))
        (void)fuzz::requireReadAllMatches(reader, path, *cat);
    return 0;
}
