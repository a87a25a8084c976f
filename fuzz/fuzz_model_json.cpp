// Fuzzes the crankshaft model file v1 loader (parseModelJson, which also validates the physics).
// Oracles: only InputError may escape; inertias, stiffnesses and damping of an accepted model are
// finite; writing an accepted model and reading it back gives the same JSON.

#include "FuzzSupport.h"

#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/Error.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const QString file = QStringLiteral("/nonexistent/fuzz-model.json");
    core::CrankshaftModel model;
    try {
        model = core::parseModelJson(json, file);
    } catch (const core::InputError &) {
        return 0;
    }
    for (const core::Station &s : model.stations) {
        fuzz::requireFinite(s.inertia_kg_m2, "station inertia");
        fuzz::requireFinite(s.damping_Nms_per_rad, "station damping");
    }
    for (const core::Shaft &s : model.shafts) {
        fuzz::requireFinite(s.stiffness_Nm_per_rad, "shaft stiffness");
        fuzz::requireFinite(s.damping_Nms_per_rad, "shaft damping");
    }
    const QByteArray written = core::modelToJson(model);
    core::CrankshaftModel again;
    try {
        again = core::parseModelJson(written, file);
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("a written model is refused by the loader: ") + e.what());
    }
    if (core::modelToJson(again) != written)
        fuzz::fuzzFail("write -> read -> write changed the model file");
    return 0;
}
