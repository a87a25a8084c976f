#pragma once
// The built-in catalogue of the paper's inertia rings (Table II) and silicone fluids (Table III),
// plus the assumed casing dimensions (DOMAIN.md section 5). Data lives in the JSON resource
// resources/catalogue/damper_catalogue.json (compiled into torsion_core as the Qt resource
// ":/torsion/catalogue/damper_catalogue.json"), not in code.

#include <torsion/core/damper/DamperGeometry.h>

#include <QByteArray>
#include <QString>

#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// Which parameter a ring of the paper's test matrix varies.
enum class RingSeries {
    LateralGap,    ///< "L": lateral gap changed, peripheral gap constant
    PeripheralGap, ///< "P": peripheral gap changed, lateral gap constant
    Standard,      ///< "S": the designed standard damper
};

struct RingSpec
{
    std::string id; ///< e.g. "No.03-L"
    RingSeries series = RingSeries::Standard;
    double inertia_kg_m2 = 0.0; ///< listed inertia (wins over the one from dimensions)
    RingDimensions dimensions;
};

struct FluidSpec
{
    std::string id; ///< e.g. "No.02"
    double kinematicViscosity_m2_s = 0.0;
    double density_kg_m3 = 0.0;
    bool densityAssumed = true; ///< true: not from the paper (default 970 kg/m^3)
    bool standard = false;       ///< the paper's standard fluid
    [[nodiscard]] double dynamicViscosity_Pa_s() const
    {
        return density_kg_m3 * kinematicViscosity_m2_s;
    }
};

/// An immutable, validated catalogue. Thread-safe for concurrent reads.
class DamperCatalogue
{
public:
    /// The catalogue compiled into torsion_core (loaded once, thread-safe initialisation).
    /// Throws InputError if the resource is missing or invalid (a build defect).
    [[nodiscard]] static const DamperCatalogue &builtIn();

    /// Parses a catalogue document; `source` names it in error messages (file name).
    /// Throws InputError with the JSON pointer of the offending field.
    [[nodiscard]] static DamperCatalogue fromJson(const QByteArray &json,
                                                  const std::string &source);
    /// Reads and parses a catalogue file (or a ":/..." resource path).
    [[nodiscard]] static DamperCatalogue fromFile(const QString &path);

    /// Looks a ring up by id (exact first, then case-insensitively ignoring spaces).
    /// Throws InputError (field "ring") listing the known ids when it is unknown.
    [[nodiscard]] const RingSpec &ring(std::string_view id) const;
    /// Same for fluids (field "fluid").
    [[nodiscard]] const FluidSpec &fluid(std::string_view id) const;
    /// Non-throwing lookups; nullptr when unknown.
    [[nodiscard]] const RingSpec *findRing(std::string_view id) const noexcept;
    [[nodiscard]] const FluidSpec *findFluid(std::string_view id) const noexcept;

    [[nodiscard]] const std::vector<RingSpec> &rings() const noexcept { return m_rings; }
    [[nodiscard]] const std::vector<FluidSpec> &fluids() const noexcept { return m_fluids; }

    /// The assumed casing (DOMAIN.md section 5) and default oil density.
    [[nodiscard]] const CasingDimensions &casing() const noexcept { return m_casing; }
    [[nodiscard]] double defaultDensity_kg_m3() const noexcept { return m_defaultDensity; }
    /// Assumed density of the ring material (7.44e3 kg/m^3 fits Table II within ~1 %).
    [[nodiscard]] double ringMaterialDensity_kg_m3() const noexcept { return m_ringDensity; }

    /// Gaps of a catalogue ring in the assumed casing (gapsInCasing).
    [[nodiscard]] DamperGaps gaps(const RingSpec &ring) const;
    /// K_g of a catalogue ring in the assumed casing (damperConstant).
    [[nodiscard]] double damperConstant_m3(const RingSpec &ring) const;

    [[nodiscard]] std::vector<std::string> ringIds() const;
    [[nodiscard]] std::vector<std::string> fluidIds() const;

private:
    DamperCatalogue() = default;
    std::vector<RingSpec> m_rings;
    std::vector<FluidSpec> m_fluids;
    CasingDimensions m_casing;
    double m_defaultDensity = 970.0;
    double m_ringDensity = 7.44e3;
};

/// Series letter "L", "P", "S".
[[nodiscard]] std::string_view seriesCode(RingSeries series) noexcept;

} // namespace torsion::core
