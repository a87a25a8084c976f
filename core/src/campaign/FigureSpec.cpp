#include <torsion/core/campaign/FigureSpec.h>
#include <torsion/core/Error.h>

#include <QJsonArray>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

namespace torsion::core {

namespace {

constexpr std::array kQuantities{
    std::pair{FigureQuantity::CasingAmplitudeVsSpeed,
              std::string_view("casing_amplitude_vs_speed")},
    std::pair{FigureQuantity::StiffnessVsFrequency, std::string_view("stiffness_vs_frequency")},
    std::pair{FigureQuantity::StiffnessVsViscosity, std::string_view("stiffness_vs_viscosity")},
    std::pair{FigureQuantity::DampingVsViscosity, std::string_view("damping_vs_viscosity")},
};

constexpr std::array<const char *, 7> kKeys{"id",    "title",  "quantity", "series",
                                            "rings", "fluids", "order"};

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

QJsonArray stringsToJson(const std::vector<std::string> &v)
{
    QJsonArray a;
    for (const std::string &s : v)
        a.append(QString::fromStdString(s));
    return a;
}

/// Reads the keys of one figure object; every error names file and "<field>/<key>[/<i>]".
class FigureReader
{
public:
    FigureReader(const QJsonObject &o, const std::string &file, const std::string &field)
        : m_o(o), m_file(file), m_field(field)
    {}

    [[noreturn]] void fail(const std::string &pointer, const std::string &message) const
    {
        throw InputError(InputLocation{m_file, 0, 0, pointer}, message);
    }
    [[nodiscard]] std::string at(const char *key) const { return m_field + "/" + key; }
    [[nodiscard]] bool has(const char *key) const
    {
        return m_o.contains(QLatin1String(key)) && !m_o.value(QLatin1String(key)).isNull();
    }

    void rejectUnknownKeys() const
    {
        for (const QString &key : m_o.keys()) {
            const std::string k = key.toStdString();
            if (std::find(kKeys.begin(), kKeys.end(), k) == kKeys.end())
                fail(m_field + "/" + k, "unknown key '" + k +
                                            "' (a figure has id, title, quantity, series, "
                                            "rings, fluids, order)");
        }
    }

    [[nodiscard]] std::string string(const char *key) const
    {
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            fail(at(key), "missing required field");
        if (!v.isString())
            fail(at(key), "expected a string");
        return v.toString().toStdString();
    }

    [[nodiscard]] std::vector<std::string> strings(const char *key) const
    {
        if (!has(key))
            return {};
        const QJsonValue v = m_o.value(QLatin1String(key));
        if (!v.isArray())
            fail(at(key), "expected an array of strings");
        const QJsonArray a = v.toArray();
        std::vector<std::string> out;
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a.at(i).isString() || a.at(i).toString().isEmpty())
                fail(at(key) + "/" + std::to_string(i), "expected a non-empty string");
            out.push_back(a.at(i).toString().toStdString());
        }
        return out;
    }

private:
    const QJsonObject &m_o;
    const std::string &m_file;
    const std::string &m_field;
};

FigureQuantity parseQuantity(const FigureReader &r)
{
    const std::string q = r.string("quantity");
    for (const auto &[quantity, name] : kQuantities)
        if (q == name)
            return quantity;
    r.fail(r.at("quantity"), "unknown quantity \"" + q +
                                 "\" (expected casing_amplitude_vs_speed, "
                                 "stiffness_vs_frequency, stiffness_vs_viscosity or "
                                 "damping_vs_viscosity)");
}

std::vector<RingSeries> parseSeries(const FigureReader &r)
{
    std::vector<RingSeries> out;
    const std::vector<std::string> codes = r.strings("series");
    for (std::size_t i = 0; i < codes.size(); ++i) {
        if (codes[i] == "L")
            out.push_back(RingSeries::LateralGap);
        else if (codes[i] == "P")
            out.push_back(RingSeries::PeripheralGap);
        else if (codes[i] == "S")
            out.push_back(RingSeries::Standard);
        else
            r.fail(r.at("series") + "/" + std::to_string(i),
                   "expected \"L\", \"P\" or \"S\", found \"" + codes[i] + "\"");
    }
    return out;
}

