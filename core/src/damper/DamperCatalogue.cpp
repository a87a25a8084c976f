#include <torsion/core/damper/DamperCatalogue.h>

#include <torsion/core/Error.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace torsion::core {

namespace {

const char *const kBuiltInPath = ":/torsion/catalogue/damper_catalogue.json";

class Reader
{
public:
    explicit Reader(std::string source) : m_source(std::move(source)) {}

    [[noreturn]] void fail(const std::string &pointer, const std::string &message) const
    {
        throw InputError(InputLocation{m_source, 0, 0, pointer}, message);
    }

    [[nodiscard]] QJsonObject object(const QJsonValue &v, const std::string &pointer) const
    {
        if (!v.isObject())
            fail(pointer, "expected a JSON object");
        return v.toObject();
    }

    [[nodiscard]] QJsonArray array(const QJsonObject &o, const char *key,
                                   const std::string &pointer) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isArray())
            fail(pointer + "/" + key, "expected a JSON array");
        return v.toArray();
    }

    [[nodiscard]] std::string string(const QJsonObject &o, const char *key,
                                     const std::string &pointer) const
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isString() || v.toString().trimmed().isEmpty())
            fail(pointer + "/" + key, "expected a non-empty string");
        return v.toString().trimmed().toStdString();
    }

    /// A positive number, given plainly or as {"value": x, "assumption": bool, "note": "..."}.
    [[nodiscard]] double positive(const QJsonObject &o, const char *key, const std::string &pointer,
                                  bool *assumed = nullptr) const
    {
        const std::string where = pointer + "/" + key;
        QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            fail(where, "missing; expected a number > 0");
        if (v.isObject()) {
            const QJsonObject inner = v.toObject();
            if (assumed)
                *assumed = inner.value(QLatin1String("assumption")).toBool(false);
            v = inner.value(QLatin1String("value"));
            if (!v.isDouble())
                fail(where + "/value", "expected a number > 0");
        } else if (assumed) {
            *assumed = false;
        }
        const double x = v.toDouble(std::nan(""));
        if (!v.isDouble() || !std::isfinite(x) || !(x > 0.0))
            fail(where, "expected a number > 0");
        return x;
    }

private:
    std::string m_source;
};

std::string normalised(std::string_view id)
{
    std::string s;
    for (char ch : id) {
        if (ch == ' ' || ch == '.' || ch == '_')
            continue;
        s += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    return s;
}

template <typename Spec> const Spec *find(const std::vector<Spec> &list, std::string_view id)
{
    for (const auto &s : list) {
        if (s.id == id)
            return &s;
    }
    const std::string key = normalised(id);
    for (const auto &s : list) {
        if (normalised(s.id) == key)
            return &s;
    }
    return nullptr;
}

template <typename Spec> std::string joinIds(const std::vector<Spec> &list)
{
    std::string s;
    for (const auto &spec : list)
        s += (s.empty() ? "" : ", ") + spec.id;
    return s;
}

} // namespace

std::string_view seriesCode(RingSeries series) noexcept
{
    switch (series) {
    case RingSeries::LateralGap:
        return "L";
    case RingSeries::PeripheralGap:
        return "P";
    case RingSeries::Standard:
        return "S";
    }
    return "?";
}

