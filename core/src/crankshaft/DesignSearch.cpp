#include <torsion/core/crankshaft/DesignSearch.h>

#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/ModelEdit.h>
#include <torsion/core/crankshaft/OrderSweep.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>

#include "crankshaft/DamperFluidLaw.h"
#include "crankshaft/PeakSynthesis.h"
#include "ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>

namespace torsion::core {

namespace {

using detail::CoarseSynthesis;
using detail::peakSynthesised;

enum class Var {
    RingWidth,
    RingOuterRadius,
    RingInnerRadius,
    LateralGap,
    OuterGap,
    InnerGap,
    Viscosity,
    RingInertia,
    Stiffness,
    Damping,
};

const std::vector<std::string_view> kVariableNames = {"ring.width_m",
                                                      "ring.outer_radius_m",
                                                      "ring.inner_radius_m",
                                                      "gap.lateral_m",
                                                      "gap.outer_m",
                                                      "gap.inner_m",
                                                      "fluid.viscosity_m2_per_s",
                                                      "damper.ring_inertia_kg_m2",
                                                      "damper.stiffness_Nm_per_rad",
                                                      "damper.damping_Nms_per_rad"};

constexpr double kFitTolerance = 1e-9; // relative slack of the envelope checks (rounding)

InputError requestError(const std::string &field, const std::string &message)
{
    return InputError(InputLocation{{}, 0, 0, field}, message);
}

/// The model's damper as the designs' starting point.
struct Baseline
{
    bool geometry = false;
    RingDimensions ring;
    DamperGaps gaps;
    double ringInertia_kg_m2 = 0.0;
    DamperCoefficients constant; ///< for constant-coefficient designs
    std::optional<DesignFluid> fluid;
    bool constantKind = false;
    CasingEnvelope envelope;
};

/// The chain solved once per order and speed with the model's own damper (see the header).
struct ReferenceChain
{
    std::size_t orders = 0, speeds = 0, shafts = 0;
    double ringInertia = 0.0;
    std::vector<double> omega;        ///< [o * speeds + s]
    std::vector<Complex> dRef;        ///< the model damper's k + j omega c
    std::vector<Complex> zRef;        ///< and its point impedance
    std::vector<Complex> casing;      ///< theta_c with the engine's torques
    std::vector<Complex> casingUnit;  ///< g_c: theta_c for a unit torque at the casing
    std::vector<Complex> shaft;       ///< [(o * speeds + s) * shafts + i]: T_i
    std::vector<Complex> shaftUnit;   ///< G_i
    std::vector<double> stressFactor; ///< per shaft 16 / (pi d^3); 0 = no diameter
    std::optional<CoarseSynthesis> coarse;
};

/// a / b without the Annex G NaN recovery of the library division (the values are finite).
inline Complex divide(Complex a, Complex b)
{
    const double n = std::norm(b);
    return {(a.real() * b.real() + a.imag() * b.imag()) / n,
            (a.imag() * b.real() - a.real() * b.imag()) / n};
}

inline Complex ringImpedance(double w2i, Complex d)
{
    return divide(-w2i * d, d - w2i);
}

ReferenceChain solveReferenceChain(const CrankshaftModel &model, const EngineExcitation &excitation,
                                   const DesignRequest &request)
{
    const TransferMatrixSolver solver(model);
    const int casingStation = solver.damperStation();
    const std::size_t n = static_cast<std::size_t>(solver.stationCount());
    ReferenceChain c;
    c.orders = request.orders.size();
    c.speeds = request.speeds_rpm.size();
    c.shafts = n - 1;
    c.ringInertia = solver.ringInertia();
    const std::size_t points = c.orders * c.speeds;
    c.omega.resize(points);
    c.dRef.resize(points);
    c.zRef.resize(points);
    c.casing.resize(points);
    c.casingUnit.resize(points);
    c.shaft.resize(points * c.shafts);
    c.shaftUnit.resize(points * c.shafts);
    for (std::size_t i = 0; i < c.shafts; ++i) {
        const double d = model.shafts[i].diameter_m;
        c.stressFactor.push_back(d > 0.0 ? 16.0 / (std::numbers::pi * d * d * d) : 0.0);
    }
    std::vector<Complex> unit(n, Complex{});
    unit[static_cast<std::size_t>(casingStation)] = 1.0;
    std::vector<Complex> pattern(n);
    const std::vector<int> cylinders = model.cylinderStations();
    for (std::size_t o = 0; o < c.orders; ++o) {
        const double order = request.orders[o];
        std::fill(pattern.begin(), pattern.end(), Complex{});
        for (std::size_t k = 0; k < cylinders.size(); ++k)
            if (cylinders[k] >= 0)
                pattern[static_cast<std::size_t>(cylinders[k])] +=
                    excitation.phaseFactor(static_cast<int>(k) + 1, order);
        for (std::size_t s = 0; s < c.speeds; ++s) {
            const std::size_t p = o * c.speeds + s;
            const double w = order * request.speeds_rpm[s] * std::numbers::pi / 30.0;
            const Complex torque = excitation.cylinderTorque(order, request.speeds_rpm[s]);
            const ForcedSolution full = solver.solve(w, pattern);
            const ForcedSolution g = solver.solve(w, unit);
            const DamperCoefficients d = solver.damperCoefficients(w);
            c.omega[p] = w;
            c.dRef[p] = {d.stiffness_Nm_per_rad, w * d.damping_Nms_per_rad};
            c.zRef[p] = ringImpedance(w * w * c.ringInertia, c.dRef[p]);
            c.casing[p] = torque * full.stations_rad[static_cast<std::size_t>(casingStation)];
            c.casingUnit[p] = g.stations_rad[static_cast<std::size_t>(casingStation)];
            for (std::size_t i = 0; i < c.shafts; ++i) {
                c.shaft[p * c.shafts + i] = torque * full.shaftTorques_Nm[i];
                c.shaftUnit[p * c.shafts + i] = g.shaftTorques_Nm[i];
            }
        }
    }
    c.coarse.emplace(request.orders);
    return c;
}

/// Per-thread work arrays of one design's evaluation.
struct Scratch
{
    std::vector<Complex> casing;   ///< [s * orders + o]
    std::vector<Complex> torque;   ///< [(s * shafts + i) * orders + o]
    std::vector<double> casingSum; ///< [s]: sum over orders of |theta_c|
    std::vector<double> torqueSum; ///< [s * shafts + i]
    std::vector<double> power;     ///< [s]
    std::vector<std::pair<double, std::size_t>> candidates;

