#include <torsion/core/signal/OrderAnalysis.h>

#include <torsion/core/Error.h>
#include <torsion/core/signal/RealFft.h>

#include "ExactFmod.h"
#include "OrderTrackDetail.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <thread>

namespace torsion::core {

std::vector<double> halfOrders(double maxOrder)
{
    std::vector<double> orders;
    for (int k = 1; 0.5 * k <= maxOrder + 1e-12; ++k)
        orders.push_back(0.5 * k);
    return orders;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireSignal(const AngleDomainSignal &s, const char *what)
{
    if (s.samplesPerCycle <= 0 || s.time_s.size() != s.displacement_rad.size() ||
        s.time_s.empty() || s.time_s.size() % static_cast<std::size_t>(s.samplesPerCycle) != 0)
        throw ComputationError(std::string(what) +
                               ": the angle-domain signal is empty or not whole cycles");
}

// Block layout and everything that depends only on the block length.
class BlockAnalyser
{
public:
    BlockAnalyser(const AngleDomainSignal &signal, std::size_t cycles,
                  const std::vector<double> &orders, SpectralWindow window,
                  double noiseHalfBand_orders, double mapMaxOrder)
        : m_perCycle(static_cast<std::size_t>(signal.samplesPerCycle)), m_cycles(cycles),
          m_length(m_perCycle * cycles), m_fft(m_length), m_windowed(m_length),
          m_spectrum(m_length / 2 + 1), m_window(m_length, 1.0)
    {
        const double revsPerCycle = signal.cycleAngle_rad / (2.0 * std::numbers::pi);
        m_binsPerOrder = static_cast<double>(cycles) * revsPerCycle;
        const std::size_t nyquist = m_length / 2;
        if (window == SpectralWindow::Hann) {
            for (std::size_t j = 0; j < m_length; ++j)
                m_window[j] =
                    0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(j) /
                                          static_cast<double>(m_length)));
        }
        double sum = 0.0;
        for (double w : m_window)
            sum += w;
        m_gain = 2.0 / sum;
        const std::size_t guard = window == SpectralWindow::Hann ? 1 : 0;

        for (double n : orders) {
            if (!std::isfinite(n) || !(n > 0.0))
                throw InputError(InputLocation{{}, 0, 0, "orders"},
                                 "expected positive orders, found " + std::to_string(n));
            const double b = n * m_binsPerOrder;
            const double rb = std::round(b);
            if (std::abs(b - rb) > 1e-9 * std::max(1.0, b))
                throw InputError(InputLocation{{}, 0, 0, "orders"},
                                 "order " + std::to_string(n) + " does not fall on a bin of a " +
                                     std::to_string(cycles) + "-cycle block (bin spacing " +
                                     std::to_string(1.0 / m_binsPerOrder) + " orders)");
            if (!(rb < static_cast<double>(nyquist)))
                throw InputError(InputLocation{{}, 0, 0, "orders"},
                                 "order " + std::to_string(n) +
                                     " is at or above the Nyquist order " +
                                     std::to_string(static_cast<double>(nyquist) / m_binsPerOrder) +
                                     " of the angle-domain sampling");
            m_bins.push_back(static_cast<std::size_t>(rb));
        }
        // Noise bins: not on the cycle-harmonic grid (multiples of `cycles`) nor within the
        // window's main lobe of it, and not at or below the first cycle harmonic (drift).
        auto isNoiseBin = [&](std::size_t b) {
            if (b <= cycles || b >= nyquist)
                return false;
            const std::size_t r = b % cycles;
            return r > guard && r + guard < cycles;
        };
        for (std::size_t k = 0; k < m_bins.size(); ++k) {
            std::vector<std::size_t> noise;
            double halfBand = noiseHalfBand_orders * m_binsPerOrder;
            for (int attempt = 0; attempt < 12 && noise.size() < 4; ++attempt) {
                noise.clear();
                const double lo = std::max(0.0, static_cast<double>(m_bins[k]) - halfBand);
                const double hi = std::min(static_cast<double>(nyquist),
                                           static_cast<double>(m_bins[k]) + halfBand);
                for (auto b = static_cast<std::size_t>(std::ceil(lo)); static_cast<double>(b) <= hi;
                     ++b)
                    if (isNoiseBin(b))
                        noise.push_back(b);
                halfBand *= 2.0;
            }
            if (noise.size() < 4) {
                noise.clear();
                m_noNoiseBins = true;
            }
            m_noiseBins.push_back(std::move(noise));
        }
        if (mapMaxOrder > 0.0) {
            const auto last = static_cast<std::size_t>(std::min(
                std::floor(mapMaxOrder * m_binsPerOrder + 1e-9), static_cast<double>(nyquist)));
            m_mapBins = last + 1;
        }
    }

