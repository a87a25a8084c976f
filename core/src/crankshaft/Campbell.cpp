#include <torsion/core/crankshaft/Campbell.h>
#include <torsion/core/crankshaft/FreeVibration.h>

#include <algorithm>
#include <cmath>

namespace torsion::core {

namespace {

std::vector<double> elastic(const std::vector<double> &f)
{
    std::vector<double> out;
    for (double v : f)
        if (v > 0.0)
            out.push_back(v);
    return out;
}

} // namespace

CampbellData campbellLines(const CrankshaftModel &model, const std::vector<double> &orders,
                           const std::vector<double> &speeds_rpm)
{
    CampbellData c;
    c.orders = orders;
    c.speeds_rpm = speeds_rpm;
    c.naturalFrequencies_Hz = elastic(naturalFrequenciesIterated(model));
    c.naturalFrequenciesRingRemoved_Hz =
        elastic(computeModes(model, RingCoupling::Removed).naturalFrequencies_Hz);
    c.naturalFrequenciesRingLocked_Hz =
        elastic(computeModes(model, RingCoupling::Locked).naturalFrequencies_Hz);
    if (speeds_rpm.empty() || orders.empty())
        return c;
    const auto [minIt, maxIt] = std::minmax_element(speeds_rpm.begin(), speeds_rpm.end());
    for (double n : orders)
        for (size_t m = 0; m < c.naturalFrequencies_Hz.size(); ++m) {
            const double f = c.naturalFrequencies_Hz[m];
            const double speed = 60.0 * f / n;
            if (speed >= *minIt && speed <= *maxIt)
                c.crossings.push_back({n, static_cast<int>(m), f, speed});
        }
    return c;
}

std::vector<OrderPeak> orderPeaks(const SweepResult &sweep, std::size_t k)
{
    std::vector<OrderPeak> peaks;
    const std::vector<double> &speeds = sweep.speeds_rpm;
    if (speeds.empty())
        return peaks;
    for (size_t o = 0; o < sweep.orders.size(); ++o) {
        size_t best = 0;
        for (size_t s = 1; s < speeds.size(); ++s)
            if (std::abs(sweep.angle(o, s, k)) > std::abs(sweep.angle(o, best, k)))
                best = s;
        OrderPeak p{sweep.orders[o], speeds[best], std::abs(sweep.angle(o, best, k))};
        // Parabola through the three points around an interior maximum (equal spacing assumed
        // only locally: the general three-point vertex formula).
        if (best > 0 && best + 1 < speeds.size()) {
            const double x0 = speeds[best - 1], x1 = speeds[best], x2 = speeds[best + 1];
            const double y0 = std::abs(sweep.angle(o, best - 1, k)), y1 = p.amplitude_rad,
                         y2 = std::abs(sweep.angle(o, best + 1, k));
            const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
            const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
            const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
            if (a < 0.0) {
                const double xv = -b / (2.0 * a);
                if (xv > x0 && xv < x2) {
                    const double cc = y1 - a * x1 * x1 - b * x1;
                    p.speed_rpm = xv;
                    p.amplitude_rad = std::max(y1, a * xv * xv + b * xv + cc);
                }
            }
        }
        peaks.push_back(p);
    }
    return peaks;
}

CampbellData campbellData(const CrankshaftModel &model, const EngineExcitation &excitation,
                          const std::vector<double> &orders, const std::vector<double> &speeds_rpm,
                          int station)
{
    CampbellData c = campbellLines(model, orders, speeds_rpm);
    if (speeds_rpm.empty() || orders.empty())
        return c;
    SweepRequest request;
    request.orders = orders;
    request.speeds_rpm = speeds_rpm;
    if (station >= 0)
        request.stations = {station};
    c.peaks = orderPeaks(sweepForcedResponse(model, excitation, request));
    return c;
}

} // namespace torsion::core
