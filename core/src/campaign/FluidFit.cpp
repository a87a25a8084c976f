#include <torsion/core/campaign/FluidFit.h>

#include <torsion/core/Error.h>

#include <unsupported/Eigen/SpecialFunctions>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace torsion::core {

namespace {

[[noreturn]] void fail(const std::string &field, const std::string &message)
{
    throw InputError(InputLocation{{}, 0, 0, field}, message);
}

std::string number(double value, int digits = 4)
{
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    return buffer;
}

void validate(const FluidFitSettings &s)
{
    if (s.modes < 1 || s.modes > 6)
        fail("modes", "expected 1 to 6 Maxwell modes, found " + std::to_string(s.modes));
    if (!std::isfinite(s.activationEnergy_J_per_mol) || s.activationEnergy_J_per_mol < 0.0)
        fail("activation_energy_J_per_mol", "expected a finite number >= 0");
    if (!std::isfinite(s.wlfC1) || !std::isfinite(s.wlfC2_K) || !(s.wlfC2_K > 0.0) ||
        !(s.wlfReferenceTemperature_K > 0.0))
        fail("wlf", "expected finite WLF constants with C2 > 0 K and T0 > 0 K");
    if (s.referenceTemperature_K &&
        (!std::isfinite(*s.referenceTemperature_K) || !(*s.referenceTemperature_K > 0.0)))
        fail("reference_temperature_K", "expected a temperature > 0 K");
    if (s.referenceTemperature_K && s.shift == TemperatureShift::None)
        fail("reference_temperature_K",
             "a reference temperature needs a temperature shift (arrhenius or wlf): without one "
             "the law holds at the runs' own temperatures");
    if (!(s.significance > 0.0 && s.significance < 1.0))
        fail("significance", "expected a probability in (0, 1)");
}

// a_T of temperature T relative to the reference temperature of the fit.
double shiftFactor(const FluidFitSettings &s, double temperature_K, double reference_K)
{
    switch (s.shift) {
    case TemperatureShift::None:
        return 1.0;
    case TemperatureShift::Arrhenius:
        return arrheniusShiftFactor(temperature_K, reference_K, s.activationEnergy_J_per_mol);
    case TemperatureShift::Wlf:
        // Both temperatures against the constants' own T0: a_T(T -> Tref) = a(T) / a(Tref).
        return wlfShiftFactor(temperature_K, s.wlfReferenceTemperature_K, s.wlfC1, s.wlfC2_K) /
               wlfShiftFactor(reference_K, s.wlfReferenceTemperature_K, s.wlfC1, s.wlfC2_K);
    }
    return 1.0;
}

bool usable(const CampaignOrderPoint &p, const FluidFitSettings &s)
{
    return !p.illConditioned && (s.includeTapeLimited || !p.tapeLimited) &&
           (p.nearNaturalFrequency || !s.nearNaturalOnly) && p.frequency_Hz > 0.0 &&
           std::isfinite(p.stiffness_Nm_per_rad) && std::isfinite(p.damping_Nms_per_rad) &&
           p.stiffnessStdErr_Nm_per_rad > 0.0 && p.dampingStdErr_Nms_per_rad > 0.0 &&
           std::isfinite(p.stiffnessStdErr_Nm_per_rad) &&
           std::isfinite(p.dampingStdErr_Nms_per_rad);
}

// The reference temperature of a fluid's runs and the warnings about it.
double referenceTemperature(const std::vector<const CampaignRunResult *> &runs,
                            const FluidFitSettings &s, FluidLawFit &law)
{
    double sum = 0.0, lo = 0.0, hi = 0.0;
    int known = 0;
    for (const CampaignRunResult *r : runs) {
        if (!(r->temperature_K > 0.0)) {
            if (s.shift != TemperatureShift::None)
                throw ComputationError(
                    "run " + r->run.ring + " / " + r->run.fluid +
                    " has no temperature (run metadata temperature_K or the campaign's "
                    "temperature_K override); --shift " +
                    std::string(temperatureShiftName(s.shift)) + " needs one for every run");
            continue;
        }
        lo = known ? std::min(lo, r->temperature_K) : r->temperature_K;
        hi = known ? std::max(hi, r->temperature_K) : r->temperature_K;
        sum += r->temperature_K;
        ++known;
    }
    if (known < static_cast<int>(runs.size()) && s.shift == TemperatureShift::None)
        law.warnings.push_back(std::to_string(runs.size() - static_cast<std::size_t>(known)) +
                               " of " + std::to_string(runs.size()) +
                               " runs state no temperature: the law's temperature is that of "
                               "the others, or unknown");
    if (s.shift == TemperatureShift::None && known > 1 && hi - lo > s.temperatureSpreadWarning_K)
        law.warnings.push_back("the runs span " + number(lo) + " to " + number(hi) +
                               " K and no temperature shift is applied: the law is an average "
                               "over them (fit with --shift arrhenius or wlf)");
    if (s.referenceTemperature_K)
        return *s.referenceTemperature_K;
    return known ? sum / known : std::numeric_limits<double>::quiet_NaN();
}

// The stated error of k or c without the ring-inertia part u |value| that the identification
// added in quadrature (DamperIdentification.h); floored against rounding.
double randomPart(double stdErr, double value, double u)
{
    const double systematic = u * std::abs(value);
    return std::sqrt(std::max(stdErr * stdErr - systematic * systematic, 1e-12 * stdErr * stdErr));
}

// The observations of one fluid (law.points and law.rings' order filled alongside). With a
// ring-inertia uncertainty u > 0 every ring is a group: its factor beta (prior 1 +- u)
// multiplies all its k and c, and the points carry their random error only.
std::vector<DamperObservation> collectPoints(const Campaign &campaign,
                                             const std::vector<const CampaignRunResult *> &runs,
                                             const FluidFitSettings &s, double u,
                                             std::vector<std::string> &rings, FluidLawFit &law)
{
    std::vector<DamperObservation> obs;
    for (const CampaignRunResult *r : runs) {
        const std::optional<double> kg = ringDamperConstant_m3(campaign, r->run.ring);
        if (!kg) {
            law.warnings.push_back("ring " + r->run.ring +
                                   " is neither in the built-in catalogue nor in the campaign's "
                                   "truth: its K_g (Eq. 3) is unknown, its run is left out");
            continue;
        }
        const double a = s.shift == TemperatureShift::None
                             ? 1.0
                             : shiftFactor(s, r->temperature_K, law.temperature_K);
        auto ring = std::find(rings.begin(), rings.end(), r->run.ring);
        if (ring == rings.end())
            ring = rings.insert(rings.end(), r->run.ring);
        const int group = u > 0.0 ? static_cast<int>(ring - rings.begin()) : -1;
        for (const CampaignOrderPoint &p : r->orders) {
            if (!usable(p, s))
                continue;
            FluidFitPoint q;
            q.ring = r->run.ring;
            q.order = p.order;
            q.speed_rpm = p.speed_rpm;
            q.frequency_Hz = p.frequency_Hz;
            if (r->temperature_K > 0.0)
                q.temperature_K = r->temperature_K;
            q.damperConstant_m3 = *kg;
            q.shiftFactor = a;
            q.stiffness_Nm_per_rad = p.stiffness_Nm_per_rad;
            q.stiffnessStdErr_Nm_per_rad = p.stiffnessStdErr_Nm_per_rad;
            q.damping_Nms_per_rad = p.damping_Nms_per_rad;
            q.dampingStdErr_Nms_per_rad = p.dampingStdErr_Nms_per_rad;
            law.points.push_back(q);
            DamperObservation o;
            o.omega_rad_s = 2.0 * std::numbers::pi * p.frequency_Hz;
            o.stiffness_Nm_per_rad = p.stiffness_Nm_per_rad;
            o.damping_Nms_per_rad = p.damping_Nms_per_rad;
            o.stiffnessStdErr_Nm_per_rad =
                randomPart(p.stiffnessStdErr_Nm_per_rad, p.stiffness_Nm_per_rad, u);
            o.dampingStdErr_Nms_per_rad =
                randomPart(p.dampingStdErr_Nms_per_rad, p.damping_Nms_per_rad, u);
            o.damperConstant_m3 = *kg;
            o.shiftFactor = a;
            o.group = group;
            obs.push_back(o);
        }
    }
    return obs;
}

void deriveModuli(FluidLawFit &law)
{
    const std::vector<MaxwellMode> &modes = law.fit.fluid.modes();
    std::vector<double> gMu, gG;
    for (const MaxwellMode &m : modes) {
        law.zeroShearViscosity_Pa_s += m.viscosity_Pa_s;
        law.plateauModulus_Pa += m.viscosity_Pa_s / m.relaxationTime_s;
        gMu.insert(gMu.end(), {1.0, 0.0});
        gG.insert(gG.end(), {1.0 / m.relaxationTime_s,
                             -m.viscosity_Pa_s / (m.relaxationTime_s * m.relaxationTime_s)});
    }
    law.zeroShearViscosityStdErr_Pa_s = propagatedStdErr(law.fit.covariance, gMu);
    law.plateauModulusStdErr_Pa = propagatedStdErr(law.fit.covariance, gG);
}

// Weighted least-squares factor s in y ~ s m over (y, m, sigma) triples.
struct ScaleSums
{
    double ym = 0.0, mm = 0.0;
    void add(double y, double m, double sigma)
    {
        ym += y * m / (sigma * sigma);
        mm += m * m / (sigma * sigma);
    }
    [[nodiscard]] double scale() const { return mm > 0.0 ? ym / mm : 0.0; }
    [[nodiscard]] double stdErr(double inflation) const
    {
        return mm > 0.0 ? inflation / std::sqrt(mm) : 0.0;
    }
};

void fillFittedValuesAndScales(FluidLawFit &law, const FluidFitSettings &s, double u)
{
    struct RingSums
    {
        double kg = 0.0;
        int points = 0;
        ScaleSums joint, k, c;
    };
    std::vector<std::pair<std::string, RingSums>> rings; // first-seen order
    for (FluidFitPoint &p : law.points) {
        const MaxwellFluid atPoint =
            p.shiftFactor == 1.0 ? law.fit.fluid : law.fit.fluid.shifted(p.shiftFactor);
        const DamperCoefficients m = damperCoefficients(atPoint, p.damperConstant_m3,
                                                        2.0 * std::numbers::pi * p.frequency_Hz);
        p.fittedStiffness_Nm_per_rad = m.stiffness_Nm_per_rad;
        p.fittedDamping_Nms_per_rad = m.damping_Nms_per_rad;
        auto it = std::find_if(rings.begin(), rings.end(),
                               [&](const auto &e) { return e.first == p.ring; });
        if (it == rings.end())
            it = rings.insert(rings.end(), {p.ring, RingSums{}});
        RingSums &r = it->second;
        r.kg = p.damperConstant_m3;
        ++r.points;
        // Random errors only: the ring's inertia uncertainty is one factor on all its points.
        const double sk = randomPart(p.stiffnessStdErr_Nm_per_rad, p.stiffness_Nm_per_rad, u);
        const double sc = randomPart(p.dampingStdErr_Nms_per_rad, p.damping_Nms_per_rad, u);
        r.joint.add(p.stiffness_Nm_per_rad, m.stiffness_Nm_per_rad, sk);
        r.joint.add(p.damping_Nms_per_rad, m.damping_Nms_per_rad, sc);
        r.k.add(p.stiffness_Nm_per_rad, m.stiffness_Nm_per_rad, sk);
        r.c.add(p.damping_Nms_per_rad, m.damping_Nms_per_rad, sc);
    }
    // The stated errors understate the scatter when the reduced chi^2 exceeds 1: inflate alike.
    const double inflation = std::sqrt(std::max(1.0, law.fit.reducedChiSquare));
    // Each factor's error: its statistics, inflated, and the ring inertia's u in quadrature.
    const auto total = [&](const ScaleSums &sums) { return std::hypot(sums.stdErr(inflation), u); };
    law.scaling = {};
    for (const auto &[id, r] : rings) {
        RingScaleFactor f;
        f.ring = id;
        f.damperConstant_m3 = r.kg;
        f.points = r.points;
        f.scale = r.joint.scale();
        f.scaleStdErr = total(r.joint);
        f.stiffnessScale = r.k.scale();
        f.stiffnessScaleStdErr = total(r.k);
        f.dampingScale = r.c.scale();
        f.dampingScaleStdErr = total(r.c);
        if (f.scaleStdErr > 0.0)
            law.scaling.chiSquare += std::pow((f.scale - 1.0) / f.scaleStdErr, 2);
        law.rings.push_back(f);
    }
    // The law's own level is fitted to the same rings: one constraint among the factors.
    law.scaling.degreesOfFreedom = static_cast<int>(law.rings.size()) - 1;
    law.scaling.pValue = chiSquarePValue(law.scaling.chiSquare, law.scaling.degreesOfFreedom);
    law.scaling.consistent =
        !(law.scaling.pValue < s.significance); // NaN (one ring) = nothing to reject
}

void compareWithTruth(FluidLawFit &law, const GeneratorTruth &truth)
{
    const FluidTruth *t = truth.findFluid(law.fluid);
    if (!t || t->modes.empty() || !std::isfinite(law.temperature_K))
        return;
    MaxwellFluid truthFluid(t->modes);
    if (std::abs(law.temperature_K - truth.temperature_K) > 1e-9)
        truthFluid = truthFluid.shifted(arrheniusShiftFactor(law.temperature_K, truth.temperature_K,
                                                             t->activationEnergy_J_per_mol));
    FluidTruthComparison c;
    c.modes = truthFluid.modes();
    for (const MaxwellMode &m : c.modes) {
        c.zeroShearViscosity_Pa_s += m.viscosity_Pa_s;
        c.plateauModulus_Pa += m.viscosity_Pa_s / m.relaxationTime_s;
    }
    const std::vector<MaxwellMode> &fitted = law.fit.fluid.modes();
    if (fitted.size() == c.modes.size()) {
        std::vector<MaxwellMode> sorted = c.modes;
        std::sort(sorted.begin(), sorted.end(), [](const MaxwellMode &l, const MaxwellMode &r) {
            return l.relaxationTime_s > r.relaxationTime_s;
        });
        c.modes = sorted;
        for (std::size_t i = 0; i < fitted.size(); ++i) {
            c.pulls.push_back((fitted[i].viscosity_Pa_s - sorted[i].viscosity_Pa_s) /
                              law.fit.viscosityStdErr_Pa_s[i]);
            c.pulls.push_back((fitted[i].relaxationTime_s - sorted[i].relaxationTime_s) /
                              law.fit.relaxationTimeStdErr_s[i]);
        }
    }
    c.zeroShearViscosityPull = (law.zeroShearViscosity_Pa_s - c.zeroShearViscosity_Pa_s) /
                               law.zeroShearViscosityStdErr_Pa_s;
    c.plateauModulusPull =
        (law.plateauModulus_Pa - c.plateauModulus_Pa) / law.plateauModulusStdErr_Pa;
    law.truth = std::move(c);
}

FluidLawFit fitOneFluid(const Campaign &campaign, const std::string &fluid,
                        const std::vector<const CampaignRunResult *> &runs,
                        const FluidFitSettings &s)
{
    FluidLawFit law;
    law.fluid = fluid;
    law.runs = static_cast<int>(runs.size());
    law.kinematicViscosity_m2_s = runs.front()->kinematicViscosity_m2_s;
    law.density_kg_m3 = runs.front()->density_kg_m3;
    try {
        law.temperature_K = referenceTemperature(runs, s, law);
        // The ring-inertia uncertainty the identification used (the one settings mapping).
        const double u = runAnalysisSettings(campaign.analysis).identification.ringInertiaRelStdErr;
        std::vector<std::string> rings;
        const std::vector<DamperObservation> obs = collectPoints(campaign, runs, s, u, rings, law);
        if (obs.empty())
            throw ComputationError("no well-conditioned point with stated uncertainties");
        MaxwellFitOptions options;
        options.modes = s.modes;
        options.weighting = FitWeighting::FromStandardErrors;
        options.inflateByReducedChiSquare = true;
        if (u > 0.0)
            options.groupScaleRelStdErr.assign(rings.size(), u);
        law.fit = fitMaxwell(obs, 1.0, options); // every observation carries its ring's K_g
        if (!law.fit.converged)
            law.warnings.push_back("the fit did not converge in " +
                                   std::to_string(law.fit.iterations) + " iterations");
        deriveModuli(law);
        fillFittedValuesAndScales(law, s, u);
        if (campaign.truth)
            compareWithTruth(law, *campaign.truth);
        law.ok = true;
    } catch (const std::exception &e) {
        law.ok = false;
        law.error = e.what();
    }
    return law;
}

void testCommonModulus(FluidFitResult &out, const FluidFitSettings &s)
{
    double sw = 0.0, swx = 0.0;
    int n = 0;
    for (const FluidLawFit &f : out.fluids)
        if (f.ok && f.plateauModulusStdErr_Pa > 0.0) {
            const double w = 1.0 / (f.plateauModulusStdErr_Pa * f.plateauModulusStdErr_Pa);
            sw += w;
            swx += w * f.plateauModulus_Pa;
            ++n;
        }
    if (n < 2)
        return;
    out.commonModulus_Pa = swx / sw;
    out.commonModulusStdErr_Pa = 1.0 / std::sqrt(sw);
    ConsistencyTest t;
    for (const FluidLawFit &f : out.fluids)
        if (f.ok && f.plateauModulusStdErr_Pa > 0.0)
            t.chiSquare += std::pow(
                (f.plateauModulus_Pa - out.commonModulus_Pa) / f.plateauModulusStdErr_Pa, 2);
    t.degreesOfFreedom = n - 1;
    t.pValue = chiSquarePValue(t.chiSquare, t.degreesOfFreedom);
    t.consistent = !(t.pValue < s.significance);
    out.commonModulus = t;
}

} // namespace

