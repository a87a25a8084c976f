# libFuzzer targets, one per reader of outside data (see README.md). Built by the `fuzz` preset
# only: project code is compiled with -fsanitize=fuzzer-no-link,address,undefined through
# torsion::options (cmake/TorsionCompilerOptions.cmake); each target links the libFuzzer main.

add_custom_target(torsion_fuzzers)

# torsion_add_fuzzer(<name> SOURCES <files...>)
function(torsion_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES} FuzzSupport.h)
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE torsion::core torsion::options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES AUTOMOC OFF)
    add_dependencies(torsion_fuzzers ${name})
endfunction()

torsion_add_fuzzer(fuzz_run_csv SOURCES fuzz_run_csv.cpp)
torsion_add_fuzzer(fuzz_pulse_csv SOURCES fuzz_pulse_csv.cpp)
target_include_directories(fuzz_pulse_csv PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
torsion_add_fuzzer(fuzz_run_mat SOURCES fuzz_run_mat.cpp)
torsion_add_fuzzer(fuzz_mat_catalogue SOURCES fuzz_mat_catalogue.cpp)
torsion_add_fuzzer(fuzz_campaign_json SOURCES fuzz_campaign_json.cpp)
torsion_add_fuzzer(fuzz_model_json SOURCES fuzz_model_json.cpp)
torsion_add_fuzzer(fuzz_pressure_trace SOURCES fuzz_pressure_trace.cpp)
torsion_add_fuzzer(fuzz_delimited SOURCES fuzz_delimited.cpp)
torsion_add_fuzzer(fuzz_uff58 SOURCES fuzz_uff58.cpp)
torsion_add_fuzzer(fuzz_tdms SOURCES fuzz_tdms.cpp)
torsion_add_fuzzer(fuzz_audio SOURCES fuzz_audio.cpp)
torsion_add_fuzzer(fuzz_hdf5 SOURCES fuzz_hdf5.cpp)
torsion_add_fuzzer(fuzz_import_profile SOURCES fuzz_import_profile.cpp)
