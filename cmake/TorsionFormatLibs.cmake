# torsion::hdf5 and torsion::matio - HDF5 and libmatio, linked from the distribution's static
# archives where it ships them (Debian's libhdf5-dev and libmatio-dev do), else shared.
#
# Why: Debian's shared HDF5 pulls in libcurl and its TLS, Kerberos, LDAP and SSH libraries for
# the (unused) S3 driver, about 35 of the 59 libraries the command-line tool loaded, and loading
# and relocating them took about 16 ms of every process start, a quarter of the time budget of
# `torsionbench-cli track` on the 60 s run-up. The static archives bring only the code that the
# readers call. Everything in a process must use the same copy, so every target uses these two
# targets, never PkgConfig::HDF5 or PkgConfig::MATIO directly.
option(TORSION_STATIC_HDF5 "Link HDF5 and libmatio statically when the archives exist" ON)
add_library(torsion_hdf5 INTERFACE)
add_library(torsion::hdf5 ALIAS torsion_hdf5)
add_library(torsion_hdf5_headers INTERFACE)
add_library(torsion::hdf5_headers ALIAS torsion_hdf5_headers)
target_include_directories(torsion_hdf5_headers SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_compile_options(torsion_hdf5_headers INTERFACE ${HDF5_CFLAGS_OTHER})
add_library(torsion_matio INTERFACE)
add_library(torsion::matio ALIAS torsion_matio)
if(TORSION_STATIC_HDF5)
    find_library(TORSION_HDF5_ARCHIVE NAMES libhdf5.a libhdf5_serial.a
        HINTS ${HDF5_LIBRARY_DIRS} NO_DEFAULT_PATH)
    find_library(TORSION_MATIO_ARCHIVE NAMES libmatio.a HINTS ${MATIO_LIBRARY_DIRS})
endif()
if(TORSION_STATIC_HDF5 AND TORSION_HDF5_ARCHIVE AND TORSION_MATIO_ARCHIVE)
    find_package(ZLIB REQUIRED)
    find_library(TORSION_SZIP_LIBRARY NAMES sz)
    target_include_directories(torsion_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
    target_compile_options(torsion_hdf5 INTERFACE ${HDF5_CFLAGS_OTHER})
    target_link_libraries(torsion_hdf5 INTERFACE "${TORSION_HDF5_ARCHIVE}" ZLIB::ZLIB
        $<$<BOOL:${TORSION_SZIP_LIBRARY}>:${TORSION_SZIP_LIBRARY}> ${CMAKE_DL_LIBS} m)
    target_include_directories(torsion_matio SYSTEM INTERFACE ${MATIO_INCLUDE_DIRS})
    # matio's archive first: its HDF5 calls resolve in the same static copy. (The linker reads
    # archives in order: a target that links core needs no torsion::hdf5 of its own, only
    # torsion::hdf5_headers for HDF5's headers.)
    target_link_libraries(torsion_matio INTERFACE "${TORSION_MATIO_ARCHIVE}" torsion::hdf5)
    message(STATUS "TorsionBench: HDF5 and matio linked statically (${TORSION_HDF5_ARCHIVE})")
else()
    target_link_libraries(torsion_hdf5 INTERFACE PkgConfig::HDF5)
    target_link_libraries(torsion_matio INTERFACE PkgConfig::MATIO PkgConfig::HDF5)
    message(STATUS "TorsionBench: HDF5 and matio linked as shared libraries")
endif()
