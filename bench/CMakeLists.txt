# Google Benchmark programs: built by the dev and release presets, never run as tests.
# Run them with: ./build/release/bench/<name> (see README, "Benchmarks").

# --- signal: pulses -> displacement -> order tracks -> order map of a synthetic 60 s run-up ---
add_executable(bench_signal bench_signal.cpp)
target_link_libraries(bench_signal PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- io: run CSV v1 load time
add_executable(bench_runcsv bench_runcsv.cpp)
target_link_libraries(bench_runcsv PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- gui: start to first plot, 10 M-point redraw, run switching
add_executable(bench_gui bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE torsion::app benchmark::benchmark torsion::options)

# --- crankshaft: 2001-speed x 24-order forced-response sweep of the default engine (< 20 ms)
add_executable(bench_crankshaft bench_crankshaft.cpp)
target_link_libraries(bench_crankshaft PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- campaign: demo generation and whole demo campaign analysis --------------------------------
add_executable(bench_campaign bench_campaign.cpp)
target_link_libraries(bench_campaign PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- io: audio (libsndfile) and HDF5 read throughput, MB/s (target >= 300 MB/s) -----------------
add_executable(bench_audiohdf5 bench_audiohdf5.cpp)
target_link_libraries(bench_audiohdf5 PRIVATE torsion::core PkgConfig::HDF5 benchmark::benchmark
    torsion::options)
