#include <torsion/core/crankshaft/EngineExcitation.h>
#include <torsion/core/Error.h>
#include <torsion/core/signal/RealFft.h>

#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace torsion::core {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double cycleDeg(int strokes)
{
    return strokes == 2 ? 360.0 : 720.0;
}

/// Harmonics of a real periodic sequence over one engine cycle: coefficient k belongs to
/// order k * orderStep; c_0 = mean, c_k = 2 X_k / N. FFTW through the signal area's RealFft,
/// whose process-wide plan cache holds the one lock on the (not thread-safe) FFTW planner.
TorqueHarmonics harmonicsOf(const std::vector<double> &samples, double orderStep)
{
    const int n = static_cast<int>(samples.size());
    const RealFft fft(samples.size());
    std::vector<Complex> spectrum(fft.outputSize());
    fft.forward(samples, spectrum);
    TorqueHarmonics h;
    h.orderStep = orderStep;
    // The Nyquist bin is ambiguous (cosine only): leave it out.
    const int last = (n % 2 == 0) ? n / 2 - 1 : n / 2;
    h.coefficients.resize(static_cast<size_t>(last + 1));
    h.coefficients[0] = Complex{spectrum[0].real() / n, 0.0};
    for (int k = 1; k <= last; ++k)
        h.coefficients[static_cast<size_t>(k)] = 2.0 / n * spectrum[static_cast<size_t>(k)];
    return h;
}

SliderCrank sliderCrankOf(const EngineData &engine)
{
    return SliderCrank{engine.crankRadius_m(), engine.conrodLength_m};
}

double volumeAt(const EngineData &e, const SliderCrank &sc, double theta)
{
    const double vd = e.pistonArea_m2() * e.stroke_m;
    return vd / (e.compressionRatio - 1.0) + e.pistonArea_m2() * sc.travel(theta);
}

/// Periodic linear interpolation of a trace onto `samples` equal steps over the cycle.
std::vector<double> resample(const PressureTrace &trace, double cycle, int samples)
{
    const auto &a = trace.crankAngle_deg;
    const auto &p = trace.pressure_Pa;
    const size_t n = a.size();
    std::vector<double> out(static_cast<size_t>(samples));
    size_t j = 0; // a[j] <= x < a[j+1] (periodic)
    for (int k = 0; k < samples; ++k) {
        const double x = cycle * k / samples;
        while (j + 1 < n && a[j + 1] <= x)
            ++j;
        double x0, x1, p0, p1;
        if (x < a[0]) { // wrap: between last and first (+cycle)
            x0 = a[n - 1] - cycle;
            p0 = p[n - 1];
            x1 = a[0];
            p1 = p[0];
        } else if (j + 1 < n) {
            x0 = a[j];
            p0 = p[j];
            x1 = a[j + 1];
            p1 = p[j + 1];
        } else {
            x0 = a[n - 1];
            p0 = p[n - 1];
            x1 = a[0] + cycle;
            p1 = p[0];
        }
        const double t = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
        out[static_cast<size_t>(k)] = p0 + t * (p1 - p0);
    }
    return out;
}

[[noreturn]] void csvFail(const QString &path, std::int64_t line, std::int64_t column,
                          const std::string &field, const std::string &msg)
{
    throw InputError(InputLocation{path.toStdString(), line, column, field}, msg);
}

