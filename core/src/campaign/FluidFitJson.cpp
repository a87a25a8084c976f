// fit-fluid --json: the document of a FluidFitResult (keys in the README, "Fluid-law fit").

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/campaign/FluidFit.h>

#include <QJsonArray>

#include <cmath>

namespace torsion::core {

namespace {

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QJsonObject testToJson(const ConsistencyTest &t)
{
    return {{"chi2", jsonNumber(t.chiSquare)},
            {"dof", t.degreesOfFreedom},
            {"p_value", jsonNumber(t.pValue)},
            {"consistent", t.consistent}};
}

QJsonArray modesToJson(const MaxwellFitResult &fit)
{
    QJsonArray modes;
    const std::vector<MaxwellMode> &m = fit.fluid.modes();
    for (std::size_t i = 0; i < m.size(); ++i)
        modes.append(
            QJsonObject{{"viscosity_Pa_s", jsonNumber(m[i].viscosity_Pa_s)},
                        {"viscosity_stderr_Pa_s", jsonNumber(fit.viscosityStdErr_Pa_s[i])},
                        {"relaxation_time_s", jsonNumber(m[i].relaxationTime_s)},
                        {"relaxation_time_stderr_s", jsonNumber(fit.relaxationTimeStdErr_s[i])},
                        {"modulus_Pa", jsonNumber(m[i].viscosity_Pa_s / m[i].relaxationTime_s)}});
    return modes;
}

// Correlation matrix of the parameters [mu_0, lambda_0, mu_1, ...] from the covariance.
QJsonArray correlationToJson(const std::vector<double> &cov, std::size_t n)
{
    QJsonArray rows;
    for (std::size_t a = 0; a < n; ++a) {
        QJsonArray row;
        for (std::size_t b = 0; b < n; ++b) {
            const double d = std::sqrt(cov[a * n + a] * cov[b * n + b]);
            row.append(jsonNumber(d > 0.0 ? cov[a * n + b] / d : 0.0));
        }
        rows.append(row);
    }
    return rows;
}

QJsonArray ringsToJson(const std::vector<RingScaleFactor> &rings)
{
    QJsonArray out;
    for (const RingScaleFactor &r : rings)
        out.append(
            QJsonObject{{"ring", qs(r.ring)},
                        {"damper_constant_m3", jsonNumber(r.damperConstant_m3)},
                        {"points", r.points},
                        {"scale_factor", jsonNumber(r.scale)},
                        {"scale_factor_stderr", jsonNumber(r.scaleStdErr)},
                        {"stiffness_scale_factor", jsonNumber(r.stiffnessScale)},
                        {"stiffness_scale_factor_stderr", jsonNumber(r.stiffnessScaleStdErr)},
                        {"damping_scale_factor", jsonNumber(r.dampingScale)},
                        {"damping_scale_factor_stderr", jsonNumber(r.dampingScaleStdErr)}});
    return out;
}

QJsonArray residualsToJson(const std::vector<FluidFitPoint> &points)
{
    QJsonArray out;
    for (const FluidFitPoint &p : points)
        out.append(QJsonObject{
            {"ring", qs(p.ring)},
            {"order", jsonNumber(p.order)},
            {"speed_rpm", jsonNumber(p.speed_rpm)},
            {"frequency_hz", jsonNumber(p.frequency_Hz)},
            {"temperature_K", jsonNumber(p.temperature_K)},
            {"shift_factor", jsonNumber(p.shiftFactor)},
            {"stiffness_Nm_per_rad", jsonNumber(p.stiffness_Nm_per_rad)},
            {"stiffness_uncertainty_Nm_per_rad", jsonNumber(p.stiffnessStdErr_Nm_per_rad)},
            {"fitted_stiffness_Nm_per_rad", jsonNumber(p.fittedStiffness_Nm_per_rad)},
            {"stiffness_pull", jsonNumber(p.stiffnessPull())},
            {"damping_Nms_per_rad", jsonNumber(p.damping_Nms_per_rad)},
            {"damping_uncertainty_Nms_per_rad", jsonNumber(p.dampingStdErr_Nms_per_rad)},
            {"fitted_damping_Nms_per_rad", jsonNumber(p.fittedDamping_Nms_per_rad)},
            {"damping_pull", jsonNumber(p.dampingPull())}});
    return out;
}

QJsonObject truthToJson(const FluidTruthComparison &t)
{
    QJsonArray modes;
    for (const MaxwellMode &m : t.modes)
        modes.append(QJsonObject{{"viscosity_Pa_s", jsonNumber(m.viscosity_Pa_s)},
                                 {"relaxation_time_s", jsonNumber(m.relaxationTime_s)}});
    QJsonArray pulls;
    for (double p : t.pulls)
        pulls.append(jsonNumber(p));
    return {{"modes", modes},
            {"zero_shear_viscosity_Pa_s", jsonNumber(t.zeroShearViscosity_Pa_s)},
            {"plateau_modulus_Pa", jsonNumber(t.plateauModulus_Pa)},
            {"pulls", pulls},
            {"zero_shear_viscosity_pull", jsonNumber(t.zeroShearViscosityPull)},
            {"plateau_modulus_pull", jsonNumber(t.plateauModulusPull)}};
}

QJsonObject lawToJson(const FluidLawFit &f)
{
    QJsonObject o{{"fluid", qs(f.fluid)},
                  {"ok", f.ok},
                  {"temperature_K", jsonNumber(f.temperature_K)},
                  {"kinematic_viscosity_m2_s", jsonNumber(f.kinematicViscosity_m2_s)},
                  {"density_kg_m3", jsonNumber(f.density_kg_m3)},
                  {"runs", f.runs},
                  {"points", static_cast<int>(f.points.size())},
                  {"warnings", jsonStrings(f.warnings)}};
    if (!f.ok) {
        o.insert("error", qs(f.error));
        return o;
    }
    const MaxwellFitResult &fit = f.fit;
    o.insert("modes", modesToJson(fit));
    o.insert("parameters", [&] {
        QJsonArray names;
        for (std::size_t i = 0; i < fit.fluid.modes().size(); ++i) {
            names.append(QStringLiteral("modes/%1/viscosity_Pa_s").arg(i));
            names.append(QStringLiteral("modes/%1/relaxation_time_s").arg(i));
        }
        return names;
    }());
    o.insert("correlation", correlationToJson(fit.covariance, 2 * fit.fluid.modes().size()));
    o.insert("zero_shear_viscosity_Pa_s", jsonNumber(f.zeroShearViscosity_Pa_s));
    o.insert("zero_shear_viscosity_stderr_Pa_s", jsonNumber(f.zeroShearViscosityStdErr_Pa_s));
    o.insert("plateau_modulus_Pa", jsonNumber(f.plateauModulus_Pa));
    o.insert("plateau_modulus_stderr_Pa", jsonNumber(f.plateauModulusStdErr_Pa));
    o.insert("chi2", jsonNumber(fit.chiSquare));
    o.insert("dof", fit.degreesOfFreedom);
    o.insert("reduced_chi2", jsonNumber(fit.reducedChiSquare));
    o.insert("stderr_scale", jsonNumber(std::sqrt(fit.covarianceScale)));
    o.insert("rms_relative_residual", jsonNumber(fit.rmsRelativeResidual));
    o.insert("converged", fit.converged);
    o.insert("iterations", fit.iterations);
    o.insert("rings", ringsToJson(f.rings));
    o.insert("scaling", testToJson(f.scaling));
    o.insert("residuals", residualsToJson(f.points));
    if (f.truth)
        o.insert("truth", truthToJson(*f.truth));
    return o;
}

} // namespace

QJsonObject fluidFitToJson(const FluidFitResult &fit)
{
    const FluidFitSettings &s = fit.settings;
    QJsonObject settings{{"modes", s.modes},
                         {"shift", qs(std::string(temperatureShiftName(s.shift)))},
                         {"include_tape_limited", s.includeTapeLimited},
                         {"near_natural_only", s.nearNaturalOnly},
                         {"significance", s.significance}};
    if (s.shift == TemperatureShift::Arrhenius)
        settings.insert("activation_energy_J_per_mol", s.activationEnergy_J_per_mol);
    if (s.shift == TemperatureShift::Wlf) {
        settings.insert("wlf_c1", s.wlfC1);
        settings.insert("wlf_c2_K", s.wlfC2_K);
        settings.insert("wlf_reference_temperature_K", s.wlfReferenceTemperature_K);
    }
    if (s.referenceTemperature_K)
        settings.insert("reference_temperature_K", *s.referenceTemperature_K);
    QJsonArray fluids;
    for (const FluidLawFit &f : fit.fluids)
        fluids.append(lawToJson(f));
    QJsonObject o{{"format", "torsionbench-fluid-fit"},
                  {"version", 1},
                  {"campaign", qs(fit.campaignName)},
                  {"synthetic", fit.synthetic},
                  {"settings", settings},
                  {"fluids", fluids}};
    if (fit.synthetic)
        o.insert("synthetic_label", qs(fit.syntheticLabel));
    if (fit.commonModulus) {
        QJsonObject common = testToJson(*fit.commonModulus);
        common.insert("plateau_modulus_Pa", jsonNumber(fit.commonModulus_Pa));
        common.insert("plateau_modulus_stderr_Pa", jsonNumber(fit.commonModulusStdErr_Pa));
        o.insert("common_plateau_modulus", common);
    }
    return o;
}

} // namespace torsion::core
