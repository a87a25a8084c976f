# Google Benchmark programs: built by the dev and release presets, never run as tests.
# Run them with: ./build/release/bench/<name> (see README, "Benchmarks").

# --- signal: pulses -> displacement -> order tracks -> order map of a synthetic 60 s run-up ---
add_executable(bench_signal bench_signal.cpp)
target_link_libraries(bench_signal PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- io: run CSV v1 load time
add_executable(bench_runcsv bench_runcsv.cpp)
target_link_libraries(bench_runcsv PRIVATE torsion::core benchmark::benchmark torsion::options)
# BM_TrackCliProcess runs the command-line tool as a user does.
target_compile_definitions(bench_runcsv PRIVATE
    TORSION_CLI_PATH="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(bench_runcsv torsionbench-cli)

# --- gui: start to first plot, 10 M-point redraw, run switching
add_executable(bench_gui bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE torsion::app benchmark::benchmark torsion::options)

# --- crankshaft: 2001-speed x 24-order forced-response sweep of the default engine (< 20 ms)
add_executable(bench_crankshaft bench_crankshaft.cpp)
target_link_libraries(bench_crankshaft PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- campaign: demo generation and whole demo campaign analysis --------------------------------
add_executable(bench_campaign bench_campaign.cpp)
target_link_libraries(bench_campaign PRIVATE torsion::core benchmark::benchmark torsion::options)
# --- campaign batch: 33 / 330 / 3300 short runs through runBatch (2 jobs) and the merge
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE torsion::core benchmark::benchmark torsion::options)

# --- io: delimited-text reader vs run CSV v1, listChannels of a 1 GB export
add_executable(bench_delimited bench_delimited.cpp)
target_link_libraries(bench_delimited PRIVATE torsion::core benchmark::benchmark torsion::options)
# --- io: UFF 58 / 58b read throughput (58b >= 300 MB/s), ASCII parse and listing
add_executable(bench_uff58 bench_uff58.cpp)
target_include_directories(bench_uff58 PRIVATE "${PROJECT_SOURCE_DIR}/tests/common")
target_link_libraries(bench_uff58 PRIVATE torsion::core benchmark::benchmark torsion::options)
# --- io: NI TDMS listing of a 1 GiB file, contiguous and interleaved read throughput ---------
add_executable(bench_tdms bench_tdms.cpp)
target_include_directories(bench_tdms PRIVATE "${PROJECT_SOURCE_DIR}/tests/common")
target_link_libraries(bench_tdms PRIVATE torsion::core Qt6::Core benchmark::benchmark torsion::options)
# --- io: audio (libsndfile) and HDF5 read throughput, MB/s (target >= 300 MB/s) -----------------
add_executable(bench_audiohdf5 bench_audiohdf5.cpp)
target_link_libraries(bench_audiohdf5 PRIVATE torsion::core torsion::hdf5_headers benchmark::benchmark
    torsion::options)

# Every benchmark runs on the executables' allocator, so in-process figures match the tools.
get_property(_bench_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(_target IN LISTS _bench_targets)
    target_link_libraries(${_target} PRIVATE torsion::allocator)
endforeach()
