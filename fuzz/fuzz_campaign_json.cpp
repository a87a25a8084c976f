// Fuzzes the campaign file v1 loader (parseCampaign; run-file existence is not checked).
// Oracles: only InputError may escape; every number of an accepted campaign is finite; saving
// an accepted campaign and loading it again gives the same file (serialise is a fixed point).

#include "FuzzSupport.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/Error.h>

namespace {

void requireSaneCampaign(const torsion::core::Campaign &c)
{
    using torsion::fuzz::requireFinite;
    requireFinite(c.analysis.orders, "analysis.orders");
    requireFinite(c.analysis.blockRevolutions, "analysis.blockRevolutions");
    requireFinite(c.analysis.overlap, "analysis.overlap");
    requireFinite(c.analysis.nearNaturalBand_Hz, "analysis.nearNaturalBand_Hz");
    for (const auto &r : c.runs) {
        if (r.ringInertia_kg_m2)
            requireFinite(*r.ringInertia_kg_m2, "run.ringInertia_kg_m2");
        if (r.kinematicViscosity_m2_s)
            requireFinite(*r.kinematicViscosity_m2_s, "run.kinematicViscosity_m2_s");
        if (r.temperature_K)
            requireFinite(*r.temperature_K, "run.temperature_K");
    }
    if (c.truth) {
        requireFinite(c.truth->temperature_K, "truth.temperature_K");
        requireFinite(c.truth->duration_s, "truth.duration_s");
        for (const auto &f : c.truth->fluids)
            requireFinite(f.kinematicViscosity_m2_s, "truth.fluid.nu");
        for (const auto &ring : c.truth->rings)
            requireFinite(ring.inertia_kg_m2, "truth.ring.inertia");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace torsion;
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const QString file = QStringLiteral("/nonexistent/fuzz.tbcampaign");
    core::Campaign campaign;
    try {
        campaign = core::parseCampaign(json, file, false);
    } catch (const core::InputError &) {
        return 0;
    }
    requireSaneCampaign(campaign);
    const QByteArray saved = core::serializeCampaign(campaign);
    core::Campaign again;
    try {
        again = core::parseCampaign(saved, file, false);
    } catch (const core::InputError &e) {
        fuzz::fuzzFail(std::string("a saved campaign is refused by the loader: ") + e.what());
    }
    if (core::serializeCampaign(again) != saved)
        fuzz::fuzzFail("save -> load -> save changed the campaign file");
    return 0;
}
