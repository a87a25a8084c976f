// torsionbench-cli sub-commands of the crankshaft area: modes, frf, predict, excitation.
#include "CliCommon.h"
#include "PredictUncertainty.h"

#include <torsion/core/analysis/RunAnalysis.h>
#include <torsion/core/crankshaft/Campbell.h>
#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/crankshaft/ForcedResponse.h>
#include <torsion/core/crankshaft/FreeVibration.h>
#include <torsion/core/crankshaft/ModelFile.h>
#include <torsion/core/crankshaft/OrderSweep.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/crankshaft/PredictionUncertainty.h>
#include <torsion/core/Error.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace torsion::cli {

namespace {

using core::Complex;
using core::CrankshaftModel;

QJsonArray toArray(const std::vector<double> &v)
{
    QJsonArray a;
    for (double x : v)
        a.append(x);
    return a;
}

/// `values` (per speed) linearly interpolated at `speed_rpm`, held constant outside.
double atSpeed(const std::vector<double> &speeds, const std::vector<double> &values,
               double speed_rpm)
{
    if (values.empty())
        return std::nan("");
    const auto hi = std::upper_bound(speeds.begin(), speeds.end(), speed_rpm);
    if (hi == speeds.begin())
        return values.front();
    if (hi == speeds.end())
        return values.back();
    const auto i = static_cast<std::size_t>(hi - speeds.begin());
    const double t = (speed_rpm - speeds[i - 1]) / (speeds[i] - speeds[i - 1]);
    return values[i - 1] + t * (values[i] - values[i - 1]);
}

int runModes(const QStringList &args)
{
    const Arguments a(args, {}, {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "MODEL");
    const CrankshaftModel model = core::loadModel(path);
    // Each mode with k(omega) at its own (iterated) frequency.
    const core::ModalResult modes = core::computeModesIterated(model);
    const core::ModalResult removed = core::computeModes(model, core::RingCoupling::Removed);
    const core::ModalResult locked = core::computeModes(model, core::RingCoupling::Locked);
    // Damped modes with k, c (and the loss factors' equivalent viscous damping) taken at the
    // first crankshaft mode with the ring locked: the first elastic mode in which the free end
    // moves at least half as much as the largest station.
    double evalHz = 0.0;
    for (size_t m = 1; m < locked.naturalFrequencies_Hz.size() && evalHz == 0.0; ++m)
        if (locked.naturalFrequencies_Hz[m] > 0.0 &&
            std::abs(locked.shapes(0, static_cast<Eigen::Index>(m))) >= 0.5)
            evalHz = locked.naturalFrequencies_Hz[m];
    if (evalHz == 0.0 && locked.naturalFrequencies_Hz.size() > 1)
        evalHz = locked.naturalFrequencies_Hz[1];
    const core::DampedModalResult damped =
        core::computeDampedModes(model, 2.0 * std::numbers::pi * std::max(evalHz, 1.0));
    if (a.flag(QStringLiteral("--json"))) {
        QJsonObject o;
        o[QStringLiteral("model")] = path;
        o[QStringLiteral("natural_frequencies_hz")] = toArray(modes.naturalFrequencies_Hz);
        QJsonArray shapes;
        for (Eigen::Index m = 0; m < modes.shapes.cols(); ++m) {
            QJsonArray col;
            for (Eigen::Index i = 0; i < modes.shapes.rows(); ++i)
                col.append(modes.shapes(i, m));
            shapes.append(col);
        }
        o[QStringLiteral("modes")] = shapes;
        QJsonArray names;
        for (const std::string &n : modes.dofNames)
            names.append(QString::fromStdString(n));
        o[QStringLiteral("dof_names")] = names;
        o[QStringLiteral("normalisation")] = QStringLiteral("max |x| = 1, largest entry positive");
        std::vector<double> df, dz;
        for (const core::DampedMode &d : damped.modes) {
            df.push_back(d.frequency_Hz);
            dz.push_back(d.dampingRatio);
        }
        o[QStringLiteral("damped_modes")] = QJsonObject{
            {QStringLiteral("evaluated_at_hz"),
             damped.damperOmega_rad_s / (2.0 * std::numbers::pi)},
            {QStringLiteral("frequency_hz"), toArray(df)},
            {QStringLiteral("damping_ratio"), toArray(dz)},
            {QStringLiteral("overdamped_rates_per_s"), toArray(damped.overdampedRates_per_s)}};
        if (model.damper) {
            o[QStringLiteral("ring_removed_natural_frequencies_hz")] =
                toArray(removed.naturalFrequencies_Hz);
            o[QStringLiteral("ring_locked_natural_frequencies_hz")] =
                toArray(locked.naturalFrequencies_Hz);
        }
        printJson(o);
        return 0;
    }
    QStringList headers{QStringLiteral("mode"), QStringLiteral("f_Hz")};
    if (model.damper)
        headers << QStringLiteral("ring_removed_Hz") << QStringLiteral("ring_locked_Hz");
    for (const std::string &n : modes.dofNames)
        headers << QString::fromStdString(n).replace(QLatin1Char(' '), QLatin1Char('_'));
    TextTable t(headers);
    for (Eigen::Index m = 0; m < modes.shapes.cols(); ++m) {
        const auto mi = static_cast<size_t>(m);
        QStringList row{QString::number(m), num(modes.naturalFrequencies_Hz[mi], 6)};
        if (model.damper) {
            row << (mi < removed.naturalFrequencies_Hz.size()
                        ? num(removed.naturalFrequencies_Hz[mi], 6)
                        : QStringLiteral("-"));
            row << (mi < locked.naturalFrequencies_Hz.size()
                        ? num(locked.naturalFrequencies_Hz[mi], 6)
                        : QStringLiteral("-"));
        }
        for (Eigen::Index i = 0; i < modes.shapes.rows(); ++i)
            row << QString::number(modes.shapes(i, m), 'f', 4);
        t.addRow(row);
    }
    t.print();
    std::puts("Mode shapes normalised to max |x| = 1 (largest entry positive); ring last.");
    std::printf("\nDamped modes (k, c and the loss factors' viscous equivalent taken at %.4g Hz;\n"
                "damping ratios far from that frequency are indicative only):\n",
                damped.damperOmega_rad_s / (2.0 * std::numbers::pi));
    TextTable dt({QStringLiteral("f_damped_Hz"), QStringLiteral("damping_ratio")});
    for (const core::DampedMode &d : damped.modes)
        dt.addRow({num(d.frequency_Hz, 6), num(d.dampingRatio, 4)});
    dt.print();
    for (double rate : damped.overdampedRates_per_s)
        std::printf("over-damped decay rate %.4g 1/s\n", rate);
    return 0;
}

int runFrf(const QStringList &args)
{
    const Arguments a(
        args, {QStringLiteral("--input"), QStringLiteral("--output"), QStringLiteral("--freqs")},
        {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "MODEL");
    for (const char *required : {"--input", "--output", "--freqs"})
        if (!a.has(QLatin1String(required)))
            throw UsageError(std::string(required) + " is required");
    const CrankshaftModel model = core::loadModel(path);
    const int input = dofIndex(model, a.value(QStringLiteral("--input")), "--input", false);
    const int output = dofIndex(model, a.value(QStringLiteral("--output")), "--output", true);
    const std::vector<double> freqs =
        parseRange(a.value(QStringLiteral("--freqs")), QStringLiteral("--freqs"));
    if (freqs.front() <= 0.0)
        throw UsageError("--freqs: frequencies must be > 0 Hz (the free-free chain has a "
                         "rigid-body mode at 0 Hz)");
    const core::TransferMatrixSolver solver(model);
    std::vector<double> mag, phase;
    for (double f : freqs) {
        const Complex h = solver.receptance(2.0 * std::numbers::pi * f, input, output);
        mag.push_back(std::abs(h));
        phase.push_back(std::arg(h));
    }
    if (a.flag(QStringLiteral("--json"))) {
        QJsonObject o;
        o[QStringLiteral("model")] = path;
        o[QStringLiteral("input")] = a.value(QStringLiteral("--input"));
        o[QStringLiteral("output")] = a.value(QStringLiteral("--output"));
        o[QStringLiteral("frequency_hz")] = toArray(freqs);
        o[QStringLiteral("magnitude_rad_per_Nm")] = toArray(mag);
        o[QStringLiteral("phase_rad")] = toArray(phase);
        printJson(o);
        return 0;
    }
    TextTable t({QStringLiteral("frequency_hz"), QStringLiteral("magnitude_rad_per_Nm"),
                 QStringLiteral("phase_rad")});
    for (size_t i = 0; i < freqs.size(); ++i)
        t.addRow({num(freqs[i], 8), num(mag[i], 6), num(phase[i], 6)});
    t.print();
    return 0;
}

QJsonArray predictionOrdersJson(const core::Prediction &p, const core::PredictionUncertainty *u)
{
    const core::SweepResult &sweep = p.sweep;
    QJsonArray perOrder;
    for (size_t k = 0; k < sweep.orders.size(); ++k) {
        std::vector<double> amp, ph, ring, ringPh;
        for (size_t s = 0; s < sweep.speeds_rpm.size(); ++s) {
            amp.push_back(std::abs(sweep.angle(k, s)));
            ph.push_back(std::arg(sweep.angle(k, s)));
            if (!sweep.ringAngle_rad.empty()) {
                ring.push_back(std::abs(sweep.ring(k, s)));
                ringPh.push_back(std::arg(sweep.ring(k, s)));
            }
        }
        QJsonObject oo;
        oo[QStringLiteral("order")] = sweep.orders[k];
        oo[QStringLiteral("speed_rpm")] = toArray(sweep.speeds_rpm);
        oo[QStringLiteral("amplitude_rad")] = toArray(amp);
        if (u)
            oo[QStringLiteral("amplitude_stderr_rad")] = toArray(u->orderAmplitude_rad[k].stdErr);
        oo[QStringLiteral("phase_rad")] = toArray(ph);
        if (!ring.empty()) {
            oo[QStringLiteral("ring_amplitude_rad")] = toArray(ring);
            oo[QStringLiteral("ring_phase_rad")] = toArray(ringPh);
        }
        const core::OrderPeak &peak = p.campbell.peaks[k];
        QJsonObject po{{QStringLiteral("speed_rpm"), peak.speed_rpm},
                       {QStringLiteral("amplitude_rad"), peak.amplitude_rad}};
        if (u) // first order: the peak's sigma is the amplitude's at the peak speed
            po[QStringLiteral("amplitude_stderr_rad")] =
                atSpeed(sweep.speeds_rpm, u->orderAmplitude_rad[k].stdErr, peak.speed_rpm);
        oo[QStringLiteral("peak")] = po;
        perOrder.append(oo);
    }
    return perOrder;
}

QJsonArray predictionShaftsJson(const core::Prediction &p, const core::PredictionUncertainty *u)
{
    QJsonArray shafts;
    for (std::size_t i = 0; i < p.shafts.size(); ++i) {
        const core::ShaftPrediction &shaft = p.shafts[i];
        QJsonObject so{{QStringLiteral("name"), QString::fromStdString(shaft.name)},
                       {QStringLiteral("vibratory_torque_Nm"), toArray(shaft.vibratoryTorque_Nm)}};
        if (u)
            so[QStringLiteral("vibratory_torque_stderr_Nm")] =
                toArray(u->shafts[i].vibratoryTorque_Nm.stdErr);
        if (shaft.diameter_m > 0.0) {
            so[QStringLiteral("diameter_m")] = shaft.diameter_m;
            so[QStringLiteral("shear_stress_Pa")] = toArray(shaft.shearStress_Pa);
            if (u)
                so[QStringLiteral("shear_stress_stderr_Pa")] =
                    toArray(u->shafts[i].shearStress_Pa.stdErr);
        }
        shafts.append(so);
    }
    return shafts;
}

QJsonObject campbellJson(const core::CampbellData &campbell)
{
    QJsonArray crossings;
    for (const core::CampbellCrossing &c : campbell.crossings)
        crossings.append(QJsonObject{{QStringLiteral("order"), c.order},
                                     {QStringLiteral("mode"), c.mode},
                                     {QStringLiteral("frequency_hz"), c.frequency_Hz},
                                     {QStringLiteral("speed_rpm"), c.speed_rpm}});
    return QJsonObject{
        {QStringLiteral("natural_frequencies_hz"), toArray(campbell.naturalFrequencies_Hz)},
        {QStringLiteral("ring_removed_natural_frequencies_hz"),
         toArray(campbell.naturalFrequenciesRingRemoved_Hz)},
        {QStringLiteral("ring_locked_natural_frequencies_hz"),
         toArray(campbell.naturalFrequenciesRingLocked_Hz)},
        {QStringLiteral("crossings"), crossings}};
}

/// The prediction as JSON; with `u`, each value's first-order 1-sigma as a "_stderr" key beside
/// it and `source` as "uncertainty".
QJsonObject predictionJson(const CrankshaftModel &model, const QString &path,
                           const core::Prediction &p,
                           const core::PredictionUncertainty *u = nullptr,
                           const QJsonObject &source = {})
{
    const std::vector<double> &speeds = p.sweep.speeds_rpm;
    QJsonObject o;
    o[QStringLiteral("model")] = path;
    o[QStringLiteral("station")] =
        QString::fromStdString(model.stations[static_cast<size_t>(p.station)].name);
    o[QStringLiteral("orders")] = predictionOrdersJson(p, u);
    QJsonObject total{
        {QStringLiteral("speed_rpm"), toArray(speeds)},
        {QStringLiteral("amplitude_sum_rad"), toArray(p.total.amplitudeSum_rad)},
        {QStringLiteral("synthesised_amplitude_rad"), toArray(p.total.synthesisedAmplitude_rad)},
        {QStringLiteral("note"),
         QStringLiteral("amplitude_sum_rad = sum over orders of |X_n| (worst case); "
                        "synthesised_amplitude_rad = half peak-to-peak of the phase-correct "
                        "time synthesis over one engine cycle")}};
    if (u) {
        total[QStringLiteral("amplitude_sum_stderr_rad")] = toArray(u->amplitudeSum_rad.stdErr);
        total[QStringLiteral("synthesised_amplitude_stderr_rad")] =
            toArray(u->synthesisedAmplitude_rad.stdErr);
    }
    o[QStringLiteral("total")] = total;
    if (model.damper) {
        QJsonObject d{{QStringLiteral("speed_rpm"), toArray(speeds)},
                      {QStringLiteral("dissipated_power_W"), toArray(p.damperPower_W)},
                      {QStringLiteral("wetted_area_m2"), p.wettedArea_m2}};
        if (u)
            d[QStringLiteral("dissipated_power_stderr_W")] = toArray(u->damperPower_W.stdErr);
        if (!p.heatLoad_W_per_m2.empty()) {
            d[QStringLiteral("heat_load_W_per_m2")] = toArray(p.heatLoad_W_per_m2);
            if (u)
                d[QStringLiteral("heat_load_stderr_W_per_m2")] =
                    toArray(u->heatLoad_W_per_m2.stdErr);
        }
        o[QStringLiteral("damper")] = d;
    }
    o[QStringLiteral("shafts")] = predictionShaftsJson(p, u);
    o[QStringLiteral("campbell")] = campbellJson(p.campbell);
    if (u)
        o[QStringLiteral("uncertainty")] = source;
    return o;
}

/// "value +- sigma unit at N r/min" of the largest value of `values` (per speed) and its sigma.
void printPeakWithSigma(const char *what, const std::vector<double> &speeds,
                        const std::vector<double> &values, const std::vector<double> &sigma,
                        double scale, const char *unit)
{
    if (values.empty())
        return;
    const auto i =
        static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
    std::printf("  %-38s %.4g +- %.2g %s at %.0f r/min\n", what, scale * values[i],
                scale * sigma[i], unit, speeds[i]);
}

/// The largest synthesised amplitude, damper power, heat load and shaft loads with their 1-sigma.
void printUncertaintyPeaks(const core::Prediction &p, const core::PredictionUncertainty &u)
{
    const std::vector<double> &speeds = p.sweep.speeds_rpm;
    std::puts("peaks with their 1-sigma (first order in the damper parameters):");
    printPeakWithSigma("synthesised amplitude", speeds, p.total.synthesisedAmplitude_rad,
                       u.synthesisedAmplitude_rad.stdErr, 1e3, "mrad");
    printPeakWithSigma("amplitude sum", speeds, p.total.amplitudeSum_rad, u.amplitudeSum_rad.stdErr,
                       1e3, "mrad");
    printPeakWithSigma("damper power", speeds, p.damperPower_W, u.damperPower_W.stdErr, 1.0, "W");
    printPeakWithSigma("heat load", speeds, p.heatLoad_W_per_m2, u.heatLoad_W_per_m2.stdErr, 1.0,
                       "W/m^2");
    for (std::size_t i = 0; i < p.shafts.size(); ++i) {
        const core::ShaftPrediction &shaft = p.shafts[i];
        const std::string torque = "torque " + shaft.name;
        printPeakWithSigma(torque.c_str(), speeds, shaft.vibratoryTorque_Nm,
                           u.shafts[i].vibratoryTorque_Nm.stdErr, 1.0, "N m");
        const std::string stress = "stress " + shaft.name;
        printPeakWithSigma(stress.c_str(), speeds, shaft.shearStress_Pa,
                           u.shafts[i].shearStress_Pa.stdErr, 1e-6, "MPa");
    }
}

void printPrediction(const CrankshaftModel &model, const core::Prediction &p,
                     const core::PredictionUncertainty *u = nullptr,
                     const UncertaintySource *source = nullptr)
{
    const core::SweepResult &sweep = p.sweep;
    std::printf("station: %s\n", model.stations[static_cast<size_t>(p.station)].name.c_str());
    if (source) {
        std::printf("damper: %s\n", qPrintable(source->summary));
        for (const QString &w : source->warnings)
            std::printf("note: %s\n", qPrintable(w));
    }
    std::puts("order peaks (amplitude at the station):");
    for (size_t k = 0; k < p.campbell.peaks.size(); ++k) {
        const core::OrderPeak &peak = p.campbell.peaks[k];
        if (u)
            std::printf(
                "  order %5.1f: %.4g +- %.2g mrad (1 sigma) at %.0f r/min\n", peak.order,
                1e3 * peak.amplitude_rad,
                1e3 * atSpeed(sweep.speeds_rpm, u->orderAmplitude_rad[k].stdErr, peak.speed_rpm),
                peak.speed_rpm);
        else
            std::printf("  order %5.1f: %.4g mrad at %.0f r/min\n", peak.order,
                        1e3 * peak.amplitude_rad, peak.speed_rpm);
    }
    if (u)
        printUncertaintyPeaks(p, *u);
    QStringList headers{QStringLiteral("speed_rpm"), QStringLiteral("sum_mrad"),
                        QStringLiteral("synth_mrad")};
    if (u)
        headers << QStringLiteral("synth_1sigma_mrad");
    if (model.damper)
        headers << QStringLiteral("damper_W");
    if (u)
        headers << QStringLiteral("damper_1sigma_W");
    for (double o : sweep.orders)
        headers << QStringLiteral("n%1_mrad").arg(o);
    TextTable t(headers);
    for (size_t s = 0; s < sweep.speeds_rpm.size(); ++s) {
        QStringList row{num(sweep.speeds_rpm[s], 6), num(1e3 * p.total.amplitudeSum_rad[s], 4),
                        num(1e3 * p.total.synthesisedAmplitude_rad[s], 4)};
        if (u)
            row << num(1e3 * u->synthesisedAmplitude_rad.stdErr[s], 3);
        if (model.damper)
            row << num(p.damperPower_W[s], 4);
        if (u)
            row << num(u->damperPower_W.stdErr[s], 3);
        for (size_t k = 0; k < sweep.orders.size(); ++k)
            row << num(1e3 * std::abs(sweep.angle(k, s)), 4);
        t.addRow(row);
    }
    t.print();
}

int runPredict(const QStringList &args)
{
    const Arguments a(args,
                      {QStringLiteral("--orders"), QStringLiteral("--speeds"),
                       QStringLiteral("--station"), QStringLiteral("--uncertainty"),
                       QStringLiteral("--fluid"), QStringLiteral("--order")},
                      {QStringLiteral("--json")});
    a.expectPositionals(1);
    for (const char *option : {"--fluid", "--order"})
        if (a.has(QLatin1String(option)) && !a.has(QStringLiteral("--uncertainty")))
            throw UsageError(std::string(option) +
                             " chooses the damper of --uncertainty FILE: give --uncertainty");
    const QString path = a.positional(0, "MODEL");
    const CrankshaftModel model = core::loadModel(path);
    if (!model.engine)
        throw core::InputError(core::InputLocation{path.toStdString(), 0, 0, "/engine"},
                               "predict needs the \"engine\" section (excitation)");
    const std::vector<double> orders =
        a.has(QStringLiteral("--orders"))
            ? parseNumberList(a.value(QStringLiteral("--orders")), QStringLiteral("--orders"))
            : core::defaultOrders();
    for (double o : orders)
        if (!(o > 0.0))
            throw UsageError("--orders: orders must be > 0");
    const std::vector<double> speeds =
        parseRange(a.value(QStringLiteral("--speeds"), QStringLiteral("1000:3000:10")),
                   QStringLiteral("--speeds"));
    if (speeds.front() <= 0.0)
        throw UsageError("--speeds: speeds must be > 0 r/min");
    int station = model.damperStation() >= 0 ? model.damperStation() : 0;
    if (a.has(QStringLiteral("--station")))
        station = dofIndex(model, a.value(QStringLiteral("--station")), "--station", false);
    const core::EngineExcitation excitation(model, modelDir(path));
    if (!a.has(QStringLiteral("--uncertainty"))) {
        const core::Prediction prediction =
            core::predictResponse(model, excitation, {orders, speeds, station, {}});
        if (a.flag(QStringLiteral("--json")))
            printJson(predictionJson(model, path, prediction));
        else
            printPrediction(model, prediction);
        return 0;
    }
    // The prediction is made with the damper whose uncertainty is propagated, so that the values
    // and their errors belong together.
    const UncertaintySource source = uncertaintySource(a, model, path);
    const core::Prediction prediction =
        core::predictResponse(model, excitation, {orders, speeds, station, source.damper.law()});
    const core::PredictionUncertainty u =
        core::predictionUncertainty(model, excitation, prediction, source.damper);
    if (a.flag(QStringLiteral("--json")))
        printJson(predictionJson(model, path, prediction, &u, source.description));
    else
        printPrediction(model, prediction, &u, &source);
    return 0;
}

int runExcitation(const QStringList &args)
{
    const Arguments a(args, {QStringLiteral("--speed"), QStringLiteral("--write-table")},
                      {QStringLiteral("--json")});
    a.expectPositionals(1);
    const QString path = a.positional(0, "MODEL");
    const CrankshaftModel model = core::loadModel(path);
    if (!model.engine)
        throw core::InputError(core::InputLocation{path.toStdString(), 0, 0, "/engine"},
                               "the model has no \"engine\" section");
    if (a.has(QStringLiteral("--write-table"))) {
        // Regenerates the synthetic harmonic table from this engine's Wiebe model.
        std::vector<double> imeps;
        for (int bar = 0; bar <= 24; bar += 4)
            imeps.push_back(bar * 1e5);
        const auto table = core::HarmonicCoefficientTable::fromWiebe(*model.engine, imeps);
        QSaveFile f(a.value(QStringLiteral("--write-table")));
        if (!f.open(QIODevice::WriteOnly))
            throw core::InputError(core::InputLocation{f.fileName().toStdString(), 0, 0, {}},
                                   "cannot write: " + f.errorString().toStdString());
        const QByteArray header =
            "# SYNTHETIC gas-torque harmonic coefficients T_n / (A r) [Pa] vs. IMEP [Pa].\n"
            "# Not published data: generated by `torsionbench-cli excitation " +
            path.toUtf8() +
            " --write-table FILE` from the single-zone Wiebe model of the default engine\n"
            "# (EngineExcitation.h, resources/models/default_engine.json), exact slider-crank\n"
            "# with its conrod ratio, crankcase pressure subtracted.\n"
            "# T(theta)/(A r) = sum cos_Pa cos(n theta) + sin_Pa sin(n theta), theta from "
            "firing TDC.\n";
        f.write(header + table.toCsv());
        if (!f.commit())
            throw core::InputError(core::InputLocation{f.fileName().toStdString(), 0, 0, {}},
                                   "cannot write: " + f.errorString().toStdString());
        return 0;
    }
    const double speed = a.value(QStringLiteral("--speed"), QStringLiteral("2000")).toDouble();
    const core::EngineExcitation ex(model, modelDir(path));
    const core::EngineData &e = *model.engine;
    std::vector<double> orders = core::defaultOrders(), gas, inertia, total, factor;
    for (double n : orders) {
        gas.push_back(std::abs(ex.gasTorque(n, speed)));
        inertia.push_back(std::abs(ex.inertiaTorque(n, speed)));
        total.push_back(std::abs(ex.cylinderTorque(n, speed)));
        factor.push_back(ex.phaseSumFactor(n));
    }
    double imep = e.imepAt(speed), peak = 0.0, peakAngle = 0.0;
    if (e.source == core::ExcitationSource::Wiebe) {
        const core::PressureTrace trace = core::syntheticPressureTrace(e, imep);
        imep = core::indicatedMeanPressure_Pa(trace, e);
        for (size_t i = 0; i < trace.pressure_Pa.size(); ++i)
            if (trace.pressure_Pa[i] > peak) {
                peak = trace.pressure_Pa[i];
                peakAngle = trace.crankAngle_deg[i];
            }
    }
    if (a.flag(QStringLiteral("--json"))) {
        printJson(QJsonObject{{QStringLiteral("model"), path},
                              {QStringLiteral("speed_rpm"), speed},
                              {QStringLiteral("imep_Pa"), imep},
                              {QStringLiteral("peak_pressure_Pa"), peak},
                              {QStringLiteral("peak_pressure_angle_deg"), peakAngle},
                              {QStringLiteral("order"), toArray(orders)},
                              {QStringLiteral("gas_torque_Nm"), toArray(gas)},
                              {QStringLiteral("inertia_torque_Nm"), toArray(inertia)},
                              {QStringLiteral("cylinder_torque_Nm"), toArray(total)},
                              {QStringLiteral("phase_sum_factor"), toArray(factor)}});
        return 0;
    }
    std::printf("speed %.0f r/min, IMEP %.4g bar", speed, imep / 1e5);
    if (peak > 0.0)
        std::printf(", synthetic trace peak %.4g bar at %.1f deg after TDC", peak / 1e5, peakAngle);
    std::printf("\n");
    TextTable t({QStringLiteral("order"), QStringLiteral("gas_Nm"), QStringLiteral("inertia_Nm"),
                 QStringLiteral("cylinder_Nm"), QStringLiteral("phase_sum")});
    for (size_t i = 0; i < orders.size(); ++i)
        t.addRow({num(orders[i], 3), num(gas[i], 5), num(inertia[i], 5), num(total[i], 5),
                  num(factor[i], 4)});
    t.print();
    return 0;
}

} // namespace

TORSION_CLI_COMMAND("modes", "modes MODEL [--json]", &runModes);
TORSION_CLI_COMMAND("frf", "frf MODEL --input STATION --output STATION --freqs F0:F1:STEP [--json]",
                    &runFrf);
TORSION_CLI_COMMAND("predict",
                    "predict MODEL [--orders 4.5,6,7.5,9] [--speeds 1000:3000:10] "
                    "[--station NAME] [--uncertainty FILE [--fluid ID] [--order N]] [--json]",
                    &runPredict);
TORSION_CLI_COMMAND("excitation", "excitation MODEL [--speed RPM] [--json] [--write-table FILE]",
                    &runExcitation);

} // namespace torsion::cli