    explicit Scratch(const ReferenceChain &c)
        : casing(c.speeds * c.orders), torque(c.speeds * c.shafts * c.orders), casingSum(c.speeds),
          torqueSum(c.speeds * c.shafts), power(c.speeds)
    {}
};

/// k + j omega c of a design at omega: constant, or K_g sum j omega mu_i / (1 + j omega lambda_i).
inline Complex designImpedanceD(const DesignPoint &d, double w)
{
    if (d.modes.empty())
        return {d.constant.stiffness_Nm_per_rad, w * d.constant.damping_Nms_per_rad};
    double re = 0.0, im = 0.0;
    for (const MaxwellMode &m : d.modes) {
        const double x = w * m.relaxationTime_s;
        const double a = w * m.viscosity_Pa_s / (1.0 + x * x);
        re += a * x;
        im += a;
    }
    return {d.damperConstant_m3 * re, d.damperConstant_m3 * im};
}

/// Peak stress, amplitude and heat load of design `d` over the orders x speeds (d.reference:
/// the model's own damper, dZ = 0).
void evaluateOnChain(const ReferenceChain &c, const DesignRequest &request, Scratch &w,
                     DesignPoint &d)
{
    const std::size_t no = c.orders, ns = c.speeds, nsh = c.shafts;
    std::fill(w.casingSum.begin(), w.casingSum.end(), 0.0);
    std::fill(w.torqueSum.begin(), w.torqueSum.end(), 0.0);
    std::fill(w.power.begin(), w.power.end(), 0.0);
    const double inertia = d.reference ? c.ringInertia : d.ringInertia_kg_m2;
    for (std::size_t o = 0; o < no; ++o)
        for (std::size_t s = 0; s < ns; ++s) {
            const std::size_t p = o * ns + s;
            const double om = c.omega[p];
            const double w2i = om * om * inertia;
            Complex dz{0.0, 0.0}, damper = c.dRef[p];
            if (!d.reference) {
                damper = designImpedanceD(d, om);
                dz = ringImpedance(w2i, damper) - c.zRef[p];
            }
            const Complex den = 1.0 + dz * c.casingUnit[p];
            if (!(std::norm(den) > 1e-24)) {
                d.feasible = false;
                d.violation = "singular chain";
                return;
            }
            const Complex casing = divide(c.casing[p], den);
            w.casing[s * no + o] = casing;
            w.casingSum[s] += std::sqrt(std::norm(casing));
            const Complex dzCasing = dz * casing;
            for (std::size_t i = 0; i < nsh; ++i) {
                const Complex t = c.shaft[p * nsh + i] - c.shaftUnit[p * nsh + i] * dzCasing;
                w.torque[(s * nsh + i) * no + o] = t;
                w.torqueSum[s * nsh + i] += std::sqrt(std::norm(t));
            }
            const Complex relative = divide(w2i * casing, damper - w2i);
            w.power[s] += 0.5 * om * damper.imag() * std::norm(relative);
        }
    std::size_t arg = 0;
    d.peakAmplitude_rad = peakSynthesised(
        w.casing, no, w.casingSum, [](std::size_t) { return 1.0; }, *c.coarse, w.candidates, arg);
    d.peakAmplitudeSpeed_rpm = request.speeds_rpm[arg];
    std::vector<double> &bounds = w.torqueSum; // scaled in place to stress bounds
    bool anyDiameter = false;
    for (std::size_t k = 0; k < bounds.size(); ++k) {
        bounds[k] *= c.stressFactor[k % nsh];
        anyDiameter = anyDiameter || c.stressFactor[k % nsh] > 0.0;
    }
    if (anyDiameter) {
        arg = 0;
        d.peakStress_Pa = peakSynthesised(
            w.torque, no, bounds, [&](std::size_t k) { return c.stressFactor[k % nsh]; }, *c.coarse,
            w.candidates, arg);
        d.peakStressShaft = static_cast<int>(arg % nsh);
        d.peakStressSpeed_rpm = request.speeds_rpm[arg / nsh];
    }
    const auto hot = std::max_element(w.power.begin(), w.power.end());
    d.peakDamperPower_W = *hot;
    d.peakHeatLoadSpeed_rpm = request.speeds_rpm[static_cast<std::size_t>(hot - w.power.begin())];
    if (d.wettedArea_m2 > 0.0)
        d.peakHeatLoad_W_per_m2 = d.peakDamperPower_W / d.wettedArea_m2;
}

/// |receptance| of `solver` from input to output at f [Hz].
double receptanceMagnitude(const TransferMatrixSolver &solver, const DesignRequest &r, double f)
{
    return std::abs(solver.receptance(2.0 * std::numbers::pi * f, r.input, r.output));
}

/// The peak of |H| over the request's frequencies, refined by golden-section search between the
/// neighbours of the highest grid point.
void evaluateFrf(const CrankshaftModel &model, const DesignRequest &r, DesignPoint &d)
{
    const TransferMatrixSolver solver(modelWithDesign(model, d));
    const std::vector<double> &f = r.frequencies_Hz;
    std::size_t k = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double h = receptanceMagnitude(solver, r, f[i]);
        if (h > best) {
            best = h;
            k = i;
        }
    }
    double bestF = f[k];
    if (k > 0 && k + 1 < f.size()) {
        constexpr double g = 0.6180339887498949;
        double a = f[k - 1], b = f[k + 1];
        double x1 = b - g * (b - a), x2 = a + g * (b - a);
        double h1 = receptanceMagnitude(solver, r, x1), h2 = receptanceMagnitude(solver, r, x2);
        for (int it = 0; it < 60 && (b - a) > 1e-12 * b; ++it) {
            if (h1 > h2) {
                b = x2;
                x2 = x1;
                h2 = h1;
                x1 = b - g * (b - a);
                h1 = receptanceMagnitude(solver, r, x1);
            } else {
                a = x1;
                x1 = x2;
                h1 = h2;
                x2 = a + g * (b - a);
                h2 = receptanceMagnitude(solver, r, x2);
            }
        }
        const double x = 0.5 * (a + b), h = receptanceMagnitude(solver, r, x);
        if (h > best) {
            best = h;
            bestF = x;
        }
    }
    d.peakFrf_rad_per_Nm = best;
    d.peakFrfFrequency_Hz = bestF;
}

Var variableId(const std::string &name, std::size_t index)
{
    for (std::size_t i = 0; i < kVariableNames.size(); ++i)
        if (kVariableNames[i] == name)
            return static_cast<Var>(i);
    std::string known;
    for (std::string_view n : kVariableNames)
        known += (known.empty() ? "" : ", ") + std::string(n);
    throw requestError("variables/" + std::to_string(index) + "/name",
                       "unknown design variable \"" + name + "\" (known: " + known + ")");
}

void validateRequest(const CrankshaftModel &model, const DesignRequest &r, std::vector<Var> &ids)
{
    if (!model.damper)
        throw requestError("damper", "the model has no damper to design");
    for (std::size_t i = 0; i < r.variables.size(); ++i) {
        const Var v = variableId(r.variables[i].name, i);
        if (std::find(ids.begin(), ids.end(), v) != ids.end())
            throw requestError("variables/" + std::to_string(i) + "/name",
                               "variable \"" + r.variables[i].name + "\" is given twice");
        ids.push_back(v);
        if (r.variables[i].values.empty())
            throw requestError("variables/" + std::to_string(i) + "/values",
                               "expected at least one value");
        for (std::size_t k = 0; k < r.variables[i].values.size(); ++k) {
            const double x = r.variables[i].values[k];
            const bool zeroOk = v == Var::Stiffness || v == Var::RingInnerRadius;
            if (!std::isfinite(x) || x < 0.0 || (!zeroOk && x == 0.0))
                throw requestError(
                    "variables/" + std::to_string(i) + "/values/" + std::to_string(k),
                    std::string("expected a finite value ") + (zeroOk ? ">= 0" : "> 0"));
        }
    }
    if (r.objective == DesignObjective::PeakFrf) {
        const int n = static_cast<int>(model.stations.size());
        if (r.input < 0 || r.input >= n)
            throw requestError("input", "expected a station index 0.." + std::to_string(n - 1));
        if (r.output < 0 || r.output > n)
            throw requestError("output", "expected a station index 0.." + std::to_string(n - 1) +
                                             " or " + std::to_string(n) + " (the ring)");
        if (r.frequencies_Hz.empty())
            throw requestError("frequencies_Hz", "expected at least one frequency");
        for (std::size_t i = 0; i < r.frequencies_Hz.size(); ++i)
            if (!(r.frequencies_Hz[i] > 0.0) || !std::isfinite(r.frequencies_Hz[i]) ||
                (i > 0 && !(r.frequencies_Hz[i] > r.frequencies_Hz[i - 1])))
                throw requestError("frequencies_Hz/" + std::to_string(i),
                                   "expected ascending frequencies > 0 Hz");
    } else {
        if (r.orders.empty())
            throw requestError("orders", "expected at least one order");
        if (r.speeds_rpm.empty())
            throw requestError("speeds_rpm", "expected at least one speed");
        for (std::size_t i = 0; i < r.orders.size(); ++i)
            if (!(r.orders[i] > 0.0) || !std::isfinite(r.orders[i]))
                throw requestError("orders/" + std::to_string(i), "expected an order > 0");
        for (std::size_t i = 0; i < r.speeds_rpm.size(); ++i)
            if (!(r.speeds_rpm[i] > 0.0) || !std::isfinite(r.speeds_rpm[i]))
                throw requestError("speeds_rpm/" + std::to_string(i), "expected a speed > 0 r/min");
        if (r.objective == DesignObjective::PeakStress &&
            std::none_of(model.shafts.begin(), model.shafts.end(),
                         [](const Shaft &s) { return s.diameter_m > 0.0; }))
            throw requestError("objective", "peak-stress needs shaft diameters (diameter_m) in "
                                            "the model");
    }
    if (!(r.heatLoadLimit_W_per_m2 > 0.0))
        throw requestError("heat_load_limit_W_per_m2", "expected a limit > 0 W/m^2");
    for (std::size_t i = 0; i < r.fluids.size(); ++i)
        if (r.fluids[i].modes.empty() || !(r.fluids[i].kinematicViscosity_m2_s > 0.0))
            throw requestError("fluids/" + std::to_string(i),
                               "expected a fluid with its law and viscosity > 0");
}

/// The fluid of the model's damper as a law, from its fluid reference.
std::optional<DesignFluid> modelFluid(const DamperModel &d)
{
    if (!d.fluidReference)
        return std::nullopt;
    const DamperFluidReference &ref = *d.fluidReference;
    const DamperCatalogue &catalogue = DamperCatalogue::builtIn();
    const FluidSpec *spec = catalogue.findFluid(ref.fluid);
    DesignFluid f;
    f.id = ref.fluid;
    f.modes = ref.modes;
    if (f.modes.empty() && spec)
        f.modes.push_back({spec->dynamicViscosity_Pa_s(), ref.relaxationTime_s});
    double mu0 = 0.0;
    for (const MaxwellMode &m : f.modes)
        mu0 += m.viscosity_Pa_s;
    f.kinematicViscosity_m2_s =
        spec ? spec->kinematicViscosity_m2_s : mu0 / catalogue.defaultDensity_kg_m3();
    f.source = ref.modes.empty() ? "the model's fluid_model (catalogue viscosity)"
                                 : "the model's fluid_model modes";
    return f;
}

Baseline baselineOf(const CrankshaftModel &model, const DesignRequest &r,
                    const std::vector<Var> &ids)
{
    const DamperModel &dm = *model.damper;
    Baseline b;
    b.ringInertia_kg_m2 = dm.ringInertia_kg_m2;
    b.geometry = damperGeometry(dm, b.ring, b.gaps);
    b.constant = {modelValue(model, ModelQuantity::DamperStiffness, 0),
                  modelValue(model, ModelQuantity::DamperDamping, 0)};
    b.fluid = r.referenceFluid ? r.referenceFluid : modelFluid(dm);
    auto has = [&](Var v) { return std::find(ids.begin(), ids.end(), v) != ids.end(); };
    const bool constantVar = has(Var::Stiffness) || has(Var::Damping);
    const bool fluidVar = has(Var::Viscosity) || !r.fluids.empty();
    const bool gapVar = has(Var::LateralGap) || has(Var::OuterGap) || has(Var::InnerGap);
    if (constantVar && (fluidVar || gapVar))
        throw requestError("variables", "damper.stiffness/damping make a constant-coefficient "
                                        "damper: they cannot be combined with fluid or gap "
                                        "variables, which act through the fluid law");
    b.constantKind = constantVar || (!b.fluid && r.fluids.empty());
    if (b.constantKind && (fluidVar || gapVar))
        throw requestError("fluids", "fluid and gap variables need a fluid law: give fitted laws "
                                     "(fit-fluid --json) or a model whose damper has a "
                                     "fluid_model");
    const bool geometryVar =
        has(Var::RingWidth) || has(Var::RingOuterRadius) || has(Var::RingInnerRadius) || gapVar;
    if ((geometryVar || !b.constantKind) && !b.geometry)
        throw requestError("damper", "the model's damper has no ring geometry "
                                     "(ring_width_m, ring_outer_radius_m, ring_inner_radius_m) "
                                     "that fits the casing");
    if (r.objective == DesignObjective::HeatLoad && !b.geometry)
        throw requestError("objective", "heat (per wetted area) needs the ring geometry of the "
                                        "model's damper");
    if (b.geometry)
        b.envelope = {
            b.ring.width_m + 2.0 * b.gaps.lateralGap_m,
            b.ring.outerRadius_m + b.gaps.outerPeripheralGap_m,
            b.ring.innerRadius_m > 0.0 ? b.ring.innerRadius_m - b.gaps.innerPeripheralGap_m : 0.0};
    if (r.envelope) {
        const CasingEnvelope &e = *r.envelope;
        if (!(e.internalWidth_m > 0.0) || !(e.internalOuterRadius_m > e.hubRadius_m) ||
            e.hubRadius_m < 0.0)
            throw requestError("envelope", "expected width > 0 and outer radius > hub radius "
                                           ">= 0");
        b.envelope = e;
    }
    return b;
}

/// Sets the ring, gaps, inertia, mass, K_g and law of design `d` from its variable values.
void applyVariables(const Baseline &b, const std::vector<Var> &ids, DesignPoint &d)
{
    auto value = [&](Var v) -> std::optional<double> {
        for (std::size_t i = 0; i < ids.size(); ++i)
            if (ids[i] == v)
                return d.values[i];
        return std::nullopt;
    };
    const CasingEnvelope &e = b.envelope;
    if (b.geometry) {
        d.gaps = b.gaps;
        if (auto x = value(Var::LateralGap))
            d.gaps.lateralGap_m = *x;
        if (auto x = value(Var::OuterGap))
            d.gaps.outerPeripheralGap_m = *x;
        if (auto x = value(Var::InnerGap))
            d.gaps.innerPeripheralGap_m = *x;
        d.ring.width_m =
            value(Var::RingWidth).value_or(e.internalWidth_m - 2.0 * d.gaps.lateralGap_m);
        d.ring.outerRadius_m = value(Var::RingOuterRadius)
                                   .value_or(e.internalOuterRadius_m - d.gaps.outerPeripheralGap_m);
        d.ring.innerRadius_m =
            value(Var::RingInnerRadius)
                .value_or(b.ring.innerRadius_m > 0.0 ? e.hubRadius_m + d.gaps.innerPeripheralGap_m
                                                     : 0.0);
        const RingDimensions &g = d.ring;
        const double slack = 1.0 + kFitTolerance;
        if (!(g.width_m > 0.0) || !(g.outerRadius_m > g.innerRadius_m))
            d.violation = "no ring left inside the envelope with these gaps";
        else if (g.width_m + 2.0 * d.gaps.lateralGap_m > e.internalWidth_m * slack)
            d.violation = "ring width + 2 lateral gaps exceed the casing width";
        else if (g.outerRadius_m + d.gaps.outerPeripheralGap_m > e.internalOuterRadius_m * slack)
            d.violation = "ring outer radius + outer gap exceed the casing radius";
        else if (g.innerRadius_m > 0.0 &&
                 g.innerRadius_m - d.gaps.innerPeripheralGap_m < e.hubRadius_m / slack)
            d.violation = "ring inner radius - inner gap is inside the hub";
        if (!d.violation.empty()) {
            d.feasible = false;
            return;
        }
        // The model's inertia at the model's geometry calibrates the density, so that the
        // reference dimensions reproduce the model's inertia exactly.
        const auto polar = [](const RingDimensions &x) {
            return std::pow(x.outerRadius_m, 4) - std::pow(x.innerRadius_m, 4);
        };
        d.ringInertia_kg_m2 =
            b.ringInertia_kg_m2 * (g.width_m * polar(g)) / (b.ring.width_m * polar(b.ring));
        d.wettedArea_m2 = 2.0 * std::numbers::pi *
                          (g.outerRadius_m * g.outerRadius_m - g.innerRadius_m * g.innerRadius_m +
                           g.width_m * (g.outerRadius_m + g.innerRadius_m));
    } else {
        d.ringInertia_kg_m2 = b.ringInertia_kg_m2;
    }
    if (auto x = value(Var::RingInertia))
        d.ringInertia_kg_m2 = *x;
    if (b.geometry) // an annulus of these radii: m = 2 I / (R_o^2 + R_i^2)
        d.ringMass_kg = 2.0 * d.ringInertia_kg_m2 /
                        (d.ring.outerRadius_m * d.ring.outerRadius_m +
                         d.ring.innerRadius_m * d.ring.innerRadius_m);
    if (b.constantKind) {
        d.constant = b.constant;
        if (auto x = value(Var::Stiffness))
            d.constant.stiffness_Nm_per_rad = *x;
        if (auto x = value(Var::Damping))
            d.constant.damping_Nms_per_rad = *x;
        return;
    }
    d.damperConstant_m3 = damperConstant(d.ring, d.gaps);
}

/// The law of fluid `f` at the viscosity variable's value (time-temperature-like scaling:
/// mu_i and lambda_i by the same factor, the plateau modulus kept).
void applyFluid(const DesignFluid &f, std::optional<double> viscosity, DesignPoint &d)
{
    d.fluid = f.id;
    if (viscosity) {
        d.modes = MaxwellFluid(f.modes).shifted(*viscosity / f.kinematicViscosity_m2_s).modes();
    } else {
        d.modes = f.modes;
    }
}

/// Indices of the non-dominated feasible designs in (objective, mass or inertia), ascending.
std::vector<std::size_t> paretoFront(const std::vector<DesignPoint> &designs, bool byMass)
{
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < designs.size(); ++i)
        if (designs[i].feasible && std::isfinite(designs[i].objective))
            order.push_back(i);
    auto size = [&](std::size_t i) {
        return byMass ? designs[i].ringMass_kg : designs[i].ringInertia_kg_m2;
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (size(a) != size(b))
            return size(a) < size(b);
        return designs[a].objective < designs[b].objective;
    });
    std::vector<std::size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i : order)
        if (designs[i].objective < best) { // lighter designs all do worse
            best = designs[i].objective;
            front.push_back(i);
        }
    return front;
}