/// Reads the rows of a small numeric CSV; every data row must have exactly `columns` cells (a
/// decimal comma would otherwise split a number silently into two cells).
QList<QStringList> readCsvRows(const QString &path, std::vector<std::int64_t> &lines,
                               bool &hadHeader, QStringList &header, qsizetype columns,
                               const char *columnNames)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        csvFail(path, 0, 0, {}, "cannot read: " + f.errorString().toStdString());
    {
        // UTF-16/32 text or binary data has NUL bytes; classic Mac files have CR-only line ends
        // (read as one long line). Say so instead of reporting a strange number.
        const QByteArray head = f.peek(4096);
        if (head.startsWith("\xFF\xFE") || head.startsWith("\xFE\xFF") || head.contains('\0'))
            csvFail(path, 1, 0, {},
                    "UTF-16/UTF-32 or binary file (byte-order mark or NUL bytes): expected UTF-8 "
                    "or ASCII text");
        if (head.contains('\r') && !head.contains('\n') && head.size() == f.size())
            csvFail(path, 1, 0, {},
                    "carriage return (CR) line ends without line feeds: expected LF or CRLF");
    }
    QList<QStringList> rows;
    std::int64_t lineNo = 0;
    hadHeader = false;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        ++lineNo;
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        QStringList cells = line.split(QLatin1Char(','));
        for (QString &c : cells)
            c = c.trimmed();
        bool numeric = false;
        cells.value(0).toDouble(&numeric);
        if (!numeric && rows.isEmpty() && !hadHeader) {
            hadHeader = true;
            header = cells;
            continue;
        }
        if (cells.size() != columns)
            csvFail(path, lineNo, std::min<qsizetype>(cells.size(), columns + 1), {},
                    "expected " + std::to_string(columns) + " comma-separated columns (" +
                        columnNames + "), found " + std::to_string(cells.size()) +
                        (cells.size() > columns ? " (a decimal comma? numbers need a '.' decimal "
                                                  "point)"
                                                : ""));
        rows.append(cells);
        lines.push_back(lineNo);
    }
    return rows;
}

double cellNumber(const QString &path, std::int64_t line, int column, const QStringList &cells,
                  const std::string &name)
{
    if (column > cells.size())
        csvFail(path, line, column, name, "missing column");
    bool ok = false;
    const double v = cells.at(column - 1).toDouble(&ok);
    if (!ok || !std::isfinite(v))
        csvFail(path, line, column, name,
                "expected a number, found '" + cells.at(column - 1).toStdString() + "'");
    return v;
}

} // namespace

// --- slider-crank ---------------------------------------------------------------------------

double SliderCrank::travel(double theta) const
{
    const double lambda = crankRadius_m / conrodLength_m;
    const double s = std::sin(theta);
    return crankRadius_m * (1.0 - std::cos(theta)) +
           conrodLength_m * (1.0 - std::sqrt(1.0 - lambda * lambda * s * s));
}

double SliderCrank::travelRate(double theta) const
{
    const double lambda = crankRadius_m / conrodLength_m;
    const double s = std::sin(theta), c = std::cos(theta);
    return crankRadius_m * s * (1.0 + lambda * c / std::sqrt(1.0 - lambda * lambda * s * s));
}

double SliderCrank::travelAcceleration(double theta) const
{
    const double lambda = crankRadius_m / conrodLength_m;
    const double s = std::sin(theta), c = std::cos(theta);
    const double root = std::sqrt(1.0 - lambda * lambda * s * s);
    return crankRadius_m * (c + lambda * (std::cos(2.0 * theta) / root +
                                          lambda * lambda * s * s * c * c / (root * root * root)));
}

// --- pressure traces ------------------------------------------------------------------------

