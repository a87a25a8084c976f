#pragma once
// Fluid-law identification over a campaign: for each fluid, one generalised Maxwell law
// mu*(omega) = sum mu_i / (1 + j omega lambda_i) fitted to the identified (f, k, c) points of
// every ring run with that fluid, each ring entering with its own damper constant K_g (Eq. 3), so
// that c = K_g mu'(omega) and k = K_g G'(omega) (Eq. 2). Then the paper's scaling claim is tested
// (a per-ring scale factor of the fitted law, which is 1 when k and c scale with K_g), and across
// fluids whether one plateau modulus G = sum mu_i / lambda_i fits all of them.

#include <torsion/core/campaign/CampaignAnalysis.h>
#include <torsion/core/damper/MaxwellFit.h>

#include <QJsonObject>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core {

/// How points measured at different temperatures are brought to one reference temperature.
enum class TemperatureShift {
    None,      ///< no shift: the law is an average over the runs' temperatures
    Arrhenius, ///< a_T = exp(E_a / R (1/T - 1/T_ref)), E_a fixed (FluidFitSettings)
    Wlf,       ///< log10 a_T = -C1 (T - T0) / (C2 + T - T0), constants fixed at their own T0
};

/// "none", "arrhenius", "wlf"; parseTemperatureShift throws InputError (field "shift") for
/// anything else.
[[nodiscard]] std::string_view temperatureShiftName(TemperatureShift shift) noexcept;
[[nodiscard]] TemperatureShift parseTemperatureShift(std::string_view name);

struct FluidFitSettings
{
    int modes = 1; ///< Maxwell modes per fluid (1..6)
    TemperatureShift shift = TemperatureShift::None;
    /// Arrhenius flow activation energy [J/mol] (*assumption* for dimethyl silicone, see
    /// MaxwellFluid.h); not fitted: a campaign at one temperature cannot determine it.
    double activationEnergy_J_per_mol = kSiliconeActivationEnergy_J_per_mol;
    /// WLF constants and the temperature they hold at (*assumption*: typical of PDMS melts,
    /// C1 = 1.90, C2 = 222 K at T0 = 303 K).
    double wlfC1 = 1.90;
    double wlfC2_K = 222.0;
    double wlfReferenceTemperature_K = 303.0;
    /// Temperature at which the fitted parameters hold (with a shift only); unset = the mean
    /// temperature of the fluid's runs.
    std::optional<double> referenceTemperature_K;
    /// Integer orders of striped tapes carry a stripe-width error that is not in their stated
    /// uncertainty (DamperPoint::tapeLimited): left out unless this is set.
    bool includeTapeLimited = false;
    /// Only the points near the natural frequency of their order (CampaignOrderPoint::
    /// nearNaturalFrequency, the half-power band of the casing peak by default; the paper's
    /// Fig. 5 selection). Far from it the casing hardly moves: at the amplitude minima between
    /// resonances k and c from a run-up carry biases of several % that their stated errors do not
    /// cover (measured on the demo, README "Fluid-law fit"). false = every usable block.
    bool nearNaturalOnly = true;
    /// Shift None: a warning when the runs of a fluid span more than this [K].
    double temperatureSpreadWarning_K = 2.0;
    /// Significance level of the scaling and common-modulus tests (p below it = rejected).
    double significance = 0.01;
};

/// One observation of a fluid fit with the law's values at it.
struct FluidFitPoint
{
    std::string ring;
    double order = 0.0;
    double speed_rpm = 0.0;
    double frequency_Hz = 0.0;
    double temperature_K = std::numeric_limits<double>::quiet_NaN(); ///< NaN = unknown
    double damperConstant_m3 = 0.0;
    double shiftFactor = 1.0; ///< a_T of the point's temperature relative to the reference
    double stiffness_Nm_per_rad = 0.0;
    double stiffnessStdErr_Nm_per_rad = 0.0;
    double damping_Nms_per_rad = 0.0;
    double dampingStdErr_Nms_per_rad = 0.0;
    double fittedStiffness_Nm_per_rad = 0.0; ///< the fitted law at this point
    double fittedDamping_Nms_per_rad = 0.0;

    /// (observed - fitted) / stated standard error.
    [[nodiscard]] double stiffnessPull() const noexcept
    {
        return (stiffness_Nm_per_rad - fittedStiffness_Nm_per_rad) / stiffnessStdErr_Nm_per_rad;
    }
    [[nodiscard]] double dampingPull() const noexcept
    {
        return (damping_Nms_per_rad - fittedDamping_Nms_per_rad) / dampingStdErr_Nms_per_rad;
    }
};

/// The scaling test of one ring: the factor s that best maps the fitted law onto the ring's own
/// points (k_obs ~ s k_law, c_obs ~ s c_law, weighted least squares), jointly and for k and c
/// alone. s = 1 within its error when the ring's k and c scale with its K_g as Eq. 2 says.
struct RingScaleFactor
{
    std::string ring;
    double damperConstant_m3 = 0.0;
    int points = 0;
    double scale = 0.0;
    /// Its statistical error (from the points' random errors, inflated by sqrt(reduced chi^2)
    /// when that exceeds 1) with the ring-inertia uncertainty u in quadrature: k and c are both
    /// proportional to the inertia, so a 1 % inertia error moves the factor by 1 %.
    double scaleStdErr = 0.0;
    double stiffnessScale = 0.0;
    double stiffnessScaleStdErr = 0.0;
    double dampingScale = 0.0;
    double dampingScaleStdErr = 0.0;
};

