#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/Error.h>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

namespace torsion::core {

namespace {

constexpr Complex kJ{0.0, 1.0};

void checkTorques(std::span<const Complex> torques, size_t stations)
{
    if (torques.size() != stations)
        throw InputError(InputLocation{}, "forced response: expected " + std::to_string(stations) +
                                              " station torques, found " +
                                              std::to_string(torques.size()));
}

void checkOmega(double omega)
{
    if (!(omega > 0.0) || !std::isfinite(omega))
        throw InputError(InputLocation{}, "forced response: expected an angular frequency > 0");
}

} // namespace

TransferMatrixSolver::TransferMatrixSolver(const CrankshaftModel &model)
{
    validateModel(model);
    for (const Station &s : model.stations) {
        m_inertia.push_back(s.inertia_kg_m2);
        m_absDamping.push_back(s.damping_Nms_per_rad);
    }
    for (const Shaft &s : model.shafts) {
        m_stiffness.push_back(s.stiffness_Nm_per_rad);
        m_relDamping.push_back(s.damping_Nms_per_rad);
        m_lossFactor.push_back(s.lossFactor);
    }
    m_damperStation = model.damperStation();
    if (model.damper) {
        m_damper = *model.damper;
        m_ringInertia = m_damper.ringInertia_kg_m2;
    }
}

void TransferMatrixSolver::setDamperLaw(DamperLaw law)
{
    m_damper.law = std::move(law);
}

DamperCoefficients TransferMatrixSolver::damperCoefficients(double omega_rad_s) const
{
    return m_damperStation >= 0 ? m_damper.coefficients(omega_rad_s) : DamperCoefficients{};
}

// One forward sweep of the Holzer chain with two state vectors at once: the homogeneous one
// (theta_0 = 1, no external torque) and the particular one (theta_0 = 0, all torques). Free ends
// give T_left(0) = 0 and T_right(n-1) = a theta_0 + b = 0, so theta_0 = -b / a. The station
// angles are then theta_i = h_i theta_0 + p_i; for the fast path only the wanted station's
// h, p are kept (no storage), the full solution runs a second pass with the true theta_0.
template <bool Full>
bool TransferMatrixSolver::run(double omega, const DamperCoefficients &damper,
                               std::span<const Complex> torques, int station, Complex *angle,
                               Complex *ring, ForcedSolution *full) const
{
    const size_t n = m_inertia.size();
    const double w2 = omega * omega;
    Complex ringFactor{0.0, 0.0}; // theta_ring / theta_casing
    Complex zRing{0.0, 0.0};
    if (m_damperStation >= 0) {
        const Complex kd{damper.stiffness_Nm_per_rad, omega * damper.damping_Nms_per_rad};
        const Complex den = kd - w2 * m_ringInertia;
        if (den == Complex{0.0, 0.0})
            return false;
        ringFactor = kd / den;
        zRing = -w2 * m_ringInertia * ringFactor;
    }
    Complex hTheta{1.0, 0.0}, hT{0.0, 0.0}, pTheta{0.0, 0.0}, pT{0.0, 0.0};
    Complex hAt{0.0, 0.0}, pAt{0.0, 0.0};
    for (size_t i = 0; i < n; ++i) {
        if (static_cast<int>(i) == station) {
            hAt = hTheta;
            pAt = pTheta;
        }
        Complex z{-w2 * m_inertia[i], omega * m_absDamping[i]};
        if (static_cast<int>(i) == m_damperStation)
            z += zRing;
        hT += z * hTheta;
        pT += z * pTheta - torques[i];
        if (i + 1 < n) {
            const Complex flex = 1.0 / Complex{m_stiffness[i], m_stiffness[i] * m_lossFactor[i] +
                                                                   omega * m_relDamping[i]};
            hTheta += hT * flex;
            pTheta += pT * flex;
        }
    }
    if (hT == Complex{0.0, 0.0})
        return false;
    const Complex theta0 = -pT / hT;
    if (!std::isfinite(theta0.real()) || !std::isfinite(theta0.imag()))
        return false;
    if constexpr (!Full) {
        *angle = hAt * theta0 + pAt;
        if (ring)
            *ring = m_damperStation >= 0 ? ringFactor * (*angle) : Complex{};
        (void)full;
        return true;
    } else {
        (void)angle;
        (void)ring;
        full->stations_rad.assign(n, Complex{});
        full->shaftTorques_Nm.assign(n - 1, Complex{});
        Complex theta = theta0, t{0.0, 0.0};
        for (size_t i = 0; i < n; ++i) {
            full->stations_rad[i] = theta;
            Complex z{-w2 * m_inertia[i], omega * m_absDamping[i]};
            if (static_cast<int>(i) == m_damperStation)
                z += zRing;
            t += z * theta - torques[i];
            if (i + 1 < n) {
                full->shaftTorques_Nm[i] = t;
                theta += t / Complex{m_stiffness[i],
                                     m_stiffness[i] * m_lossFactor[i] + omega * m_relDamping[i]};
            }
        }
        full->ring_rad = m_damperStation >= 0
                             ? ringFactor * full->stations_rad[static_cast<size_t>(m_damperStation)]
                             : Complex{};
        return true;
    }
}

ForcedSolution TransferMatrixSolver::solve(double omega_rad_s,
                                           std::span<const Complex> stationTorques_Nm) const
{
    checkOmega(omega_rad_s);
    checkTorques(stationTorques_Nm, m_inertia.size());
    ForcedSolution s;
    if (!run<true>(omega_rad_s, damperCoefficients(omega_rad_s), stationTorques_Nm, -1, nullptr,
                   nullptr, &s))
        throw ComputationError("forced response: the chain is singular at " +
                               std::to_string(omega_rad_s / (2.0 * std::numbers::pi)) +
                               " Hz (undamped resonance)");
    return s;
}

bool TransferMatrixSolver::solveAt(double omega_rad_s, const DamperCoefficients &damper,
                                   std::span<const Complex> stationTorques_Nm, int station,
                                   Complex &angle, Complex *ring) const
{
    return run<false>(omega_rad_s, damper, stationTorques_Nm, station, &angle, ring, nullptr);
}

Complex TransferMatrixSolver::receptance(double omega_rad_s, int inputStation, int outputDof) const
{
    const int n = stationCount();
    if (inputStation < 0 || inputStation >= n)
        throw InputError(InputLocation{}, "receptance: input station out of range");
    if (outputDof < 0 || outputDof > n || (outputDof == n && !hasRing()))
        throw InputError(InputLocation{}, "receptance: output degree of freedom out of range");
    std::vector<Complex> torques(static_cast<size_t>(n), Complex{});
    torques[static_cast<size_t>(inputStation)] = 1.0;
    const ForcedSolution s = solve(omega_rad_s, torques);
    return outputDof == n ? s.ring_rad : s.stations_rad[static_cast<size_t>(outputDof)];
}

ForcedSolution solveDynamicStiffness(const CrankshaftModel &model, double omega_rad_s,
                                     std::span<const Complex> stationTorques_Nm,
                                     const DamperCoefficients *damper)
{
    checkOmega(omega_rad_s);
    const Eigen::Index n = static_cast<Eigen::Index>(model.stations.size());
    checkTorques(stationTorques_Nm, model.stations.size());
    const int d = model.damperStation();
    const Eigen::Index dofs = n + (d >= 0 ? 1 : 0);
    const double w = omega_rad_s;
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(dofs, dofs);
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(dofs);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Station &s = model.stations[static_cast<size_t>(i)];
        a(i, i) += -w * w * s.inertia_kg_m2 + kJ * w * s.damping_Nms_per_rad;
        rhs(i) = stationTorques_Nm[static_cast<size_t>(i)];
    }
    auto couple = [&](Eigen::Index i, Eigen::Index k, Complex stiffness) {
        a(i, i) += stiffness;
        a(k, k) += stiffness;
        a(i, k) -= stiffness;
        a(k, i) -= stiffness;
    };
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        const Shaft &s = model.shafts[static_cast<size_t>(i)];
        couple(i, i + 1,
               Complex{s.stiffness_Nm_per_rad,
                       s.stiffness_Nm_per_rad * s.lossFactor + w * s.damping_Nms_per_rad});
    }
    if (d >= 0) {
        const DamperCoefficients c = damper ? *damper : model.damper->coefficients(w);
        a(n, n) += -w * w * model.damper->ringInertia_kg_m2;
        couple(d, n, Complex{c.stiffness_Nm_per_rad, w * c.damping_Nms_per_rad});
    }
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
    const Eigen::VectorXcd x = lu.solve(rhs);
    if (!x.allFinite())
        throw ComputationError("dynamic stiffness solve: singular system");
    ForcedSolution s;
    for (Eigen::Index i = 0; i < n; ++i)
        s.stations_rad.push_back(x(i));
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        const Shaft &sh = model.shafts[static_cast<size_t>(i)];
        const Complex ks{sh.stiffness_Nm_per_rad,
                         sh.stiffness_Nm_per_rad * sh.lossFactor + w * sh.damping_Nms_per_rad};
        s.shaftTorques_Nm.push_back(ks * (x(i + 1) - x(i)));
    }
    if (d >= 0)
        s.ring_rad = x(n);
    return s;
}

