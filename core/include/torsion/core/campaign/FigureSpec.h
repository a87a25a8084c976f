#pragma once
// Campaign figures as data: each figure of the campaign (the paper's Figs. 3-8 by default) is a
// FigureSpec saying what it plots and which runs it takes. The campaign analysis builds one
// FigureData per spec; the plot area, the headless export and `campaign --json` iterate them,
// so a user can choose a figure's rings or add a figure without a new code path.

#include <torsion/core/damper/DamperCatalogue.h>

#include <QJsonObject>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace torsion::core {

/// What a figure plots.
enum class FigureQuantity {
    CasingAmplitudeVsSpeed, ///< Figs. 3-4: measured and computed casing amplitude per run, one
                            ///< order
    StiffnessVsFrequency,   ///< Fig. 5: k of every block near resonance vs frequency
    StiffnessVsViscosity,   ///< Fig. 7: the runs' representative k vs kinematic viscosity
    DampingVsViscosity,     ///< Figs. 6, 8: the runs' representative c vs kinematic viscosity
};

/// One figure. A run enters when it matches every non-empty filter.
struct FigureSpec
{
    std::string id;    ///< stable key: file base name of exports, key in `campaign --json`
    std::string title; ///< e.g. "Fig. 3: casing amplitude, P series"
    FigureQuantity quantity = FigureQuantity::CasingAmplitudeVsSpeed;
    std::vector<RingSeries> series;  ///< empty = every series
    std::vector<std::string> rings;  ///< catalogue ids; empty = every ring
    std::vector<std::string> fluids; ///< catalogue ids; empty = every fluid
    /// CasingAmplitudeVsSpeed: the order shown first (the view may switch); nullopt = the
    /// lowest identified order. StiffnessVsFrequency: only this order; nullopt = every order.
    std::optional<double> order;

    [[nodiscard]] bool operator==(const FigureSpec &) const = default;
};

/// The JSON name of a quantity ("casing_amplitude_vs_speed", "stiffness_vs_frequency",
/// "stiffness_vs_viscosity", "damping_vs_viscosity").
[[nodiscard]] std::string_view quantityName(FigureQuantity quantity) noexcept;

/// The paper's six figures: fig3 (P and S series at fluid No.02), fig4 (L and S at No.02), fig5
/// (ring No.03-L, every fluid), fig6 (P and S), fig7 and fig8 (every ring). Their ids are the
/// `campaign --json` figure keys.
[[nodiscard]] std::vector<FigureSpec> paperFigures();

/// JSON form kept in the campaign file under "figures" (absent = paperFigures()). Throws
/// InputError (file = `file`, field = "/figures/<i>/<key>") on unknown quantities, series or
/// keys of the wrong type.
[[nodiscard]] QJsonObject figureSpecToJson(const FigureSpec &spec);
[[nodiscard]] FigureSpec figureSpecFromJson(const QJsonObject &o, const std::string &file,
                                            const std::string &field);

} // namespace torsion::core