/// A chi-square consistency test: chi^2 with dof degrees of freedom, its p-value (probability of
/// a chi^2 at least this large if the hypothesis holds) and the verdict at the settings'
/// significance level.
struct ConsistencyTest
{
    double chiSquare = 0.0;
    int degreesOfFreedom = 0;
    double pValue = std::numeric_limits<double>::quiet_NaN(); ///< NaN when dof = 0
    bool consistent = true;
};

/// The generator truth of a synthetic campaign for one fluid, at the fit's reference
/// temperature (shifted with the truth's own Arrhenius energy when the temperatures differ).
struct FluidTruthComparison
{
    std::vector<MaxwellMode> modes;
    double zeroShearViscosity_Pa_s = 0.0;
    double plateauModulus_Pa = 0.0;
    /// (fitted - truth) / fitted stderr per mode parameter [mu_0, lambda_0, ...]; only when the
    /// fit has as many modes as the truth, else empty.
    std::vector<double> pulls;
    double zeroShearViscosityPull = 0.0;
    double plateauModulusPull = 0.0;
};

/// The fitted law of one fluid.
struct FluidLawFit
{
    std::string fluid;
    double temperature_K = std::numeric_limits<double>::quiet_NaN(); ///< reference; NaN = unknown
    double kinematicViscosity_m2_s = 0.0; ///< nominal, of the runs (for the Newtonian line)
    double density_kg_m3 = 0.0;
    int runs = 0;
    bool ok = false;
    std::string error; ///< why no law could be fitted (ok == false)
    MaxwellFitResult fit;
    double zeroShearViscosity_Pa_s = 0.0; ///< sum mu_i
    double zeroShearViscosityStdErr_Pa_s = 0.0;
    double plateauModulus_Pa = 0.0; ///< sum mu_i / lambda_i (the law's instantaneous modulus)
    double plateauModulusStdErr_Pa = 0.0;
    std::vector<FluidFitPoint> points;
    std::vector<RingScaleFactor> rings;
    ConsistencyTest scaling; ///< hypothesis: every ring's scale factor is 1
    std::optional<FluidTruthComparison> truth;
    std::vector<std::string> warnings;
};

/// The whole fit.
struct FluidFitResult
{
    std::string campaignName;
    bool synthetic = false;
    std::string syntheticLabel;
    FluidFitSettings settings;
    std::vector<FluidLawFit> fluids; ///< in the order the fluids first occur in the campaign
    /// Hypothesis: every fitted fluid has the same plateau modulus (inverse-variance weighted
    /// mean, chi^2 with fluids - 1 degrees of freedom). Set when at least two fluids were fitted.
    std::optional<ConsistencyTest> commonModulus;
    double commonModulus_Pa = 0.0;
    double commonModulusStdErr_Pa = 0.0;

    /// At least one fluid has a fitted law.
    [[nodiscard]] bool anyFitted() const noexcept
    {
        for (const FluidLawFit &f : fluids)
            if (f.ok)
                return true;
        return false;
    }
};

/// Fits one law per fluid to the analysed runs of `result` (ok runs only). Points used: finite
/// k and c with stated standard errors > 0, not ill-conditioned, not tape-limited (unless the
/// settings include them). The ring-inertia part of the stated errors (relative u of the
/// identification, runAnalysisSettings) is one factor per ring, not independent per point: each
/// ring enters the fit with a nuisance factor of prior 1 +- u on its k and c, its points with their
/// random errors only (MaxwellFitOptions::groupScaleRelStdErr). K_g of each ring: the generator
/// truth's when the campaign has one, else the built-in catalogue's (DamperCatalogue); runs whose
/// ring is in neither are left out with a warning. A fluid whose fit fails is reported in its
/// FluidLawFit (ok = false, error). Throws InputError for invalid settings (field named).
[[nodiscard]] FluidFitResult fitFluidLaws(const Campaign &campaign, const CampaignResult &result,
                                          const FluidFitSettings &settings = {});

/// Adds the fitted laws' lines to the k and c figures of `figures` (FigureData::lawCurves, see
/// LawCurve): for every ring (and, over frequency, fluid) with points in the figure and an ok fit
/// of its fluid (over viscosity: rings with at least two fitted fluids); damping-vs-viscosity
/// figures also get each ring's Newtonian line. The laws are
/// drawn at their reference temperature. `runs` gives each run's representative frequency.
void addFluidLawCurves(std::vector<FigureData> &figures, const Campaign &campaign,
                       const std::vector<CampaignRunResult> &runs, const FluidFitResult &fit);

/// The ok laws of a fit as campaign fluid laws (Campaign::fluidLaws), in the fit's fluid order.
[[nodiscard]] std::vector<CampaignFluidLaw> campaignFluidLaws(const FluidFitResult &fit);

/// The `fit-fluid --json` document ("format": "torsionbench-fluid-fit", "version": 1); keys are
/// listed in the README (section "Fluid-law fit").
[[nodiscard]] QJsonObject fluidFitToJson(const FluidFitResult &fit);

/// p-value of a chi-square statistic: Q(dof / 2, chi2 / 2), the regularised upper incomplete
/// gamma function (Eigen's igammac). NaN for dof < 1.
[[nodiscard]] double chiSquarePValue(double chiSquare, int degreesOfFreedom);

} // namespace torsion::core