double inputPower_W(const ForcedSolution &solution, double omega_rad_s,
                    std::span<const Complex> stationTorques_Nm)
{
    double p = 0.0;
    for (size_t i = 0; i < solution.stations_rad.size() && i < stationTorques_Nm.size(); ++i)
        p += 0.5 * std::real(stationTorques_Nm[i] *
                             std::conj(kJ * omega_rad_s * solution.stations_rad[i]));
    return p;
}

double dissipatedPower_W(const CrankshaftModel &model, const ForcedSolution &solution,
                         double omega_rad_s, const DamperCoefficients *damper)
{
    const double w = omega_rad_s;
    double p = 0.0;
    for (size_t i = 0; i < model.stations.size(); ++i)
        p += 0.5 * w * w * model.stations[i].damping_Nms_per_rad *
             std::norm(solution.stations_rad[i]);
    for (size_t i = 0; i + 1 < model.stations.size(); ++i) {
        const Shaft &s = model.shafts[i];
        const double cEff = s.damping_Nms_per_rad + s.lossFactor * s.stiffness_Nm_per_rad / w;
        p +=
            0.5 * w * w * cEff * std::norm(solution.stations_rad[i + 1] - solution.stations_rad[i]);
    }
    const int d = model.damperStation();
    if (d >= 0) {
        const DamperCoefficients c = damper ? *damper : model.damper->coefficients(w);
        p += damperPower_W(w, c.damping_Nms_per_rad, solution.ring_rad,
                           solution.stations_rad[static_cast<size_t>(d)]);
    }
    return p;
}

double nominalShearStress_Pa(double torque_Nm, double diameter_m)
{
    if (!(diameter_m > 0.0))
        return 0.0;
    return 16.0 * std::abs(torque_Nm) / (std::numbers::pi * diameter_m * diameter_m * diameter_m);
}

} // namespace torsion::core