PressureTrace loadPressureTrace(const QString &path, int strokes)
{
    std::vector<std::int64_t> lines;
    bool header = false;
    QStringList names;
    const QList<QStringList> rows =
        readCsvRows(path, lines, header, names, 2, "crank_angle_deg, pressure_Pa");
    const double cycle = cycleDeg(strokes);
    std::vector<std::pair<double, double>> points;
    for (qsizetype i = 0; i < rows.size(); ++i) {
        const std::int64_t line = lines[static_cast<size_t>(i)];
        const double angle = cellNumber(path, line, 1, rows[i], "crank_angle_deg");
        const double p = cellNumber(path, line, 2, rows[i], "pressure_Pa");
        if (p < 0.0)
            csvFail(path, line, 2, "pressure_Pa", "expected an absolute pressure >= 0 Pa");
        double wrapped = std::fmod(angle, cycle);
        if (wrapped < 0.0)
            wrapped += cycle;
        if (wrapped >= cycle) // -1e-17 + 720 rounds to 720: that is angle 0 of the cycle
            wrapped = 0.0;
        points.emplace_back(wrapped, p);
    }
    if (points.size() < 16)
        csvFail(path, 0, 0, {},
                "expected at least 16 points over one cycle, found " +
                    std::to_string(points.size()));
    std::sort(points.begin(), points.end());
    PressureTrace t;
    for (size_t i = 0; i < points.size(); ++i) {
        if (i > 0 && points[i].first - points[i - 1].first < 1e-9)
            csvFail(path, 0, 0, "crank_angle_deg",
                    "two samples at the same crank angle " + std::to_string(points[i].first) +
                        " deg (after wrapping to one cycle)");
        t.crankAngle_deg.push_back(points[i].first);
        t.pressure_Pa.push_back(points[i].second);
    }
    // The largest gap must be small against the cycle, else the trace is not a whole cycle.
    double gap = t.crankAngle_deg.front() + cycle - t.crankAngle_deg.back();
    for (size_t i = 1; i < t.crankAngle_deg.size(); ++i)
        gap = std::max(gap, t.crankAngle_deg[i] - t.crankAngle_deg[i - 1]);
    if (gap > 10.0)
        csvFail(path, 0, 0, "crank_angle_deg",
                "the trace does not cover a whole cycle of " + std::to_string(int(cycle)) +
                    " deg (gap of " + std::to_string(gap) + " deg)");
    return t;
}

PressureTrace syntheticPressureTrace(const EngineData &e, double imep_Pa, int points)
{
    if (points < 64 || points % 4 != 0)
        throw InputError(InputLocation{{}, 0, 0, "points"},
                         "synthetic trace: expected a multiple of 4, >= 64 points");
    if (!(e.compressionRatio > 1.0) || !(e.bore_m > 0.0) || !(e.stroke_m > 0.0) ||
        !(e.conrodLength_m > e.crankRadius_m()))
        throw InputError(
            InputLocation{{}, 0, 0, "/engine"},
            "synthetic trace: needs bore, stroke, conrod length and compression ratio");
    const WiebeParameters &w = e.wiebe;
    const SliderCrank sc = sliderCrankOf(e);
    const double cycle = cycleDeg(e.strokes);
    const double step = cycle / points;
    const double kappa = w.polytropicExponent;
    const int quarter = points / 4; // closed part: -quarter .. +quarter steps (-180 .. 180 deg)
    const int closed = 2 * quarter + 1;
    std::vector<double> motored(static_cast<size_t>(closed)), unit(static_cast<size_t>(closed));
    const double vBdc = volumeAt(e, sc, -kPi);
    const double c0 = w.intakePressure_Pa * std::pow(vBdc, kappa);
    auto burnt = [&](double phiDeg) {
        if (phiDeg <= w.startOfCombustion_deg)
            return 0.0;
        const double t = (phiDeg - w.startOfCombustion_deg) / w.duration_deg;
        return 1.0 - std::exp(-w.efficiencyFactor * std::pow(t, w.shapeFactor + 1.0));
    };
    // p V^kappa = c0 + (kappa - 1) integral V^(kappa-1) dQ: heat enters linearly, so the trace
    // is motored + Q * unit (trapezoid rule in the burnt fraction).
    double integral = 0.0, prevX = 0.0, prevG = 0.0;
    for (int i = 0; i < closed; ++i) {
        const double phi = (i - quarter) * step;
        const double v = volumeAt(e, sc, phi * kDeg);
        const double g = std::pow(v, kappa - 1.0);
        const double x = burnt(phi);
        if (i > 0)
            integral += 0.5 * (g + prevG) * (x - prevX);
        prevX = x;
        prevG = g;
        const double vk = std::pow(v, kappa);
        motored[static_cast<size_t>(i)] = c0 / vk;
        unit[static_cast<size_t>(i)] = (kappa - 1.0) * integral / vk;
    }
    auto assemble = [&](double heat) {
        PressureTrace t;
        t.crankAngle_deg.resize(static_cast<size_t>(points));
        t.pressure_Pa.resize(static_cast<size_t>(points));
        for (int k = 0; k < points; ++k) {
            t.crankAngle_deg[static_cast<size_t>(k)] = k * step;
            int i = -1; // index into the closed part
            if (k <= quarter)
                i = k + quarter;
            else if (k >= points - quarter)
                i = k - points + quarter;
            t.pressure_Pa[static_cast<size_t>(k)] =
                i >= 0 ? motored[static_cast<size_t>(i)] + heat * unit[static_cast<size_t>(i)]
                       : w.intakePressure_Pa; // gas exchange, pumping loss neglected
        }
        return t;
    };
    const double imepMotored = indicatedMeanPressure_Pa(assemble(0.0), e);
    const double imepUnit = indicatedMeanPressure_Pa(assemble(1.0), e) - imepMotored;
    if (!(imepUnit > 0.0))
        throw ComputationError("synthetic trace: the heat release does no work");
    return assemble((imep_Pa - imepMotored) / imepUnit);
}

