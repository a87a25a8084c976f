#pragma once
// View-side data: what each view draws, as plain vectors with units in the names. Core results
// map onto these one to one (app/gui/CoreAdapters does it); the views never compute physics.

#include <torsion/widgets/EvenlySpaced.h>

#include <QString>
#include <QStringList>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace torsion::widgets {

/// An immutable vector shared between the document, the live view and print copies.
using SharedVector = std::shared_ptr<const std::vector<double>>;

class LevelOfDetailPyramid; // LevelOfDetailSeries.h

/// Torsional displacement of casing and ring of one run (DOMAIN.md section 2, step 3). All
/// vectors have the same length and hold finite values only (Qwt slows down badly on NaN).
struct WaveformData
{
    QString runName;
    SharedVector time_s; ///< sample times [s]
    /// Crank angle of sample j [deg], crankAngle_deg->at(j): the samples are evenly spaced in
    /// the mean rotation, so the axis is not stored. Absent when unknown.
    std::optional<EvenlySpaced> crankAngle_deg;
    SharedVector casing_rad; ///< casing torsional displacement [rad]
    SharedVector ring_rad;   ///< inertia-ring torsional displacement [rad]
    /// True when each channel is shown about its mean over one engine cycle (removeCycleMean:
    /// engine orders unchanged, order 0 and slow drift removed); the axis titles say so.
    bool cycleMeanRemoved = false;
    /// Min/max pyramids of casing_rad and ring_rad (WaveformView::buildLevelOfDetail, on the
    /// thread that makes the data), shared by every view that draws the run; null: a view
    /// builds its own on the GUI thread.
    std::shared_ptr<const LevelOfDetailPyramid> casingPyramid = nullptr;
    std::shared_ptr<const LevelOfDetailPyramid> ringPyramid = nullptr;
};

/// Amplitude (and phase) per engine order of both channels at one mean speed.
struct OrderSpectrumData
{
    QString runName;
    double meanSpeed_rpm = 0.0;
    std::vector<double> order;               ///< engine orders (0.5, 1, 1.5 ...)
    std::vector<double> casingAmplitude_rad; ///< |Phi_p| per order [rad]
    std::vector<double> ringAmplitude_rad;   ///< |Phi_d| per order [rad]
    std::vector<double> casingPhase_rad;     ///< psi_p per order [rad]; may be empty
    std::vector<double> ringPhase_rad;       ///< psi_d per order [rad]; may be empty
};

/// A resonance marked on an order map / Campbell diagram: where an order crosses a mode.
struct ResonanceMarker
{
    double speed_rpm = 0.0;
    double frequency_Hz = 0.0;
    double order = 0.0;
    QString label;
};

/// A grid of amplitude over engine speed (x, one column per analysis block) and frequency or
/// order (y, equally spaced rows), row-major: value(ix, iy) = amplitude[iy * columns + ix] with
/// columns = speed_rpm.size(). Speeds are the column centres, ascending (a run-up's blocks);
/// a column reaches half-way to its neighbours. Non-finite cells are drawn transparent.
struct OrderMapData
{
    enum class YKind { Frequency_Hz, Order };
    QString runName;
    YKind yKind = YKind::Frequency_Hz;
    std::vector<double> speed_rpm; ///< column centres [r/min], ascending
    double yMin = 0.0, yMax = 0.0; ///< centres of the first/last row [Hz or order]
    size_t rows = 0;
    SharedVector amplitude; ///< rows * columns values [amplitudeUnit]
    QString amplitudeUnit = QStringLiteral("rad");
    std::vector<double> orders;                ///< order lines to draw (f = n * speed / 60)
    std::vector<double> naturalFrequencies_Hz; ///< the model's natural frequencies
    std::vector<ResonanceMarker> resonances;
};

/// Amplitude of chosen orders against mean speed (run-up or stepped speeds).
struct OrderTrackData
{
    struct Track
    {
        double order = 0.0;
        std::vector<double> speed_rpm;
        std::vector<double> casingAmplitude_rad;
        std::vector<double> ringAmplitude_rad; ///< may be empty
        std::vector<double> casingPhase_rad;   ///< psi per speed [rad]; may be empty
        std::vector<double> ringPhase_rad;     ///< may be empty
    };
    QString runName;
    std::vector<Track> tracks;
};

