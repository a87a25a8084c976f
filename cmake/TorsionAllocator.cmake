# torsion::allocator - the executables' memory allocator (link it into executables only).
#
# The analysis works on arrays of millions of doubles that are written once, freshly allocated.
# With glibc's malloc each such array is a new anonymous mapping touched page by page: a 60 s
# run-up took about 13 000 page faults, a third of its wall time on this kind of (virtual)
# machine. jemalloc with transparent huge pages (app/allocator/MallocConfig.cpp) takes them
# 2 MiB at a time and keeps freed memory for the next array: about 1 700 faults, and about 600
# when large arrays also start on a 2 MiB boundary (app/allocator/LargeArrays.cpp).
# Sanitizer and fuzz builds keep the sanitizers' own allocator.
option(TORSION_JEMALLOC "Link the executables with jemalloc (transparent huge pages)" ON)
add_library(torsion_allocator INTERFACE)
add_library(torsion::allocator ALIAS torsion_allocator)
if(TORSION_JEMALLOC AND NOT TORSION_SANITIZE AND NOT TORSION_BUILD_FUZZ)
    pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
    target_sources(torsion_allocator INTERFACE
        "${PROJECT_SOURCE_DIR}/app/allocator/MallocConfig.cpp"
        "${PROJECT_SOURCE_DIR}/app/allocator/LargeArrays.cpp")
    target_link_libraries(torsion_allocator INTERFACE PkgConfig::JEMALLOC)
    target_compile_definitions(torsion_allocator INTERFACE TORSION_ALLOCATOR_LINKED)
    message(STATUS "TorsionBench: executables use jemalloc ${JEMALLOC_VERSION}")
endif()