double indicatedMeanPressure_Pa(const PressureTrace &trace, const EngineData &e)
{
    const SliderCrank sc = sliderCrankOf(e);
    const size_t n = trace.crankAngle_deg.size();
    const double cycle = cycleDeg(e.strokes);
    double work = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        const double a0 = trace.crankAngle_deg[i];
        const double a1 = j == 0 ? trace.crankAngle_deg[0] + cycle : trace.crankAngle_deg[j];
        const double dv = volumeAt(e, sc, a1 * kDeg) - volumeAt(e, sc, a0 * kDeg);
        work += 0.5 * (trace.pressure_Pa[i] + trace.pressure_Pa[j]) * dv;
    }
    return work / (e.pistonArea_m2() * e.stroke_m);
}

// --- torque harmonics -----------------------------------------------------------------------

Complex TorqueHarmonics::at(double order) const
{
    const double k = order / orderStep;
    const double kr = std::round(k);
    if (std::abs(k - kr) > 1e-9 || kr < 0.0 || kr >= static_cast<double>(coefficients.size()))
        return Complex{0.0, 0.0};
    return coefficients[static_cast<size_t>(kr)];
}

TorqueHarmonics gasTorqueHarmonics(const PressureTrace &trace, const EngineData &e, int samples)
{
    if (trace.crankAngle_deg.size() < 2 || trace.crankAngle_deg.size() != trace.pressure_Pa.size())
        throw InputError(InputLocation{}, "gas torque: empty or inconsistent pressure trace");
    const double cycle = cycleDeg(e.strokes);
    const std::vector<double> p = resample(trace, cycle, samples);
    const SliderCrank sc = sliderCrankOf(e);
    const double area = e.pistonArea_m2();
    std::vector<double> torque(static_cast<size_t>(samples));
    for (int k = 0; k < samples; ++k)
        torque[static_cast<size_t>(k)] = (p[static_cast<size_t>(k)] - e.crankcasePressure_Pa) *
                                         area * sc.travelRate(cycle * k / samples * kDeg);
    return harmonicsOf(torque, 360.0 / cycle);
}

TorqueHarmonics inertiaTorqueHarmonics(const EngineData &e, int samples)
{
    const double cycle = cycleDeg(e.strokes);
    const SliderCrank sc = sliderCrankOf(e);
    std::vector<double> torque(static_cast<size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        const double theta = cycle * k / samples * kDeg;
        torque[static_cast<size_t>(k)] =
            -e.reciprocatingMass_kg * sc.travelAcceleration(theta) * sc.travelRate(theta);
    }
    return harmonicsOf(torque, 360.0 / cycle);
}

