// The campaign's figures from its analysed runs (FigureSpec.h): selection by the spec's filters,
// one builder per quantity, and their `campaign --json` form.

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/campaign/CampaignAnalysis.h>

#include "CampaignFigures.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <map>

namespace torsion::core {

namespace {

template <typename T> bool admits(const std::vector<T> &filter, const T &value)
{
    return filter.empty() || std::find(filter.begin(), filter.end(), value) != filter.end();
}

bool selects(const FigureSpec &spec, const CampaignRunResult &r)
{
    return r.ok && admits(spec.series, r.run.series) && admits(spec.rings, r.run.ring) &&
           admits(spec.fluids, r.run.fluid);
}

/// A point of run `r` with its run's identity filled in.
FigurePoint pointOf(const CampaignRunResult &r)
{
    FigurePoint p;
    p.ring = r.run.ring;
    p.fluid = r.run.fluid;
    p.series = r.run.series;
    p.kinematicViscosity_m2_s = r.kinematicViscosity_m2_s;
    p.ringInertia_kg_m2 = r.ringInertia_kg_m2;
    return p;
}

void addCurves(const CampaignRunResult &r, std::vector<AmplitudeCurve> &out)
{
    std::map<double, AmplitudeCurve> curves; // ascending order
    for (const CampaignOrderPoint &p : r.orders) {
        AmplitudeCurve &c = curves[p.order];
        c.ring = r.run.ring;
        c.fluid = r.run.fluid;
        c.series = r.run.series;
        c.kinematicViscosity_m2_s = r.kinematicViscosity_m2_s;
        c.order = p.order;
        c.speed_rpm.push_back(p.speed_rpm);
        c.measured_rad.push_back(p.casingAmplitude_rad);
        c.computed_rad.push_back(p.computedCasingAmplitude_rad);
        c.computedStdErr_rad.push_back(p.computedCasingAmplitudeStdErr_rad);
    }
    for (auto &[order, curve] : curves)
        out.push_back(std::move(curve));
}

void addStiffnessVsFrequency(const CampaignRunResult &r, const FigureSpec &spec,
                             std::vector<FigurePoint> &out)
{
    for (const CampaignOrderPoint &o : r.orders) {
        if (!o.nearNaturalFrequency || (spec.order && std::abs(o.order - *spec.order) > 1e-9))
            continue;
        FigurePoint p = pointOf(r);
        p.x = o.frequency_Hz;
        p.value = o.stiffness_Nm_per_rad;
        p.stdErr = o.stiffnessStdErr_Nm_per_rad;
        p.order = o.order;
        p.illConditioned = o.illConditioned;
        p.tapeLimited = o.tapeLimited;
        p.conditioningNote = o.conditioningNote;
        out.push_back(std::move(p));
    }
}

/// Why a run has no representative value: no well-conditioned point near the natural
/// frequency, with the damper area's reasons among the points there (grouped by the reason's
/// words before its numbers, most frequent first) and one full note as an example.
std::string noRepresentativeNote(const CampaignRunResult &r)
{
    std::map<std::string, int> reasons;
    std::string example;
    int near = 0;
    for (const CampaignOrderPoint &p : r.orders) {
        if (!p.nearNaturalFrequency)
            continue;
        ++near;
        for (std::size_t begin = 0; begin < p.conditioningNote.size();) {
            const std::size_t end =
                std::min(p.conditioningNote.find("; ", begin), p.conditioningNote.size());
            const std::string reason = p.conditioningNote.substr(begin, end - begin);
            ++reasons[reason.substr(0, reason.find(':'))];
            begin = end + 2;
        }
        if (example.empty())
            example = p.conditioningNote;
    }
    std::string note = "no well-conditioned point near the natural frequency";
    if (near == 0)
        return note + " (the run has no point there)";
    std::vector<std::pair<std::string, int>> sorted(reasons.begin(), reasons.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto &a, const auto &b) { return a.second > b.second; });
    note += " (" + std::to_string(near) + " points there, all ill-conditioned";
    for (std::size_t i = 0; i < sorted.size(); ++i)
        note +=
            (i == 0 ? ": " : ", ") + sorted[i].first + " " + std::to_string(sorted[i].second) + "x";
    if (!example.empty())
        note += "; e.g. " + example;
    return note + ")";
}

FigurePoint representativePoint(const CampaignRunResult &r, bool stiffness)
{
    FigurePoint p = pointOf(r);
    p.x = r.kinematicViscosity_m2_s;
    p.value = stiffness ? r.stiffness_Nm_per_rad : r.damping_Nms_per_rad;
    p.stdErr = stiffness ? r.stiffnessStdErr_Nm_per_rad : r.dampingStdErr_Nms_per_rad;
    p.illConditioned = r.wellConditionedPoints == 0;
    if (p.illConditioned) {
        p.conditioningNote = noRepresentativeNote(r);
    } else {
        // The representative value falls back to tape-limited points only when no half-order
        // point qualifies (CampaignRunResult).
        p.tapeLimited = std::none_of(r.orders.begin(), r.orders.end(), [](const auto &o) {
            return o.nearNaturalFrequency && !o.illConditioned && !o.tapeLimited;
        });
    }
    return p;
}

QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

QJsonArray curvesToJson(const std::vector<AmplitudeCurve> &curves)
{
    QJsonArray a;
    for (const AmplitudeCurve &c : curves)
        a.append(
            QJsonObject{{"ring", qs(c.ring)},
                        {"fluid", qs(c.fluid)},
                        {"order", c.order},
                        {"speed_rpm", jsonNumbers(c.speed_rpm)},
                        {"measured_amplitude_rad", jsonNumbers(c.measured_rad)},
                        {"computed_amplitude_rad", jsonNumbers(c.computed_rad)},
                        {"computed_amplitude_uncertainty_rad", jsonNumbers(c.computedStdErr_rad)}});
    return a;
}

QJsonArray pointsToJson(const FigureData &figure)
{
    const FigureQuantity q = figure.spec.quantity;
    const bool perBlock = q == FigureQuantity::StiffnessVsFrequency;
    const bool stiffness = q != FigureQuantity::DampingVsViscosity;
    const QLatin1String xKey(perBlock ? "frequency_hz" : "kinematic_viscosity_m2_s");
    const QLatin1String valueKey(stiffness ? "stiffness_Nm_per_rad" : "damping_Nms_per_rad");
    const QLatin1String stdErrKey(stiffness ? "stiffness_uncertainty_Nm_per_rad"
                                            : "damping_uncertainty_Nms_per_rad");
    QJsonArray a;
    for (const FigurePoint &p : figure.points) {
        QJsonObject o{{"ring", qs(p.ring)},
                      {"fluid", qs(p.fluid)},
                      {xKey, jsonNumber(p.x)},
                      {valueKey, jsonNumber(p.value)},
                      {stdErrKey, jsonNumber(p.stdErr)},
                      {"ill_conditioned", p.illConditioned}};
        if (perBlock) {
            o.insert("order", p.order);
            o.insert("tape_limited", p.tapeLimited);
        }
        a.append(o);
    }
    return a;
}

} // namespace

