#pragma once
// Campbell data: natural frequencies, order lines, crossings and resonance peaks.

#include <torsion/core/crankshaft/OrderSweep.h>

#include <cstddef>
#include <vector>

namespace torsion::core {

struct CampbellCrossing
{
    double order = 0.0;
    int mode = 0;              ///< index into CampbellData::naturalFrequencies_Hz
    double frequency_Hz = 0.0; ///< natural frequency of that mode
    double speed_rpm = 0.0;    ///< 60 f / n
};

struct OrderPeak
{
    double order = 0.0;
    double speed_rpm = 0.0;     ///< speed of the largest amplitude in the sweep (parabolic refined)
    double amplitude_rad = 0.0; ///< |X_n| there
};

struct CampbellData
{
    /// Elastic natural frequencies [Hz] with the ring on k(omega), k iterated to each mode's own
    /// frequency (naturalFrequenciesIterated); the rigid-body 0 Hz mode is left out. They do not
    /// depend on speed in this linear model, so they are horizontal lines of the diagram.
    std::vector<double> naturalFrequencies_Hz;
    /// Ring removed and ring locked, for the limiting lines.
    std::vector<double> naturalFrequenciesRingRemoved_Hz;
    std::vector<double> naturalFrequenciesRingLocked_Hz;
    std::vector<double> orders;
    std::vector<double> speeds_rpm;          ///< the speed axis (order line n: f = n N / 60)
    std::vector<CampbellCrossing> crossings; ///< every order x mode crossing inside the speeds
    std::vector<OrderPeak> peaks;            ///< per order, at recorded station 0 of the sweep
};

/// The free-vibration part of the Campbell data: natural frequencies (iterated, ring removed,
/// ring locked) and the order x mode crossings inside [min, max] of `speeds_rpm`; `peaks` is
/// left empty (no forced sweep).
[[nodiscard]] CampbellData campbellLines(const CrankshaftModel &model,
                                         const std::vector<double> &orders,
                                         const std::vector<double> &speeds_rpm);

/// Per order the largest |X_n| of recorded station `k` over the sweep's speeds, refined by the
/// parabola through it and its two neighbours when it is an interior maximum (the refined
/// amplitude is never below the largest sample).
[[nodiscard]] std::vector<OrderPeak> orderPeaks(const SweepResult &sweep, std::size_t k = 0);

/// campbellLines plus the peaks of a forced sweep at `station` (-1 = damper casing). A caller
/// that has a sweep already takes campbellLines and orderPeaks of it instead.
[[nodiscard]] CampbellData campbellData(const CrankshaftModel &model,
                                        const EngineExcitation &excitation,
                                        const std::vector<double> &orders,
                                        const std::vector<double> &speeds_rpm, int station = -1);

} // namespace torsion::core