/// One ring/fluid combination of the amplitude-curve figures (paper Figs. 3/4).
struct AmplitudeCurve
{
    QString ring;   ///< e.g. "No.03-L"
    QString series; ///< "P", "L" or "S"
    double viscosity_m2_per_s = 0.0;
    std::vector<double> measuredSpeed_rpm;
    std::vector<double> measuredAmplitude_rad; ///< casing amplitude, measured
    std::vector<double> computedSpeed_rpm;
    std::vector<double> computedAmplitude_rad; ///< casing amplitude, transfer-matrix prediction
    /// 1-sigma of each computed amplitude (same size, NaN = unknown): drawn as 1- and 2-sigma
    /// bands around the computed line.
    std::vector<double> computedStdErr_rad;
};

struct AmplitudeCurveData
{
    double order = 0.0; ///< the order whose casing amplitude is plotted (0 = synthesised total)
    std::vector<AmplitudeCurve> curves;
};

/// One identified dynamic characteristic (DOMAIN.md Eqs. 5-6) with its uncertainty.
struct DynamicPoint
{
    QString ring;
    QString series; ///< "P", "L" or "S"
    double viscosity_m2_per_s = 0.0;
    double order = 0.0;
    double frequency_Hz = 0.0;
    double speed_rpm = 0.0;
    double k_Nm_per_rad = 0.0;
    double kStdErr_Nm_per_rad = 0.0; ///< one standard uncertainty of k
    double c_Nms_per_rad = 0.0;
    double cStdErr_Nms_per_rad = 0.0;
    bool illConditioned = false;
    QString reason; ///< why the point is ill-conditioned: the core's conditioning note (tooltip)
    /// An integer order measured with striped tapes: the tapes' stripe-width error is not in
    /// the stated uncertainty (the tooltip says so).
    bool tapeLimited = false;
};

/// A line of a fitted fluid law over the points (or the Newtonian reference c = K_g rho nu), in
/// the quantity and abscissa it was computed for; drawn in the colour of its ring.
struct LawLine
{
    QString ring;               ///< the DynamicPoint::ring it belongs to (same colour, same filter)
    QString series;             ///< "P", "L" or "S"
    bool stiffness = true;      ///< y is k [N m/rad], else c [N m s/rad]
    bool overFrequency = false; ///< x is frequency [Hz], else kinematic viscosity [m^2/s]
    bool newtonian = false;
    std::vector<double> x;
    std::vector<double> y;
};

struct DynamicCharacteristicsData
{
    std::vector<DynamicPoint> points;
    std::vector<LawLine> lines;
};

/// Normalised residuals of a fluid-law fit: per point, (observed - fitted) / stated error of k
/// and of c, against frequency (FluidFit.h).
struct FitResidualData
{
    struct Point
    {
        QString fluid;
        QString ring;
        double order = 0.0;
        double frequency_Hz = 0.0;
        double stiffnessPull = 0.0;
        double dampingPull = 0.0;
    };
    std::vector<Point> points;
    QStringList fluids; ///< legend order (one colour each)
};

