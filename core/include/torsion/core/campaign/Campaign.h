#pragma once
// Campaign (project) file v1: a named set of two-point runs, the model used for predictions, the
// analysis settings and, for synthetic campaigns, every parameter of the generator's truth.

#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/damper/MaxwellFluid.h>
#include <torsion/core/io/ImportProfile.h>

#include <QByteArray>
#include <QString>

#include <complex>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace torsion::core {

/// One run of a campaign.
struct CampaignRun
{
    std::string path; ///< run file, relative to the campaign file's folder (or absolute)
    /// How a foreign run file becomes a run: an import profile file (relative to the campaign
    /// file's folder, or absolute; JSON key "profile" as a string) or an inline profile (key
    /// "profile" as an object; wins). Neither = a native file (run CSV v1, TorsionBench MAT) or
    /// the suggested profile when it is complete (ImportProfile.h, loadRunFile).
    std::string profilePath;
    std::optional<ImportProfile> profile;
    std::string ring;                         ///< catalogue id, e.g. "No.03-L"
    std::string fluid;                        ///< catalogue id, e.g. "No.02"
    RingSeries series = RingSeries::Standard; ///< from DamperCatalogue.h
    bool included = true;                     ///< excluded runs are listed but not analysed

    /// Per-run overrides of the run file's metadata / the catalogue (unset = use the file).
    std::optional<double> ringInertia_kg_m2;
    std::optional<double> kinematicViscosity_m2_s;
    std::optional<double> temperature_K;
    std::string notes;
};

/// Order-tracking and identification settings of a campaign analysis.
struct CampaignAnalysisSettings
{
    std::vector<double> orders{4.5, 6.0, 7.5, 9.0}; ///< engine orders identified per block
    double blockRevolutions = 16.0; ///< crank revolutions per order-tracking block (even = whole
                                    ///< 4-stroke cycles)
    double overlap = 0.5;           ///< block overlap fraction, [0, 1)
    std::string window = "hann";    ///< window name understood by the order tracker
    /// Which points give a run's representative k, c and the Fig. 5 table ("near the natural
    /// frequency"): 0 = the half-power points of each order (casing amplitude >= peak / sqrt 2);
    /// > 0 = points within +-band/2 [Hz] of the frequency of each order's casing peak.
    double nearNaturalBand_Hz = 0.0;
};

/// Generator truth of one fluid.
struct FluidTruth
{
    std::string fluid;                    ///< "No.01"
    double kinematicViscosity_m2_s = 0.0; ///< nominal (catalogue, at reference temperature)
    double density_kg_m3 = 970.0;
    double referenceTemperature_K = 298.15;     ///< temperature of the nominal viscosity
    double activationEnergy_J_per_mol = 15.0e3; ///< Arrhenius flow activation energy (assumed)
    double shiftFactor = 1.0;       ///< a_T: mu0(T) = a_T rho nu, lambda(T) = a_T lambda(T_ref)
    double plateauModulus_Pa = 0.0; ///< G = mu_0 / lambda of the (single) mode, for the record
    /// Maxwell modes at the campaign temperature (already shifted): mu*(omega) = sum mu_i / (1 + j
    /// omega lambda_i) (DOMAIN.md section 3, MaxwellFluid).
    std::vector<MaxwellMode> modes;

    /// Zero-shear viscosity at the campaign temperature [Pa s] = sum mu_i.
    [[nodiscard]] double zeroShearViscosity_Pa_s() const;
};

/// Generator truth of one ring (dimensions, assumed casing, gaps, Eq. 3 damper constant).
struct RingTruth
{
    std::string ring;               ///< "No.03-L"
    double inertia_kg_m2 = 0.0;     ///< listed (Table II)
    double width_m = 0.0;           ///< b
    double outerRadius_m = 0.0;     ///< R_o
    double innerRadius_m = 0.0;     ///< R_i
    double lateralGap_m = 0.0;      ///< h_s, each side
    double outerGap_m = 0.0;        ///< h_o
    double innerGap_m = 0.0;        ///< h_i
    double damperConstant_m3 = 0.0; ///< K_g, Eq. 3 from the values above
};

/// Everything the synthetic generator used, so that an analysis can be checked against it.
/// Truth damper: k(omega) + j omega c(omega) = j omega K_g mu*(omega), i.e.
/// c = K_g Re(mu*), k = -omega K_g Im(mu*) (Eq. 2).
struct GeneratorTruth
{
    std::uint64_t seed = 1;
    double temperature_K = 333.0;
    double casingInnerWidth_m = 0.020;       ///< assumption (DOMAIN.md section 5)
    double casingInnerOuterRadius_m = 0.121; ///< assumption
    double innerGap_m = 0.0005;              ///< assumption
    std::vector<FluidTruth> fluids;
    std::vector<RingTruth> rings;