    [[nodiscard]] std::size_t length() const noexcept { return m_length; }
    [[nodiscard]] std::size_t mapBins() const noexcept { return m_mapBins; }
    [[nodiscard]] double binsPerOrder() const noexcept { return m_binsPerOrder; }
    [[nodiscard]] bool lacksNoiseBins() const noexcept { return m_noNoiseBins; }

    /// Transforms samples [first, first + length) of `phi`.
    void transform(std::span<const double> phi, std::size_t first)
    {
        for (std::size_t j = 0; j < m_length; ++j)
            m_windowed[j] = m_window[j] * phi[first + j];
        m_fft.forward(m_windowed.span(), m_spectrum.span());
    }

    /// Phasor of order k after transform(), referenced to the absolute mean angle: the block
    /// starts at theta_m = startAngle, so X_b carries an extra exp(j n startAngle).
    [[nodiscard]] std::complex<double> phasor(std::size_t k, double order,
                                              double startAngle_rad) const
    {
        const double rot = -detail::exactFmod(order * startAngle_rad, 2.0 * std::numbers::pi);
        return m_gain * m_spectrum[m_bins[k]] * std::polar(1.0, rot);
    }

    /// Noise-floor component standard error of order k after transform(); NaN when unknown.
    [[nodiscard]] double noiseStdErr(std::size_t k) const
    {
        const std::vector<std::size_t> &bins = m_noiseBins[k];
        if (bins.empty())
            return kNaN;
        double power = 0.0;
        for (std::size_t b : bins)
            power += std::norm(m_spectrum[b]);
        power *= m_gain * m_gain / static_cast<double>(bins.size());
        return std::sqrt(0.5 * power);
    }

    /// Amplitude of DFT bin b after transform() (bin 0: |mean|).
    /// Phase of DFT bin b after transform(), referenced like phasor(): the bin's order is
    /// b / binsPerOrder.
    [[nodiscard]] double binPhase(std::size_t b, double startAngle_rad) const
    {
        const double order = static_cast<double>(b) / m_binsPerOrder;
        const double rot = -detail::exactFmod(order * startAngle_rad, 2.0 * std::numbers::pi);
        return std::arg(m_spectrum[b] * std::polar(1.0, rot));
    }

    [[nodiscard]] double binAmplitude(std::size_t b) const
    {
        const double a = m_gain * std::abs(m_spectrum[b]);
        return b == 0 ? 0.5 * a : a;
    }

private:
    std::size_t m_perCycle;
    std::size_t m_cycles;
    std::size_t m_length;
    RealFft m_fft;
    FftwRealBuffer m_windowed;
    FftwComplexBuffer m_spectrum;
    std::vector<double> m_window;
    double m_gain = 1.0;
    double m_binsPerOrder = 1.0;
    std::vector<std::size_t> m_bins;
    std::vector<std::vector<std::size_t>> m_noiseBins;
    bool m_noNoiseBins = false;
    std::size_t m_mapBins = 0;
};

// Adds the tape-geometry uncertainty of integer orders (pulse channels) in quadrature: a
// systematic error of the record, not seen by the noise floor or the block scatter.
double withTape(double noise, double order, const AngleDomainSignal &s)
{
    if (!(s.tapeStdErrOrder1_rad > 0.0) || !std::isfinite(noise))
        return noise;
    if (std::abs(order - std::round(order)) > 1e-9 ||
        !(order < 0.5 * static_cast<double>(s.tapeStripesPerRevolution)))
        return noise;
    return std::hypot(noise, s.tapeStdErrOrder1_rad / order);
}

