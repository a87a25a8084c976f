#pragma once
// A small synthetic campaign for the application tests: two rings x one fluid of the demo
// generator with a short run-up, written once per test into a temporary folder.

#include <torsion/core/campaign/DemoCampaign.h>

#include <QString>

namespace torsion::test {

/// Demo options of a small campaign: `rings` rings x fluid No.02, 6 s run-ups.
inline core::DemoOptions smallDemoOptions(int rings = 2)
{
    core::DemoOptions options;
    options.duration_s = 6.0;
    options.rings = {"No.02-S", "No.03-L", "No.01-P", "No.04-L"};
    options.rings.resize(static_cast<size_t>(rings));
    options.fluids = {"No.02"};
    return options;
}

/// Writes a 2-run demo campaign (No.02-S and No.03-L, fluid No.02, 6 s run-up) into `dir` and
/// returns the campaign file.
inline QString writeSmallCampaign(const QString &dir, int rings = 2)
{
    return core::writeDemoCampaign(dir, smallDemoOptions(rings));
}

} // namespace torsion::test
