#include <torsion/core/damper/DamperIdentification.h>

#include "damper/DamperValidation.h"

#include <torsion/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace torsion::core {

using damper_detail::fail;
using damper_detail::number;
using damper_detail::requireFinite;
using damper_detail::requireNonNegative;
using damper_detail::requirePositive;

namespace {

void requireFinite(std::complex<double> value, const char *field)
{
    if (!std::isfinite(value.real()) || !std::isfinite(value.imag()))
        fail(field, "expected a finite complex amplitude, found (" + number(value.real()) + ", " +
                        number(value.imag()) + ")");
}

// theta = -arg(r), mapped to (-pi, pi] (std::arg gives (-pi, pi], so its negative can hit -pi).
double lagOf(std::complex<double> ratio)
{
    const double theta = -std::arg(ratio);
    return theta <= -std::numbers::pi ? std::numbers::pi : theta;
}

// 2x2 symmetric covariance [a b; b d].
struct Cov2
{
    double a = 0.0, b = 0.0, d = 0.0;
};

// Mahalanobis length of v under `cov`. A singular covariance (e.g. only one of the two errors
// known) falls back to |v| / sqrt(trace), i.e. the known variance spread isotropically.
double mahalanobis(double vx, double vy, const Cov2 &cov)
{
    const double trace = cov.a + cov.d;
    if (!(trace > 0.0))
        return std::numeric_limits<double>::infinity();
    const double det = cov.a * cov.d - cov.b * cov.b;
    if (det <= 1e-12 * trace * trace)
        return std::hypot(vx, vy) / std::sqrt(trace);
    const double q = (cov.d * vx * vx - 2.0 * cov.b * vx * vy + cov.a * vy * vy) / det;
    return std::sqrt(std::max(q, 0.0));
}

void appendNote(std::string &note, const std::string &text)
{
    if (!note.empty())
        note += "; ";
    note += text;
}

} // namespace

PhasorEstimate PhasorEstimate::fromComponentStdErr(std::complex<double> phasor_rad,
                                                   double componentStdErr_rad)
{
    requireFinite(phasor_rad, "phasor_rad");
    requireNonNegative(componentStdErr_rad, "component_stderr_rad");
    PhasorEstimate e;
    e.phasor_rad = phasor_rad;
    e.magnitudeStdErr_rad = componentStdErr_rad;
    const double magnitude = std::abs(phasor_rad);
    // A zero phasor has an undefined phase; ratioEstimate refuses it, so any value does here.
    e.phaseStdErr_rad = magnitude > 0.0 ? componentStdErr_rad / magnitude : 0.0;
    return e;
}

RatioEstimate ratioEstimate(const PhasorEstimate &casing, const PhasorEstimate &ring)
{
    requireFinite(casing.phasor_rad, "casing.phasor_rad");
    requireFinite(ring.phasor_rad, "ring.phasor_rad");
    requireNonNegative(casing.magnitudeStdErr_rad, "casing.magnitude_stderr_rad");
    requireNonNegative(casing.phaseStdErr_rad, "casing.phase_stderr_rad");
    requireNonNegative(ring.magnitudeStdErr_rad, "ring.magnitude_stderr_rad");
    requireNonNegative(ring.phaseStdErr_rad, "ring.phase_stderr_rad");
    const double ap = std::abs(casing.phasor_rad);
    const double ad = std::abs(ring.phasor_rad);
    if (!(ap > 0.0))
        throw ComputationError("damper identification: the casing amplitude is zero, so the "
                               "ring-to-casing ratio is undefined");
    if (!(ad > 0.0))
        throw ComputationError("damper identification: the ring amplitude is zero, so the "
                               "ring-to-casing ratio (and its phase) is undefined");
    RatioEstimate r;
    const std::complex<double> ratio = ring.phasor_rad / casing.phasor_rad;
    r.amplitudeRatio = ad / ap;
    r.phaseLag_rad = lagOf(ratio);
    // ln r = ln|Phi_d| - ln|Phi_p| + j(arg Phi_d - arg Phi_p): independent channels add variances.
    r.amplitudeRatioStdErr = r.amplitudeRatio * std::hypot(ring.magnitudeStdErr_rad / ad,
                                                           casing.magnitudeStdErr_rad / ap);
    r.phaseLagStdErr_rad = std::hypot(ring.phaseStdErr_rad, casing.phaseStdErr_rad);
    r.ratioLagCovariance_rad = 0.0;
    return r;
}

