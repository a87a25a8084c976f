# Google Benchmark programs: built by the dev and release presets, never run as tests.
# Run them with: ./build/release/bench/<name> (see README, "Benchmarks").