double endTimeOfSample(const AngleDomainSignal &s, std::size_t endSample)
{
    return endSample < s.time_s.size() ? s.time_s[endSample] : s.endTime_s;
}

std::vector<double> resolveOrders(const std::vector<double> &orders, double defaultMax,
                                  const AngleDomainSignal &s)
{
    if (!orders.empty())
        return orders;
    const double revsPerCycle = s.cycleAngle_rad / (2.0 * std::numbers::pi);
    const double nyquistOrder = 0.5 * s.samplesPerCycle / revsPerCycle;
    std::vector<double> out = halfOrders(defaultMax);
    while (!out.empty() && !(out.back() < nyquistOrder))
        out.pop_back();
    return out;
}

void warnNoNoise(std::vector<SignalWarning> &warnings, std::size_t cycles)
{
    warnings.push_back(SignalWarning{
        -1, kNaN,
        "standard errors unknown (NaN): a block of " + std::to_string(cycles) +
            " engine cycle(s) has fewer than 4 bins between the order bins to estimate the "
            "noise floor from; use longer blocks"});
}

struct SteadyResult
{
    std::vector<OrderEstimate> estimates;
    double speed_rad_s = 0.0;
};

SteadyResult steadyChannel(const AngleDomainSignal &s, const std::vector<double> &orders,
                           const HarmonicOptions &options, std::vector<SignalWarning> &warnings)
{
    const std::size_t cycles = s.cycleCount();
    const std::size_t perCycle = static_cast<std::size_t>(s.samplesPerCycle);
    SteadyResult result;
    result.speed_rad_s =
        s.cycleAngle_rad * static_cast<double>(cycles) / (s.endTime_s - s.time_s.front());
    if (cycles >= 2) {
        // A steady-run spectrum of a run-up smears every order over the speeds it passed.
        const double first = s.cycleAngle_rad / (s.time_s[perCycle] - s.time_s[0]);
        const double last = s.cycleAngle_rad / (s.endTime_s - s.time_s[(cycles - 1) * perCycle]);
        const double change = std::abs(last - first) / result.speed_rad_s;
        if (change > 0.02)
            warnings.push_back(SignalWarning{
                -1, s.time_s.front(),
                "the mean speed changes by " + std::to_string(100.0 * change) +
                    " % between the first and the last cycle: this is not a steady run, the "
                    "whole-run spectrum smears the orders (use order tracks)"});
    }
    bool scatter = options.stdErr == StdErrEstimator::BlockScatter;
    std::size_t blockCycles = 0, blocks = 0;
    if (scatter) {
        if (options.scatterBlockCycles < 1)
            throw InputError(InputLocation{{}, 0, 0, "scatterBlockCycles"},
                             "expected at least 1 cycle per block");
        blockCycles = static_cast<std::size_t>(options.scatterBlockCycles);
        blocks = cycles / blockCycles;
        if (blocks < 4) {
            warnings.push_back(SignalWarning{
                -1, kNaN,
                "block-scatter standard error needs at least 4 blocks of " +
                    std::to_string(blockCycles) + " cycles; only " + std::to_string(blocks) +
                    " available: the noise-floor estimate is used instead"});
            scatter = false;
        }
    }
    if (!scatter) {
        BlockAnalyser analyser(s, cycles, orders, options.window, options.noiseHalfBand_orders,
                               0.0);
        if (analyser.lacksNoiseBins())
            warnNoNoise(warnings, cycles);
        analyser.transform(s.displacement_rad, 0);
        for (std::size_t k = 0; k < orders.size(); ++k)
            result.estimates.push_back(
                OrderEstimate{orders[k], analyser.phasor(k, orders[k], s.startAngle_rad),
                              withTape(analyser.noiseStdErr(k), orders[k], s)});
        return result;
    }
    BlockAnalyser analyser(s, blockCycles, orders, options.window, options.noiseHalfBand_orders,
                           0.0);
    std::vector<std::vector<std::complex<double>>> values(orders.size());
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t first = b * blockCycles * perCycle;
        analyser.transform(s.displacement_rad, first);
        const double a0 = s.startAngle_rad + static_cast<double>(first) * s.angleStep_rad();
        for (std::size_t k = 0; k < orders.size(); ++k)
            values[k].push_back(analyser.phasor(k, orders[k], a0));
    }
    if (blocks * blockCycles < cycles)
        warnings.push_back(
            SignalWarning{-1, kNaN,
                          "block scatter: " + std::to_string(cycles - blocks * blockCycles) +
                              " trailing cycle(s) that do not fill a block of " +
                              std::to_string(blockCycles) + " are not used"});
    for (std::size_t k = 0; k < orders.size(); ++k) {
        std::complex<double> mean = 0.0;
        for (auto v : values[k])
            mean += v;
        mean /= static_cast<double>(blocks);
        double ss = 0.0;
        for (auto v : values[k])
            ss += std::norm(v - mean);
        const double m = static_cast<double>(blocks);
        result.estimates.push_back(OrderEstimate{
            orders[k], mean, withTape(std::sqrt(ss / (2.0 * m * (m - 1.0))), orders[k], s)});
    }
    return result;
}

