// Fuzzes the registry's MATLAB reader ("mat", core/src/io/readers/MatReader.cpp) the way an
// import does: list the channels of any .mat, then read them all.
// Oracles: only InputError may escape; every listed channel is read, with as many values as the
// catalogue says, all finite.
// v7.3 inputs (header version 0x0200) are skipped: they go to libhdf5, whose robustness against
// corrupted internals is out of our hands (RunMat.h; mutants leak and crash inside libhdf5
// 1.10). The v7.3 layouts are covered by tst_matreader on h5py-written files.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunReader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    static const core::RunReader *reader = core::ReaderRegistry::instance().find("mat");
    if (!reader)
        fuzz::fuzzFail("no reader 'mat' registered");
    if (size >= 128 &&
        ((data[124] == 0x00 && data[125] == 0x02) || (data[124] == 0x02 && data[125] == 0x00)))
        return 0;
    const QString path = fuzz::writeScratchFile(data, size, ".mat");
    try {
        const core::ChannelCatalogue cat = reader->listChannels(path, {});
        const std::vector<core::ChannelData> channels = reader->read(path, {}, {});
        if (channels.size() != cat.channels.size())
            fuzz::fuzzFail("read() returned another number of channels than listChannels()");
        for (std::size_t k = 0; k < channels.size(); ++k) {
            if (channels[k].id != cat.channels[k].id)
                fuzz::fuzzFail("read() changed the channel order");
            if (static_cast<std::int64_t>(channels[k].values.size()) != cat.channels[k].samples)
                fuzz::fuzzFail("channel '" + channels[k].id + "' has another length than listed");
            fuzz::requireFinite(channels[k].values, channels[k].id);
            if (channels[k].dt_s)
                fuzz::requireFinite(*channels[k].dt_s, channels[k].id + " dt");
        }
    } catch (const core::InputError &) {
    }
    return 0;
}
