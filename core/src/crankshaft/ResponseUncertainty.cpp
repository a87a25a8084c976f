#include <torsion/core/crankshaft/ResponseUncertainty.h>

#include <torsion/core/damper/MaxwellFit.h>

#include <cmath>
#include <string>

namespace torsion::core {

namespace {

/// |theta| and its derivatives d|theta|/dx = Re(conj(theta) d theta/dx) / |theta| from the
/// complex angle and its derivatives.
void setAmplitude(ResponseSensitivity &out)
{
    out.amplitude_rad = std::abs(out.angle_rad);
    if (out.amplitude_rad > 0.0) {
        out.dAmplitude_dStiffness =
            std::real(std::conj(out.angle_rad) * out.dAngle_dStiffness) / out.amplitude_rad;
        out.dAmplitude_dDamping =
            std::real(std::conj(out.angle_rad) * out.dAngle_dDamping) / out.amplitude_rad;
    } else {
        out.dAmplitude_dStiffness = out.dAmplitude_dDamping = 0.0;
    }
}

} // namespace

bool responseSensitivity(const TransferMatrixSolver &solver, double omega_rad_s,
                         const DamperCoefficients &damper,
                         std::span<const Complex> stationTorques_Nm, int station,
                         ResponseSensitivity &out)
{
    const int s = solver.damperStation();
    if (s < 0)
        return false;
    Complex angle, casing;
    if (!solver.solveAt(omega_rad_s, damper, stationTorques_Nm, station, angle, nullptr))
        return false;
    if (station == s)
        casing = angle; // the usual case: the casing's own amplitude (Figs. 3-4)
    else if (!solver.solveAt(omega_rad_s, damper, stationTorques_Nm, s, casing, nullptr))
        return false;
    // G(station, s): the response of `station` to a unit torque at the casing.
    std::vector<Complex> unit(static_cast<std::size_t>(solver.stationCount()), Complex{0.0, 0.0});
    unit[static_cast<std::size_t>(s)] = 1.0;
    Complex g;
    if (!solver.solveAt(omega_rad_s, damper, unit, station, g, nullptr))
        return false;
    const double w2i = omega_rad_s * omega_rad_s * solver.ringInertia();
    const Complex d{damper.stiffness_Nm_per_rad, omega_rad_s * damper.damping_Nms_per_rad};
    const Complex dZdD = (w2i * w2i) / ((d - w2i) * (d - w2i));
    const Complex dThetadD = -g * casing * dZdD;
    out.angle_rad = angle;
    out.dAngle_dStiffness = dThetadD;
    out.dAngle_dDamping = Complex{0.0, omega_rad_s} * dThetadD;
    setAmplitude(out);
    return true;
}

bool ringResponseSensitivity(const TransferMatrixSolver &solver, double omega_rad_s,
                             const DamperCoefficients &damper,
                             std::span<const Complex> stationTorques_Nm, ResponseSensitivity &out)
{
    ResponseSensitivity casing;
    if (!responseSensitivity(solver, omega_rad_s, damper, stationTorques_Nm, solver.damperStation(),
                             casing))
        return false;
    const double w2i = omega_rad_s * omega_rad_s * solver.ringInertia();
    const Complex d{damper.stiffness_Nm_per_rad, omega_rad_s * damper.damping_Nms_per_rad};
    const Complex follow = d / (d - w2i);
    const Complex dRingdD =
        -w2i * casing.angle_rad / ((d - w2i) * (d - w2i)) + follow * casing.dAngle_dStiffness;
    out.angle_rad = follow * casing.angle_rad;
    out.dAngle_dStiffness = dRingdD;
    out.dAngle_dDamping = Complex{0.0, omega_rad_s} * dRingdD;
    setAmplitude(out);
    return true;
}

double amplitudeStdErr(const ResponseSensitivity &s, double stiffnessStdErr, double dampingStdErr)
{
    return std::hypot(s.dAmplitude_dStiffness * stiffnessStdErr,
                      s.dAmplitude_dDamping * dampingStdErr);
}

void lawParameterDerivatives(const MaxwellFluid &fluid, double damperConstant_m3,
                             double omega_rad_s, std::vector<double> &dStiffness,
                             std::vector<double> &dDamping)
{
    dStiffness.clear();
    dDamping.clear();
    const double kg = damperConstant_m3, w = omega_rad_s;
    for (const MaxwellMode &m : fluid.modes()) {
        const double x = w * m.relaxationTime_s;
        const double q = 1.0 + x * x;
        // k_i = K mu w x / q, c_i = K mu / q with x = w lambda.
        dStiffness.push_back(kg * w * x / q);
        dDamping.push_back(kg / q);
        dStiffness.push_back(kg * m.viscosity_Pa_s * w * w * (1.0 - x * x) / (q * q));
        dDamping.push_back(-2.0 * kg * m.viscosity_Pa_s * w * x / (q * q));
    }
}

double amplitudeStdErr(const ResponseSensitivity &s, const MaxwellFluid &fluid,
                       double damperConstant_m3, double omega_rad_s,
                       std::span<const double> covariance)
{
    std::vector<double> dk, dc;
    lawParameterDerivatives(fluid, damperConstant_m3, omega_rad_s, dk, dc);
    std::vector<double> g(dk.size());
    for (std::size_t i = 0; i < g.size(); ++i)
        g[i] = s.dAmplitude_dStiffness * dk[i] + s.dAmplitude_dDamping * dc[i];
    return propagatedStdErr(covariance, g);
}

} // namespace torsion::core
