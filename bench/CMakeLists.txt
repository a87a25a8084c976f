# Google Benchmark programs: built by the dev and release presets, never run as tests.
# Run them with: ./build/release/bench/<name> (see README, "Benchmarks").

# --- gui: start to first plot, 10 M-point redraw, run switching
add_executable(bench_gui bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE torsion::app benchmark::benchmark torsion::options)
