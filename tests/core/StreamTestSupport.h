#pragma once
// Shared by the tests of the streamed analysis (a record in pieces against the whole record):
// a synthetic run-up, bit-for-bit comparison and the text of an error.

#include <torsion/core/signal/SyntheticPulses.h>

#include <QFile>
#include <QString>

#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace torsion::test {

/// A linear run-up 1000 -> 3000 r/min over `duration_s` with an order-6 vibration of
/// `amplitude_rad` and `phase_rad` (speed given for the generator's root finding).
inline core::RotationFunction runUp(double duration_s, double amplitude_rad = 1e-3,
                                    double phase_rad = 0.0)
{
    const double w0 = core::rpmToRadPerSecond(1000.0);
    const double a = (core::rpmToRadPerSecond(3000.0) - w0) / duration_s;
    core::RotationFunction f;
    f.angle_rad = [=](double t) {
        const double base = w0 * t + 0.5 * a * t * t;
        return base + amplitude_rad * std::sin(6.0 * base + phase_rad);
    };
    f.speed_rad_s = [=](double t) {
        const double base = w0 * t + 0.5 * a * t * t;
        return (w0 + a * t) * (1.0 + 6.0 * amplitude_rad * std::cos(6.0 * base + phase_rad));
    };
    return f;
}

/// The same bits (a NaN equals itself).
inline bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

inline bool sameBits(std::span<const double> a, std::span<const double> b)
{
    // Empty vectors may hold null data(), which memcmp must not be given.
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// What `f` throws (what()), "" when it throws nothing.
inline std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::exception &e) {
        return e.what();
    }
    return {};
}

/// A file's whole text ("" when it cannot be read).
inline std::string readText(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string();
}

/// Writes `text` to `path`; false when it cannot.
[[nodiscard]] inline bool writeText(const QString &path, const std::string &text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) &&
           f.write(text.data(), static_cast<qint64>(text.size())) == qint64(text.size());
}

} // namespace torsion::test