/// An id names export files: a plain file base name, no path separators.
bool validId(const std::string &id)
{
    if (id.empty() || id.front() == '.')
        return false;
    return std::all_of(id.begin(), id.end(), [](char ch) {
        const auto c = static_cast<unsigned char>(ch);
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
    });
}

FigureSpec figure(std::string id, std::string title, FigureQuantity quantity,
                  std::vector<RingSeries> series = {}, std::vector<std::string> rings = {},
                  std::vector<std::string> fluids = {})
{
    FigureSpec f;
    f.id = std::move(id);
    f.title = std::move(title);
    f.quantity = quantity;
    f.series = std::move(series);
    f.rings = std::move(rings);
    f.fluids = std::move(fluids);
    return f;
}

} // namespace

std::string_view quantityName(FigureQuantity quantity) noexcept
{
    for (const auto &[q, name] : kQuantities)
        if (q == quantity)
            return name;
    return {};
}

std::vector<FigureSpec> paperFigures()
{
    using Q = FigureQuantity;
    const std::vector<RingSeries> p{RingSeries::PeripheralGap, RingSeries::Standard};
    const std::vector<RingSeries> l{RingSeries::LateralGap, RingSeries::Standard};
    const std::string standardFluid = "No.02"; // 0.10 m^2/s (paper, Figs. 3-4)
    return {
        figure("fig3_casing_amplitude_peripheral_series", "Fig. 3: casing amplitude, P series",
               Q::CasingAmplitudeVsSpeed, p, {}, {standardFluid}),
        figure("fig4_casing_amplitude_lateral_series", "Fig. 4: casing amplitude, L series",
               Q::CasingAmplitudeVsSpeed, l, {}, {standardFluid}),
        figure("fig5_stiffness_vs_frequency_No03L", "Fig. 5: k vs frequency, ring No.03-L",
               Q::StiffnessVsFrequency, {}, {"No.03-L"}),
        figure("fig6_damping_vs_viscosity_peripheral_series", "Fig. 6: c vs viscosity, P series",
               Q::DampingVsViscosity, p),
        figure("fig7_stiffness_vs_viscosity", "Fig. 7: k vs viscosity", Q::StiffnessVsViscosity),
        figure("fig8_damping_vs_viscosity", "Fig. 8: c vs viscosity", Q::DampingVsViscosity),
    };
}

QJsonObject figureSpecToJson(const FigureSpec &spec)
{
    QJsonObject o{{"id", QString::fromStdString(spec.id)},
                  {"title", QString::fromStdString(spec.title)},
                  {"quantity", qs(quantityName(spec.quantity))}};
    if (!spec.series.empty()) {
        QJsonArray series;
        for (RingSeries s : spec.series)
            series.append(qs(seriesCode(s)));
        o.insert("series", series);
    }
    if (!spec.rings.empty())
        o.insert("rings", stringsToJson(spec.rings));
    if (!spec.fluids.empty())
        o.insert("fluids", stringsToJson(spec.fluids));
    if (spec.order)
        o.insert("order", *spec.order);
    return o;
}

FigureSpec figureSpecFromJson(const QJsonObject &o, const std::string &file,
                              const std::string &field)
{
    const FigureReader r(o, file, field);
    r.rejectUnknownKeys();
    FigureSpec spec;
    spec.id = r.string("id");
    if (!validId(spec.id))
        r.fail(r.at("id"), "expected a non-empty file base name (letters, digits, '_', '-', "
                           "'.'; not starting with '.'), found \"" +
                               spec.id + "\"");
    spec.title = r.has("title") ? r.string("title") : spec.id;
    spec.quantity = parseQuantity(r);
    spec.series = parseSeries(r);
    spec.rings = r.strings("rings");
    spec.fluids = r.strings("fluids");
    if (r.has("order")) {
        const QJsonValue v = o.value(QLatin1String("order"));
        if (!v.isDouble() || !std::isfinite(v.toDouble()) || !(v.toDouble() > 0.0))
            r.fail(r.at("order"), "expected an engine order > 0");
        if (spec.quantity != FigureQuantity::CasingAmplitudeVsSpeed &&
            spec.quantity != FigureQuantity::StiffnessVsFrequency)
            r.fail(r.at("order"), "only casing_amplitude_vs_speed and stiffness_vs_frequency "
                                  "figures take an order");
        spec.order = v.toDouble();
    }
    return spec;
}

} // namespace torsion::core