double objectiveOf(DesignObjective o, const DesignPoint &d)
{
    switch (o) {
    case DesignObjective::PeakStress:
        return d.peakStress_Pa;
    case DesignObjective::PeakAmplitude:
        return d.peakAmplitude_rad;
    case DesignObjective::HeatLoad:
        return d.peakHeatLoad_W_per_m2;
    case DesignObjective::PeakFrf:
        return d.peakFrf_rad_per_Nm;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

/// The model's own damper as a design (not yet evaluated): the reference point of the search.
DesignPoint referenceDesign(const CrankshaftModel &model, const Baseline &base)
{
    DesignPoint d;
    d.reference = true;
    d.ringInertia_kg_m2 = model.damper->ringInertia_kg_m2;
    d.wettedArea_m2 = model.damper->wettedArea_m2();
    if (base.geometry) {
        d.ring = base.ring;
        d.gaps = base.gaps;
        d.ringMass_kg = 2.0 * base.ringInertia_kg_m2 /
                        (base.ring.outerRadius_m * base.ring.outerRadius_m +
                         base.ring.innerRadius_m * base.ring.innerRadius_m);
        if (model.damper->fluidReference)
            d.damperConstant_m3 = damperConstant(base.ring, base.gaps);
    }
    d.constant = base.constant;
    if (model.damper->fluidReference && base.fluid) {
        d.fluid = base.fluid->id;
        d.modes = modelFluid(*model.damper)->modes;
    }
    return d;
}

} // namespace

std::string_view designObjectiveName(DesignObjective objective) noexcept
{
    switch (objective) {
    case DesignObjective::PeakStress:
        return "peak-stress";
    case DesignObjective::PeakAmplitude:
        return "peak-amplitude";
    case DesignObjective::HeatLoad:
        return "heat";
    case DesignObjective::PeakFrf:
        return "peak-frf";
    }
    return "?";
}

DesignObjective parseDesignObjective(std::string_view name)
{
    for (DesignObjective o : {DesignObjective::PeakStress, DesignObjective::PeakAmplitude,
                              DesignObjective::HeatLoad, DesignObjective::PeakFrf})
        if (designObjectiveName(o) == name)
            return o;
    throw requestError("objective", "expected peak-stress, peak-amplitude, heat or peak-frf, "
                                    "found \"" +
                                        std::string(name) + "\"");
}

const std::vector<std::string_view> &designVariableNames()
{
    return kVariableNames;
}

CrankshaftModel modelWithDesign(const CrankshaftModel &model, const DesignPoint &design)
{
    if (design.reference || !model.damper)
        return model;
    CrankshaftModel m = model;
    DamperModel &d = *m.damper;
    d.ringInertia_kg_m2 = design.ringInertia_kg_m2;
    if (design.ring.outerRadius_m > 0.0) {
        d.ringOuterRadius_m = design.ring.outerRadius_m;
        d.ringInnerRadius_m = design.ring.innerRadius_m;
        d.ringWidth_m = design.ring.width_m;
    }
    if (design.modes.empty()) {
        d.law = {};
        d.fluidReference.reset();
        d.constant = design.constant;
        return m;
    }
    DamperFluidReference ref;
    ref.fluid = design.fluid;
    ref.modes = design.modes;
    ref.lateralGap_m = design.gaps.lateralGap_m;
    ref.outerGap_m = design.gaps.outerPeripheralGap_m;
    ref.innerGap_m = design.gaps.innerPeripheralGap_m;
    d.fluidReference = std::move(ref);
    resolveFluidLaw(d, "/damper/fluid_model", {});
    return m;
}

DesignResult searchDamperDesigns(const CrankshaftModel &model, const EngineExcitation *excitation,
                                 const DesignRequest &request,
                                 const std::function<void(std::size_t, std::size_t)> &progress,
                                 const std::stop_token &stop)
{
    validateModel(model);
    std::vector<Var> ids;
    validateRequest(model, request, ids);
    const bool frf = request.objective == DesignObjective::PeakFrf;
    if (!frf && !excitation)
        throw requestError("objective", std::string(designObjectiveName(request.objective)) +
                                            " needs the engine's excitation (\"engine\" section)");
    const Baseline base = baselineOf(model, request, ids);

    DesignResult result;
    result.objective = request.objective;
    for (const DesignVariable &v : request.variables)
        result.variables.push_back(v.name);
    result.envelope = base.envelope;
    result.heatLoadLimit_W_per_m2 = request.heatLoadLimit_W_per_m2;

    std::vector<DesignFluid> fluids = request.fluids;
    if (fluids.empty() && !base.constantKind)
        fluids.push_back(*base.fluid);
    std::size_t count = std::max<std::size_t>(1, fluids.size());
    for (const DesignVariable &v : request.variables) {
        if (count > 5'000'000 / v.values.size())
            throw requestError("variables", "more than 5 000 000 designs: use coarser grids");
        count *= v.values.size();
    }
    if (!base.constantKind)
        result.notes.push_back(
            "fluid designs: K_g from the ring and gaps (Eq. 3); a viscosity other than the "
            "fluid's own scales every mu_i and lambda_i by the same factor (the plateau modulus "
            "kept, as the demo's fluids share one)");
    if (base.geometry)
        result.notes.push_back("ring inertia from its dimensions with the density that gives the "
                               "model's ring inertia at the model's ring; ring mass of an annulus "
                               "m = 2 I / (R_o^2 + R_i^2)");
    if (!request.envelope && base.geometry)
        result.notes.push_back("envelope: the model's ring plus its gaps (the casing cavity)");

    std::optional<ReferenceChain> chain;
    if (!frf)
        chain = solveReferenceChain(model, *excitation, request);

    result.reference = referenceDesign(model, base);
    if (frf) {
        evaluateFrf(model, request, result.reference);
    } else {
        Scratch scratch(*chain);
        evaluateOnChain(*chain, request, scratch, result.reference);
    }
    result.reference.objective = objectiveOf(request.objective, result.reference);

    result.designs.resize(count);
    std::optional<std::size_t> viscosityIndex;
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == Var::Viscosity)
            viscosityIndex = i;
    constexpr std::size_t kChunk = 32;
    const std::size_t chunks = (count + kChunk - 1) / kChunk;
    std::atomic<std::size_t> done{0};
    detail::parallelFor(
        chunks, request.threads,
        [&](std::size_t chunk) {
            std::unique_ptr<Scratch> scratch = chain ? std::make_unique<Scratch>(*chain) : nullptr;
            const std::size_t end = std::min(count, (chunk + 1) * kChunk);
            for (std::size_t index = chunk * kChunk; index < end; ++index) {
                DesignPoint &d = result.designs[index];
                // Mixed radix: the fluid slowest, the last variable fastest.
                std::size_t rest = index;
                d.values.resize(request.variables.size());
                for (std::size_t v = request.variables.size(); v-- > 0;) {
                    const std::vector<double> &grid = request.variables[v].values;
                    d.values[v] = grid[rest % grid.size()];
                    rest /= grid.size();
                }
                applyVariables(base, ids, d);
                if (!base.constantKind)
                    applyFluid(fluids[rest],
                               viscosityIndex ? std::optional(d.values[*viscosityIndex])
                                              : std::nullopt,
                               d);
                if (!d.feasible)
                    continue;
                if (frf)
                    evaluateFrf(model, request, d);
                else
                    evaluateOnChain(*chain, request, *scratch, d);
                d.objective = objectiveOf(request.objective, d);
                if (d.feasible && d.peakHeatLoad_W_per_m2 > request.heatLoadLimit_W_per_m2) {
                    d.feasible = false;
                    d.violation = "heat load above the limit";
                }
            }
            const std::size_t n = done.fetch_add(end - chunk * kChunk) + (end - chunk * kChunk);
            if (progress)
                progress(n, count);
        },
        stop);
    if (stop.stop_requested())
        for (DesignPoint &d : result.designs)
            if (d.values.empty()) {
                d.feasible = false;
                d.violation = "cancelled";
            }

    const bool byMass = base.geometry;
    result.pareto = paretoFront(result.designs, byMass);
    for (std::size_t i = 0; i < result.designs.size(); ++i) {
        const DesignPoint &d = result.designs[i];
        if (d.feasible && std::isfinite(d.objective) &&
            (!result.best || d.objective < result.designs[*result.best].objective))
            result.best = i;
    }
    return result;
}

} // namespace torsion::core
