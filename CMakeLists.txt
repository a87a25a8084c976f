cmake_minimum_required(VERSION 3.24)
project(TorsionBench
    VERSION 0.1.0
    DESCRIPTION "Torsional-vibration workbench for viscous crankshaft dampers"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(TORSION_WERROR "Treat compiler warnings in project code as errors" OFF)
option(TORSION_BUILD_TESTS "Build the QtTest suite" ON)
option(TORSION_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(TORSION_BUILD_FUZZ "Build libFuzzer targets (clang only)" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS
    Core Gui Widgets Svg PrintSupport Concurrent Test LinguistTools)
qt_standard_project_setup()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(Qwt 6.2 REQUIRED)

include(TorsionCompilerOptions)
include(TorsionAllocator)
include(TorsionFormatLibs)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)

if(TORSION_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(TORSION_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(TORSION_BUILD_FUZZ)
    add_subdirectory(fuzz)
endif()
