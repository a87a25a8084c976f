#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/Error.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace torsion::core {

void assembleUndamped(const CrankshaftModel &model, RingCoupling coupling,
                      double ringStiffness_Nm_per_rad, Eigen::MatrixXd &stiffness,
                      Eigen::VectorXd &inertia)
{
    const Eigen::Index n = static_cast<Eigen::Index>(model.stations.size());
    const int d = model.damperStation();
    const bool ringDof = d >= 0 && coupling == RingCoupling::Spring;
    const Eigen::Index dofs = n + (ringDof ? 1 : 0);
    stiffness = Eigen::MatrixXd::Zero(dofs, dofs);
    inertia = Eigen::VectorXd::Zero(dofs);
    for (Eigen::Index i = 0; i < n; ++i)
        inertia(i) = model.stations[static_cast<size_t>(i)].inertia_kg_m2;
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        const double k = model.shafts[static_cast<size_t>(i)].stiffness_Nm_per_rad;
        stiffness(i, i) += k;
        stiffness(i + 1, i + 1) += k;
        stiffness(i, i + 1) -= k;
        stiffness(i + 1, i) -= k;
    }
    if (d < 0)
        return;
    const double ring = model.damper->ringInertia_kg_m2;
    if (coupling == RingCoupling::Locked) {
        inertia(d) += ring;
    } else if (ringDof) {
        const double k = ringStiffness_Nm_per_rad;
        inertia(n) = ring;
        stiffness(d, d) += k;
        stiffness(n, n) += k;
        stiffness(d, n) -= k;
        stiffness(n, d) -= k;
    }
}

ModalResult computeModes(const CrankshaftModel &model, RingCoupling coupling,
                         double damperOmega_rad_s)
{
    double ringK = 0.0;
    if (model.damper)
        ringK = model.damper->coefficients(damperOmega_rad_s).stiffness_Nm_per_rad;
    Eigen::MatrixXd k;
    Eigen::VectorXd j;
    assembleUndamped(model, coupling, ringK, k, j);

    // K x = w^2 J x with J diagonal positive: B = J is SPD, as the solver requires.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        k, j.asDiagonal().toDenseMatrix());
    if (solver.info() != Eigen::Success)
        throw ComputationError("free vibration: the generalized eigensolver did not converge");

    ModalResult r;
    const Eigen::Index dofs = j.size();
    const double highest = std::max(solver.eigenvalues().maxCoeff(), 0.0);
    r.shapes.resize(dofs, dofs);
    for (Eigen::Index m = 0; m < dofs; ++m) {
        double lambda = solver.eigenvalues()(m);
        // Rigid-body (and free ring with k = 0) modes come out as +-1e-12 of the largest.
        if (std::abs(lambda) <= 1e-10 * highest)
            lambda = 0.0;
        if (lambda < 0.0)
            throw ComputationError("free vibration: negative eigenvalue (stiffness not "
                                   "positive semi-definite)");
        r.naturalFrequencies_Hz.push_back(std::sqrt(lambda) / (2.0 * std::numbers::pi));
        Eigen::VectorXd x = solver.eigenvectors().col(m);
        Eigen::Index at = 0;
        const double peak = x.cwiseAbs().maxCoeff();
        for (Eigen::Index i = 0; i < dofs; ++i)
            if (std::abs(x(i)) >= peak * (1.0 - 1e-9)) {
                at = i;
                break;
            }
        x /= x(at); // largest entry becomes +1
        r.shapes.col(m) = x;
    }
    for (const Station &s : model.stations)
        r.dofNames.push_back(s.name);
    if (model.damper && coupling == RingCoupling::Spring)
        r.dofNames.emplace_back("damper ring");
    return r;
}

