// ForcedResponse.h first: it defines Complex, which EngineExcitation.h uses without including it.
#include <torsion/core/crankshaft/ForcedResponse.h>

#include <torsion/core/analysis/AnalysisJson.h>
#include <torsion/core/campaign/MeasuredVsComputed.h>
#include <torsion/core/crankshaft/Prediction.h>
#include <torsion/core/crankshaft/ResponseUncertainty.h>
#include <torsion/core/Error.h>

#include <QJsonArray>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <numeric>

namespace torsion::core {

namespace {

[[noreturn]] void fail(const char *field, const std::string &message)
{
    throw InputError(InputLocation{{}, 0, 0, field}, message);
}

/// Shortest text of an order ("4.5", "6").
std::string orderText(double order)
{
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, order).ptr;
    return std::string(buffer, end);
}

bool sameOrder(double a, double b)
{
    return std::abs(a - b) < 1e-9;
}

const ChannelTracks *findChannel(const RunResult &result, const std::string &name)
{
    const auto it = std::find_if(result.tracks.channels.begin(), result.tracks.channels.end(),
                                 [&name](const ChannelTracks &c) { return c.channel == name; });
    return it == result.tracks.channels.end() ? nullptr : &*it;
}

const OrderTrack *findOrder(const ChannelTracks *channel, double order)
{
    if (!channel)
        return nullptr;
    const auto it =
        std::find_if(channel->tracks.begin(), channel->tracks.end(),
                     [order](const OrderTrack &t) { return sameOrder(t.order, order); });
    return it == channel->tracks.end() ? nullptr : &*it;
}

/// "0.5, 1, 1.5" of the orders tracked in `channel`.
std::string trackedOrders(const ChannelTracks *channel)
{
    std::string out;
    if (channel)
        for (const OrderTrack &t : channel->tracks)
            out += (out.empty() ? "" : ", ") + orderText(t.order);
    return out.empty() ? "none" : out;
}

/// The computed amplitude and its 1-sigma at one speed of the order, at `station` or the ring.
class PlaceResponse
{
public:
    PlaceResponse(const CrankshaftModel &model, const EngineExcitation &excitation,
                  const RunDamperModel &damper, double order, int station, bool ring)
        : m_solver(model), m_excitation(excitation), m_damper(damper), m_order(order),
          m_station(station), m_ring(ring), m_torques(model.stations.size())
    {}

    std::pair<double, double> at(double speed_rpm)
    {
        m_excitation.stationTorques(m_order, speed_rpm, m_torques);
        const double omega = 2.0 * std::numbers::pi * m_order * speed_rpm / 60.0;
        const DamperCoefficients kc = m_damper.damper.coefficients(omega);
        ResponseSensitivity s;
        const bool ok = m_ring ? ringResponseSensitivity(m_solver, omega, kc, m_torques, s)
                               : responseSensitivity(m_solver, omega, kc, m_torques, m_station, s);
        if (!ok)
            throw ComputationError("measured vs computed: the shaft line is singular at order " +
                                   orderText(m_order) + ", " + std::to_string(speed_rpm) +
                                   " r/min");
        return {s.amplitude_rad, computedAmplitudeStdErr(s, m_damper, omega)};
    }

private:
    TransferMatrixSolver m_solver;
    const EngineExcitation &m_excitation;
    const RunDamperModel &m_damper;
    double m_order;
    int m_station;
    bool m_ring;
    std::vector<Complex> m_torques;
};

/// The curve's speeds: evenly over [lo, hi]; a range narrower than 1 % of its mean (a steady run)
/// is widened to +-5 % so that the curve shows the response around the operating point.
std::vector<double> curveSpeeds(double lo, double hi, int points)
{
    const double mean = 0.5 * (lo + hi);
    if (hi - lo < 0.01 * mean) {
        lo = 0.95 * mean;
        hi = 1.05 * mean;
    }
    std::vector<double> speeds(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i)
        speeds[std::size_t(i)] = lo + (hi - lo) * double(i) / double(points - 1);
    return speeds;
}

} // namespace

