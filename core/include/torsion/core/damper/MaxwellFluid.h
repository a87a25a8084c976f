#pragma once
// Viscoelastic silicone-oil models: generalised Maxwell fluid, the damper coefficients it gives in
// a damper of constant K_g, and temperature shift factors (DOMAIN.md section 3).
//
// Sign convention (Eq. 2): complex viscosity mu*(omega) = mu'(omega) - j G'(omega) / omega, with
// the damper's complex damping coefficient C* = K_g mu* = c - j k / omega, hence
//   c(omega) = K_g mu'(omega)    [N m s/rad],     k(omega) = K_g G'(omega)    [N m/rad].
// Generalised Maxwell: mu*(omega) = sum_i mu_i / (1 + j omega lambda_i), so per mode
//   mu'_i = mu_i / (1 + (omega lambda_i)^2),  G'_i = mu_i omega^2 lambda_i / (1 + (omega
//   lambda_i)^2).
// Limits: omega -> 0 gives c -> K_g sum mu_i and k -> 0; at omega lambda = 1 (one mode) c =
// k/omega.

#include <torsion/core/damper/DamperGeometry.h>

#include <complex>
#include <vector>

namespace torsion::core {

/// One Maxwell element: a dashpot of viscosity mu_i in series with a spring mu_i / lambda_i.
struct MaxwellMode
{
    double viscosity_Pa_s = 0.0;   ///< mu_i, the mode's share of the zero-shear viscosity [Pa s]
    double relaxationTime_s = 0.0; ///< lambda_i [s]; 0 = purely viscous (Newtonian) element

    friend bool operator==(const MaxwellMode &, const MaxwellMode &) = default;
};

/// k and c of the damper at one angular frequency.
struct DamperCoefficients
{
    double stiffness_Nm_per_rad = 0.0; ///< k [N m/rad]
    double damping_Nms_per_rad = 0.0;  ///< c [N m s/rad]
};

/// A generalised Maxwell fluid (value type, immutable, thread-safe to share).
class MaxwellFluid
{
public:
    /// Throws InputError (field "/modes/<i>/...") unless there is at least one mode, every
    /// viscosity is > 0 and every relaxation time >= 0, all finite.
    explicit MaxwellFluid(std::vector<MaxwellMode> modes);

    /// A Newtonian fluid of dynamic viscosity mu = rho nu (one mode with lambda = 0).
    [[nodiscard]] static MaxwellFluid newtonian(double dynamicViscosity_Pa_s);

    [[nodiscard]] const std::vector<MaxwellMode> &modes() const noexcept { return m_modes; }

    /// mu_0 = sum mu_i [Pa s].
    [[nodiscard]] double zeroShearViscosity() const noexcept;

    /// mu*(omega) = mu' - j G'/omega [Pa s]. omega in rad/s, >= 0 (InputError otherwise).
    [[nodiscard]] std::complex<double> complexViscosity(double omega_rad_s) const;
    /// mu'(omega) [Pa s].
    [[nodiscard]] double dynamicViscosity(double omega_rad_s) const;
    /// G'(omega) [Pa].
    [[nodiscard]] double storageModulus(double omega_rad_s) const;

    /// Time-temperature superposition with shift factor a_T (> 0): mu_i -> a_T mu_i and
    /// lambda_i -> a_T lambda_i (the vertical density/temperature factor rho T / rho_0 T_0 is
    /// neglected, a few % over 300-400 K). See arrheniusShiftFactor / wlfShiftFactor.
    [[nodiscard]] MaxwellFluid shifted(double shiftFactor) const;

private:
    std::vector<MaxwellMode> m_modes;
};

/// c(omega) = K_g mu'(omega), k(omega) = K_g G'(omega) of a damper of constant K_g [m^3]
/// (see damperConstant). Throws InputError for K_g <= 0 or omega < 0.
[[nodiscard]] DamperCoefficients damperCoefficients(const MaxwellFluid &fluid,
                                                    double damperConstant_m3, double omega_rad_s);

/// The single Maxwell mode that reproduces one identified point exactly:
///   lambda = k / (c omega^2),  mu_0 = c (1 + (omega lambda)^2) / K_g.
/// Throws InputError unless k >= 0, c > 0, omega > 0, K_g > 0 (all finite).
[[nodiscard]] MaxwellMode maxwellModeFromPoint(const DamperCoefficients &point, double omega_rad_s,
                                               double damperConstant_m3);

/// Arrhenius shift factor a_T = exp(E_a / R (1/T - 1/T_ref)), R = 8.314462618 J/(mol K).
/// For dimethyl silicone (PDMS) a flow activation energy of about 15 kJ/mol is a typical value
/// (an *assumption*, not from the paper): viscosity falls by roughly 1.6 % per K near 333 K.
/// Throws InputError unless T, T_ref > 0 and E_a >= 0, all finite.
[[nodiscard]] double arrheniusShiftFactor(double temperature_K, double referenceTemperature_K,
                                          double activationEnergy_J_per_mol);

/// Default flow activation energy of dimethyl silicone used by callers (*assumption*) [J/mol].
inline constexpr double kSiliconeActivationEnergy_J_per_mol = 15.0e3;

/// WLF shift factor log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref).
/// Throws InputError for non-finite input or when C2 + T - T_ref <= 0 (outside the WLF range).
[[nodiscard]] double wlfShiftFactor(double temperature_K, double referenceTemperature_K, double c1,
                                    double c2_K);

} // namespace torsion::core
