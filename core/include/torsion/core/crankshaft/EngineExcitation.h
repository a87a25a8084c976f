#pragma once
// Engine excitation per order (DOMAIN.md section 4): gas torque from a pressure trace through
// the exact slider-crank (FFTW harmonics per half order) or from a harmonic-coefficient table,
// plus the reciprocating inertia torque, phased by the firing order.
//
// Harmonic convention: a cylinder's torque on the crank as a function of its own crank angle
// theta (0 = its firing TDC) is T(theta) = T_mean + sum_n Re{T_n e^{j n theta}}, n = 0.5, 1, ...
// A cylinder firing alpha_i after cylinder 1 sees theta_i = Omega t - alpha_i, so its
// complex amplitude at e^{j n Omega t} is T_n e^{-j n alpha_i} (phase lag n alpha_i).

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <QString>

#include <complex>
#include <span>
#include <vector>

namespace torsion::core {

/// Exact slider-crank kinematics. theta = crank angle from TDC [rad]; x = piston travel from
/// TDC [m], positive towards BDC.
struct SliderCrank
{
    double crankRadius_m = 0.0;
    double conrodLength_m = 0.0;

    /// x = r (1 - cos theta) + l (1 - sqrt(1 - lambda^2 sin^2 theta)), lambda = r / l.
    [[nodiscard]] double travel(double theta) const;
    /// dx/dtheta [m/rad] (torque per unit piston force).
    [[nodiscard]] double travelRate(double theta) const;
    /// d^2x/dtheta^2 [m/rad^2] (piston acceleration per Omega^2).
    [[nodiscard]] double travelAcceleration(double theta) const;
};

/// One engine cycle of cylinder pressure; angle 0 = firing TDC, strictly increasing, spanning
/// 720 deg (4-stroke) or 360 deg (2-stroke); absolute pressure.
struct PressureTrace
{
    std::vector<double> crankAngle_deg;
    std::vector<double> pressure_Pa;
};

/// Reads a CSV (header line optional; columns crank angle deg, pressure Pa; '#' comments).
/// Angles may start anywhere and are wrapped to [0, cycle). Throws InputError with line/column.
[[nodiscard]] PressureTrace loadPressureTrace(const QString &path, int strokes = 4);

/// Built-in synthetic full-load trace: single zone, polytropic (kappa) compression from BDC at
/// the intake pressure, Wiebe heat release x = 1 - exp(-a ((theta - theta0)/dtheta)^(m+1)),
/// polytropic expansion, instantaneous blow-down at BDC, gas exchange at intake pressure.
/// The heat released is solved so that the trace's IMEP equals `imep_Pa` exactly (the model
/// is linear in the heat). `points` samples per cycle, equally spaced from 0.
[[nodiscard]] PressureTrace syntheticPressureTrace(const EngineData &engine, double imep_Pa,
                                                   int points = 1440);

/// Indicated mean effective pressure of a trace, (closed integral p dV) / V_swept [Pa].
[[nodiscard]] double indicatedMeanPressure_Pa(const PressureTrace &trace, const EngineData &engine);

/// Harmonics of one cylinder's torque, coefficients[k] for order k * orderStep
/// (orderStep 0.5 for 4-stroke); coefficients[0] = mean torque (real).
struct TorqueHarmonics
{
    double orderStep = 0.5;
    std::vector<Complex> coefficients; ///< N m