std::optional<RunDamperModel> runDamperModel(const Campaign &campaign, const CampaignRunResult &r)
{
    if (!r.ok)
        return std::nullopt;
    const CampaignFluidLaw *law = campaign.fluidLaw(r.run.fluid);
    const std::optional<double> kg = ringDamperConstant_m3(campaign, r.run.ring);
    if (law && kg) {
        MaxwellFluid fluid(law->modes);
        std::vector<double> covariance = law->covariance;
        if (law->temperature_K > 0.0 && r.temperature_K > 0.0 &&
            std::abs(law->temperature_K - r.temperature_K) > 1e-9) {
            const double a = arrheniusShiftFactor(r.temperature_K, law->temperature_K,
                                                  kSiliconeActivationEnergy_J_per_mol);
            fluid = fluid.shifted(a);
            for (double &v : covariance)
                v *= a * a;
        }
        const bool known = !covariance.empty();
        if (!known) {
            const std::size_t n = 2 * fluid.modes().size();
            covariance.assign(n * n, 0.0);
        }
        return RunDamperModel{DamperUncertainty::fluidLaw(std::move(fluid), *kg, covariance), true,
                              known, r.ringInertia_kg_m2};
    }
    if (r.wellConditionedPoints == 0)
        return std::nullopt;
    const bool known = std::isfinite(r.stiffnessStdErr_Nm_per_rad) &&
                       std::isfinite(r.dampingStdErr_Nms_per_rad) &&
                       r.stiffnessStdErr_Nm_per_rad >= 0.0 && r.dampingStdErr_Nms_per_rad >= 0.0;
    return RunDamperModel{
        DamperUncertainty::constant({r.stiffness_Nm_per_rad, r.damping_Nms_per_rad},
                                    known ? r.stiffnessStdErr_Nm_per_rad : 0.0,
                                    known ? r.dampingStdErr_Nms_per_rad : 0.0),
        false, known, r.ringInertia_kg_m2};
}

double computedAmplitudeStdErr(const ResponseSensitivity &s, const RunDamperModel &damper,
                               double omega_rad_s)
{
    if (!damper.uncertaintyKnown)
        return MeasuredVsComputed::nan;
    const DamperUncertainty &u = damper.damper;
    if (u.isFluidLaw())
        return amplitudeStdErr(s, *u.fluid(), u.damperConstant_m3(), omega_rad_s, u.covariance());
    const std::vector<double> &c = u.covariance(); // diag(sigma_k^2, sigma_c^2)
    return amplitudeStdErr(s, std::sqrt(c[0]), std::sqrt(c[3]));
}

MeasuredVsComputed measuredVsComputed(const CrankshaftModel &model,
                                      const EngineExcitation &excitation,
                                      const RunDamperModel &damper, const RunResult &result,
                                      const std::string &casingChannel,
                                      const std::string &ringChannel,
                                      const MeasuredVsComputedRequest &request)
{
    if (!model.damper)
        fail("/damper", "the shaft-line model has no damper: the run's k, c have no place in it");
    if (!model.engine)
        fail("/engine", "the shaft-line model has no engine data: nothing excites it");
    if (!(request.order > 0.0) || !std::isfinite(request.order))
        fail("order", "expected an engine order > 0, found " + orderText(request.order));
    if (request.curvePoints < 2)
        fail("curvePoints", "expected at least 2 points on the computed curve");
    CrankshaftModel m = model;
    m.damper->ringInertia_kg_m2 = damper.ringInertia_kg_m2;
    m.damper->law = damper.damper.law();
    const int casingStation = m.damperStation();
    const int stations = static_cast<int>(m.stations.size());
    const int station =
        request.ring ? casingStation : (request.station < 0 ? casingStation : request.station);
    if (station >= stations)
        fail("station", "expected a station index from 0 to " + std::to_string(stations - 1) +
                            " of the shaft-line model, found " + std::to_string(station));

    MeasuredVsComputed out;
    out.order = request.order;
    out.ring = request.ring;
    out.station = request.ring ? -1 : station;
    out.place = request.ring ? std::string("inertia ring") : m.stations[std::size_t(station)].name;
    out.fromFluidLaw = damper.fromFluidLaw;
    out.ringInertia_kg_m2 = damper.ringInertia_kg_m2;

    const ChannelTracks *casing = findChannel(result, casingChannel);
    const OrderTrack *reference = findOrder(casing, request.order);
    if (!reference)
        fail("order", "order " + orderText(request.order) + " was not tracked in run " +
                          result.file + " (channel \"" + casingChannel +
                          "\"; tracked orders: " + trackedOrders(casing) + ")");
    const std::string measuredName =
        request.ring ? ringChannel : (station == casingStation ? casingChannel : std::string());
    const OrderTrack *measured = measuredName.empty()
                                     ? nullptr
                                     : findOrder(findChannel(result, measuredName), request.order);
    const OrderTrack &blocks = measured ? *measured : *reference;
    if (measured)
        out.measuredChannel = measuredName;

    std::vector<std::size_t> index;
    for (std::size_t b = 0; b < blocks.speed_rpm.size(); ++b)
        if (std::isfinite(blocks.speed_rpm[b]) && blocks.speed_rpm[b] > 0.0 &&
            (!measured || std::isfinite(blocks.amplitude_rad[b])))
            index.push_back(b);
    if (index.empty())
        fail("order", "order " + orderText(request.order) + " of run " + result.file +
                          " has no block with a speed");
    std::stable_sort(index.begin(), index.end(), [&blocks](std::size_t a, std::size_t b) {
        return blocks.speed_rpm[a] < blocks.speed_rpm[b];
    });

    PlaceResponse place(m, excitation, damper, request.order, station, request.ring);
    double sumSq = 0.0, sumMeasSq = 0.0;
    for (std::size_t b : index) {
        const double speed = blocks.speed_rpm[b];
        const auto [computed, sigma] = place.at(speed);
        out.speed_rpm.push_back(speed);
        out.computed_rad.push_back(computed);
        out.computedStdErr_rad.push_back(sigma);
        if (!measured)
            continue;
        const double value = blocks.amplitude_rad[b];
        const double valueSigma =
            b < blocks.amplitudeStdErr_rad.size() ? blocks.amplitudeStdErr_rad[b] : out.nan;
        out.measured_rad.push_back(value);
        out.measuredStdErr_rad.push_back(valueSigma);
        out.residual_rad.push_back(value - computed);
        out.residualStdErr_rad.push_back(std::hypot(valueSigma, sigma));
        sumSq += (value - computed) * (value - computed);
        sumMeasSq += value * value;
    }
    if (measured) {
        const double n = double(out.residual_rad.size());
        out.residualRms_rad = std::sqrt(sumSq / n);
        out.residualRmsRelative = sumMeasSq > 0.0 ? std::sqrt(sumSq / sumMeasSq) : out.nan;
    }

    out.curveSpeed_rpm =
        curveSpeeds(out.speed_rpm.front(), out.speed_rpm.back(), request.curvePoints);
    for (double speed : out.curveSpeed_rpm) {
        const auto [computed, sigma] = place.at(speed);
        out.curve_rad.push_back(computed);
        out.curveStdErr_rad.push_back(sigma);
    }

    PredictionRequest loads;
    loads.orders = {request.order};
    loads.speeds_rpm = out.curveSpeed_rpm;
    loads.station = casingStation;
    loads.damperLaw = m.damper->law;
    const Prediction prediction = predictResponse(m, excitation, loads);
    const PredictionUncertainty uncertainty =
        predictionUncertainty(m, excitation, prediction, damper.damper);
    for (std::size_t i = 0; i < prediction.shafts.size(); ++i) {
        const ShaftPrediction &s = prediction.shafts[i];
        const ShaftUncertainty &u = uncertainty.shafts[i];
        ShaftOrderLoad load{s.name,
                            s.diameter_m,
                            s.vibratoryTorque_Nm,
                            u.vibratoryTorque_Nm.stdErr,
                            s.shearStress_Pa,
                            u.shearStress_Pa.stdErr};
        if (!damper.uncertaintyKnown) {
            std::fill(load.torqueStdErr_Nm.begin(), load.torqueStdErr_Nm.end(), out.nan);
            std::fill(load.shearStressStdErr_Pa.begin(), load.shearStressStdErr_Pa.end(), out.nan);
        }
        out.shafts.push_back(std::move(load));
    }
    return out;
}