/// The shaft line for the model editor: stations joined by shafts, the damper on station 0.
struct ShaftModelData
{
    struct Station
    {
        QString name;
        double inertia_kg_m2 = 0.0;
        double absoluteDamping_Nms_per_rad = 0.0;
    };
    struct Shaft ///< between station i and i + 1
    {
        double stiffness_Nm_per_rad = 0.0;
        double relativeDamping_Nms_per_rad = 0.0;
    };
    struct Mode
    {
        double frequency_Hz = 0.0;
        std::vector<double> shape; ///< relative amplitude per station (max |.| = 1 with the ring)
        /// Relative amplitude of the damper's inertia ring (its own degree of freedom on the
        /// fluid's spring k(f) at this mode's frequency); NaN when the ring is not a DOF.
        double ringAmplitude = std::numeric_limits<double>::quiet_NaN();
    };
    std::vector<Station> stations;
    std::vector<Shaft> shafts; ///< stations.size() - 1 entries
    double ringInertia_kg_m2 = 0.0;
    int damperStation = -1; ///< station index of the damper casing; -1 without a damper
    double damperStiffness_Nm_per_rad = 0.0;
    double damperDamping_Nms_per_rad = 0.0;
    /// Where k and c above were taken [Hz] (the fluid law's values at that frequency).
    double damperFrequency_Hz = 0.0;
    /// True when k and c come from a frequency-dependent fluid law (editing them replaces the
    /// law by constants); false for a damper with constant k and c.
    bool damperFromFluidLaw = false;
    std::vector<Mode> modes;
    std::vector<double> frfFrequency_Hz;
    std::vector<double> frfAmplitude_rad_per_Nm; ///< receptance at the pulley, |X/T|
};

/// Vibratory torque and nominal shear stress of every shaft of the shaft line against engine
/// speed (the forced response synthesised over the engine orders, DOMAIN.md section 4).
struct ShaftLoadData
{
    struct Shaft ///< between station i and i + 1
    {
        QString name;                           ///< "<station i> - <station i + 1>"
        std::vector<double> vibratoryTorque_Nm; ///< per speed [N m]
        std::vector<double> shearStress_MPa;    ///< per speed [MPa]; empty without a diameter
    };
    std::vector<double> speed_rpm; ///< ascending [r/min]
    std::vector<Shaft> shafts;
    QString note; ///< what the curves are (orders, station) or why there are none
};

/// One run's measured order track against the computed response at one place of the shaft line
/// (core measuredVsComputed), with the residual and the shaft loads at that order.
struct MeasuredComputedData
{
    QString runName;
    double order = 0.0;
    QString place;                    ///< the station's name, or "inertia ring"
    QString measuredChannel;          ///< empty: the place is not measured (computed only)
    QString computedFrom;             ///< what the model's damper is (law or k, c), for the footer
    std::vector<double> speed_rpm;    ///< the run's blocks of the order, ascending
    std::vector<double> measured_rad; ///< empty when not measured
    std::vector<double> measuredStdErr_rad; ///< 1-sigma (NaN = unknown)
    std::vector<double> computed_rad;       ///< at the blocks' speeds
    std::vector<double> computedStdErr_rad;
    std::vector<double> residual_rad; ///< measured - computed (empty when not measured)
    std::vector<double> residualStdErr_rad;
    double residualRms_rad = 0.0;
    double residualRmsRelative = 0.0;
    /// The computed curve over the blocks' speed range: line and 1-, 2-sigma bands.
    std::vector<double> curveSpeed_rpm;
    std::vector<double> curve_rad;
    std::vector<double> curveStdErr_rad;
    ShaftLoadData loads; ///< every shaft at the order over curveSpeed_rpm
    QString note;        ///< why nothing is shown ("" when there is data)
};

/// The damper designs of a design search (core DesignSearch.h) as the Design tab shows them:
/// objective against ring mass, in display units.
struct DesignPlotData
{
    struct Point
    {
        double size = 0.0;      ///< ring mass [kg] (or inertia [kg m^2], see sizeTitle)
        double objective = 0.0; ///< in the unit of objectiveTitle
        double heatLoad_W_per_m2 = 0.0;
        bool feasible = true;
        bool pareto = false;
        std::vector<double> values; ///< per variable name, in the unit of its name
        QString fluid;              ///< empty for a constant-coefficient damper
        QString status;             ///< "feasible" or why not
    };
    QStringList variables;          ///< names of the varied quantities, with units
    std::vector<Point> points;      ///< index = design index of the search
    std::optional<Point> reference; ///< the model's own damper
    std::optional<std::size_t> best;
    QString objectiveTitle; ///< e.g. "Peak shear stress [MPa]"
    QString sizeTitle = QStringLiteral("Ring mass [kg]");
    QString note; ///< what the search was, or why there is nothing
};

} // namespace torsion::widgets