TorqueHarmonics inertiaTorqueSeries(const EngineData &e)
{
    const double r = e.crankRadius_m();
    const double lambda = r / e.conrodLength_m;
    const double scale = e.reciprocatingMass_kg * r * r;
    // b sin(n theta) = Re{-j b e^{j n theta}}
    TorqueHarmonics h;
    h.orderStep = 1.0;
    h.coefficients = {Complex{0.0, 0.0}, Complex{0.0, -scale * lambda / 4.0},
                      Complex{0.0, scale * 0.5}, Complex{0.0, scale * 3.0 * lambda / 4.0},
                      Complex{0.0, scale * lambda * lambda / 4.0}};
    return h;
}

// --- harmonic coefficient table -------------------------------------------------------------

HarmonicCoefficientTable HarmonicCoefficientTable::load(const QString &path)
{
    std::vector<std::int64_t> lines;
    bool header = false;
    QStringList names;
    const QList<QStringList> rows =
        readCsvRows(path, lines, header, names, 4, "imep_Pa, order, cos_Pa, sin_Pa");
    struct Entry
    {
        double imep, order;
        Complex value;
        std::int64_t line;
    };
    std::vector<Entry> entries;
    for (qsizetype i = 0; i < rows.size(); ++i) {
        const std::int64_t line = lines[static_cast<size_t>(i)];
        const double imep = cellNumber(path, line, 1, rows[i], "imep_Pa");
        const double order = cellNumber(path, line, 2, rows[i], "order");
        const double c = cellNumber(path, line, 3, rows[i], "cos_Pa");
        const double s = cellNumber(path, line, 4, rows[i], "sin_Pa");
        if (imep < 0.0)
            csvFail(path, line, 1, "imep_Pa", "expected an IMEP >= 0 Pa");
        if (!(order > 0.0))
            csvFail(path, line, 2, "order", "expected an order > 0");
        entries.push_back({imep, order, Complex{c, -s}, line});
    }
    HarmonicCoefficientTable t;
    for (const Entry &en : entries) {
        if (std::find(t.m_imeps.begin(), t.m_imeps.end(), en.imep) == t.m_imeps.end())
            t.m_imeps.push_back(en.imep);
        if (std::find(t.m_orders.begin(), t.m_orders.end(), en.order) == t.m_orders.end())
            t.m_orders.push_back(en.order);
    }
    std::sort(t.m_imeps.begin(), t.m_imeps.end());
    std::sort(t.m_orders.begin(), t.m_orders.end());
    if (t.m_imeps.size() < 2)
        csvFail(path, 0, 0, "imep_Pa", "expected at least two IMEP values");
    const size_t no = t.m_orders.size();
    t.m_values.assign(t.m_imeps.size() * no, Complex{std::nan(""), 0.0});
    for (const Entry &en : entries) {
        const size_t i = static_cast<size_t>(
            std::find(t.m_imeps.begin(), t.m_imeps.end(), en.imep) - t.m_imeps.begin());
        const size_t o = static_cast<size_t>(
            std::find(t.m_orders.begin(), t.m_orders.end(), en.order) - t.m_orders.begin());
        if (!std::isnan(t.m_values[i * no + o].real()))
            csvFail(path, en.line, 0, {}, "duplicate entry for this IMEP and order");
        t.m_values[i * no + o] = en.value;
    }
    for (size_t i = 0; i < t.m_imeps.size(); ++i)
        for (size_t o = 0; o < no; ++o)
            if (std::isnan(t.m_values[i * no + o].real()))
                csvFail(path, 0, 0, "order",
                        "no entry for order " + std::to_string(t.m_orders[o]) + " at IMEP " +
                            std::to_string(t.m_imeps[i]) + " Pa (the table must be complete)");
    return t;
}

HarmonicCoefficientTable HarmonicCoefficientTable::builtIn()
{
    static const HarmonicCoefficientTable table =
        load(QStringLiteral(":/torsion/excitation/gas_harmonics_synthetic.csv"));
    return table;
}