RatioEstimate ratioEstimateFromBlocks(std::span<const std::complex<double>> casing,
                                      std::span<const std::complex<double>> ring)
{
    if (casing.size() != ring.size())
        fail("ring", "expected as many ring blocks as casing blocks (" +
                         std::to_string(casing.size()) + "), found " + std::to_string(ring.size()));
    if (casing.size() < 3)
        fail("casing", "expected at least 3 blocks to estimate a scatter, found " +
                           std::to_string(casing.size()));
    const auto n = static_cast<double>(casing.size());
    std::vector<std::complex<double>> ratios;
    ratios.reserve(casing.size());
    std::complex<double> mean = 0.0;
    for (std::size_t i = 0; i < casing.size(); ++i) {
        requireFinite(casing[i], "casing");
        requireFinite(ring[i], "ring");
        if (!(std::abs(casing[i]) > 0.0))
            throw ComputationError("damper identification: casing amplitude of block " +
                                   std::to_string(i) + " is zero");
        ratios.push_back(ring[i] / casing[i]);
        mean += ratios.back();
    }
    mean /= n;
    Cov2 s; // sample covariance of (Re r_i, Im r_i)
    for (const auto &ri : ratios) {
        const std::complex<double> dv = ri - mean;
        s.a += dv.real() * dv.real();
        s.b += dv.real() * dv.imag();
        s.d += dv.imag() * dv.imag();
    }
    const double scale = 1.0 / ((n - 1.0) * n); // sample covariance / n = covariance of the mean
    s.a *= scale;
    s.b *= scale;
    s.d *= scale;

    const double m = std::abs(mean);
    if (!(m > 0.0))
        throw ComputationError("damper identification: the mean ring-to-casing ratio is zero");
    const double x = mean.real();
    const double y = mean.imag();
    // G = d(M, theta)/d(x, y) with M = |r|, theta = -atan2(y, x).
    const double g11 = x / m, g12 = y / m;
    const double g21 = y / (m * m), g22 = -x / (m * m);
    const double varM = g11 * g11 * s.a + 2.0 * g11 * g12 * s.b + g12 * g12 * s.d;
    const double varT = g21 * g21 * s.a + 2.0 * g21 * g22 * s.b + g22 * g22 * s.d;
    const double covMT = g11 * g21 * s.a + (g11 * g22 + g12 * g21) * s.b + g12 * g22 * s.d;

    RatioEstimate r;
    r.amplitudeRatio = m;
    r.phaseLag_rad = lagOf(mean);
    r.amplitudeRatioStdErr = std::sqrt(std::max(varM, 0.0));
    r.phaseLagStdErr_rad = std::sqrt(std::max(varT, 0.0));
    r.ratioLagCovariance_rad = covMT;
    return r;
}

