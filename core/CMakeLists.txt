# torsion::core - numerics, data model and file formats. QtCore at most: never QtGui/QtWidgets.
add_library(torsion_core STATIC)
add_library(torsion::core ALIAS torsion_core)

configure_file(src/BuildConfig.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/BuildConfig.h" @ONLY)

target_sources(torsion_core PRIVATE
    include/torsion/core/BuildInfo.h
    src/BuildInfo.cpp
)

target_include_directories(torsion_core
    PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
    PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" src)
target_link_libraries(torsion_core
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE PkgConfig::FFTW3 PkgConfig::MATIO torsion::options)
set_target_properties(torsion_core PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
