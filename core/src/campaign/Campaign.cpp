#include <torsion/core/campaign/Campaign.h>
#include <torsion/core/Error.h>

#include <torsion/core/campaign/FluidLawFile.h>

#include "campaign/CampaignJsonReader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSaveFile>

#include <cmath>

namespace torsion::core {

namespace {

constexpr const char *kFormat = "torsionbench-campaign";
constexpr int kVersion = 1;

using campaign_json::parseFluidLaws;
using campaign_json::parseModes;
using campaign_json::Reader;

RingSeries parseSeries(const Reader &r, const char *key)
{
    const std::string s = r.string(key);
    if (s == "L")
        return RingSeries::LateralGap;
    if (s == "P")
        return RingSeries::PeripheralGap;
    if (s == "S")
        return RingSeries::Standard;
    r.fail(r.at(key), "expected \"L\", \"P\" or \"S\", found \"" + s + "\"");
}

CampaignAnalysisSettings parseAnalysis(const Reader &r)
{
    CampaignAnalysisSettings a;
    a.orders = r.numbers("orders", true);
    if (a.orders.empty())
        r.fail(r.at("orders"), "expected at least one order");
    a.blockRevolutions = r.number("block_revolutions");
    a.overlap = r.number("overlap", false, true);
    if (a.overlap >= 1.0)
        r.fail(r.at("overlap"), "expected 0 <= overlap < 1");
    a.window = r.string("window");
    if (a.window != "hann" && a.window != "rectangular")
        r.fail(r.at("window"), "expected \"hann\" or \"rectangular\", found \"" + a.window + "\"");
    a.nearNaturalBand_Hz = r.number("near_natural_band_hz", 0.0, false, true);
    return a;
}

GeneratorTruth parseTruth(const Reader &r)
{
    GeneratorTruth t;
    const double seed = r.number("seed", false, true);
    if (seed != std::floor(seed) || seed > 9007199254740992.0)
        r.fail(r.at("seed"), "expected an integer 0 <= seed <= 2^53");
    t.seed = static_cast<std::uint64_t>(seed);
    t.temperature_K = r.number("temperature_K");

    const Reader casing = r.object("casing");
    t.casingInnerWidth_m = casing.number("internal_width_m");
    t.casingInnerOuterRadius_m = casing.number("internal_outer_radius_m");
    t.innerGap_m = casing.number("inner_peripheral_gap_m");

    const QJsonArray fluids = r.array("fluids");
    for (qsizetype i = 0; i < fluids.size(); ++i) {
        const Reader f = r.element(fluids, "fluids", i);
        FluidTruth ft;
        ft.fluid = f.string("fluid");
        ft.kinematicViscosity_m2_s = f.number("kinematic_viscosity_m2_s");
        ft.density_kg_m3 = f.number("density_kg_m3");
        ft.referenceTemperature_K = f.number("reference_temperature_K");
        ft.activationEnergy_J_per_mol = f.number("activation_energy_J_per_mol", false, true);
        ft.shiftFactor = f.number("shift_factor");
        ft.plateauModulus_Pa = f.number("plateau_modulus_Pa", 0.0, false, true);
        ft.modes = parseModes(f);
        t.fluids.push_back(std::move(ft));
    }
    const QJsonArray rings = r.array("rings");
    for (qsizetype i = 0; i < rings.size(); ++i) {
        const Reader g = r.element(rings, "rings", i);
        RingTruth rt;
        rt.ring = g.string("ring");
        rt.inertia_kg_m2 = g.number("inertia_kg_m2");
        rt.width_m = g.number("width_m");
        rt.outerRadius_m = g.number("outer_radius_m");
        rt.innerRadius_m = g.number("inner_radius_m", false, true);
        rt.lateralGap_m = g.number("lateral_gap_m");
        rt.outerGap_m = g.number("outer_gap_m");
        rt.innerGap_m = g.number("inner_gap_m");
        rt.damperConstant_m3 = g.number("damper_constant_m3");
        t.rings.push_back(std::move(rt));
    }

    const Reader runUp = r.object("run_up");
    t.speedStart_rpm = runUp.number("speed_start_rpm");
    t.speedEnd_rpm = runUp.number("speed_end_rpm");
    t.duration_s = runUp.number("duration_s");
    t.driftAmplitude_rpm = runUp.number("drift_amplitude_rpm", false, true);
    t.driftPeriod_s = runUp.number("drift_period_s");
    t.loadFraction = runUp.number("load_fraction", false, true);

    const Reader chain = r.object("measuring_chain");
    t.stripesCasing = chain.integer("stripes_casing", 2);
    t.stripesRing = chain.integer("stripes_ring", 2);
    t.buttJointError = chain.number("butt_joint_error", false, false);
    t.stripeWidthErrorRms = chain.number("stripe_width_error_rms", false, true);
    t.edgeJitter_s = chain.number("edge_jitter_s", false, true);
    t.counterClock_Hz = chain.number("counter_clock_Hz");
    t.synthesisOrders = r.numbers("synthesis_orders", true);
    return t;
}

/// The campaign's figure list; ids must be unique (they name exports and JSON keys).
std::vector<FigureSpec> parseFigures(const Reader &root, const std::string &file)
{
    const QJsonArray a = root.array("figures");
    std::vector<FigureSpec> figures;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const std::string p = "/figures/" + std::to_string(i);
        if (!a.at(i).isObject())
            root.fail(p, "expected a figure object");
        FigureSpec f = figureSpecFromJson(a.at(i).toObject(), file, p);
        for (const FigureSpec &g : figures)
            if (g.id == f.id)
                root.fail(p + "/id", "figure id \"" + f.id + "\" is used twice");
        figures.push_back(std::move(f));
    }
    return figures;
}

QJsonArray toArray(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(x);
    return a;
}

QJsonArray modesToJson(const std::vector<MaxwellMode> &modes)
{
    QJsonArray a;
    for (const MaxwellMode &m : modes)
        a.append(QJsonObject{{"viscosity_Pa_s", m.viscosity_Pa_s},
                             {"relaxation_time_s", m.relaxationTime_s}});
    return a;
}

QJsonArray fluidLawsToJson(const std::vector<CampaignFluidLaw> &laws)
{
    QJsonArray a;
    for (const CampaignFluidLaw &law : laws) {
        QJsonObject o{{"fluid", QString::fromStdString(law.fluid)},
                      {"temperature_K", law.temperature_K},
                      {"modes", modesToJson(law.modes)}};
        if (!law.covariance.empty())
            o.insert("covariance", toArray(law.covariance));
        a.append(o);
    }
    return a;
}

QJsonObject truthToJson(const GeneratorTruth &t)
{
    QJsonObject o;
    o.insert("seed", static_cast<double>(t.seed));
    o.insert("temperature_K", t.temperature_K);
    o.insert("casing", QJsonObject{{"internal_width_m", t.casingInnerWidth_m},
                                   {"internal_outer_radius_m", t.casingInnerOuterRadius_m},
                                   {"inner_peripheral_gap_m", t.innerGap_m}});
    o.insert("damper_model",
             QStringLiteral("k(w) + j w c(w) = j w K_g mu*(w), mu*(w) = sum_i mu_i / (1 + j w "
                            "lambda_i) at temperature_K (modes already shifted by shift_factor "
                            "= a_T, Arrhenius); K_g from Eq. 3 with the ring's gaps"));
    QJsonArray fluids;
    for (const FluidTruth &f : t.fluids) {
        const QJsonArray modes = modesToJson(f.modes);
        fluids.append(QJsonObject{{"fluid", QString::fromStdString(f.fluid)},
                                  {"kinematic_viscosity_m2_s", f.kinematicViscosity_m2_s},
                                  {"density_kg_m3", f.density_kg_m3},
                                  {"reference_temperature_K", f.referenceTemperature_K},
                                  {"activation_energy_J_per_mol", f.activationEnergy_J_per_mol},
                                  {"shift_factor", f.shiftFactor},
                                  {"plateau_modulus_Pa", f.plateauModulus_Pa},
                                  {"modes", modes}});
    }
    o.insert("fluids", fluids);
    QJsonArray rings;
    for (const RingTruth &g : t.rings)
        rings.append(QJsonObject{{"ring", QString::fromStdString(g.ring)},
                                 {"inertia_kg_m2", g.inertia_kg_m2},
                                 {"width_m", g.width_m},
                                 {"outer_radius_m", g.outerRadius_m},
                                 {"inner_radius_m", g.innerRadius_m},
                                 {"lateral_gap_m", g.lateralGap_m},
                                 {"outer_gap_m", g.outerGap_m},
                                 {"inner_gap_m", g.innerGap_m},
                                 {"damper_constant_m3", g.damperConstant_m3}});
    o.insert("rings", rings);
    o.insert("run_up", QJsonObject{{"speed_start_rpm", t.speedStart_rpm},
                                   {"speed_end_rpm", t.speedEnd_rpm},
                                   {"duration_s", t.duration_s},
                                   {"drift_amplitude_rpm", t.driftAmplitude_rpm},
                                   {"drift_period_s", t.driftPeriod_s},
                                   {"load_fraction", t.loadFraction}});
    o.insert("measuring_chain", QJsonObject{{"stripes_casing", t.stripesCasing},
                                            {"stripes_ring", t.stripesRing},
                                            {"butt_joint_error", t.buttJointError},
                                            {"stripe_width_error_rms", t.stripeWidthErrorRms},
                                            {"edge_jitter_s", t.edgeJitter_s},
                                            {"counter_clock_Hz", t.counterClock_Hz}});
    o.insert("synthesis_orders", toArray(t.synthesisOrders));
    return o;
}

} // namespace

