// torsionbench-cli fit-fluid: one viscoelastic law per fluid fitted to a campaign's identified
// k, c points (core/campaign/FluidFit.h).

#include "CliCommon.h"

#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/campaign/FluidFit.h>

#include <cmath>
#include <cstdio>

namespace torsion::cli {

namespace {

core::FluidFitSettings fitSettings(const Arguments &a)
{
    core::FluidFitSettings s;
    s.modes = positiveInteger(a, QStringLiteral("--modes"), 1);
    if (s.modes > 3)
        throw UsageError("--modes: expected 1, 2 or 3");
    if (a.has(QStringLiteral("--shift")))
        s.shift = core::parseTemperatureShift(a.value(QStringLiteral("--shift")).toStdString());
    if (a.has(QStringLiteral("--activation-energy")))
        s.activationEnergy_J_per_mol = parseNumber(a.value(QStringLiteral("--activation-energy")),
                                                   QStringLiteral("--activation-energy"));
    if (a.has(QStringLiteral("--reference-temperature")))
        s.referenceTemperature_K = parseNumber(a.value(QStringLiteral("--reference-temperature")),
                                               QStringLiteral("--reference-temperature"));
    s.includeTapeLimited = a.flag(QStringLiteral("--include-tape-limited"));
    s.nearNaturalOnly = !a.flag(QStringLiteral("--all-points"));
    return s;
}

QString pm(double value, double sigma)
{
    return num(value, 5) + QStringLiteral(" +- ") + num(sigma, 2);
}

QString verdict(const core::ConsistencyTest &t)
{
    if (t.degreesOfFreedom < 1)
        return QStringLiteral("not testable (one value)");
    return QStringLiteral("chi2 %1 / %2 dof, p = %3: %4")
        .arg(num(t.chiSquare, 4), QString::number(t.degreesOfFreedom), num(t.pValue, 3),
             t.consistent ? QStringLiteral("consistent") : QStringLiteral("rejected"));
}

void printLaw(const core::FluidLawFit &f)
{
    std::printf("\nfluid %s (nominal nu %s m^2/s): %d runs, %zu points\n", f.fluid.c_str(),
                qPrintable(num(f.kinematicViscosity_m2_s, 3)), f.runs, f.points.size());
    for (const std::string &w : f.warnings)
        std::fprintf(stderr, "fluid %s: warning: %s\n", f.fluid.c_str(), w.c_str());
    if (!f.ok) {
        std::printf("  no law: %s\n", f.error.c_str());
        return;
    }
    std::printf("  parameters at %s K; chi2 %s / %d dof (reduced %s)%s\n",
                qPrintable(num(f.temperature_K, 5)), qPrintable(num(f.fit.chiSquare, 4)),
                f.fit.degreesOfFreedom, qPrintable(num(f.fit.reducedChiSquare, 3)),
                f.fit.covarianceScale > 1.0 ? ", stderrs scaled by sqrt(reduced chi2)" : "");
    TextTable modes({QStringLiteral("mode"), QStringLiteral("mu Pa s"), QStringLiteral("lambda s"),
                     QStringLiteral("G Pa"), QStringLiteral("truth mu"),
                     QStringLiteral("truth lambda")});
    const std::vector<core::MaxwellMode> &m = f.fit.fluid.modes();
    for (std::size_t i = 0; i < m.size(); ++i) {
        QStringList row{QString::number(i), pm(m[i].viscosity_Pa_s, f.fit.viscosityStdErr_Pa_s[i]),
                        pm(m[i].relaxationTime_s, f.fit.relaxationTimeStdErr_s[i]),
                        num(m[i].viscosity_Pa_s / m[i].relaxationTime_s, 4)};
        const bool truth = f.truth && f.truth->modes.size() == m.size();
        row << (truth ? num(f.truth->modes[i].viscosity_Pa_s, 5) : QStringLiteral("-"))
            << (truth ? num(f.truth->modes[i].relaxationTime_s, 5) : QStringLiteral("-"));
        modes.addRow(row);
    }
    modes.print();
    std::printf("  plateau modulus G = %s Pa, zero-shear viscosity %s Pa s\n",
                qPrintable(pm(f.plateauModulus_Pa, f.plateauModulusStdErr_Pa)),
                qPrintable(pm(f.zeroShearViscosity_Pa_s, f.zeroShearViscosityStdErr_Pa_s)));
    std::printf("  k, c scale with K_g across rings: %s\n", qPrintable(verdict(f.scaling)));
    TextTable rings({QStringLiteral("ring"), QStringLiteral("K_g m^3"), QStringLiteral("points"),
                     QStringLiteral("scale"), QStringLiteral("k scale"),
                     QStringLiteral("c scale")});
    for (const core::RingScaleFactor &r : f.rings)
        rings.addRow({QString::fromStdString(r.ring), num(r.damperConstant_m3, 4),
                      QString::number(r.points), pm(r.scale, r.scaleStdErr),
                      pm(r.stiffnessScale, r.stiffnessScaleStdErr),
                      pm(r.dampingScale, r.dampingScaleStdErr)});
    rings.print();
}

int runFitFluid(const QStringList &args)
{
    const Arguments a(args,
                      {QStringLiteral("--modes"), QStringLiteral("--shift"),
                       QStringLiteral("--activation-energy"),
                       QStringLiteral("--reference-temperature"), QStringLiteral("--threads")},
                      {QStringLiteral("--json"), QStringLiteral("--include-tape-limited"),
                       QStringLiteral("--all-points"), QStringLiteral("--apply")});
    a.expectPositionals(1);
    const core::FluidFitSettings settings = fitSettings(a);
    const QString path = a.positional(0, "CAMPAIGN");
    core::Campaign campaign = core::loadCampaign(path);
    core::CampaignAnalysisControl control;
    control.threads = positiveInteger(a, QStringLiteral("--threads"), 0);
    const core::CampaignResult analysed = core::analyseCampaign(campaign, path, control);
    for (const core::CampaignRunResult &r : analysed.runs)
        if (!r.ok)
            std::fprintf(stderr, "%s %s: left out: %s\n", r.run.ring.c_str(), r.run.fluid.c_str(),
                         r.error.c_str());
    const core::FluidFitResult fit = core::fitFluidLaws(campaign, analysed, settings);

    if (a.flag(QStringLiteral("--json"))) {
        printJson(core::fluidFitToJson(fit));
    } else {
        if (fit.synthetic)
            std::printf("%s\n", fit.syntheticLabel.c_str());
        std::printf("%s: fluid laws (%d Maxwell mode%s, temperature shift %s)\n",
                    fit.campaignName.c_str(), settings.modes, settings.modes > 1 ? "s" : "",
                    std::string(core::temperatureShiftName(settings.shift)).c_str());
        for (const core::FluidLawFit &f : fit.fluids)
            printLaw(f);
        if (fit.commonModulus)
            std::printf("\none plateau modulus for all fluids: G = %s Pa; %s\n",
                        qPrintable(pm(fit.commonModulus_Pa, fit.commonModulusStdErr_Pa)),
                        qPrintable(verdict(*fit.commonModulus)));
    }
    int failed = 0;
    for (const core::FluidLawFit &f : fit.fluids)
        failed += f.ok ? 0 : 1;
    if (a.flag(QStringLiteral("--apply"))) {
        // The predictions of the campaign (Figs. 3-4) then use these laws (atomic save).
        campaign.fluidLaws = core::campaignFluidLaws(fit);
        core::saveCampaign(campaign, path);
        std::fprintf(stderr, "%zu fluid law(s) written to %s\n", campaign.fluidLaws.size(),
                     qPrintable(path));
    }
    return failed == 0 && !fit.fluids.empty() ? 0 : 1;
}

} // namespace

TORSION_CLI_COMMAND(
    "fit-fluid",
    "fit-fluid CAMPAIGN [--modes 1|2|3] [--shift none|arrhenius|wlf] "
    "[--activation-energy J_PER_MOL] [--reference-temperature K] "
    "[--all-points] [--include-tape-limited] [--threads N] [--json] [--apply]   fit one "
    "viscoelastic "
    "(Maxwell) law per fluid to the campaign's k, c; --apply saves them in the campaign for "
    "its predictions (exit 1 when a fluid has none)",
    &runFitFluid);

} // namespace torsion::cli
