#pragma once

#include <QString>
#include <QVector>

#include <optional>
#include <vector>

namespace torsion::widgets {

/// The units the views show angles, engine speeds and frequencies in. The data stay SI (angles
/// in rad, speeds in r/min, frequencies in Hz, see ViewData.h); a view multiplies by the scale
/// factors below only when it builds its series, axis titles, read-outs and CSV. The angle
/// unit is that of torsional displacements and amplitudes; positions on the cycle (the crank
/// angle of the waveform, the phases of the order spectrum) keep degrees, and coefficients
/// per radian (k [N m/rad], c [N m s/rad]) stay per radian: they are identification results,
/// quoted as the paper and the campaign files do. A value type; the default is SI.
struct DisplayUnits
{
    enum class Angle { Radian, Milliradian, Degree };
    enum class Speed { RevolutionsPerMinute, Hertz };
    enum class Frequency { Hertz, CyclesPerMinute };

    Angle angle = Angle::Radian;
    Speed speed = Speed::RevolutionsPerMinute;
    Frequency frequency = Frequency::Hertz;

    /// Shown value per radian: 1 (rad), 1000 (mrad) or 180/pi (deg).
    [[nodiscard]] double angleScale() const;
    /// Shown value per r/min: 1 (r/min) or 1/60 (Hz, revolutions per second).
    [[nodiscard]] double speedScale() const;
    /// Shown value per Hz: 1 (Hz) or 60 (cycles per minute).
    [[nodiscard]] double frequencyScale() const;

    [[nodiscard]] double angleFrom_rad(double angle_rad) const { return angle_rad * angleScale(); }
    [[nodiscard]] double speedFrom_rpm(double speed_rpm) const { return speed_rpm * speedScale(); }
    [[nodiscard]] double frequencyFrom_Hz(double f_Hz) const { return f_Hz * frequencyScale(); }
    /// Back to SI: a shown speed in r/min, a shown frequency in Hz.
    [[nodiscard]] double speedTo_rpm(double shown) const { return shown / speedScale(); }
    [[nodiscard]] double frequencyTo_Hz(double shown) const { return shown / frequencyScale(); }

    /// The unit labels axis titles and CSV headers carry: "rad", "mrad", "deg"; "r/min", "Hz";
    /// "Hz", "cpm". Not translated (they are symbols).
    [[nodiscard]] QString angleUnit() const;
    [[nodiscard]] QString speedUnit() const;
    [[nodiscard]] QString frequencyUnit() const;
    /// A speed [r/min] as shown, with its unit: "2000 r/min", "33.33 Hz" (whole r/min, Hz to
    /// two decimals).
    [[nodiscard]] QString speedText(double speed_rpm) const;

    /// Shown frequency of a speed difference of one shown speed unit (the rotation frequency:
    /// 1 r/min = 1/60 Hz); 1 when speed and frequency are shown alike (r/min and cpm, Hz and
    /// Hz).
    [[nodiscard]] double frequencyPerSpeed() const;

    /// `values` times `scale`, the first `n` at most (all by default).
    [[nodiscard]] static QVector<double> scaled(const std::vector<double> &values, double scale,
                                                std::size_t n = std::size_t(-1));

    /// The settings' spelling of each choice is its unit label; parsing returns nullopt for
    /// anything else.
    [[nodiscard]] static std::optional<Angle> parseAngle(const QString &unit);
    [[nodiscard]] static std::optional<Speed> parseSpeed(const QString &unit);
    [[nodiscard]] static std::optional<Frequency> parseFrequency(const QString &unit);

    /// The units with these labels; an unknown label leaves that quantity SI.
    [[nodiscard]] static DisplayUnits fromUnits(const QString &angle, const QString &speed,
                                                const QString &frequency);

    friend bool operator==(const DisplayUnits &, const DisplayUnits &) = default;
};

} // namespace torsion::widgets