struct BlockPlan
{
    std::size_t blockCycles = 0;
    std::size_t hop = 0;
    std::vector<TrackBlock> blocks;
};

// Block length and hop in cycles (options checked; a rounded length is a warning).
BlockPlan blockLayout(const AngleDomainSignal &s, const TrackOptions &options,
                      std::vector<SignalWarning> &warnings)
{
    if (!std::isfinite(options.overlap) || options.overlap < 0.0 || !(options.overlap < 1.0))
        throw InputError(InputLocation{{}, 0, 0, "overlap"},
                         "expected an overlap 0 <= overlap < 1, found " +
                             std::to_string(options.overlap));
    if (!std::isfinite(options.blockRevolutions) || !(options.blockRevolutions > 0.0))
        throw InputError(InputLocation{{}, 0, 0, "blockRevolutions"},
                         "expected a positive block length in revolutions");
    const double revsPerCycle = s.cycleAngle_rad / (2.0 * std::numbers::pi);
    const auto blockCycles = static_cast<std::size_t>(
        std::max(1.0, std::round(options.blockRevolutions / revsPerCycle)));
    if (std::abs(static_cast<double>(blockCycles) * revsPerCycle - options.blockRevolutions) > 1e-9)
        warnings.push_back(SignalWarning{
            -1, kNaN,
            "block length rounded to whole engine cycles: " + std::to_string(blockCycles) +
                " cycles = " + std::to_string(static_cast<double>(blockCycles) * revsPerCycle) +
                " revolutions"});
    BlockPlan plan;
    plan.blockCycles = blockCycles;
    plan.hop = static_cast<std::size_t>(
        std::max(1.0, std::round(static_cast<double>(blockCycles) * (1.0 - options.overlap))));
    return plan;
}

void requireOneBlock(std::size_t cycles, std::size_t blockCycles)
{
    if (cycles < blockCycles)
        throw ComputationError("order tracking: the signal has " + std::to_string(cycles) +
                               " whole cycles, fewer than one block of " +
                               std::to_string(blockCycles));
}

// The block of `length` samples from `firstSample`: its start, end and middle sample times.
TrackBlock makeBlock(std::size_t firstSample, std::size_t length, double start_s, double end_s,
                     double centre_s, double cycleAngle_rad, std::size_t blockCycles)
{
    TrackBlock b;
    b.firstSample = firstSample;
    b.samples = length;
    b.startTime_s = start_s;
    b.endTime_s = end_s;
    b.centreTime_s = centre_s;
    b.meanSpeed_rad_s =
        cycleAngle_rad * static_cast<double>(blockCycles) / (b.endTime_s - b.startTime_s);
    b.speed_rpm = radPerSecondToRpm(b.meanSpeed_rad_s);
    return b;
}