QJsonObject measuredVsComputedToJson(const MeasuredVsComputed &c)
{
    QJsonObject blocks{{"speed_rpm", jsonNumbers(c.speed_rpm)},
                       {"computed_amplitude_rad", jsonNumbers(c.computed_rad)},
                       {"computed_amplitude_uncertainty_rad", jsonNumbers(c.computedStdErr_rad)}};
    if (!c.measuredChannel.empty()) {
        blocks.insert("measured_amplitude_rad", jsonNumbers(c.measured_rad));
        blocks.insert("measured_amplitude_uncertainty_rad", jsonNumbers(c.measuredStdErr_rad));
        blocks.insert("residual_rad", jsonNumbers(c.residual_rad));
        blocks.insert("residual_uncertainty_rad", jsonNumbers(c.residualStdErr_rad));
    }
    QJsonArray shafts;
    for (const ShaftOrderLoad &s : c.shafts) {
        QJsonObject o{{"name", QString::fromStdString(s.name)},
                      {"torque_Nm", jsonNumbers(s.torque_Nm)},
                      {"torque_uncertainty_Nm", jsonNumbers(s.torqueStdErr_Nm)}};
        if (s.diameter_m > 0.0) {
            o.insert("diameter_m", s.diameter_m);
            o.insert("shear_stress_Pa", jsonNumbers(s.shearStress_Pa));
            o.insert("shear_stress_uncertainty_Pa", jsonNumbers(s.shearStressStdErr_Pa));
        }
        shafts.append(o);
    }
    return QJsonObject{{"order", c.order},
                       {"station", c.station},
                       {"place", QString::fromStdString(c.place)},
                       {"measured_channel", QString::fromStdString(c.measuredChannel)},
                       {"computed_from", c.fromFluidLaw ? "fluid_law" : "representative_k_c"},
                       {"ring_inertia_kg_m2", c.ringInertia_kg_m2},
                       {"residual_rms_rad", jsonNumber(c.residualRms_rad)},
                       {"residual_rms_relative", jsonNumber(c.residualRmsRelative)},
                       {"blocks", blocks},
                       {"curve", QJsonObject{{"speed_rpm", jsonNumbers(c.curveSpeed_rpm)},
                                             {"computed_amplitude_rad", jsonNumbers(c.curve_rad)},
                                             {"computed_amplitude_uncertainty_rad",
                                              jsonNumbers(c.curveStdErr_rad)}}},
                       {"shafts", shafts}};
}

} // namespace torsion::core
