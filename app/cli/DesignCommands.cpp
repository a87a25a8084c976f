// torsionbench-cli design: the damper design search (core/crankshaft/DesignSearch.h) on a model,
// with fitted fluid laws (fit-fluid --json) for fluid designs.

#include "CliCommon.h"

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/campaign/FluidLawFile.h>
#include <torsion/core/crankshaft/DesignSearch.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/damper/DamperCatalogue.h>
#include <torsion/core/Error.h>

#include <cstdio>

namespace torsion::cli {

namespace {

using core::DesignFluid;

/// "NAME=LO:HI:N" -> the variable with N evenly spaced values from LO to HI (N = 1: LO).
core::DesignVariable parseVary(const QString &text)
{
    const qsizetype eq = text.indexOf(QLatin1Char('='));
    const QStringList parts = text.mid(eq + 1).split(QLatin1Char(':'));
    if (eq <= 0 || parts.size() != 3)
        throw UsageError(
            QStringLiteral("--vary: expected NAME=LO:HI:N, found '%1'").arg(text).toStdString());
    core::DesignVariable v;
    v.name = text.left(eq).trimmed().toStdString();
    const QString option = QStringLiteral("--vary ") + text.left(eq);
    const double lo = parseNumber(parts[0], option), hi = parseNumber(parts[1], option);
    bool ok = false;
    const int n = parts[2].trimmed().toInt(&ok);
    if (!ok || n < 1 || n > 1000000)
        throw UsageError(QStringLiteral("%1: expected a point count N >= 1, found '%2'")
                             .arg(option, parts[2])
                             .toStdString());
    if (n > 1 && !(hi > lo))
        throw UsageError(QStringLiteral("%1: expected LO < HI").arg(option).toStdString());
    for (int i = 0; i < n; ++i)
        v.values.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
    return v;
}

std::string fittedSource(const core::CampaignFluidLaw &law, const QString &file)
{
    return "fitted (" + file.toStdString() + ", at " + num(law.temperature_K, 4).toStdString() +
           " K)";
}

struct FluidChoice
{
    std::optional<DesignFluid> reference;
    std::vector<DesignFluid> fluids;
};

FluidChoice chooseFluids(const Arguments &a, const core::CrankshaftModel &model)
{
    FluidChoice choice;
    if (!a.has(QStringLiteral("--fluid-law"))) {
        if (a.has(QStringLiteral("--fluids")) || a.has(QStringLiteral("--fluid")))
            throw UsageError("--fluids/--fluid need --fluid-law FIT.json");
        return choice;
    }
    const QString file = a.value(QStringLiteral("--fluid-law"));
    const std::vector<core::CampaignFluidLaw> laws = core::readFluidLawFile(file);
    std::string id = a.value(QStringLiteral("--fluid")).toStdString();
    if (id.empty() && model.damper && model.damper->fluidReference)
        id = model.damper->fluidReference->fluid;
    if (id.empty() && laws.size() == 1)
        id = laws.front().fluid;
    const core::CampaignFluidLaw *law = id.empty() ? nullptr : core::findFluidLaw(laws, id);
    if (!law) {
        QStringList known;
        for (const core::CampaignFluidLaw &l : laws)
            known << QString::fromStdString(l.fluid);
        throw core::InputError(
            core::InputLocation{file.toStdString(), 0, 0, "fluids"},
            (id.empty() ? std::string("name the model's fluid with --fluid")
                        : "no fitted law for fluid \"" + id + "\"") +
                " (the file has: " + known.join(QStringLiteral(", ")).toStdString() + ")");
    }
    choice.reference = core::designFluid(*law, fittedSource(*law, file));
    if (a.has(QStringLiteral("--fluids"))) {
        const QString list = a.value(QStringLiteral("--fluids"));
        std::vector<std::string> ids;
        if (list == QLatin1String("catalogue"))
            ids = core::DamperCatalogue::builtIn().fluidIds();
        else
            for (const QString &s : list.split(QLatin1Char(','), Qt::SkipEmptyParts))
                ids.push_back(s.trimmed().toStdString());
        for (const std::string &f : ids)
            choice.fluids.push_back(core::designFluid(f, laws, *choice.reference,
                                                      "fitted (" + file.toStdString() + ")"));
    }
    return choice;
}

core::DesignRequest designRequest(const Arguments &a, const core::CrankshaftModel &model)
{
    core::DesignRequest r;
    if (!a.has(QStringLiteral("--objective")))
        throw UsageError("--objective: expected peak-stress, peak-amplitude, heat or peak-frf");
    r.objective = core::parseDesignObjective(a.value(QStringLiteral("--objective")).toStdString());
    for (const QString &v : a.values(QStringLiteral("--vary")))
        r.variables.push_back(parseVary(v));
    FluidChoice fluids = chooseFluids(a, model);
    r.referenceFluid = std::move(fluids.reference);
    r.fluids = std::move(fluids.fluids);
    if (a.has(QStringLiteral("--envelope"))) {
        const std::vector<double> e = parseNumberList(
            a.value(QStringLiteral("--envelope")).replace(QLatin1Char(':'), QLatin1Char(',')),
            QStringLiteral("--envelope"));
        if (e.size() != 3)
            throw UsageError("--envelope: expected WIDTH:OUTER_RADIUS:HUB_RADIUS in metres");
        r.envelope = core::CasingEnvelope{e[0], e[1], e[2]};
    }
    if (a.has(QStringLiteral("--heat-limit")))
        r.heatLoadLimit_W_per_m2 =
            parseNumber(a.value(QStringLiteral("--heat-limit")), QStringLiteral("--heat-limit"));
    r.threads = positiveInteger(a, QStringLiteral("--threads"), 0);
    if (r.objective == core::DesignObjective::PeakFrf) {
        for (const char *o : {"--input", "--output", "--freqs"})
            if (!a.has(QLatin1String(o)))
                throw UsageError(std::string(o) + ": required by --objective peak-frf");
        r.input = dofIndex(model, a.value(QStringLiteral("--input")), "--input", false);
        r.output = dofIndex(model, a.value(QStringLiteral("--output")), "--output", true);
        r.frequencies_Hz =
            parseRange(a.value(QStringLiteral("--freqs")), QStringLiteral("--freqs"));
    } else {
        r.orders =
            a.has(QStringLiteral("--orders"))
                ? parseNumberList(a.value(QStringLiteral("--orders")), QStringLiteral("--orders"))
                : core::defaultOrders();
        r.speeds_rpm =
            parseRange(a.value(QStringLiteral("--speeds"), QStringLiteral("1000:3000:10")),
                       QStringLiteral("--speeds"));
    }
    return r;
}

QString describe(const core::DesignResult &r, const core::DesignPoint &d)
{
    QStringList parts;
    for (std::size_t i = 0; i < r.variables.size() && i < d.values.size(); ++i)
        parts << QStringLiteral("%1=%2").arg(QString::fromStdString(r.variables[i]),
                                             num(d.values[i], 5));
    if (!d.fluid.empty())
        parts << QStringLiteral("fluid=%1").arg(QString::fromStdString(d.fluid));
    return parts.isEmpty() ? QStringLiteral("(model's damper)") : parts.join(QLatin1Char(' '));
}

QString objectiveText(const core::DesignResult &r, const core::DesignPoint &d)
{
    switch (r.objective) {
    case core::DesignObjective::PeakStress:
        return QStringLiteral("%1 MPa").arg(num(d.objective / 1e6, 5));
    case core::DesignObjective::PeakAmplitude:
        return QStringLiteral("%1 mrad").arg(num(d.objective * 1e3, 5));
    case core::DesignObjective::HeatLoad:
        return QStringLiteral("%1 W/m^2").arg(num(d.objective, 5));
    case core::DesignObjective::PeakFrf:
        return QStringLiteral("%1 rad/(N m) at %2 Hz")
            .arg(num(d.objective, 6), num(d.peakFrfFrequency_Hz, 6));
    }
    return {};
}

void printResult(const core::DesignResult &r)
{
    std::size_t feasible = 0;
    for (const core::DesignPoint &d : r.designs)
        feasible += d.feasible ? 1 : 0;
    std::printf("objective %s: %zu designs, %zu feasible (heat-load limit %.0f W/m^2)\n",
                core::designObjectiveName(r.objective).data(), r.designs.size(), feasible,
                r.heatLoadLimit_W_per_m2);
    for (const std::string &n : r.notes)
        std::printf("note: %s\n", n.c_str());
    std::printf("reference (model's damper): %s, ring %s kg\n",
                qPrintable(objectiveText(r, r.reference)),
                qPrintable(num(r.reference.ringMass_kg, 4)));
    if (!r.best) {
        std::printf("no feasible design\n");
        return;
    }
    const core::DesignPoint &b = r.designs[*r.best];
    std::printf("best: %s: %s, ring %s kg\n", qPrintable(describe(r, b)),
                qPrintable(objectiveText(r, b)), qPrintable(num(b.ringMass_kg, 4)));
    std::printf("Pareto front (objective against ring mass), %zu designs:\n", r.pareto.size());
    TextTable t({QStringLiteral("index"), QStringLiteral("ring_kg"),
                 QStringLiteral("inertia_kg_m2"), QStringLiteral("objective"),
                 QStringLiteral("heat_W_per_m2"), QStringLiteral("design")});
    for (std::size_t i : r.pareto) {
        const core::DesignPoint &d = r.designs[i];
        t.addRow({QString::number(i), num(d.ringMass_kg, 4), num(d.ringInertia_kg_m2, 4),
                  objectiveText(r, d), num(d.peakHeatLoad_W_per_m2, 4), describe(r, d)});
    }
    t.print();
}

int runDesign(const QStringList &args)
{
    const Arguments a(
        args,
        {QStringLiteral("--fluid-law"), QStringLiteral("--fluid"), QStringLiteral("--fluids"),
         QStringLiteral("--vary"), QStringLiteral("--objective"), QStringLiteral("--orders"),
         QStringLiteral("--speeds"), QStringLiteral("--input"), QStringLiteral("--output"),
         QStringLiteral("--freqs"), QStringLiteral("--envelope"), QStringLiteral("--heat-limit"),
         QStringLiteral("--threads")},
        {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "MODEL");
    const core::CrankshaftModel model = core::loadModel(path);
    const core::DesignRequest request = designRequest(a, model);
    std::optional<core::EngineExcitation> excitation;
    if (request.objective != core::DesignObjective::PeakFrf) {
        if (!model.engine)
            throw core::InputError(
                core::InputLocation{path.toStdString(), 0, 0, "/engine"},
                "design needs the \"engine\" section (excitation) for --objective " +
                    std::string(core::designObjectiveName(request.objective)));
        excitation.emplace(model, modelDir(path));
    }
    const core::DesignResult result =
        core::searchDamperDesigns(model, excitation ? &*excitation : nullptr, request);
    if (a.flag(QStringLiteral("--json"))) {
        QJsonObject o = core::designResultToJson(result);
        o.insert(QStringLiteral("model"), path);
        printJson(o);
    } else {
        printResult(result);
    }
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("design",
                    "design MODEL --objective peak-stress|peak-amplitude|heat|peak-frf "
                    "[--vary NAME=LO:HI:N ...] [--fluid-law FIT.json [--fluid ID] "
                    "[--fluids catalogue|ID,...]] [--orders LIST] [--speeds A:B:STEP] "
                    "[--input S --output S --freqs F0:F1:STEP] [--envelope B:R:r] "
                    "[--heat-limit W_PER_M2] [--threads N] [--json]",
                    &runDesign);

} // namespace torsion::cli