std::string_view temperatureShiftName(TemperatureShift shift) noexcept
{
    switch (shift) {
    case TemperatureShift::None:
        return "none";
    case TemperatureShift::Arrhenius:
        return "arrhenius";
    case TemperatureShift::Wlf:
        return "wlf";
    }
    return "none";
}

TemperatureShift parseTemperatureShift(std::string_view name)
{
    for (TemperatureShift s :
         {TemperatureShift::None, TemperatureShift::Arrhenius, TemperatureShift::Wlf})
        if (name == temperatureShiftName(s))
            return s;
    fail("shift", "unknown temperature shift \"" + std::string(name) +
                      "\" (expected none, arrhenius or wlf)");
}

double chiSquarePValue(double chiSquare, int degreesOfFreedom)
{
    if (degreesOfFreedom < 1 || !std::isfinite(chiSquare))
        return std::numeric_limits<double>::quiet_NaN();
    const Eigen::ArrayXd a = Eigen::ArrayXd::Constant(1, 0.5 * degreesOfFreedom);
    const Eigen::ArrayXd x = Eigen::ArrayXd::Constant(1, 0.5 * std::max(chiSquare, 0.0));
    return Eigen::igammac(a, x)(0);
}

FluidFitResult fitFluidLaws(const Campaign &campaign, const CampaignResult &result,
                            const FluidFitSettings &settings)
{
    validate(settings);
    FluidFitResult out;
    out.campaignName = result.campaignName;
    out.synthetic = result.synthetic;
    out.syntheticLabel = result.syntheticLabel;
    out.settings = settings;
    std::vector<std::pair<std::string, std::vector<const CampaignRunResult *>>> byFluid;
    for (const CampaignRunResult &r : result.runs) {
        if (!r.ok)
            continue;
        auto it = std::find_if(byFluid.begin(), byFluid.end(),
                               [&](const auto &e) { return e.first == r.run.fluid; });
        if (it == byFluid.end())
            it = byFluid.insert(byFluid.end(), {r.run.fluid, {}});
        it->second.push_back(&r);
    }
    for (const auto &[fluid, runs] : byFluid)
        out.fluids.push_back(fitOneFluid(campaign, fluid, runs, settings));
    testCommonModulus(out, settings);
    return out;
}

} // namespace torsion::core
