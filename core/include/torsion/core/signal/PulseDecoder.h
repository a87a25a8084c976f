#pragma once
// Pulses -> angle: decodes the edge time stamps of an N-stripe zebra tape into an AngleTrack,
// with stripe-geometry correction and repair of missing / extra edges (DOMAIN.md section 2).
//
// Model: the tape has N stripes (N edges, i.e. N intervals, per revolution; "pulses per rev").
// Stripe s spans the angle [A_s, A_s + w_s) with sum w_s = 2 pi. Stripe 0 is the butt-joint
// stripe (the one of odd width); A_0 = 0 is the angle origin. Edge k of the record is at the
// time the part reaches A_{s(k)} + 2 pi r(k).
//
// Algorithm (all O(number of edges)):
//  1. Local expectation of every interval: the mean of the two intervals either side; where
//     the ratio to it is not clearly normal, or next to an odd interval, the median of the three
//     either side (robust to the joint and a bad edge nearby). q_i = dt_i / expectation; an
//     interval is "odd" when |q - 1| > oddIntervalThreshold.
//  2. Butt joint: per residue class (interval index mod N) the median of q over up to 64
//     revolutions spread over the record; the class whose median deviates most from 1 is the
//     joint if that deviation exceeds 0.03 and 8 times the typical deviation of the other
//     classes; q_joint is that median. It is found again on the repaired train (up to 256
//     revolutions), which fixes the revolution phase (which edge is stripe 0) independently of
//     where the record starts; a joint wider than the odd threshold must then sit exactly every
//     N intervals, else ComputationError (the edge count between joints is wrong). No joint
//     found: stripe 0 is the first edge's stripe and a warning says so.
//  3. Every other odd interval is explained, in time order, as
//       - a missing edge (q ~ 2, or q ~ 1 + q_joint next to the joint): an edge is inserted at
//         the time that splits the interval in the ratio of the two stripe widths (a warning);
//       - an extra edge (two consecutive short intervals whose sum is ~ one stripe): the spurious
//         edge is removed (a warning);
//       - otherwise the train cannot be repaired: ComputationError naming the edge index and time.
//     Repairs are refused (ComputationError) when more than maxRepairFraction of the edges would
//     need one: such a signal is not a tape signal with a few glitches.
//  4. Stripe widths (StripeCorrection::Local, the default; "local" in stripe order: only the
//     stripe-to-stripe part of the pattern is taken as tape error). Every interval is divided
//     by the interval a constant-acceleration timing model through three consecutive
//     revolution marks predicts, and the ratios are averaged per stripe over an even number of
//     revolutions (half orders alternate in sign and cancel). That pattern holds the tape errors
//     AND the revolution-synchronous (integer-order) vibration, which no single tape can tell
//     apart. It is split over stripe orders k (DFT over the N stripes): orders k <= P (the
//     "protected" band, default max(24, N/4), at most N/2 - 2) are left alone, so integer-order
//     vibration up to P is never absorbed into the geometry, even in a steady run; above P only
//     tape errors remain and are corrected. The joint is one stripe's width: a delta whose
//     spectrum is flat, so its size is estimated from the orders above P and it is removed in
//     full (all orders). What stays uncorrected is the part of random stripe errors in the
//     band k <= P: it affects integer orders only; its size is estimated and reported
//     (stripeWidthStd, tapeGeometryStdErr_rad and a warning).
//     StripeCorrection::PerRevolution uses the averaged pattern at all orders: it corrects all
//     stripe errors but ALSO removes the integer-order vibration averaged over the record; use
//     it on a calibration record (motored / coast-down) and pass the result as `geometry` to
//     decode the measurement. StripeCorrection::None assumes equal stripes (the joint still
//     sets the phase and its width).
//  5. theta at every edge = cumulated stripe widths.
// Thread-safety: pure functions.

#include <torsion/core/signal/AngleTrack.h>