std::vector<double> naturalFrequenciesIterated(const CrankshaftModel &model)
{
    ModalResult first = computeModes(model, RingCoupling::Spring, 0.0);
    if (!model.damper || !model.damper->law)
        return first.naturalFrequencies_Hz;
    std::vector<double> out;
    const size_t modes = first.naturalFrequencies_Hz.size();
    for (size_t m = 0; m < modes; ++m) {
        double f = first.naturalFrequencies_Hz[m];
        // A free ring (k(0) = 0) starts at 0 Hz: start its iteration at the locked-ring
        // fundamental instead, where k(omega) of a viscoelastic fluid is no longer ~0.
        if (f == 0.0 && m > 0) {
            const ModalResult locked = computeModes(model, RingCoupling::Locked);
            f = locked.naturalFrequencies_Hz.size() > 1 ? locked.naturalFrequencies_Hz[1] : 1.0;
        }
        if (m == 0) {
            out.push_back(f); // free-free rigid-body mode: stays 0
            continue;
        }
        bool converged = false;
        for (int it = 0; it < 100; ++it) {
            const double next =
                computeModes(model, RingCoupling::Spring, 2.0 * std::numbers::pi * f)
                    .naturalFrequencies_Hz[m];
            const double change = std::abs(next - f);
            f = next;
            if (change <= 1e-9 * std::max(f, 1e-12)) {
                converged = true;
                break;
            }
        }
        if (!converged)
            throw ComputationError("natural frequency " + std::to_string(m) +
                                   ": k(omega) iteration did not converge in 100 steps");
        out.push_back(f);
    }
    return out;
}

ModalResult computeModesIterated(const CrankshaftModel &model)
{
    ModalResult modes = computeModes(model, RingCoupling::Spring, 0.0);
    if (!model.damper || !model.damper->law)
        return modes;
    const std::vector<double> f = naturalFrequenciesIterated(model);
    for (size_t m = 0; m < f.size(); ++m) {
        const auto column = static_cast<Eigen::Index>(m);
        const ModalResult at =
            computeModes(model, RingCoupling::Spring, 2.0 * std::numbers::pi * f[m]);
        modes.naturalFrequencies_Hz[m] = f[m];
        modes.shapes.col(column) = at.shapes.col(column);
    }
    return modes;
}

DampedModalResult computeDampedModes(const CrankshaftModel &model, double damperOmega_rad_s)
{
    const double w = damperOmega_rad_s;
    DamperCoefficients dc;
    if (model.damper)
        dc = model.damper->coefficients(w);
    Eigen::MatrixXd k;
    Eigen::VectorXd j;
    assembleUndamped(model, RingCoupling::Spring, dc.stiffness_Nm_per_rad, k, j);
    const Eigen::Index n = j.size();
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
    auto couple = [&](Eigen::Index a, Eigen::Index b, double value) {
        c(a, a) += value;
        c(b, b) += value;
        c(a, b) -= value;
        c(b, a) -= value;
    };
    for (size_t i = 0; i < model.stations.size(); ++i)
        c(Eigen::Index(i), Eigen::Index(i)) += model.stations[i].damping_Nms_per_rad;
    for (size_t i = 0; i + 1 < model.stations.size(); ++i) {
        const Shaft &s = model.shafts[i];
        double value = s.damping_Nms_per_rad;
        if (s.lossFactor > 0.0) {
            if (!(w > 0.0))
                throw ComputationError("damped modes: shaft loss factors need the frequency "
                                       "(damperOmega_rad_s > 0) for their equivalent damping");
            value += s.lossFactor * s.stiffness_Nm_per_rad / w;
        }
        couple(Eigen::Index(i), Eigen::Index(i + 1), value);
    }
    const int d = model.damperStation();
    if (d >= 0)
        couple(d, n - 1, dc.damping_Nms_per_rad);

    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    const Eigen::VectorXd jinv = j.cwiseInverse();
    a.topRightCorner(n, n).setIdentity();
    a.bottomLeftCorner(n, n) = -(jinv.asDiagonal() * k);
    a.bottomRightCorner(n, n) = -(jinv.asDiagonal() * c);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
    if (solver.info() != Eigen::Success)
        throw ComputationError("damped modes: the eigensolver did not converge");
    DampedModalResult r;
    r.damperOmega_rad_s = w;
    const Eigen::VectorXcd lambda = solver.eigenvalues();
    const double scale = lambda.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
        const std::complex<double> l = lambda(i);
        const double mag = std::abs(l);
        if (mag <= 1e-9 * scale)
            continue; // rigid body (and a free ring without stiffness and damping)
        if (std::abs(l.imag()) <= 1e-9 * mag) {
            r.overdampedRates_per_s.push_back(-l.real());
        } else if (l.imag() > 0.0) {
            r.modes.push_back({l.imag() / (2.0 * std::numbers::pi), mag / (2.0 * std::numbers::pi),
                               -l.real() / mag});
        }
    }
    std::sort(r.modes.begin(), r.modes.end(), [](const DampedMode &x, const DampedMode &y) {
        return x.frequency_Hz < y.frequency_Hz;
    });
    std::sort(r.overdampedRates_per_s.begin(), r.overdampedRates_per_s.end());
    return r;
}

} // namespace torsion::core