double FluidTruth::zeroShearViscosity_Pa_s() const
{
    double mu0 = 0.0;
    for (const MaxwellMode &m : modes)
        mu0 += m.viscosity_Pa_s;
    return mu0;
}

std::optional<double> ringDamperConstant_m3(const Campaign &campaign, const std::string &ring)
{
    if (campaign.truth)
        if (const RingTruth *t = campaign.truth->findRing(ring))
            return t->damperConstant_m3;
    const DamperCatalogue &cat = DamperCatalogue::builtIn();
    if (const RingSpec *spec = cat.findRing(ring))
        return cat.damperConstant_m3(*spec);
    return std::nullopt;
}

const CampaignFluidLaw *Campaign::fluidLaw(const std::string &fluid) const
{
    return findFluidLaw(fluidLaws, fluid);
}

const FluidTruth *GeneratorTruth::findFluid(const std::string &id) const
{
    for (const FluidTruth &f : fluids)
        if (f.fluid == id)
            return &f;
    return nullptr;
}

const RingTruth *GeneratorTruth::findRing(const std::string &id) const
{
    for (const RingTruth &r : rings)
        if (r.ring == id)
            return &r;
    return nullptr;
}

std::complex<double> GeneratorTruth::damperImpedance(const std::string &ring,
                                                     const std::string &fluid,
                                                     double omega_rad_s) const
{
    const RingTruth *r = findRing(ring);
    if (!r)
        throw InputError(InputLocation{{}, 0, 0, "ring"},
                         "ring '" + ring + "' is not in the generator truth");
    const FluidTruth *f = findFluid(fluid);
    if (!f)
        throw InputError(InputLocation{{}, 0, 0, "fluid"},
                         "fluid '" + fluid + "' is not in the generator truth");
    const DamperCoefficients kc =
        damperCoefficients(MaxwellFluid(f->modes), r->damperConstant_m3, omega_rad_s);
    return {kc.stiffness_Nm_per_rad, omega_rad_s * kc.damping_Nms_per_rad};
}

