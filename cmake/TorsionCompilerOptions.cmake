# Compiler options for project code, as INTERFACE targets that project targets link privately.
#   torsion::warnings  - the warning set (errors with TORSION_WERROR)
#   torsion::sanitizers - ASan + UBSan when TORSION_SANITIZE is ON

add_library(torsion_warnings INTERFACE)
add_library(torsion::warnings ALIAS torsion_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(torsion_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
        -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference)
    if(TORSION_WERROR)
        target_compile_options(torsion_warnings INTERFACE -Werror)
    endif()
elseif(MSVC)
    target_compile_options(torsion_warnings INTERFACE /W4 $<$<BOOL:${TORSION_WERROR}>:/WX>)
endif()

option(TORSION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_library(torsion_sanitizers INTERFACE)
add_library(torsion::sanitizers ALIAS torsion_sanitizers)
if(TORSION_BUILD_FUZZ)
    # libFuzzer build (clang only): coverage instrumentation for the fuzzer plus ASan + UBSan on
    # all project code; the fuzz targets add -fsanitize=fuzzer at link time (fuzz/CMakeLists.txt).
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "TORSION_BUILD_FUZZ needs clang (use the 'fuzz' preset: clang++-14)")
    endif()
    set(_san -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer)
    target_compile_options(torsion_sanitizers INTERFACE ${_san})
    target_link_options(torsion_sanitizers INTERFACE -fsanitize=address,undefined)
elseif(TORSION_SANITIZE)
    set(_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_compile_options(torsion_sanitizers INTERFACE ${_san})
    target_link_options(torsion_sanitizers INTERFACE ${_san})
endif()

# Everything a project target links privately for options.
add_library(torsion_options INTERFACE)
add_library(torsion::options ALIAS torsion_options)
target_link_libraries(torsion_options INTERFACE torsion::warnings torsion::sanitizers)