namespace {

void validateIdentificationInputs(const RatioEstimate &ratio, double omega_rad_s,
                                  double ringInertia_kg_m2, const IdentificationOptions &options)
{
    requirePositive(omega_rad_s, "omega_rad_s");
    requirePositive(ringInertia_kg_m2, "ring_inertia_kg_m2");
    requirePositive(ratio.amplitudeRatio, "amplitude_ratio");
    requireFinite(ratio.phaseLag_rad, "phase_lag_rad");
    requireNonNegative(ratio.amplitudeRatioStdErr, "amplitude_ratio_stderr");
    requireNonNegative(ratio.phaseLagStdErr_rad, "phase_lag_stderr_rad");
    requireFinite(ratio.ratioLagCovariance_rad, "ratio_lag_covariance_rad");
    requireNonNegative(options.ringInertiaRelStdErr, "ring_inertia_rel_stderr");
    requirePositive(options.maxRelativeUncertainty, "max_relative_uncertainty");
    requireNonNegative(options.minRelativeMotion, "min_relative_motion");
    requireNonNegative(options.significanceSigmas, "significance_sigmas");
    requirePositive(options.minSnr, "min_snr");
}

// Standard errors and covariance of k and c: the sensitivities to (M, theta) applied to the
// ratio's covariance, plus the relative ring-inertia uncertainty u (k and c scale with I).
void propagateUncertainty(DamperIdentification &out, const RatioEstimate &ratio, double u)
{
    const double sM = ratio.amplitudeRatioStdErr;
    const double sT = ratio.phaseLagStdErr_rad;
    const double cMT = ratio.ratioLagCovariance_rad;
    const double k = out.stiffness_Nm_per_rad;
    const double c = out.damping_Nms_per_rad;
    auto quad = [&](double gM, double gT, double hM, double hT) {
        return gM * hM * sM * sM + (gM * hT + gT * hM) * cMT + gT * hT * sT * sT;
    };
    const double varK = quad(out.dk_dM, out.dk_dtheta, out.dk_dM, out.dk_dtheta) + k * k * u * u;
    const double varC = quad(out.dc_dM, out.dc_dtheta, out.dc_dM, out.dc_dtheta) + c * c * u * u;
    out.stiffnessStdErr_Nm_per_rad = std::sqrt(std::max(varK, 0.0));
    out.dampingStdErr_Nms_per_rad = std::sqrt(std::max(varC, 0.0));
    out.stiffnessDampingCovariance =
        quad(out.dk_dM, out.dk_dtheta, out.dc_dM, out.dc_dtheta) + k * c * u * u;
}

void requireFiniteResults(const DamperIdentification &out, double d)
{
    for (double v : {out.stiffness_Nm_per_rad, out.damping_Nms_per_rad, out.dk_dM, out.dk_dtheta,
                     out.dc_dM, out.dc_dtheta, out.stiffnessStdErr_Nm_per_rad,
                     out.dampingStdErr_Nms_per_rad, out.stiffnessDampingCovariance}) {
        if (!std::isfinite(v))
            throw ComputationError("damper identification: k, c or their sensitivities overflow "
                                   "(D = " +
                                   number(d) + "); the ring is effectively locked");
    }
}

// Conditioning flags and their note. (ux, uy) = r - 1; cs, sn = cos, sin of the phase lag.
void flagConditioning(DamperIdentification &out, const IdentificationOptions &options, double ux,
                      double uy, double cs, double sn)
{
    const RatioEstimate &ratio = out.ratio;
    const double m = ratio.amplitudeRatio;
    const double sM = ratio.amplitudeRatioStdErr;
    const double sT = ratio.phaseLagStdErr_rad;
    const double cMT = ratio.ratioLagCovariance_rad;
    const double k = out.stiffness_Nm_per_rad;
    const double c = out.damping_Nms_per_rad;
    out.uncertaintySupplied = sM > 0.0 || sT > 0.0;
    std::string &note = out.conditioningNote;
    const double thr = options.maxRelativeUncertainty;
    out.flags.stiffnessUncertaintyExceeded = out.stiffnessStdErr_Nm_per_rad > thr * std::abs(k);
    out.flags.dampingUncertaintyExceeded = out.dampingStdErr_Nms_per_rad > thr * std::abs(c);
    if (out.flags.stiffnessUncertaintyExceeded || out.flags.dampingUncertaintyExceeded) {
        out.flags.uncertaintyExceeded = true;
        const std::string which = out.flags.stiffnessUncertaintyExceeded
                                      ? (out.flags.dampingUncertaintyExceeded ? "k and c" : "k")
                                      : "c";
        appendNote(note,
                   "uncertainty of " + which + " too large: sigma_k/|k| = " +
                       number(out.stiffnessStdErr_Nm_per_rad / std::abs(k)) +
                       ", sigma_c/|c| = " + number(out.dampingStdErr_Nms_per_rad / std::abs(c)) +
                       " (threshold " + number(thr) + ")");
    }
    if (out.relativeMotion < options.minRelativeMotion) {
        out.flags.relativeMotionTooSmall = true;
        appendNote(note,
                   "ring nearly locked: relative motion |r - 1| = " + number(out.relativeMotion) +
                       " below " + number(options.minRelativeMotion));
    }
    if (out.uncertaintySupplied) {
        // Covariance of (Re r, Im r) from that of (M, theta): r = M (cos theta - j sin theta).
        const double j11 = cs, j12 = -m * sn;  // d Re r / d(M, theta)
        const double j21 = -sn, j22 = -m * cs; // d Im r / d(M, theta)
        Cov2 cr;
        cr.a = j11 * j11 * sM * sM + 2.0 * j11 * j12 * cMT + j12 * j12 * sT * sT;
        cr.b = j11 * j21 * sM * sM + (j11 * j22 + j12 * j21) * cMT + j12 * j22 * sT * sT;
        cr.d = j21 * j21 * sM * sM + 2.0 * j21 * j22 * cMT + j22 * j22 * sT * sT;
        const double distance = mahalanobis(ux, uy, cr);
        if (distance < options.significanceSigmas) {
            out.flags.relativeMotionNotSignificant = true;
            appendNote(note, "relative motion of ring and casing only " + number(distance) +
                                 " standard deviations from zero");
        }
        if (sM > m / options.minSnr || sT > 1.0 / options.minSnr) {
            out.flags.ratioNotSignificant = true;
            appendNote(note, "amplitude ratio or phase lag dominated by noise (sigma_M/M = " +
                                 number(sM / m) + ", sigma_theta = " + number(sT) + " rad)");
        }
    }
    out.illConditioned = out.flags.uncertaintyExceeded || out.flags.relativeMotionTooSmall ||
                         out.flags.relativeMotionNotSignificant || out.flags.ratioNotSignificant;
}

} // namespace

