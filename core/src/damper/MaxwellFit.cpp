#include <torsion/core/damper/MaxwellFit.h>

#include "damper/DamperValidation.h"

#include <torsion/core/Error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace torsion::core {

using damper_detail::fail;
using damper_detail::number;

namespace {

constexpr int kMaxModes = 6;

struct Problem
{
    std::span<const DamperObservation> obs;
    double kg = 1.0;
    std::vector<double> sigmaK; // per observation
    std::vector<double> sigmaC;
    int modes = 1;
    std::vector<double> groupU; // relative prior uncertainty of each group factor

    [[nodiscard]] int groups() const noexcept { return static_cast<int>(groupU.size()); }

    /// K_g of observation `o` (its own, else the fit's).
    [[nodiscard]] double kgOf(const DamperObservation &o) const noexcept
    {
        return o.damperConstant_m3 > 0.0 ? o.damperConstant_m3 : kg;
    }
};

// Parameters p = [ln mu_0, ln lambda_0, ln mu_1, ln lambda_1, ..., ln beta_0, ln beta_1, ...].
// Residuals (model - observed) / sigma: rows 2n (k) and 2n + 1 (c); then one prior row
// ln(beta_g) / u_g per group.
void evaluate(const Problem &pb, const Eigen::VectorXd &p, Eigen::VectorXd &res,
              Eigen::MatrixXd *jac)
{
    const auto n = static_cast<Eigen::Index>(pb.obs.size());
    const int g0 = 2 * pb.modes;
    res.resize(2 * n + pb.groups());
    if (jac)
        jac->setZero(2 * n + pb.groups(), g0 + pb.groups());
    for (Eigen::Index row = 0; row < n; ++row) {
        const auto &o = pb.obs[static_cast<std::size_t>(row)];
        const double w = o.omega_rad_s;
        const double kg = pb.kgOf(o);
        const double a = o.shiftFactor; // d ln(a mu) / d ln mu = 1: the Jacobian keeps its form
        const double beta = o.group >= 0 ? std::exp(p[g0 + o.group]) : 1.0;
        double k = 0.0;
        double c = 0.0;
        for (int i = 0; i < pb.modes; ++i) {
            const double mu = a * std::exp(p[2 * i]);
            const double lambda = a * std::exp(p[2 * i + 1]);
            const double x = w * lambda;
            const double q = 1.0 + x * x;
            const double ci = beta * kg * mu / q;
            const double ki = beta * kg * mu * w * x / q;
            c += ci;
            k += ki;
            if (jac) {
                (*jac)(2 * row, 2 * i) = ki;
                (*jac)(2 * row + 1, 2 * i) = ci;
                (*jac)(2 * row, 2 * i + 1) = beta * kg * mu * w * x * (1.0 - x * x) / (q * q);
                (*jac)(2 * row + 1, 2 * i + 1) = -2.0 * x * x * beta * kg * mu / (q * q);
            }
        }
        if (jac && o.group >= 0) { // d model / d ln beta = model
            (*jac)(2 * row, g0 + o.group) = k;
            (*jac)(2 * row + 1, g0 + o.group) = c;
        }
        const auto s = static_cast<std::size_t>(row);
        res[2 * row] = (k - o.stiffness_Nm_per_rad) / pb.sigmaK[s];
        res[2 * row + 1] = (c - o.damping_Nms_per_rad) / pb.sigmaC[s];
        if (jac) {
            jac->row(2 * row) /= pb.sigmaK[s];
            jac->row(2 * row + 1) /= pb.sigmaC[s];
        }
    }
    for (int g = 0; g < pb.groups(); ++g) {
        const auto u = pb.groupU[static_cast<std::size_t>(g)];
        res[2 * n + g] = p[g0 + g] / u;
        if (jac)
            (*jac)(2 * n + g, g0 + g) = 1.0 / u;
    }
}

// A start of the law's parameters extended by the group factors at their prior (ln beta = 0).
Eigen::VectorXd withGroups(const Problem &pb, const Eigen::VectorXd &p)
{
    Eigen::VectorXd out = Eigen::VectorXd::Zero(2 * pb.modes + pb.groups());
    out.head(2 * pb.modes) = p;
    return out;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Several modes: relaxation times log-spaced between spread / omega_max and 1 / (spread *
// omega_min), viscosities by weighted linear least squares at those fixed times (negative ones
// floored: LM on ln mu then moves them properly).
Eigen::VectorXd gridGuess(const Problem &pb, double wMin, double wMax, double spread)
{
    Eigen::VectorXd p(2 * pb.modes);
    const double lo = std::log(spread / wMax);
    const double hi = std::log(1.0 / (spread * wMin));
    const auto n = static_cast<Eigen::Index>(pb.obs.size());
    Eigen::MatrixXd a(2 * n, pb.modes);
    Eigen::VectorXd b(2 * n);
    std::vector<double> lambdas(static_cast<std::size_t>(pb.modes));
    for (int i = 0; i < pb.modes; ++i)
        lambdas[static_cast<std::size_t>(i)] =
            std::exp(pb.modes == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (pb.modes - 1));
    double cMax = 0.0;
    for (Eigen::Index row = 0; row < n; ++row) {
        const auto s = static_cast<std::size_t>(row);
        const auto &o = pb.obs[s];
        const double kgA = pb.kgOf(o) * o.shiftFactor;
        cMax = std::max(cMax, std::abs(o.damping_Nms_per_rad) / kgA);
        for (int i = 0; i < pb.modes; ++i) {
            const double x = o.omega_rad_s * o.shiftFactor * lambdas[static_cast<std::size_t>(i)];
            const double q = 1.0 + x * x;
            a(2 * row, i) = kgA * o.omega_rad_s * x / q / pb.sigmaK[s];
            a(2 * row + 1, i) = kgA / q / pb.sigmaC[s];
        }
        b[2 * row] = o.stiffness_Nm_per_rad / pb.sigmaK[s];
        b[2 * row + 1] = o.damping_Nms_per_rad / pb.sigmaC[s];
    }
    const Eigen::VectorXd mu = a.colPivHouseholderQr().solve(b);
    const double muScale = std::max(cMax, 1e-300);
    for (int i = 0; i < pb.modes; ++i) {
        const double v = std::isfinite(mu[i]) && mu[i] > 0.0 ? mu[i] : 1e-3 * muScale / pb.modes;
        p[2 * i] = std::log(std::max(v, 1e-6 * muScale));
        p[2 * i + 1] = std::log(lambdas[static_cast<std::size_t>(i)]);
    }
    return p;
}

Eigen::VectorXd initialGuess(const Problem &pb, const MaxwellFitOptions &options)
{
    Eigen::VectorXd p(2 * pb.modes);
    if (!options.initialGuess.empty()) {
        for (int i = 0; i < pb.modes; ++i) {
            const auto &g = options.initialGuess[static_cast<std::size_t>(i)];
            const std::string base = "/initial_guess/" + std::to_string(i) + "/";
            damper_detail::requirePositive(g.viscosity_Pa_s, (base + "viscosity_Pa_s").c_str());
            damper_detail::requirePositive(g.relaxationTime_s,
                                           (base + "relaxation_time_s").c_str());
            p[2 * i] = std::log(g.viscosity_Pa_s);
            p[2 * i + 1] = std::log(g.relaxationTime_s);
        }
        return p;
    }
    double wMin = pb.obs.front().omega_rad_s;
    double wMax = wMin;
    std::vector<double> logMu, logLambda, cs;
    for (const auto &o : pb.obs) {
        wMin = std::min(wMin, o.omega_rad_s);
        wMax = std::max(wMax, o.omega_rad_s);
        // Viscosity scale and single-point inversions, mapped to the reference temperature.
        cs.push_back(std::abs(o.damping_Nms_per_rad) / (pb.kgOf(o) * o.shiftFactor));
        if (o.stiffness_Nm_per_rad > 0.0 && o.damping_Nms_per_rad > 0.0) {
            const MaxwellMode m = maxwellModeFromPoint(
                {o.stiffness_Nm_per_rad, o.damping_Nms_per_rad}, o.omega_rad_s, pb.kgOf(o));
            logMu.push_back(std::log(m.viscosity_Pa_s / o.shiftFactor));
            logLambda.push_back(std::log(m.relaxationTime_s / o.shiftFactor));
        }
    }
    if (pb.modes == 1) {
        // Exact single-point inversions, combined robustly (median of the logarithms).
        if (!logMu.empty()) {
            p[0] = median(logMu);
            p[1] = median(logLambda);
        } else {
            p[0] = std::log(std::max(median(cs), 1e-300));
            p[1] = -std::log(std::sqrt(wMin * wMax));
        }
        return p;
    }
    return gridGuess(pb, wMin, wMax, 1.0);
}

struct LmState
{
    Eigen::VectorXd p;
    Eigen::VectorXd res;
    Eigen::MatrixXd jac;
    double chi2 = 0.0;
    int iterations = 0;
    bool converged = false;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling, from p0.
LmState levenbergMarquardt(const Problem &pb, Eigen::VectorXd p0, const MaxwellFitOptions &options)
{
    LmState st;
    st.p = withGroups(pb, p0);
    evaluate(pb, st.p, st.res, &st.jac);
    st.chi2 = st.res.squaredNorm();
    double damping = 1e-3;
    const auto np = static_cast<int>(st.p.size());
    for (int iter = 1; iter <= options.maxIterations; ++iter) {
        st.iterations = iter;
        const Eigen::MatrixXd a = st.jac.transpose() * st.jac;
        const Eigen::VectorXd g = st.jac.transpose() * st.res;
        // Scale-free gradient test (cosine between residual and each Jacobian column).
        const double rNorm = std::sqrt(st.chi2);
        double cosMax = 0.0;
        for (int j = 0; j < np; ++j) {
            const double colNorm = std::sqrt(a(j, j));
            if (colNorm > 0.0 && rNorm > 0.0)
                cosMax = std::max(cosMax, std::abs(g[j]) / (colNorm * rNorm));
        }
        if (st.chi2 <= 1e-28 * static_cast<double>(st.res.size()) || cosMax <= 1e-10) {
            st.converged = true;
            return st;
        }
        bool accepted = false;
        while (damping < 1e16) {
            Eigen::MatrixXd lhs = a;
            for (int j = 0; j < np; ++j)
                lhs(j, j) += damping * std::max(a(j, j), 1e-300);
            Eigen::VectorXd step = lhs.ldlt().solve(-g);
            if (!step.allFinite()) {
                damping *= 10.0;
                continue;
            }
            const double maxStep = step.cwiseAbs().maxCoeff();
            if (maxStep > 5.0) // at most a factor e^5 per parameter per iteration
                step *= 5.0 / maxStep;
            const Eigen::VectorXd trial = st.p + step;
            Eigen::VectorXd trialRes;
            evaluate(pb, trial, trialRes, nullptr);
            const double trialChi2 = trialRes.squaredNorm();
            if (std::isfinite(trialChi2) && trialChi2 < st.chi2) {
                const double decrease = st.chi2 - trialChi2;
                st.p = trial;
                evaluate(pb, st.p, st.res, &st.jac);
                st.chi2 = st.res.squaredNorm();
                damping = std::max(damping / 10.0, 1e-12);
                accepted = true;
                if (decrease <= options.tolerance * st.chi2 && maxStep <= 1e-6) {
                    st.converged = true;
                    return st;
                }
                break;
            }
            damping *= 10.0;
        }
        if (!accepted) {
            // No step reduces chi-square any more. A minimum to working precision when the
            // undamped Gauss-Newton step is negligible (the cosine test is meaningless once the
            // residuals are rounding noise); otherwise LM is stuck.
            const Eigen::VectorXd gn = a.ldlt().solve(-g);
            st.converged = gn.allFinite() && gn.cwiseAbs().maxCoeff() <= 1e-6;
            return st;
        }
    }
    return st;
}

} // namespace

double propagatedStdErr(std::span<const double> covariance, std::span<const double> gradient)
{
    const std::size_t n = gradient.size();
    if (covariance.size() != n * n)
        fail("covariance", "expected " + std::to_string(n * n) + " covariance entries for " +
                               std::to_string(n) + " parameters, found " +
                               std::to_string(covariance.size()));
    double v = 0.0;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
            v += gradient[a] * covariance[a * n + b] * gradient[b];
    return std::sqrt(std::max(v, 0.0));
}

DamperObservation toObservation(const DamperIdentification &identified) noexcept
{
    DamperObservation o;
    o.omega_rad_s = identified.omega_rad_s;
    o.stiffness_Nm_per_rad = identified.stiffness_Nm_per_rad;
    o.damping_Nms_per_rad = identified.damping_Nms_per_rad;
    o.stiffnessStdErr_Nm_per_rad = identified.stiffnessStdErr_Nm_per_rad;
    o.dampingStdErr_Nms_per_rad = identified.dampingStdErr_Nms_per_rad;
    return o;
}

namespace {

void validateFitOptions(double damperConstant_m3, const MaxwellFitOptions &options)
{
    damper_detail::requirePositive(damperConstant_m3, "damper_constant_m3");
    if (options.modes < 1 || options.modes > kMaxModes)
        fail("modes", "expected 1 to " + std::to_string(kMaxModes) + " Maxwell modes, found " +
                          std::to_string(options.modes));
    if (options.maxIterations < 1)
        fail("max_iterations", "expected at least 1 iteration");
    damper_detail::requirePositive(options.tolerance, "tolerance");
    for (std::size_t g = 0; g < options.groupScaleRelStdErr.size(); ++g)
        damper_detail::requirePositive(options.groupScaleRelStdErr[g],
                                       ("/group_scale_rel_stderr/" + std::to_string(g)).c_str());
    if (!options.initialGuess.empty() &&
        options.initialGuess.size() != static_cast<std::size_t>(options.modes))
        fail("initial_guess", "expected " + std::to_string(options.modes) +
                                  " modes in the initial guess, found " +
                                  std::to_string(options.initialGuess.size()));
}

// Checks every observation; returns whether all of them carry standard errors of k and c.
bool validateObservations(std::span<const DamperObservation> observations,
                          const MaxwellFitOptions &options)
{
    if (observations.empty())
        throw ComputationError("Maxwell fit: no observations");
    bool allSigmas = true;
    for (std::size_t i = 0; i < observations.size(); ++i) {
        const auto &o = observations[i];
        const std::string base = "/observations/" + std::to_string(i) + "/";
        damper_detail::requirePositive(o.omega_rad_s, (base + "omega_rad_s").c_str());
        damper_detail::requireFinite(o.stiffness_Nm_per_rad,
                                     (base + "stiffness_Nm_per_rad").c_str());
        damper_detail::requireFinite(o.damping_Nms_per_rad, (base + "damping_Nms_per_rad").c_str());
        damper_detail::requireNonNegative(o.stiffnessStdErr_Nm_per_rad,
                                          (base + "stiffness_stderr_Nm_per_rad").c_str());
        damper_detail::requireNonNegative(o.dampingStdErr_Nms_per_rad,
                                          (base + "damping_stderr_Nms_per_rad").c_str());
        damper_detail::requireNonNegative(o.damperConstant_m3,
                                          (base + "damper_constant_m3").c_str());
        damper_detail::requirePositive(o.shiftFactor, (base + "shift_factor").c_str());
        if (o.group < -1 || o.group >= static_cast<int>(options.groupScaleRelStdErr.size()))
            fail(base + "group", "expected -1 or a group index below " +
                                     std::to_string(options.groupScaleRelStdErr.size()) +
                                     ", found " + std::to_string(o.group));
        const bool has = o.stiffnessStdErr_Nm_per_rad > 0.0 && o.dampingStdErr_Nms_per_rad > 0.0;
        if (!has && options.weighting == FitWeighting::FromStandardErrors)
            fail(base + (o.stiffnessStdErr_Nm_per_rad > 0.0 ? "damping_stderr_Nms_per_rad"
                                                            : "stiffness_stderr_Nm_per_rad"),
                 "weighting from standard errors needs stderrs > 0 for k and c");
        allSigmas = allSigmas && has;
    }
    return allSigmas;
}

// Distinct frequencies: each gives two equations (k and c), each mode two unknowns.
void requireEnoughFrequencies(std::span<const DamperObservation> observations, int modes)
{
    std::vector<double> ws;
    for (const auto &o : observations)
        ws.push_back(o.omega_rad_s);
    std::sort(ws.begin(), ws.end());
    int distinct = 1;
    for (std::size_t i = 1; i < ws.size(); ++i)
        distinct += ws[i] > ws[i - 1] * (1.0 + 1e-9) ? 1 : 0;
    if (distinct < modes)
        throw ComputationError("Maxwell fit under-determined: " + std::to_string(modes) +
                               " modes need at least as many distinct frequencies, found " +
                               std::to_string(distinct));
}

// The residual scales sigma_k, sigma_c per observation for the chosen weighting.
void setWeights(Problem &pb, FitWeighting weighting, bool scaleByChi2)
{
    const std::span<const DamperObservation> observations = pb.obs;
    const auto nObs = static_cast<int>(observations.size());
    if (scaleByChi2) {
        double sk = 0.0, sc = 0.0;
        for (const auto &o : observations) {
            sk += o.stiffness_Nm_per_rad * o.stiffness_Nm_per_rad;
            sc += o.damping_Nms_per_rad * o.damping_Nms_per_rad;
        }
        sk = std::sqrt(sk / nObs);
        sc = std::sqrt(sc / nObs);
        if (!(sk > 0.0) || !(sc > 0.0))
            throw ComputationError("Maxwell fit: all observed k or all observed c are zero");
        if (weighting == FitWeighting::Uniform) {
            pb.sigmaK.assign(observations.size(), sk);
            pb.sigmaC.assign(observations.size(), sc);
        } else {
            for (const auto &o : observations) {
                pb.sigmaK.push_back(std::max(std::abs(o.stiffness_Nm_per_rad), 1e-9 * sk));
                pb.sigmaC.push_back(std::max(std::abs(o.damping_Nms_per_rad), 1e-9 * sc));
            }
        }
    } else {
        for (const auto &o : observations) {
            pb.sigmaK.push_back(o.stiffnessStdErr_Nm_per_rad);
            pb.sigmaC.push_back(o.dampingStdErr_Nms_per_rad);
        }
    }
}

LmState bestFit(const Problem &pb, const MaxwellFitOptions &options)
{
    LmState best = levenbergMarquardt(pb, initialGuess(pb, options), options);
    if (pb.modes > 1 && options.initialGuess.empty()) {
        // Several modes have local minima: restart from narrower and wider grids.
        double wMin = pb.obs.front().omega_rad_s, wMax = wMin;
        for (const auto &o : pb.obs) {
            wMin = std::min(wMin, o.omega_rad_s);
            wMax = std::max(wMax, o.omega_rad_s);
        }
        for (double spread : {3.0, 0.3, 10.0}) {
            LmState trial = levenbergMarquardt(pb, gridGuess(pb, wMin, wMax, spread), options);
            if (trial.p.allFinite() && std::isfinite(trial.chi2) && trial.chi2 < best.chi2)
                best = std::move(trial);
        }
    }
    return best;
}

// Parameter covariance in log space; singular normal matrix = parameters not determined.
Eigen::MatrixXd logParameterCovariance(const Eigen::MatrixXd &jac)
{
    const Eigen::MatrixXd a = jac.transpose() * jac;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
    const double eMax = eig.eigenvalues().maxCoeff();
    const double eMin = eig.eigenvalues().minCoeff();
    if (!(eMax > 0.0) || !(eMin > 1e-13 * eMax))
        throw ComputationError("Maxwell fit: the data do not determine all parameters (normal "
                               "matrix singular, eigenvalue ratio " +
                               number(eMin / eMax) +
                               "); use fewer modes or a wider frequency range");
    return eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
           eig.eigenvectors().transpose();
}

// The fitted modes and their standard errors into `result`.
// The fitted modes, longest relaxation time first (a stable presentation), their standard errors
// and the covariance in SI units: d theta = theta d ln theta, so cov_ij = theta_i theta_j
// cov(ln theta)_ij.
void storeModes(MaxwellFitResult &result, const Eigen::VectorXd &p, const Eigen::MatrixXd &logCov,
                int nModes)
{
    std::vector<int> order(static_cast<std::size_t>(nModes));
    for (int i = 0; i < nModes; ++i)
        order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(),
              [&](int l, int r) { return p[2 * l + 1] > p[2 * r + 1]; });
    const int np = 2 * nModes;
    Eigen::VectorXi index(np); // sorted parameter -> fitted parameter
    for (int j = 0; j < nModes; ++j) {
        index[2 * j] = 2 * order[static_cast<std::size_t>(j)];
        index[2 * j + 1] = 2 * order[static_cast<std::size_t>(j)] + 1;
    }
    Eigen::VectorXd theta(np);
    for (int j = 0; j < np; ++j)
        theta[j] = std::exp(p[index[j]]);
    std::vector<MaxwellMode> modes;
    result.covariance.assign(static_cast<std::size_t>(np * np), 0.0);
    for (int a = 0; a < np; ++a)
        for (int b = 0; b < np; ++b)
            result.covariance[static_cast<std::size_t>(a * np + b)] =
                theta[a] * theta[b] * logCov(index[a], index[b]);
    for (int j = 0; j < nModes; ++j) {
        modes.push_back({theta[2 * j], theta[2 * j + 1]});
        result.viscosityStdErr_Pa_s.push_back(std::sqrt(
            std::max(result.covariance[static_cast<std::size_t>(2 * j * np + 2 * j)], 0.0)));
        result.relaxationTimeStdErr_s.push_back(std::sqrt(std::max(
            result.covariance[static_cast<std::size_t>((2 * j + 1) * np + 2 * j + 1)], 0.0)));
    }
    result.fluid = MaxwellFluid(std::move(modes));
}

// Residuals of the fitted fluid at every observation and their RMS relative size.
void storeResiduals(MaxwellFitResult &result, const Problem &pb, const Eigen::VectorXd &p)
{
    double sumRel = 0.0;
    int terms = 0;
    for (const auto &o : pb.obs) {
        const MaxwellFluid atPoint =
            o.shiftFactor == 1.0 ? result.fluid : result.fluid.shifted(o.shiftFactor);
        const double beta = o.group >= 0 ? std::exp(p[2 * pb.modes + o.group]) : 1.0;
        const DamperCoefficients m = damperCoefficients(atPoint, beta * pb.kgOf(o), o.omega_rad_s);
        DamperCoefficients r{m.stiffness_Nm_per_rad - o.stiffness_Nm_per_rad,
                             m.damping_Nms_per_rad - o.damping_Nms_per_rad};
        result.residuals.push_back(r);
        if (o.stiffness_Nm_per_rad != 0.0) {
            sumRel += std::pow(r.stiffness_Nm_per_rad / o.stiffness_Nm_per_rad, 2);
            ++terms;
        }
        if (o.damping_Nms_per_rad != 0.0) {
            sumRel += std::pow(r.damping_Nms_per_rad / o.damping_Nms_per_rad, 2);
            ++terms;
        }
    }
    result.rmsRelativeResidual = terms > 0 ? std::sqrt(sumRel / terms) : 0.0;
}

} // namespace

MaxwellFitResult fitMaxwell(std::span<const DamperObservation> observations,
                            double damperConstant_m3, const MaxwellFitOptions &options)
{
    validateFitOptions(damperConstant_m3, options);
    const bool allSigmas = validateObservations(observations, options);
    requireEnoughFrequencies(observations, options.modes);

    MaxwellFitResult result;
    result.weightingUsed =
        options.weighting == FitWeighting::Automatic
            ? (allSigmas ? FitWeighting::FromStandardErrors : FitWeighting::Relative)
            : options.weighting;
    const auto nObs = static_cast<int>(observations.size());
    result.degreesOfFreedom = 2 * nObs - 2 * options.modes;
    const bool scaleByChi2 = result.weightingUsed != FitWeighting::FromStandardErrors;
    if (scaleByChi2 && result.degreesOfFreedom < 1)
        throw ComputationError("Maxwell fit under-determined: without standard errors the scatter "
                               "is estimated from the residuals, which needs more than " +
                               std::to_string(options.modes) + " distinct frequencies");

    Problem pb;
    pb.obs = observations;
    pb.kg = damperConstant_m3;
    pb.modes = options.modes;
    pb.groupU = options.groupScaleRelStdErr;
    setWeights(pb, result.weightingUsed, scaleByChi2);

    const LmState best = bestFit(pb, options);
    const Eigen::VectorXd &p = best.p;
    const double chi2 = best.chi2;
    result.iterations = best.iterations;
    result.converged = best.converged;
    if (!p.allFinite() || !std::isfinite(chi2))
        throw ComputationError("Maxwell fit did not produce finite parameters");

    Eigen::MatrixXd cov = logParameterCovariance(best.jac);
    result.chiSquare = chi2;
    result.reducedChiSquare = result.degreesOfFreedom > 0 ? chi2 / result.degreesOfFreedom : 0.0;
    if (scaleByChi2)
        result.covarianceScale = result.reducedChiSquare;
    else if (options.inflateByReducedChiSquare)
        result.covarianceScale = std::max(1.0, result.reducedChiSquare);
    cov *= result.covarianceScale;

    storeModes(result, p, cov, options.modes);
    for (int g = 0; g < pb.groups(); ++g) {
        const int j = 2 * options.modes + g;
        result.groupScale.push_back(std::exp(p[j]));
        result.groupScaleStdErr.push_back(std::exp(p[j]) * std::sqrt(std::max(cov(j, j), 0.0)));
    }
    storeResiduals(result, pb, p);
    return result;
}

} // namespace torsion::core