DamperCatalogue DamperCatalogue::fromJson(const QByteArray &json, const std::string &source)
{
    const Reader rd(source);
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError)
        throw InputError(InputLocation{source, 0, 0, {}}, "invalid JSON at byte " +
                                                              std::to_string(err.offset) + ": " +
                                                              err.errorString().toStdString());
    const QJsonObject root =
        rd.object(doc.isObject() ? QJsonValue(doc.object()) : QJsonValue(), "");
    if (root.value(QLatin1String("format")).toString() !=
        QLatin1String("torsionbench-damper-catalogue"))
        rd.fail("/format", "expected \"torsionbench-damper-catalogue\"");
    if (root.value(QLatin1String("version")).toInt(0) != 1)
        rd.fail("/version", "expected catalogue version 1");

    DamperCatalogue cat;
    const QJsonObject casing = rd.object(root.value(QLatin1String("casing")), "/casing");
    cat.m_casing.internalWidth_m = rd.positive(casing, "internal_width_m", "/casing");
    cat.m_casing.internalOuterRadius_m =
        rd.positive(casing, "internal_outer_radius_m", "/casing");
    cat.m_casing.innerPeripheralGap_m = rd.positive(casing, "inner_peripheral_gap_m", "/casing");
    bool densityAssumed = true;
    cat.m_defaultDensity = rd.positive(root, "fluid_density_kg_m3", "", &densityAssumed);
    cat.m_ringDensity = rd.positive(root, "ring_material_density_kg_m3", "");

    const QJsonArray rings = rd.array(root, "rings", "");
    for (qsizetype i = 0; i < rings.size(); ++i) {
        const std::string ptr = "/rings/" + std::to_string(i);
        const QJsonObject o = rd.object(rings.at(i), ptr);
        RingSpec r;
        r.id = rd.string(o, "id", ptr);
        if (cat.findRing(r.id) != nullptr)
            rd.fail(ptr + "/id", "duplicate ring id '" + r.id + "'");
        const std::string series = rd.string(o, "series", ptr);
        if (series == "L")
            r.series = RingSeries::LateralGap;
        else if (series == "P")
            r.series = RingSeries::PeripheralGap;
        else if (series == "S")
            r.series = RingSeries::Standard;
        else
            rd.fail(ptr + "/series", "expected \"L\", \"P\" or \"S\", found \"" + series + "\"");
        r.inertia_kg_m2 = rd.positive(o, "inertia_kg_m2", ptr);
        r.dimensions.width_m = rd.positive(o, "width_m", ptr);
        r.dimensions.outerRadius_m = rd.positive(o, "outer_radius_m", ptr);
        r.dimensions.innerRadius_m = rd.positive(o, "inner_radius_m", ptr);
        if (!(r.dimensions.innerRadius_m < r.dimensions.outerRadius_m))
            rd.fail(ptr + "/inner_radius_m", "expected an inner radius below the outer radius");
        cat.m_rings.push_back(std::move(r));
    }

    const QJsonArray fluids = rd.array(root, "fluids", "");
    for (qsizetype i = 0; i < fluids.size(); ++i) {
        const std::string ptr = "/fluids/" + std::to_string(i);
        const QJsonObject o = rd.object(fluids.at(i), ptr);
        FluidSpec f;
        f.id = rd.string(o, "id", ptr);
        if (cat.findFluid(f.id) != nullptr)
            rd.fail(ptr + "/id", "duplicate fluid id '" + f.id + "'");
        f.kinematicViscosity_m2_s = rd.positive(o, "kinematic_viscosity_m2_s", ptr);
        if (o.contains(QLatin1String("density_kg_m3"))) {
            f.density_kg_m3 = rd.positive(o, "density_kg_m3", ptr, &f.densityAssumed);
        } else {
            f.density_kg_m3 = cat.m_defaultDensity;
            f.densityAssumed = densityAssumed;
        }
        f.standard = o.value(QLatin1String("standard")).toBool(false);
        cat.m_fluids.push_back(std::move(f));
    }
    if (cat.m_rings.empty())
        rd.fail("/rings", "expected at least one ring");
    if (cat.m_fluids.empty())
        rd.fail("/fluids", "expected at least one fluid");
    // Every ring must fit the casing: gapsInCasing names the offending dimension.
    for (std::size_t i = 0; i < cat.m_rings.size(); ++i) {
        try {
            (void)gapsInCasing(cat.m_rings[i].dimensions, cat.m_casing);
        } catch (const InputError &e) {
            rd.fail("/rings/" + std::to_string(i) + "/" + e.location().field, e.message());
        }
    }
    return cat;
}

DamperCatalogue DamperCatalogue::fromFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot open the damper catalogue: " + file.errorString().toStdString());
    return fromJson(file.readAll(), path.toStdString());
}

const DamperCatalogue &DamperCatalogue::builtIn()
{
    static const DamperCatalogue catalogue = fromFile(QString::fromLatin1(kBuiltInPath));
    return catalogue;
}

const RingSpec *DamperCatalogue::findRing(std::string_view id) const noexcept
{
    return find(m_rings, id);
}

const FluidSpec *DamperCatalogue::findFluid(std::string_view id) const noexcept
{
    return find(m_fluids, id);
}

const RingSpec &DamperCatalogue::ring(std::string_view id) const
{
    if (const RingSpec *r = findRing(id))
        return *r;
    throw InputError(InputLocation{{}, 0, 0, "ring"},
                     "unknown ring '" + std::string(id) + "'; known rings: " + joinIds(m_rings));
}

const FluidSpec &DamperCatalogue::fluid(std::string_view id) const
{
    if (const FluidSpec *f = findFluid(id))
        return *f;
    throw InputError(InputLocation{{}, 0, 0, "fluid"},
                     "unknown fluid '" + std::string(id) + "'; known fluids: " + joinIds(m_fluids));
}

DamperGaps DamperCatalogue::gaps(const RingSpec &ring) const
{
    return gapsInCasing(ring.dimensions, m_casing);
}

double DamperCatalogue::damperConstant_m3(const RingSpec &ring) const
{
    return damperConstant(ring.dimensions, gaps(ring));
}

std::vector<std::string> DamperCatalogue::ringIds() const
{
    std::vector<std::string> ids;
    for (const auto &r : m_rings)
        ids.push_back(r.id);
    return ids;
}

std::vector<std::string> DamperCatalogue::fluidIds() const
{
    std::vector<std::string> ids;
    for (const auto &f : m_fluids)
        ids.push_back(f.id);
    return ids;
}

} // namespace torsion::core
