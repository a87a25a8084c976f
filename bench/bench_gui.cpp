// GUI speed targets (issue 6): start to first plot of the demo campaign (< 2 s), redraw of a
// 10-million-point waveform (< 100 ms), switching runs (< 200 ms; BM_SwitchRuns before the
// campaign analysis finished, BM_SwitchAnalysedRuns after it), overlaying the 33 demo runs
// (<= 100 ms of GUI-thread time, BM_OverlayDemoRuns). Offscreen platform, Fusion style, fixed
// window size; the demo is generated once beforehand (not timed).
//
// Run: ./build/release/bench/bench_gui --benchmark_repetitions=5
//          --benchmark_report_aggregates_only=true
// or, for the memory and time of the GUI's load of one run (no benchmark; see
// loadRunViewsRequested):
//      /usr/bin/time -f "%e %U %S %M" ./build/release/bench/bench_gui --load-run-views=FILE
#include "CampaignDocument.h"
#include "MainWindow.h"
#include "PlotArea.h"
#include "RunViewsLoader.h"
#include "Settings.h"

#include <torsion/core/campaign/DemoCampaign.h>
#include <torsion/widgets/PlotView.h>
#include <torsion/widgets/WaveformView.h>

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QwtPlotCanvas>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>
#include <stop_token>
#include <string_view>
#include <vector>

namespace {

QString demoCampaign()
{
    static const QString path = torsion::core::ensureDemoCampaign(
        QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
            .filePath(QStringLiteral("demo")));
    return path;
}

/// Runs the event loop until `signal` of `sender` fires (or 60 s pass).
template <class Sender, class Signal> bool waitFor(Sender *sender, Signal signal)
{
    QEventLoop loop;
    bool fired = false;
    const auto c = QObject::connect(sender, signal, &loop, [&] {
        fired = true;
        loop.quit();
    });
    QTimer::singleShot(60000, &loop, &QEventLoop::quit);
    loop.exec();
    QObject::disconnect(c);
    return fired;
}

/// A window on its own settings file, shown at a fixed size, the demo campaign opening in it
/// (its first run and the campaign analysis follow asynchronously).
struct DemoWindow
{
    QTemporaryDir dir;
    torsion::app::Settings settings{dir.filePath(QStringLiteral("bench.ini"))};
    torsion::app::MainWindow window{settings};

    DemoWindow()
    {
        window.resize(1500, 950);
        window.show();
        window.openFile(demoCampaign());
    }
};

/// Window creation, opening the demo campaign and the first run drawn (the campaign analysis
/// started on opening keeps running in the background and is cancelled afterwards).
void BM_StartToFirstPlot(benchmark::State &state)
{
    const QString campaign = demoCampaign();
    QTemporaryDir dir;
    for (auto _ : state) {
        torsion::app::Settings settings(dir.filePath(QStringLiteral("bench.ini")));
        torsion::app::MainWindow window(settings);
        window.resize(1500, 950);
        window.show();
        window.openFile(campaign);
        if (!waitFor(&window, &torsion::app::MainWindow::runShown))
            state.SkipWithError("the first run was not shown");
        window.plotArea()->waveformView()->casingPlot()->canvas()->grab();
        state.PauseTiming();
        window.cancelAnalysis();
        state.ResumeTiming();
    }
}
BENCHMARK(BM_StartToFirstPlot)->Unit(benchmark::kMillisecond)->Iterations(3);

/// A 60 s record of `n` samples per channel: a 150 Hz tone with a slow beat.
torsion::widgets::WaveformData longWaveform(size_t n)
{
    auto t = std::make_shared<std::vector<double>>(n);
    auto a = std::make_shared<std::vector<double>>(n);
    auto b = std::make_shared<std::vector<double>>(n);
    for (size_t i = 0; i < n; ++i) {
        const double ti = 60.0 * double(i) / double(n);
        (*t)[i] = ti;
        (*a)[i] = 0.01 * std::sin(2.0 * 3.14159265 * 150.0 * ti) * (1.0 + 0.3 * std::sin(ti));
        (*b)[i] = 0.012 * std::cos(2.0 * 3.14159265 * 150.0 * ti);
    }
    torsion::widgets::WaveformData d;
    d.time_s = t;
    d.casing_rad = a;
    d.ring_rad = b;
    return d;
}

/// Handing a 10-million-sample run to the view: bounds and the min/max pyramid of both channels.
void BM_SetData10MWaveform(benchmark::State &state)
{
    const torsion::widgets::WaveformData d = longWaveform(size_t(state.range(0)));
    torsion::widgets::WaveformView view;
    for (auto _ : state)
        view.setData(d);
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 2 * state.range(0));
}
BENCHMARK(BM_SetData10MWaveform)->Arg(10'000'000)->Unit(benchmark::kMillisecond);

