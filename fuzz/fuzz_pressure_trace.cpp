// Fuzzes the cylinder-pressure trace CSV reader (loadPressureTrace; the bytes go through a
// scratch file as a user's file would). The first byte picks 4- or 2-stroke.
// Oracles: only InputError may escape; an accepted trace has finite angles within one cycle,
// strictly increasing, and finite pressures >= 0.

#include "FuzzSupport.h"

#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/Error.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    if (size == 0)
        return 0;
    const int strokes = (data[0] & 1) ? 2 : 4;
    const double cycle = strokes == 2 ? 360.0 : 720.0;
    const QString path = fuzz::writeScratchFile(data + 1, size - 1, ".csv");
    core::PressureTrace trace;
    try {
        trace = core::loadPressureTrace(path, strokes);
    } catch (const core::InputError &) {
        return 0;
    }
    if (trace.crankAngle_deg.size() != trace.pressure_Pa.size())
        fuzz::fuzzFail("angle and pressure counts differ");
    fuzz::requireFinite(trace.crankAngle_deg, "crank angle");
    fuzz::requireFinite(trace.pressure_Pa, "pressure");
    for (std::size_t i = 0; i < trace.crankAngle_deg.size(); ++i) {
        const double a = trace.crankAngle_deg[i];
        if (a < 0.0 || a >= cycle)
            fuzz::fuzzFail("crank angle " + std::to_string(a) + " outside one cycle");
        if (i > 0 && !(a > trace.crankAngle_deg[i - 1]))
            fuzz::fuzzFail("crank angles not strictly increasing");
        if (trace.pressure_Pa[i] < 0.0)
            fuzz::fuzzFail("negative absolute pressure");
    }
    return 0;
}