BlockPlan planBlocks(const AngleDomainSignal &s, const TrackOptions &options,
                     std::vector<SignalWarning> &warnings)
{
    BlockPlan plan = blockLayout(s, options, warnings);
    const std::size_t cycles = s.cycleCount();
    requireOneBlock(cycles, plan.blockCycles);
    const std::size_t perCycle = static_cast<std::size_t>(s.samplesPerCycle);
    const std::size_t length = plan.blockCycles * perCycle;
    for (std::size_t c = 0; c + plan.blockCycles <= cycles; c += plan.hop) {
        const std::size_t first = c * perCycle;
        plan.blocks.push_back(
            makeBlock(first, length, s.time_s[first], endTimeOfSample(s, first + length),
                      s.time_s[first + length / 2], s.cycleAngle_rad, plan.blockCycles));
    }
    return plan;
}

// One channel's order tracks block by block (and its map): the analyser of the block length,
// the estimates and map rows of each block appended.
class ChannelTracker
{
public:
    ChannelTracker(const AngleDomainSignal &s, std::size_t blockCycles,
                   const std::vector<double> &orders, const TrackOptions &options,
                   std::vector<OrderEstimate> &values, OrderMap *map,
                   std::vector<SignalWarning> &warnings)
        : m_signal(s), m_orders(orders), m_values(values), m_map(map),
          m_analyser(s, blockCycles, orders, options.window, options.noiseHalfBand_orders,
                     map ? (options.mapMaxOrder > 0.0
                                ? options.mapMaxOrder
                                : *std::max_element(orders.begin(), orders.end()))
                         : 0.0)
    {
        if (m_analyser.lacksNoiseBins())
            warnNoNoise(warnings, blockCycles);
        values.clear();
        if (map) {
            map->orders.resize(m_analyser.mapBins());
            for (std::size_t b = 0; b < m_analyser.mapBins(); ++b)
                map->orders[b] = static_cast<double>(b) / m_analyser.binsPerOrder();
            map->speed_rpm.clear();
            map->time_s.clear();
            map->amplitude_rad.clear();
            map->phase_rad.clear();
        }
    }
    void reserve(std::size_t blocks)
    {
        m_values.reserve(blocks * m_orders.size());
        if (m_map) {
            m_map->amplitude_rad.reserve(blocks * m_analyser.mapBins());
            m_map->phase_rad.reserve(blocks * m_analyser.mapBins());
        }
    }
    /// `block` of the signal, whose samples [block.firstSample, ...) are displacement[first..].
    void add(const TrackBlock &block, std::span<const double> displacement, std::size_t first)
    {
        m_analyser.transform(displacement, first);
        const double a0 = m_signal.startAngle_rad +
                          static_cast<double>(block.firstSample) * m_signal.angleStep_rad();
        for (std::size_t k = 0; k < m_orders.size(); ++k)
            m_values.push_back(
                OrderEstimate{m_orders[k], m_analyser.phasor(k, m_orders[k], a0),
                              withTape(m_analyser.noiseStdErr(k), m_orders[k], m_signal)});
        if (m_map) {
            m_map->speed_rpm.push_back(block.speed_rpm);
            m_map->time_s.push_back(block.centreTime_s);
            for (std::size_t b = 0; b < m_analyser.mapBins(); ++b) {
                m_map->amplitude_rad.push_back(m_analyser.binAmplitude(b));
                m_map->phase_rad.push_back(m_analyser.binPhase(b, a0));
            }
        }
    }

private:
    const AngleDomainSignal &m_signal;
    const std::vector<double> &m_orders;
    std::vector<OrderEstimate> &m_values;
    OrderMap *m_map;
    BlockAnalyser m_analyser;
};

void trackChannel(const AngleDomainSignal &s, const BlockPlan &plan,
                  const std::vector<double> &orders, const TrackOptions &options,
                  std::vector<OrderEstimate> &values, OrderMap *map,
                  std::vector<SignalWarning> &warnings)
{
    ChannelTracker tracker(s, plan.blockCycles, orders, options, values, map, warnings);
    tracker.reserve(plan.blocks.size());
    for (const TrackBlock &block : plan.blocks)
        tracker.add(block, s.displacement_rad, block.firstSample);
}

