// Fuzzes the MAT reader (libmatio wrapper readRunMat): the input bytes are written to a scratch
// file and read back through the project's wrapper, as a user's file would be.
// Oracles: only InputError may escape; an accepted run is valid and holds finite numbers only.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunMat.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const QString path = fuzz::writeScratchFile(data, size, ".mat");
    try {
        const core::Run run = core::readRunMat(path);
        fuzz::requireSaneRun(run);
    } catch (const core::InputError &) {
    }
    return 0;
}