HarmonicCoefficientTable HarmonicCoefficientTable::fromWiebe(const EngineData &engine,
                                                             const std::vector<double> &imeps_Pa,
                                                             double maxOrder)
{
    HarmonicCoefficientTable t;
    t.m_imeps = imeps_Pa;
    std::sort(t.m_imeps.begin(), t.m_imeps.end());
    const double step = engine.strokes == 2 ? 1.0 : 0.5;
    for (double n = step; n <= maxOrder + 1e-9; n += step)
        t.m_orders.push_back(n);
    const double ar = engine.pistonArea_m2() * engine.crankRadius_m();
    for (double imep : t.m_imeps) {
        const TorqueHarmonics h = gasTorqueHarmonics(syntheticPressureTrace(engine, imep), engine);
        for (double n : t.m_orders)
            t.m_values.push_back(h.at(n) / ar);
    }
    return t;
}

Complex HarmonicCoefficientTable::coefficient(double order, double imep_Pa) const
{
    size_t o = m_orders.size();
    for (size_t i = 0; i < m_orders.size(); ++i)
        if (std::abs(m_orders[i] - order) < 1e-9)
            o = i;
    if (o == m_orders.size() || m_imeps.size() < 2)
        return Complex{0.0, 0.0};
    size_t hi = static_cast<size_t>(std::upper_bound(m_imeps.begin(), m_imeps.end(), imep_Pa) -
                                    m_imeps.begin());
    hi = std::clamp<size_t>(hi, 1, m_imeps.size() - 1);
    const size_t lo = hi - 1;
    const double t = (imep_Pa - m_imeps[lo]) / (m_imeps[hi] - m_imeps[lo]);
    const size_t no = m_orders.size();
    return m_values[lo * no + o] + t * (m_values[hi * no + o] - m_values[lo * no + o]);
}

QByteArray HarmonicCoefficientTable::toCsv() const
{
    QByteArray out("imep_Pa,order,cos_Pa,sin_Pa\n");
    const size_t no = m_orders.size();
    for (size_t i = 0; i < m_imeps.size(); ++i)
        for (size_t o = 0; o < no; ++o) {
            const Complex v = m_values[i * no + o];
            out += QByteArray::number(m_imeps[i], 'g', 10) + ',' +
                   QByteArray::number(m_orders[o], 'g', 6) + ',' +
                   QByteArray::number(v.real(), 'g', 10) + ',' +
                   QByteArray::number(-v.imag(), 'g', 10) + '\n';
        }
    return out;
}

// --- engine excitation ----------------------------------------------------------------------

EngineExcitation::EngineExcitation(const CrankshaftModel &model, const QString &modelDir)
{
    m_stations = static_cast<int>(model.stations.size());
    if (!model.engine)
        return; // no engine: no excitation (all torques zero)
    m_engine = *model.engine;
    const EngineData &e = m_engine;
    m_cylinderStation = model.cylinderStations();
    m_firing_rad = e.firingAngles_rad();
    m_inertia = inertiaTorqueHarmonics(e);
    auto resolve = [&](const std::string &name) {
        const QString n = QString::fromStdString(name);
        if (modelDir.isEmpty() || QFileInfo(n).isAbsolute() || n.startsWith(QLatin1Char(':')))
            return n;
        return modelDir + QLatin1Char('/') + n;
    };
    const double ar = e.pistonArea_m2() * e.crankRadius_m();
    switch (e.source) {
    case ExcitationSource::None:
        break;
    case ExcitationSource::Wiebe: {
        // The single-zone model is affine in the IMEP: two knots interpolate it exactly.
        for (double imep : {0.0, 1.0e6}) {
            m_gasImeps.push_back(imep);
            m_gas.push_back(gasTorqueHarmonics(syntheticPressureTrace(e, imep), e));
        }
        break;
    }
    case ExcitationSource::PressureTrace: {
        const PressureTrace trace = loadPressureTrace(resolve(e.pressureTraceFile), e.strokes);
        m_gasImeps.push_back(0.0);
        m_gas.push_back(gasTorqueHarmonics(trace, e));
        break;
    }
    case ExcitationSource::HarmonicTable: {
        const HarmonicCoefficientTable table =
            e.harmonicTableFile.empty() || e.harmonicTableFile == "default"
                ? HarmonicCoefficientTable::builtIn()
                : HarmonicCoefficientTable::load(resolve(e.harmonicTableFile));
        const double step = e.strokes == 2 ? 1.0 : 0.5;
        for (double imep : table.imeps_Pa()) {
            TorqueHarmonics h;
            h.orderStep = step;
            const double top = table.orders().empty() ? 0.0 : table.orders().back();
            h.coefficients.assign(static_cast<size_t>(std::lround(top / step)) + 1, Complex{});
            for (double n : table.orders()) {
                const double k = n / step;
                if (std::abs(k - std::round(k)) > 1e-9)
                    throw InputError(InputLocation{e.harmonicTableFile, 0, 0, "order"},
                                     "order " + std::to_string(n) +
                                         " is not a multiple of the engine's order step");
                h.coefficients[static_cast<size_t>(std::lround(k))] =
                    ar * table.coefficient(n, imep);
            }
            m_gasImeps.push_back(imep);
            m_gas.push_back(std::move(h));
        }
        break;
    }
    }
    m_maxOrder = (static_cast<double>(m_inertia.coefficients.size()) - 1.0) * m_inertia.orderStep;
    for (const TorqueHarmonics &h : m_gas)
        m_maxOrder =
            std::min(m_maxOrder, (static_cast<double>(h.coefficients.size()) - 1.0) * h.orderStep);
}