// The casing's warnings, then the ring's with "ring: " in front.
std::vector<SignalWarning> twoChannelWarnings(const std::vector<SignalWarning> &casing,
                                              const std::vector<SignalWarning> &ring)
{
    std::vector<SignalWarning> out = casing;
    for (const SignalWarning &w : ring) {
        SignalWarning copy = w;
        copy.message = "ring: " + copy.message;
        out.push_back(copy);
    }
    return out;
}

void requireSameInstants(const TwoChannelAngleSignal &s)
{
    requireSignal(s.casing, "two-channel analysis (casing)");
    requireSignal(s.ring, "two-channel analysis (ring)");
    if (s.casing.time_s != s.ring.time_s || s.casing.samplesPerCycle != s.ring.samplesPerCycle ||
        s.casing.startAngle_rad != s.ring.startAngle_rad)
        throw InputError(InputLocation{{}, 0, 0, "ring"},
                         "casing and ring must be resampled at the same instants on a common "
                         "reference (use resampleTwoChannel)");
}

} // namespace

OrderSpectrum analyseOrders(const AngleDomainSignal &signal, const HarmonicOptions &options)
{
    requireSignal(signal, "order analysis");
    OrderSpectrum out;
    const std::vector<double> orders = resolveOrders(options.orders, 24.0, signal);
    out.warnings = signal.warnings;
    const SteadyResult r = steadyChannel(signal, orders, options, out.warnings);
    out.orders = r.estimates;
    out.meanSpeed_rad_s = r.speed_rad_s;
    out.speed_rpm = radPerSecondToRpm(r.speed_rad_s);
    out.cycles = signal.cycleCount();
    out.startTime_s = signal.time_s.front();
    out.endTime_s = signal.endTime_s;
    return out;
}

TwoChannelOrderSpectrum analyseOrdersTwoChannel(const TwoChannelAngleSignal &signal,
                                                const HarmonicOptions &options)
{
    requireSameInstants(signal);
    TwoChannelOrderSpectrum out;
    const std::vector<double> orders = resolveOrders(options.orders, 24.0, signal.casing);
    out.warnings = signal.casing.warnings;
    for (const SignalWarning &w : signal.ring.warnings) {
        SignalWarning copy = w;
        copy.message = "ring: " + copy.message;
        out.warnings.push_back(copy);
    }
    const SteadyResult c = steadyChannel(signal.casing, orders, options, out.warnings);
    std::vector<SignalWarning> ringWarnings; // identical to the casing's (same layout)
    const SteadyResult r = steadyChannel(signal.ring, orders, options, ringWarnings);
    out.casing = c.estimates;
    out.ring = r.estimates;
    out.meanSpeed_rad_s = c.speed_rad_s;
    out.speed_rpm = radPerSecondToRpm(c.speed_rad_s);
    out.cycles = signal.casing.cycleCount();
    return out;
}

OrderTracks trackOrders(const AngleDomainSignal &signal, const TrackOptions &options)
{
    requireSignal(signal, "order tracking");
    OrderTracks out;
    out.warnings = signal.warnings;
    out.orders = resolveOrders(options.orders, 12.0, signal);
    if (out.orders.empty())
        throw InputError(InputLocation{{}, 0, 0, "orders"}, "no order to track");
    BlockPlan plan = planBlocks(signal, options, out.warnings);
    trackChannel(signal, plan, out.orders, options, out.values,
                 options.computeMap ? &out.map : nullptr, out.warnings);
    out.blocks = std::move(plan.blocks);
    return out;
}