QString resolveModelPath(const QString &campaignPath, const Campaign &campaign)
{
    const QString model = QString::fromStdString(campaign.model);
    if (model == QLatin1String("default") || QFileInfo(model).isAbsolute())
        return model;
    return QFileInfo(campaignPath).absoluteDir().filePath(model);
}

QString resolveRunPath(const QString &campaignPath, const CampaignRun &run)
{
    const QString p = QString::fromStdString(run.path);
    if (QFileInfo(p).isAbsolute())
        return QDir::cleanPath(p);
    return QDir::cleanPath(QFileInfo(campaignPath).absoluteDir().filePath(p));
}

QString resolveProfilePath(const QString &campaignPath, const CampaignRun &run)
{
    if (run.profilePath.empty())
        return {};
    const QString p = QString::fromStdString(run.profilePath);
    if (QFileInfo(p).isAbsolute())
        return QDir::cleanPath(p);
    return QDir::cleanPath(QFileInfo(campaignPath).absoluteDir().filePath(p));
}

ImportedRun loadCampaignRun(const QString &campaignPath, const CampaignRun &run)
{
    const QString path = resolveRunPath(campaignPath, run);
    if (run.profile)
        return loadRunFile(path, &*run.profile);
    if (!run.profilePath.empty()) {
        const ImportProfile profile = loadImportProfile(resolveProfilePath(campaignPath, run));
        return loadRunFile(path, &profile);
    }
    return loadRunFile(path);
}