#include <optional>
#include <span>
#include <vector>

namespace torsion::core {

/// How stripe widths are estimated.
enum class StripeCorrection { None, Local, PerRevolution };

/// The angular geometry of a tape: width of each stripe, stripe 0 = butt joint.
struct StripeGeometry
{
    std::vector<double> width_rad; ///< N widths [rad], sum = 2 pi
};

struct PulseDecoderOptions
{
    int stripesPerRevolution = 0; ///< N (metadata pulses_per_rev_<channel>); required, >= 4
    StripeCorrection correction = StripeCorrection::Local;
    /// Use this geometry instead of estimating one (e.g. from a calibration record). Its size
    /// must equal stripesPerRevolution; the joint is still used to find stripe 0.
    std::optional<StripeGeometry> geometry;
    /// An interval whose ratio to the local expectation differs from 1 by more than this is
    /// "odd" (joint, missing or extra edge). Stripe-width errors must stay well below it.
    double oddIntervalThreshold = 0.25;
    /// StripeCorrection::Local: highest stripe order left alone (vibration band); 0 = automatic
    /// max(24, N/4), capped at N/2 - 2. Must cover the highest integer order analysed.
    int protectedOrder = 0;
    /// Refuse to repair when more than this fraction of the edges would need a repair.
    double maxRepairFraction = 0.001;
    /// Minimum number of complete revolutions for geometry estimation (fewer: ComputationError
    /// unless correction == None or geometry is given).
    int minRevolutions = 8;
};

/// What was found in the pulse train.
struct PulseDecodeResult
{
    AngleTrack track;        ///< one sample per (repaired) edge; warnings collected here
    StripeGeometry geometry; ///< estimated (or given) widths, stripe 0 = joint
    bool jointFound = false; ///< false: stripe 0 is the first edge's stripe (warning issued)
    double jointRelativeWidth = 1.0; ///< width of the joint stripe / nominal width
    int missingEdgesInserted = 0;
    int extraEdgesRemoved = 0;
    int revolutions = 0; ///< complete revolutions in the record
    /// Estimated relative std of the stripe widths (joint excluded), from stripe-to-stripe
    /// differences of the estimated geometry (StripeCorrection::Local); 0 when the geometry was
    /// given or averaged per revolution (taken as exact), NaN with StripeCorrection::None.
    double stripeWidthStd = 0.0;

    /// Systematic standard error [rad, per component of the complex amplitude] that the
    /// uncorrectable low-order part of random stripe-width errors adds to an INTEGER order n of
    /// this channel: a random walk of N width errors of relative std s has a revolution-periodic
    /// angle error whose order-n Fourier amplitude has rms 2 s / (n sqrt(N)), i.e.
    /// sqrt(2) s / (n sqrt(N)) per component. 0 for non-integer orders (they do not repeat every
    /// revolution) and for orders >= N/2.
    [[nodiscard]] double tapeGeometryStdErr_rad(double order) const;
};

/// Decodes edge time stamps [s] (strictly increasing) into a rotation angle history.
/// Throws InputError (field "edges_s", the offending index) for non-finite or non-increasing
/// times or too few edges (< 3 revolutions), and ComputationError (edge index and time in the
/// message) when an anomaly cannot be repaired. Every repair and assumption is a SignalWarning
/// in result.track.warnings.
[[nodiscard]] PulseDecodeResult decodePulses(std::span<const double> edges_s,
                                             const PulseDecoderOptions &options);
/// The same, taking the edges: when nothing is repaired they become result.track.time_s
/// without a copy, and a repaired channel frees them as soon as its repaired train exists (a
/// long channel's times are so held once, not twice). `edges_s` is left empty on success and
/// may be anything on an error.
[[nodiscard]] PulseDecodeResult decodePulses(std::vector<double> &&edges_s,
                                             const PulseDecoderOptions &options);

} // namespace torsion::core