TwoChannelOrderTracks trackOrdersTwoChannel(const TwoChannelAngleSignal &signal,
                                            const TrackOptions &options)
{
    requireSameInstants(signal);
    TwoChannelOrderTracks out;
    out.warnings = twoChannelWarnings(signal.casing.warnings, signal.ring.warnings);
    out.orders = resolveOrders(options.orders, 12.0, signal.casing);
    if (out.orders.empty())
        throw InputError(InputLocation{{}, 0, 0, "orders"}, "no order to track");
    BlockPlan plan = planBlocks(signal.casing, options, out.warnings);
    std::vector<SignalWarning> ringWarnings; // the casing's again (same layout)
    auto ring = [&] {
        trackChannel(signal.ring, plan, out.orders, options, out.ring,
                     options.computeMap ? &out.ringMap : nullptr, ringWarnings);
    };
    std::exception_ptr ringFailure;
    {
        std::jthread second;
        if (options.parallel)
            second = std::jthread([&] {
                try {
                    ring();
                } catch (...) {
                    ringFailure = std::current_exception();
                }
            });
        trackChannel(signal.casing, plan, out.orders, options, out.casing,
                     options.computeMap ? &out.casingMap : nullptr, out.warnings);
        if (!options.parallel)
            ring();
    }
    if (ringFailure)
        std::rethrow_exception(ringFailure);
    out.blocks = std::move(plan.blocks);
    return out;
}

namespace detail {

struct TwoChannelBlocks::Impl
{
    Impl(const AngleDomainSignal &c, const AngleDomainSignal &r, const TrackOptions &o)
        : casing(c), ring(r), options(o), orders(resolveOrders(o.orders, 12.0, c))
    {
        if (orders.empty())
            throw InputError(InputLocation{{}, 0, 0, "orders"}, "no order to track");
        plan = blockLayout(casing, options, warnings);
        std::vector<SignalWarning> ringWarnings; // the casing's again (same layout)
        casingTracker.emplace(casing, plan.blockCycles, orders, options, out.casing,
                              options.computeMap ? &out.casingMap : nullptr, warnings);
        ringTracker.emplace(ring, plan.blockCycles, orders, options, out.ring,
                            options.computeMap ? &out.ringMap : nullptr, ringWarnings);
    }

    AngleDomainSignal casing;
    AngleDomainSignal ring;
    TrackOptions options;
    std::vector<double> orders;
    std::vector<SignalWarning> warnings; ///< of the block layout and the casing's tracker
    BlockPlan plan;
    TwoChannelOrderTracks out;
    std::optional<ChannelTracker> casingTracker;
    std::optional<ChannelTracker> ringTracker;
};

TwoChannelBlocks::TwoChannelBlocks(const AngleDomainSignal &casing, const AngleDomainSignal &ring,
                                   const TrackOptions &options)
    : m(std::make_unique<Impl>(casing, ring, options))
{}

TwoChannelBlocks::~TwoChannelBlocks() = default;

std::size_t TwoChannelBlocks::blockCycles() const
{
    return m->plan.blockCycles;
}

std::size_t TwoChannelBlocks::hop() const
{
    return m->plan.hop;
}

void TwoChannelBlocks::add(std::size_t firstSample, double start_s, double end_s, double centre_s,
                           std::span<const double> casing, std::span<const double> ring,
                           std::size_t offset)
{
    const std::size_t length =
        m->plan.blockCycles * static_cast<std::size_t>(m->casing.samplesPerCycle);
    const TrackBlock block = makeBlock(firstSample, length, start_s, end_s, centre_s,
                                       m->casing.cycleAngle_rad, m->plan.blockCycles);
    m->casingTracker->add(block, casing, offset);
    m->ringTracker->add(block, ring, offset);
    m->plan.blocks.push_back(block);
}

TwoChannelOrderTracks TwoChannelBlocks::finish(std::size_t cycles,
                                               const std::vector<SignalWarning> &casingWarnings,
                                               const std::vector<SignalWarning> &ringWarnings)
{
    requireOneBlock(cycles, m->plan.blockCycles);
    TwoChannelOrderTracks out = std::move(m->out);
    out.warnings = twoChannelWarnings(casingWarnings, ringWarnings);
    out.warnings.insert(out.warnings.end(), m->warnings.begin(), m->warnings.end());
    out.orders = m->orders;
    out.blocks = std::move(m->plan.blocks);
    m->casingTracker.reset();
    m->ringTracker.reset();
    return out;
}

} // namespace detail

} // namespace torsion::core
