// Fuzzes the import-profile parser. Oracles: only InputError may escape; an accepted profile is
// written and parsed back to the same profile (no silent change), and every accepted unit is
// one the unit table knows for the mapped quantity.

#include "FuzzSupport.h"

#include <torsion/core/Error.h>
#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/Units.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    core::ImportProfile profile;
    try {
        profile = core::parseImportProfile(json, "fuzz.json");
    } catch (const core::InputError &) {
        return 0;
    }
    for (const core::ChannelMapping &m : profile.channels)
        if (!core::findUnit(m.unit))
            fuzz::fuzzFail("accepted an unknown unit '" + m.unit + "'");
    core::ImportProfile again;
    try {
        again = core::parseImportProfile(core::formatImportProfile(profile), "fuzz.json");
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("the writer's output is refused by the parser: ") + e.what());
    }
    if (!(again == profile))
        fuzz::fuzzFail("a profile changed through format + parse");
    return 0;
}
