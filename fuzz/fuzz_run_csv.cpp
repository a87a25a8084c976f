// Fuzzes the run CSV v1 reader (sampled and pulse layouts, metadata lines).
// Oracles: only InputError may escape; an accepted run is valid and finite, and writing it and
// reading it back gives exactly the same numbers and metadata (no silent change).

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    core::Run run;
    try {
        run = core::parseRunCsv(text, "fuzz.csv");
    } catch (const core::InputError &) {
        return 0;
    }
    fuzz::requireSaneRun(run);
    std::string written;
    try {
        written = core::formatRunCsv(run);
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("an accepted run cannot be written: ") + e.what());
    }
    core::Run again;
    try {
        again = core::parseRunCsv(written, "roundtrip.csv");
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("the writer's output is refused by the reader: ") + e.what());
    }
    fuzz::requireSameRun(run, again);
    return 0;
}