Campaign parseCampaign(const QByteArray &json, const QString &fileForErrors, bool checkRunFiles)
{
    const std::string file = fileForErrors.toStdString();
    const Reader root(campaign_json::parseObject(json, file), "", file);

    if (root.string("format") != kFormat)
        root.fail("/format", std::string("expected \"") + kFormat + "\"");
    if (root.number("version", false) != kVersion)
        root.fail("/version", "unsupported version (this build reads version 1)");

    Campaign c;
    c.name = root.string("name");
    c.synthetic = root.boolean("synthetic", false);
    c.syntheticLabel = root.string("synthetic_label", c.synthetic ? "SYNTHETIC" : "");
    c.model = root.string("model", "default");
    c.analysis = parseAnalysis(root.object("analysis"));

    const QJsonArray runs = root.array("runs");
    for (qsizetype i = 0; i < runs.size(); ++i) {
        const Reader r = root.element(runs, "runs", i);
        // A misspelt or misplaced key would otherwise be ignored without a word.
        r.rejectUnknownKeys(
            {"path", "ring", "fluid", "series", "included", "notes", "profile", "overrides"},
            "a run entry", {"ring_inertia_kg_m2", "kinematic_viscosity_m2_s", "temperature_K"},
            "it belongs in the run's \"overrides\" object");
        CampaignRun run;
        run.path = r.string("path");
        if (run.path.empty())
            r.fail(r.at("path"), "expected a non-empty path");
        run.ring = r.string("ring");
        run.fluid = r.string("fluid");
        run.series = parseSeries(r, "series");
        run.included = r.boolean("included", true);
        run.notes = r.string("notes", "");
        if (r.has("profile")) {
            const QJsonValue profile = r.value("profile");
            if (profile.isString() && !profile.toString().isEmpty())
                run.profilePath = profile.toString().toStdString();
            else if (profile.isObject())
                run.profile = importProfileFromJson(profile.toObject(), file, r.at("profile"));
            else
                r.fail(r.at("profile"),
                       "expected an import profile file name or an inline profile object");
        }
        if (r.has("overrides")) {
            const Reader o = r.object("overrides");
            o.rejectUnknownKeys({"ring_inertia_kg_m2", "kinematic_viscosity_m2_s", "temperature_K"},
                                "\"overrides\"");
            run.ringInertia_kg_m2 = o.optionalNumber("ring_inertia_kg_m2");
            run.kinematicViscosity_m2_s = o.optionalNumber("kinematic_viscosity_m2_s");
            run.temperature_K = o.optionalNumber("temperature_K");
        }
        if (checkRunFiles) {
            const QString resolved = resolveRunPath(fileForErrors, run);
            if (!QFileInfo(resolved).isFile())
                r.fail(r.at("path"), "run file '" + run.path + "' does not exist (looked for " +
                                         resolved.toStdString() + ")");
        }
        c.runs.push_back(std::move(run));
    }

    if (root.has("truth"))
        c.truth = parseTruth(root.object("truth"));
    if (root.has("figures"))
        c.figures = parseFigures(root, file);
    if (root.has("fluid_laws"))
        c.fluidLaws = parseFluidLaws(root);
    if (c.truth) {
        for (std::size_t i = 0; i < c.runs.size(); ++i) {
            const std::string p = "/runs/" + std::to_string(i);
            if (!c.truth->findRing(c.runs[i].ring))
                root.fail(p + "/ring", "ring '" + c.runs[i].ring + "' is not in /truth/rings");
            if (!c.truth->findFluid(c.runs[i].fluid))
                root.fail(p + "/fluid", "fluid '" + c.runs[i].fluid + "' is not in /truth/fluids");
        }
    }
    return c;
}