/// Panning a 10-million-sample waveform zoomed to a tenth: new x range, repaint of both plots.
void BM_Pan10MWaveformZoomed(benchmark::State &state)
{
    torsion::widgets::WaveformView view;
    view.setData(longWaveform(size_t(state.range(0))));
    view.resize(1200, 800);
    view.show();
    QApplication::processEvents();
    double x0 = 10.0;
    for (auto _ : state) {
        x0 = x0 > 40.0 ? 10.0 : x0 + 0.37;
        view.casingPlot()->setAxisScale(QwtAxis::XBottom, x0, x0 + 6.0);
        view.casingPlot()->replot(); // the linked ring plot follows
        benchmark::DoNotOptimize(view.grab());
    }
}
BENCHMARK(BM_Pan10MWaveformZoomed)->Arg(10'000'000)->Unit(benchmark::kMillisecond);

/// One full repaint of a plot holding a 10-million-sample waveform.
void BM_Redraw10MWaveform(benchmark::State &state)
{
    const auto n = static_cast<size_t>(state.range(0));
    torsion::widgets::WaveformView view;
    view.setData(longWaveform(n));
    view.resize(1200, 800);
    view.show();
    QApplication::processEvents();
    QWidget *canvas = view.casingPlot()->canvas();
    for (auto _ : state) {
        view.casingPlot()->replot();
        benchmark::DoNotOptimize(canvas->grab()); // paints the canvas now
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_Redraw10MWaveform)->Arg(10'000'000)->Unit(benchmark::kMillisecond);

/// Selecting another run: load + per-run analysis (core) + all per-run views redrawn.
void BM_SwitchRuns(benchmark::State &state)
{
    DemoWindow demo;
    torsion::app::MainWindow &window = demo.window;
    waitFor(&window, &torsion::app::MainWindow::runShown);
    window.cancelAnalysis();
    int row = 0;
    for (auto _ : state) {
        row = (row + 1) % 4;
        window.selectRun(row);
        if (!waitFor(&window, &torsion::app::MainWindow::runShown))
            state.SkipWithError("the run was not shown");
        window.plotArea()->currentWidget()->grab();
    }
}
BENCHMARK(BM_SwitchRuns)->Unit(benchmark::kMillisecond)->Iterations(8);

/// Selecting another run of an analysed campaign: the views map the campaign analysis' own
/// result of the run (kept per run, read once through the document's cache): no read, no
/// analysis, only the mapping and the redraw.
void BM_SwitchAnalysedRuns(benchmark::State &state)
{
    DemoWindow demo;
    torsion::app::MainWindow &window = demo.window;
    if (!waitFor(&window, &torsion::app::MainWindow::analysisFinished))
        state.SkipWithError("the campaign analysis did not finish");
    int row = 0;
    for (auto _ : state) {
        row = (row + 1) % 4;
        window.selectRun(row);
        if (!waitFor(&window, &torsion::app::MainWindow::runShown))
            state.SkipWithError("the run was not shown");
        window.plotArea()->currentWidget()->grab();
    }
}
BENCHMARK(BM_SwitchAnalysedRuns)->Unit(benchmark::kMillisecond)->Iterations(8);

/// Delivers what a change of the views left for the event loop: deferred deletes (legend
/// entries), layout requests and the repaint of what is shown.
void drainEvents()
{
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    QApplication::processEvents();
}

/// The GUI-thread part of overlaying every run of the analysed demo campaign (33) in the window
/// with the Order tracks tab in front: PlotArea::setOverlayRuns (waveform, spectrum and track
/// overlays with their legends) and what it leaves for the event loop (layout, deletes, the
/// repaint of the tab shown). The runs' views are mapped beforehand, as the overlay task does
/// on its worker (not timed); each iteration starts from the current run alone. The CPU column
/// is the GUI thread's own time; counters: set_ms (setOverlayRuns), events_ms (the rest).
void BM_OverlayDemoRuns(benchmark::State &state)
{
    DemoWindow demo;
    torsion::app::MainWindow &window = demo.window;
    if (!waitFor(&window, &torsion::app::MainWindow::analysisFinished)) {
        state.SkipWithError("the campaign analysis did not finish");
        return;
    }
    torsion::app::CampaignDocument *document = window.document();
    std::vector<std::shared_ptr<const torsion::app::RunViews>> views;
    for (int row = 0; row < document->runCount(); ++row)
        views.push_back(std::make_shared<const torsion::app::RunViews>(
            torsion::app::loadRunViews(torsion::app::runViewsRequest(*document, row),
                                       *document->runCache(), {}, std::stop_token())));
    torsion::app::PlotArea *area = window.plotArea();
    for (const auto &figure : area->figures())
        if (figure.name == QLatin1String("order_tracks"))
            area->setCurrentWidget(figure.tab);
    drainEvents();
    double set_ms = 0.0, events_ms = 0.0;
    QElapsedTimer clock;
    for (auto _ : state) {
        state.PauseTiming();
        area->setOverlayRuns({});
        drainEvents();
        state.ResumeTiming();
        clock.start();
        area->setOverlayRuns(views);
        const qint64 set_ns = clock.nsecsElapsed();
        drainEvents();
        set_ms += double(set_ns) * 1e-6;
        events_ms += double(clock.nsecsElapsed() - set_ns) * 1e-6;
    }
    state.counters["runs"] = double(views.size());
    state.counters["set_ms"] = set_ms / double(state.iterations());
    state.counters["events_ms"] = events_ms / double(state.iterations());
    window.cancelAnalysis();
}
BENCHMARK(BM_OverlayDemoRuns)->Unit(benchmark::kMillisecond)->Iterations(5);

/// --load-run-views=FILE: the per-run views of FILE opened alone, made once as the GUI's run
/// task makes them (CampaignDocument::openRun, runViewsRequest, loadRunViews on the document's
/// run cache), nothing else: for /usr/bin/time's peak RSS and wall time of the GUI's load of a
/// long recording. A pulse file streams from core::kStreamFrom_bytes on, or from
/// TORSIONBENCH_STREAM_FROM_BYTES (a huge value gives the whole-run path). False when not asked.
bool loadRunViewsRequested(int argc, char **argv, int &status)
{
    QString path;
    for (int i = 1; i < argc; ++i)
        if (const std::string_view a(argv[i]); a.starts_with("--load-run-views="))
            path = QString::fromUtf8(a.substr(17));
    if (path.isEmpty())
        return false;
    try {
        QElapsedTimer clock;
        clock.start();
        torsion::app::CampaignDocument document;
        document.openRun(path);
        const torsion::app::RunViewsRequest request = torsion::app::runViewsRequest(document, 0);
        const torsion::app::RunViews views =
            torsion::app::loadRunViews(request, *document.runCache(), {}, {});
        const qint64 elapsed_ms = clock.elapsed();
        // A digest of the drawn samples: the streamed and the whole-run load must agree.
        std::uint64_t digest = 1469598103934665603ull; // FNV-1a
        const torsion::widgets::WaveformData &w = views.waveform;
        if (w.crankAngle_deg)
            for (const double x : {w.crankAngle_deg->first, w.crankAngle_deg->step}) {
                std::uint64_t bits = 0;
                std::memcpy(&bits, &x, sizeof bits);
                digest = (digest ^ bits) * 1099511628211ull;
            }
        for (const torsion::widgets::SharedVector &v : {w.time_s, w.casing_rad, w.ring_rad})
            for (const double x : v ? std::span<const double>(*v) : std::span<const double>()) {
                std::uint64_t bits = 0;
                std::memcpy(&bits, &x, sizeof bits);
                digest = (digest ^ bits) * 1099511628211ull;
            }
        std::printf("%s: %zu waveform samples (digest %016llx), %zu order-map columns, %s (%d "
                    "whole reads), %lld ms\n",
                    qPrintable(path), w.time_s ? w.time_s->size() : 0,
                    static_cast<unsigned long long>(digest), views.orderMap.speed_rpm.size(),
                    document.runCache()->find(request.source) ? "loaded whole" : "streamed",
                    document.runCache()->reads(), static_cast<long long>(elapsed_ms));
        status = 0;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bench_gui: %s\n", e.what());
        status = 2;
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) // e.g. xcb on an X server to compare
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TorsionBench"));
    QApplication::setOrganizationName(QStringLiteral("TorsionBench"));
    QApplication::setStyle(QStringLiteral("Fusion"));
    if (int status = 0; loadRunViewsRequested(argc, argv, status))
        return status;
    demoCampaign(); // generate outside the timed region
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
