#include <torsion/core/damper/MaxwellFluid.h>

#include "damper/DamperValidation.h"

#include <cmath>
#include <string>

namespace torsion::core {

using damper_detail::fail;
using damper_detail::number;
using damper_detail::requireFinite;
using damper_detail::requireNonNegative;
using damper_detail::requirePositive;

MaxwellFluid::MaxwellFluid(std::vector<MaxwellMode> modes) : m_modes(std::move(modes))
{
    if (m_modes.empty())
        fail("/modes", "expected at least one Maxwell mode");
    for (std::size_t i = 0; i < m_modes.size(); ++i) {
        const std::string base = "/modes/" + std::to_string(i) + "/";
        const double mu = m_modes[i].viscosity_Pa_s;
        const double lambda = m_modes[i].relaxationTime_s;
        if (!std::isfinite(mu) || !(mu > 0.0))
            fail(base + "viscosity_Pa_s",
                 "expected a finite viscosity > 0 Pa s, found " + number(mu));
        if (!std::isfinite(lambda) || lambda < 0.0)
            fail(base + "relaxation_time_s",
                 "expected a finite relaxation time >= 0 s, found " + number(lambda));
    }
}

MaxwellFluid MaxwellFluid::newtonian(double dynamicViscosity_Pa_s)
{
    requirePositive(dynamicViscosity_Pa_s, "dynamic_viscosity_Pa_s");
    return MaxwellFluid({MaxwellMode{dynamicViscosity_Pa_s, 0.0}});
}

double MaxwellFluid::zeroShearViscosity() const noexcept
{
    double sum = 0.0;
    for (const auto &mode : m_modes)
        sum += mode.viscosity_Pa_s;
    return sum;
}

std::complex<double> MaxwellFluid::complexViscosity(double omega_rad_s) const
{
    requireNonNegative(omega_rad_s, "omega_rad_s");
    double real = 0.0;
    double imag = 0.0;
    for (const auto &mode : m_modes) {
        // mu / (1 + j x) = mu (1 - j x) / (1 + x^2), x = omega lambda
        const double x = omega_rad_s * mode.relaxationTime_s;
        const double f = mode.viscosity_Pa_s / (1.0 + x * x);
        real += f;
        imag -= f * x;
    }
    return {real, imag};
}

double MaxwellFluid::dynamicViscosity(double omega_rad_s) const
{
    return complexViscosity(omega_rad_s).real();
}

double MaxwellFluid::storageModulus(double omega_rad_s) const
{
    // mu* = mu' - j G'/omega  =>  G' = -omega Im mu*, written per mode to stay exact at omega = 0.
    requireNonNegative(omega_rad_s, "omega_rad_s");
    double g = 0.0;
    for (const auto &mode : m_modes) {
        const double x = omega_rad_s * mode.relaxationTime_s;
        g += mode.viscosity_Pa_s * omega_rad_s * x / (1.0 + x * x);
    }
    return g;
}

MaxwellFluid MaxwellFluid::shifted(double shiftFactor) const
{
    requirePositive(shiftFactor, "shift_factor");
    std::vector<MaxwellMode> modes = m_modes;
    for (auto &mode : modes) {
        mode.viscosity_Pa_s *= shiftFactor;
        mode.relaxationTime_s *= shiftFactor;
    }
    return MaxwellFluid(std::move(modes));
}

DamperCoefficients damperCoefficients(const MaxwellFluid &fluid, double damperConstant_m3,
                                      double omega_rad_s)
{
    requirePositive(damperConstant_m3, "damper_constant_m3");
    requireNonNegative(omega_rad_s, "omega_rad_s");
    DamperCoefficients out;
    out.damping_Nms_per_rad = damperConstant_m3 * fluid.dynamicViscosity(omega_rad_s);
    out.stiffness_Nm_per_rad = damperConstant_m3 * fluid.storageModulus(omega_rad_s);
    return out;
}

MaxwellMode maxwellModeFromPoint(const DamperCoefficients &point, double omega_rad_s,
                                 double damperConstant_m3)
{
    requireNonNegative(point.stiffness_Nm_per_rad, "stiffness_Nm_per_rad");
    requirePositive(point.damping_Nms_per_rad, "damping_Nms_per_rad");
    requirePositive(omega_rad_s, "omega_rad_s");
    requirePositive(damperConstant_m3, "damper_constant_m3");
    // k / c = omega^2 lambda for one mode; then c = K_g mu0 / (1 + x^2) gives mu0.
    MaxwellMode mode;
    mode.relaxationTime_s =
        point.stiffness_Nm_per_rad / (point.damping_Nms_per_rad * omega_rad_s * omega_rad_s);
    const double x = omega_rad_s * mode.relaxationTime_s;
    mode.viscosity_Pa_s = point.damping_Nms_per_rad * (1.0 + x * x) / damperConstant_m3;
    requireFinite(mode.relaxationTime_s, "relaxation_time_s");
    requireFinite(mode.viscosity_Pa_s, "viscosity_Pa_s");
    return mode;
}

double arrheniusShiftFactor(double temperature_K, double referenceTemperature_K,
                            double activationEnergy_J_per_mol)
{
    requirePositive(temperature_K, "temperature_K");
    requirePositive(referenceTemperature_K, "reference_temperature_K");
    requireNonNegative(activationEnergy_J_per_mol, "activation_energy_J_per_mol");
    constexpr double gasConstant = 8.314462618; // J/(mol K)
    const double exponent = activationEnergy_J_per_mol / gasConstant *
                            (1.0 / temperature_K - 1.0 / referenceTemperature_K);
    const double a = std::exp(exponent);
    if (!std::isfinite(a) || !(a > 0.0))
        fail("temperature_K",
             "Arrhenius shift factor out of range (exponent " + number(exponent) + ")");
    return a;
}

double wlfShiftFactor(double temperature_K, double referenceTemperature_K, double c1, double c2_K)
{
    requirePositive(temperature_K, "temperature_K");
    requirePositive(referenceTemperature_K, "reference_temperature_K");
    requireFinite(c1, "c1");
    requireFinite(c2_K, "c2_K");
    const double dt = temperature_K - referenceTemperature_K;
    const double den = c2_K + dt;
    if (!(den > 0.0))
        fail("temperature_K",
             "outside the WLF range: C2 + T - T_ref = " + number(den) + " K, expected > 0");
    const double a = std::pow(10.0, -c1 * dt / den);
    if (!std::isfinite(a) || !(a > 0.0))
        fail("temperature_K", "WLF shift factor out of range");
    return a;
}

} // namespace torsion::core