Campaign loadCampaign(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot open campaign file: " + f.errorString().toStdString());
    return parseCampaign(f.readAll(), path, true);
}

QByteArray serializeCampaign(const Campaign &c)
{
    QJsonObject root;
    root.insert("format", QLatin1String(kFormat));
    root.insert("version", kVersion);
    root.insert("name", QString::fromStdString(c.name));
    root.insert("synthetic", c.synthetic);
    root.insert("synthetic_label", QString::fromStdString(c.syntheticLabel));
    root.insert("model", QString::fromStdString(c.model));
    root.insert("analysis", QJsonObject{{"orders", toArray(c.analysis.orders)},
                                        {"block_revolutions", c.analysis.blockRevolutions},
                                        {"overlap", c.analysis.overlap},
                                        {"window", QString::fromStdString(c.analysis.window)},
                                        {"near_natural_band_hz", c.analysis.nearNaturalBand_Hz}});
    QJsonArray runs;
    for (const CampaignRun &r : c.runs) {
        QJsonObject o{{"path", QString::fromStdString(r.path)},
                      {"ring", QString::fromStdString(r.ring)},
                      {"fluid", QString::fromStdString(r.fluid)},
                      {"series", QString::fromUtf8(seriesCode(r.series).data(),
                                                   qsizetype(seriesCode(r.series).size()))},
                      {"included", r.included}};
        QJsonObject overrides;
        if (r.ringInertia_kg_m2)
            overrides.insert("ring_inertia_kg_m2", *r.ringInertia_kg_m2);
        if (r.kinematicViscosity_m2_s)
            overrides.insert("kinematic_viscosity_m2_s", *r.kinematicViscosity_m2_s);
        if (r.temperature_K)
            overrides.insert("temperature_K", *r.temperature_K);
        if (!overrides.isEmpty())
            o.insert("overrides", overrides);
        if (!r.notes.empty())
            o.insert("notes", QString::fromStdString(r.notes));
        if (r.profile)
            o.insert("profile", importProfileToJson(*r.profile));
        else if (!r.profilePath.empty())
            o.insert("profile", QString::fromStdString(r.profilePath));
        runs.append(o);
    }
    root.insert("runs", runs);
    if (c.truth)
        root.insert("truth", truthToJson(*c.truth));
    if (c.figures != paperFigures()) {
        QJsonArray figures;
        for (const FigureSpec &f : c.figures)
            figures.append(figureSpecToJson(f));
        root.insert("figures", figures);
    }
    if (!c.fluidLaws.empty())
        root.insert("fluid_laws", fluidLawsToJson(c.fluidLaws));
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

void saveCampaign(const Campaign &campaign, const QString &path)
{
    const QByteArray bytes = serializeCampaign(campaign);
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot write campaign file: " + f.errorString().toStdString());
    if (f.write(bytes) != bytes.size()) {
        f.cancelWriting();
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot write campaign file: " + f.errorString().toStdString());
    }
    if (!f.commit())
        throw InputError(InputLocation{path.toStdString(), 0, 0, {}},
                         "cannot save campaign file: " + f.errorString().toStdString());
}

} // namespace torsion::core
