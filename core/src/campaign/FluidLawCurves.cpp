// The fitted fluid laws drawn over the points of the k and c figures (paper Figs. 5-8).

#include <torsion/core/campaign/FluidFit.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace torsion::core {

namespace {

constexpr int kFrequencySamples = 60;

const FluidLawFit *okLaw(const FluidFitResult &fit, const std::string &fluid)
{
    for (const FluidLawFit &f : fit.fluids)
        if (f.fluid == fluid && f.ok)
            return &f;
    return nullptr;
}

const CampaignRunResult *runOf(const std::vector<CampaignRunResult> &runs, const std::string &ring,
                               const std::string &fluid)
{
    for (const CampaignRunResult &r : runs)
        if (r.ok && r.run.ring == ring && r.run.fluid == fluid)
            return &r;
    return nullptr;
}

double lawValue(const FluidLawFit &law, double kg, double frequency_Hz, bool stiffness)
{
    const DamperCoefficients kc =
        damperCoefficients(law.fit.fluid, kg, 2.0 * std::numbers::pi * frequency_Hz);
    return stiffness ? kc.stiffness_Nm_per_rad : kc.damping_Nms_per_rad;
}

// k over frequency for every ring and fluid of the figure, over the points' band + 5 %.
void overFrequency(FigureData &figure, const Campaign &campaign, const FluidFitResult &fit)
{
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const FigurePoint &p : figure.points)
        if (std::find(pairs.begin(), pairs.end(), std::pair{p.ring, p.fluid}) == pairs.end())
            pairs.emplace_back(p.ring, p.fluid);
    for (const auto &[ring, fluid] : pairs) {
        const FluidLawFit *law = okLaw(fit, fluid);
        const std::optional<double> kg = ringDamperConstant_m3(campaign, ring);
        if (!law || !kg)
            continue;
        double lo = 0.0, hi = 0.0;
        bool first = true;
        LawCurve c;
        for (const FigurePoint &p : figure.points)
            if (p.ring == ring && p.fluid == fluid) {
                lo = first ? p.x : std::min(lo, p.x);
                hi = first ? p.x : std::max(hi, p.x);
                first = false;
                c.series = p.series;
            }
        lo *= 0.95;
        hi *= 1.05;
        c.ring = ring;
        c.fluid = fluid;
        for (int i = 0; i < kFrequencySamples; ++i) {
            const double f = lo + (hi - lo) * i / (kFrequencySamples - 1);
            c.x.push_back(f);
            c.value.push_back(lawValue(*law, *kg, f, true));
        }
        figure.lawCurves.push_back(std::move(c));
    }
}

// One ring's k or c across the fluids at each run's representative frequency, and (damping) the
// Newtonian line through the origin.
void overViscosity(FigureData &figure, const Campaign &campaign,
                   const std::vector<CampaignRunResult> &runs, const FluidFitResult &fit,
                   bool stiffness)
{
    std::vector<std::string> rings;
    for (const FigurePoint &p : figure.points)
        if (std::find(rings.begin(), rings.end(), p.ring) == rings.end())
            rings.push_back(p.ring);
    for (const std::string &ring : rings) {
        const std::optional<double> kg = ringDamperConstant_m3(campaign, ring);
        if (!kg)
            continue;
        std::vector<std::pair<double, double>> xy;
        LawCurve newtonian;
        newtonian.ring = ring;
        newtonian.newtonian = true;
        double maxNu = 0.0, density = 0.0;
        RingSeries series = RingSeries::Standard;
        for (const FigurePoint &p : figure.points) {
            if (p.ring != ring)
                continue;
            series = p.series;
            const CampaignRunResult *run = runOf(runs, ring, p.fluid);
            if (run && run->density_kg_m3 > 0.0 && p.x > maxNu) {
                maxNu = p.x;
                density = run->density_kg_m3;
            }
            const FluidLawFit *law = okLaw(fit, p.fluid);
            if (law && run && run->representativeFrequency_Hz > 0.0)
                xy.emplace_back(p.x,
                                lawValue(*law, *kg, run->representativeFrequency_Hz, stiffness));
        }
        std::sort(xy.begin(), xy.end());
        if (xy.size() >= 2) { // a line needs two fluids
            LawCurve c;
            c.ring = ring;
            c.series = series;
            for (const auto &[x, v] : xy) {
                c.x.push_back(x);
                c.value.push_back(v);
            }
            figure.lawCurves.push_back(std::move(c));
        }
        if (!stiffness && maxNu > 0.0) {
            newtonian.series = series;
            newtonian.x = {0.0, 1.05 * maxNu};
            newtonian.value = {0.0, *kg * density * 1.05 * maxNu};
            figure.lawCurves.push_back(std::move(newtonian));
        }
    }
}

} // namespace

void addFluidLawCurves(std::vector<FigureData> &figures, const Campaign &campaign,
                       const std::vector<CampaignRunResult> &runs, const FluidFitResult &fit)
{
    for (FigureData &figure : figures) {
        figure.lawCurves.clear();
        switch (figure.spec.quantity) {
        case FigureQuantity::CasingAmplitudeVsSpeed:
            break;
        case FigureQuantity::StiffnessVsFrequency:
            overFrequency(figure, campaign, fit);
            break;
        case FigureQuantity::StiffnessVsViscosity:
            overViscosity(figure, campaign, runs, fit, true);
            break;
        case FigureQuantity::DampingVsViscosity:
            overViscosity(figure, campaign, runs, fit, false);
            break;
        }
    }
}

std::vector<CampaignFluidLaw> campaignFluidLaws(const FluidFitResult &fit)
{
    std::vector<CampaignFluidLaw> laws;
    for (const FluidLawFit &f : fit.fluids)
        if (f.ok)
            laws.push_back({f.fluid, std::isfinite(f.temperature_K) ? f.temperature_K : 0.0,
                            f.fit.fluid.modes(), f.fit.covariance});
    return laws;
}

} // namespace torsion::core