Complex EngineExcitation::gasTorque(double order, double speed_rpm) const
{
    if (m_gas.empty())
        return Complex{0.0, 0.0};
    if (m_gas.size() == 1)
        return m_gas.front().at(order);
    const double imep = m_engine.imepAt(speed_rpm);
    size_t hi = static_cast<size_t>(std::upper_bound(m_gasImeps.begin(), m_gasImeps.end(), imep) -
                                    m_gasImeps.begin());
    hi = std::clamp<size_t>(hi, 1, m_gasImeps.size() - 1);
    const size_t lo = hi - 1;
    const double t = (imep - m_gasImeps[lo]) / (m_gasImeps[hi] - m_gasImeps[lo]);
    const Complex a = m_gas[lo].at(order), b = m_gas[hi].at(order);
    return a + t * (b - a);
}

Complex EngineExcitation::inertiaTorque(double order, double speed_rpm) const
{
    const double omega = speed_rpm * kPi / 30.0;
    return omega * omega * m_inertia.at(order);
}

Complex EngineExcitation::cylinderTorque(double order, double speed_rpm) const
{
    return gasTorque(order, speed_rpm) + inertiaTorque(order, speed_rpm);
}

Complex EngineExcitation::phaseFactor(int cylinder, double order) const
{
    if (cylinder < 1 || cylinder > static_cast<int>(m_firing_rad.size()))
        return Complex{0.0, 0.0};
    return std::polar(1.0, -order * m_firing_rad[static_cast<size_t>(cylinder - 1)]);
}

void EngineExcitation::stationTorques(double order, double speed_rpm, std::span<Complex> out) const
{
    std::fill(out.begin(), out.end(), Complex{0.0, 0.0});
    if (m_firing_rad.empty())
        return;
    const Complex t = cylinderTorque(order, speed_rpm);
    for (size_t c = 0; c < m_cylinderStation.size(); ++c) {
        const int s = m_cylinderStation[c];
        if (s >= 0 && static_cast<size_t>(s) < out.size())
            out[static_cast<size_t>(s)] += t * phaseFactor(static_cast<int>(c) + 1, order);
    }
}

double EngineExcitation::phaseSumFactor(double order) const
{
    if (m_firing_rad.empty())
        return 0.0;
    Complex sum{0.0, 0.0};
    for (size_t c = 0; c < m_firing_rad.size(); ++c)
        sum += phaseFactor(static_cast<int>(c) + 1, order);
    return std::abs(sum) / static_cast<double>(m_firing_rad.size());
}

} // namespace torsion::core