    /// T_n for order n (0 when n is beyond the table or not a multiple of orderStep).
    [[nodiscard]] Complex at(double order) const;
};

/// Gas torque (p - p_crankcase) A dx/dtheta of one cylinder, resampled on `samples` equal
/// steps (periodic linear interpolation of the trace) and analysed with FFTW r2c.
[[nodiscard]] TorqueHarmonics gasTorqueHarmonics(const PressureTrace &trace,
                                                 const EngineData &engine, int samples = 1440);

/// Reciprocating inertia torque per Omega^2, -m x''(theta) x'(theta) [N m s^2], exact
/// slider-crank, harmonics by FFT (integer orders only). Multiply by Omega^2 [rad/s]^2.
[[nodiscard]] TorqueHarmonics inertiaTorqueHarmonics(const EngineData &engine, int samples = 1440);

/// Classical series of the same torque, truncated after lambda^2 (lambda = r/l):
/// T/(m r^2 Omega^2) = lambda/4 sin th - 1/2 sin 2th - 3 lambda/4 sin 3th - lambda^2/4 sin 4th;
/// returned as complex coefficients (orders 1..4) per Omega^2 [N m s^2].
[[nodiscard]] TorqueHarmonics inertiaTorqueSeries(const EngineData &engine);

/// Gas-torque harmonic coefficients per unit piston area and crank radius, T_n / (A r) [Pa],
/// tabulated against IMEP; linear interpolation in IMEP (linear extrapolation outside).
/// CSV columns: imep_Pa, order, cos_Pa, sin_Pa with T_n/(A r) = cos_Pa - j sin_Pa, i.e.
/// T(theta)/(A r) = sum cos_Pa cos(n theta) + sin_Pa sin(n theta).
class HarmonicCoefficientTable
{
public:
    /// Reads the CSV; throws InputError naming line and column.
    [[nodiscard]] static HarmonicCoefficientTable load(const QString &path);
    /// The built-in synthetic table (":/torsion/excitation/gas_harmonics_synthetic.csv").
    [[nodiscard]] static HarmonicCoefficientTable builtIn();
    /// Generates a table from synthetic Wiebe traces of `engine` at the given IMEPs.
    [[nodiscard]] static HarmonicCoefficientTable fromWiebe(const EngineData &engine,
                                                            const std::vector<double> &imeps_Pa,
                                                            double maxOrder = 12.0);
    /// T_n / (A r) at an IMEP [Pa] (0 for orders not in the table).
    [[nodiscard]] Complex coefficient(double order, double imep_Pa) const;
    [[nodiscard]] const std::vector<double> &imeps_Pa() const { return m_imeps; }
    [[nodiscard]] const std::vector<double> &orders() const { return m_orders; }
    /// CSV text in the load format.
    [[nodiscard]] QByteArray toCsv() const;

private:
    std::vector<double> m_imeps;   ///< ascending
    std::vector<double> m_orders;  ///< ascending
    std::vector<Complex> m_values; ///< [imep * orders + order]
};

/// The excitation of a whole engine per order and speed. Built once from the model's engine
/// data; const member functions are thread-safe.
class EngineExcitation
{
public:
    /// Throws InputError when the engine data or the excitation files are unusable.
    /// `modelDir` resolves relative file names of the excitation.
    explicit EngineExcitation(const CrankshaftModel &model, const QString &modelDir = {});

    /// One cylinder's torque harmonic T_n [N m] (gas + inertia) at a speed, in its own angle.
    [[nodiscard]] Complex cylinderTorque(double order, double speed_rpm) const;
    /// Gas part only / inertia part only [N m].
    [[nodiscard]] Complex gasTorque(double order, double speed_rpm) const;
    [[nodiscard]] Complex inertiaTorque(double order, double speed_rpm) const;
    /// Firing phase factor e^{-j n alpha_i} of cylinder number `cylinder` (1-based).
    [[nodiscard]] Complex phaseFactor(int cylinder, double order) const;
    /// Torque amplitudes on all stations [N m] (out.size() == stations); zero off cylinders.
    void stationTorques(double order, double speed_rpm, std::span<Complex> out) const;
    /// |sum_i e^{-j n alpha_i}| / z: 1 for major orders, < 1 where cylinders partly cancel.
    [[nodiscard]] double phaseSumFactor(double order) const;
    /// Highest order with data (12 for the default sampling).
    [[nodiscard]] double maxOrder() const { return m_maxOrder; }
    [[nodiscard]] const EngineData &engine() const { return m_engine; }

private:
    EngineData m_engine;
    std::vector<int> m_cylinderStation; ///< per cylinder number - 1
    std::vector<double> m_firing_rad;   ///< per cylinder number - 1
    std::vector<double> m_gasImeps;     ///< IMEP knots of m_gas
    std::vector<TorqueHarmonics> m_gas; ///< gas harmonics at each IMEP knot
    TorqueHarmonics m_inertia;          ///< per Omega^2
    double m_maxOrder = 0.0;
    int m_stations = 0;
};

} // namespace torsion::core