DamperIdentification identifyDamper(const RatioEstimate &ratio, double omega_rad_s,
                                    double ringInertia_kg_m2, const IdentificationOptions &options)
{
    validateIdentificationInputs(ratio, omega_rad_s, ringInertia_kg_m2, options);

    const double m = ratio.amplitudeRatio;
    const double theta = ratio.phaseLag_rad;
    const double cs = std::cos(theta);
    const double sn = std::sin(theta);
    const double aK = ringInertia_kg_m2 * omega_rad_s * omega_rad_s; // I omega^2
    const double aC = ringInertia_kg_m2 * omega_rad_s;               // I omega

    // D = |r - 1|^2 from the components of r - 1: near lock (M -> 1, theta -> 0) this keeps a
    // relative rounding error of order eps / sqrt(D) instead of eps / D for 1 - 2 M cos + M^2.
    const double ux = m * cs - 1.0;
    const double uy = -m * sn;
    const double d = ux * ux + uy * uy;
    if (!(d > 0.0) || !std::isfinite(aK / d))
        throw ComputationError("damper identification: the ring moves exactly with the casing "
                               "(D = |r - 1|^2 = " +
                               number(d) + "), so k and c cannot be identified");

    const double nk = m * m - m * cs;
    const double nc = m * sn;
    const double dD_dM = 2.0 * (m - cs);
    const double dD_dT = 2.0 * m * sn;

    DamperIdentification out;
    out.omega_rad_s = omega_rad_s;
    out.ringInertia_kg_m2 = ringInertia_kg_m2;
    out.ratio = ratio;
    out.denominator = d;
    out.relativeMotion = std::sqrt(d);
    out.stiffness_Nm_per_rad = aK * nk / d;
    out.damping_Nms_per_rad = aC * nc / d;
    out.dk_dM = aK * ((2.0 * m - cs) * d - nk * dD_dM) / (d * d);
    out.dk_dtheta = aK * (m * sn * d - nk * dD_dT) / (d * d);
    out.dc_dM = aC * (sn * d - nc * dD_dM) / (d * d);
    out.dc_dtheta = aC * (m * cs * d - nc * dD_dT) / (d * d);

    propagateUncertainty(out, ratio, options.ringInertiaRelStdErr);
    requireFiniteResults(out, d);
    flagConditioning(out, options, ux, uy, cs, sn);
    return out;
}

DamperIdentification identifyDamper(const PhasorEstimate &casing, const PhasorEstimate &ring,
                                    double omega_rad_s, double ringInertia_kg_m2,
                                    const IdentificationOptions &options)
{
    return identifyDamper(ratioEstimate(casing, ring), omega_rad_s, ringInertia_kg_m2, options);
}

std::complex<double> ringToCasingRatio(double stiffness_Nm_per_rad, double damping_Nms_per_rad,
                                       double omega_rad_s, double ringInertia_kg_m2)
{
    requireFinite(stiffness_Nm_per_rad, "stiffness_Nm_per_rad");
    requireFinite(damping_Nms_per_rad, "damping_Nms_per_rad");
    requirePositive(omega_rad_s, "omega_rad_s");
    requirePositive(ringInertia_kg_m2, "ring_inertia_kg_m2");
    const std::complex<double> z(stiffness_Nm_per_rad, omega_rad_s * damping_Nms_per_rad);
    const std::complex<double> den = z - ringInertia_kg_m2 * omega_rad_s * omega_rad_s;
    if (den == 0.0)
        throw ComputationError("ring-to-casing ratio: undamped ring resonance (c = 0 and "
                               "k = I omega^2), the ratio is infinite");
    return z / den;
}

std::complex<double> complexStiffnessFromRatio(std::complex<double> ratio, double omega_rad_s,
                                               double ringInertia_kg_m2)
{
    requireFinite(ratio, "ratio");
    requirePositive(omega_rad_s, "omega_rad_s");
    requirePositive(ringInertia_kg_m2, "ring_inertia_kg_m2");
    if (ratio == 1.0)
        throw ComputationError(
            "complex stiffness: r = 1 (ring locked to the casing), k + j omega c "
            "is unbounded");
    const std::complex<double> z =
        ringInertia_kg_m2 * omega_rad_s * omega_rad_s * ratio / (ratio - 1.0);
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
        throw ComputationError("complex stiffness: overflow, the ring is effectively locked");
    return z;
}

} // namespace torsion::core