    // run-up and measuring chain
    double speedStart_rpm = 1000.0;
    double speedEnd_rpm = 3000.0;
    double duration_s = 12.0;
    double driftAmplitude_rpm = 3.0; ///< slow sinusoidal speed drift on top of the linear ramp
    double driftPeriod_s = 7.0;
    int stripesCasing = 120;
    int stripesRing = 120;
    double buttJointError = 0.2;         ///< butt-joint stripe width error, fraction of a stripe
    double stripeWidthErrorRms = 0.001;  ///< random stripe-width error, fraction of a stripe (rms)
    double edgeJitter_s = 1.0e-7;        ///< rms timing jitter of each edge
    double counterClock_Hz = 1.0e8;      ///< edge times quantised to ticks of this counter clock
    std::vector<double> synthesisOrders; ///< orders synthesised into the angle histories
    double loadFraction = 1.0;           ///< full load

    [[nodiscard]] const FluidTruth *findFluid(const std::string &id) const;
    [[nodiscard]] const RingTruth *findRing(const std::string &id) const;
    /// Truth dynamic stiffness k + j omega c [N m/rad] of ring x fluid at omega [rad/s].
    /// Throws InputError (field = id) when ring or fluid is not in the truth.
    [[nodiscard]] std::complex<double>
    damperImpedance(const std::string &ring, const std::string &fluid, double omega_rad_s) const;
};

/// A viscoelastic law of one fluid that the campaign's predictions use (typically the result of
/// fit-fluid, FluidFit.h): at `temperature_K`, mu*(omega) = sum mu_i / (1 + j omega lambda_i).
struct CampaignFluidLaw
{
    std::string fluid;          ///< catalogue id, e.g. "No.02"
    double temperature_K = 0.0; ///< where the modes hold; 0 = unknown (never shifted)
    std::vector<MaxwellMode> modes;
    /// Covariance of [mu_0, lambda_0, mu_1, ...] in SI units, row-major ((2 modes)^2 entries,
    /// MaxwellFitResult::covariance); empty = unknown (the predictions then carry no band).
    std::vector<double> covariance;

    friend bool operator==(const CampaignFluidLaw &, const CampaignFluidLaw &) = default;
};

/// A campaign: what the file holds.
struct Campaign
{
    std::string name;
    bool synthetic = false;
    std::string syntheticLabel;    ///< shown wherever synthetic data is shown
    std::string model = "default"; ///< model file (relative to the campaign) or "default"
    CampaignAnalysisSettings analysis;
    std::vector<CampaignRun> runs;
    std::optional<GeneratorTruth> truth;
    /// The figures the analysis builds (FigureSpec.h). File key "figures": absent = the paper's
    /// figures; written only when it differs from paperFigures(), so files without it round-trip
    /// byte-identically.
    std::vector<FigureSpec> figures = paperFigures();
    /// Fluid laws for the predictions (file key "fluid_laws", written only when not empty). A run
    /// whose fluid has a law gets its computed casing amplitude (Figs. 3-4) from k(omega),
    /// c(omega) of that law in its ring's K_g; the others from their representative constant
    /// k, c.
    std::vector<CampaignFluidLaw> fluidLaws;

    /// The law of `fluid`, or null.
    [[nodiscard]] const CampaignFluidLaw *fluidLaw(const std::string &fluid) const;
};

/// Reads a campaign file (JSON, "format": "torsionbench-campaign", "version": 1).
/// Throws InputError with file and JSON pointer (field "/runs/3/path") for every bad or missing
/// field, an unsupported format/version, and a run whose file does not exist.
/// Thread-safe (no shared state).
[[nodiscard]] Campaign loadCampaign(const QString &path);

/// Parses campaign JSON text. `fileForErrors` names the file in errors and resolves run paths;
/// `checkRunFiles` = false skips the existence check of run files.
[[nodiscard]] Campaign parseCampaign(const QByteArray &json, const QString &fileForErrors,
                                     bool checkRunFiles = true);

/// Serialises a campaign to indented JSON (deterministic key order and number formatting).
[[nodiscard]] QByteArray serializeCampaign(const Campaign &campaign);

/// Atomically writes the campaign (QSaveFile): on any failure the previous file is left
/// byte-identical and InputError (file = path) is thrown.
void saveCampaign(const Campaign &campaign, const QString &path);

/// K_g (Eq. 3) of a campaign's ring: the generator truth's when the campaign has one for it, else
/// the built-in catalogue's (assumed casing); nullopt for a ring in neither.
[[nodiscard]] std::optional<double> ringDamperConstant_m3(const Campaign &campaign,
                                                          const std::string &ring);

/// The campaign's shaft-line model for loadModel(): "default" (the built-in engine) as it is,
/// a model file resolved against the campaign file's folder.
[[nodiscard]] QString resolveModelPath(const QString &campaignPath, const Campaign &campaign);
/// Absolute path of a run file: `run.path` resolved against the campaign file's folder.
[[nodiscard]] QString resolveRunPath(const QString &campaignPath, const CampaignRun &run);
/// Absolute path of a run's import profile file (`run.profilePath` resolved the same way);
/// empty when the run has none.
[[nodiscard]] QString resolveProfilePath(const QString &campaignPath, const CampaignRun &run);
/// Loads a campaign's run through its profile (inline, file, or none: loadRunFile()).
/// Throws InputError. Thread-safe.
[[nodiscard]] ImportedRun loadCampaignRun(const QString &campaignPath, const CampaignRun &run);

} // namespace torsion::core