std::vector<FigureData> buildFigures(const std::vector<CampaignRunResult> &runs,
                                     const std::vector<FigureSpec> &specs)
{
    std::vector<FigureData> figures;
    figures.reserve(specs.size());
    for (const FigureSpec &spec : specs) {
        FigureData f{spec, {}, {}, {}};
        for (const CampaignRunResult &r : runs) {
            if (!selects(spec, r))
                continue;
            switch (spec.quantity) {
            case FigureQuantity::CasingAmplitudeVsSpeed:
                addCurves(r, f.curves);
                break;
            case FigureQuantity::StiffnessVsFrequency:
                addStiffnessVsFrequency(r, spec, f.points);
                break;
            case FigureQuantity::StiffnessVsViscosity:
                f.points.push_back(representativePoint(r, true));
                break;
            case FigureQuantity::DampingVsViscosity:
                f.points.push_back(representativePoint(r, false));
                break;
            }
        }
        figures.push_back(std::move(f));
    }
    return figures;
}

const FigureData *CampaignResult::figure(std::string_view id) const
{
    for (const FigureData &f : figures)
        if (f.spec.id == id)
            return &f;
    return nullptr;
}

QJsonObject detail::figuresToJson(const std::vector<FigureData> &figures)
{
    QJsonObject o;
    for (const FigureData &f : figures)
        o.insert(qs(f.spec.id), f.spec.quantity == FigureQuantity::CasingAmplitudeVsSpeed
                                    ? curvesToJson(f.curves)
                                    : pointsToJson(f));
    return o;
}

} // namespace torsion::core
