# FindQwt
# -------
# Finds a Qt 6 build of the Qwt library (>= 6.2).
#
# Result:
#   Qwt::Qwt        imported target (headers + library, links Qt6::Widgets, Qt6::Svg,
#                   Qt6::PrintSupport, Qt6::Concurrent)
#   Qwt_FOUND, Qwt_VERSION, Qwt_INCLUDE_DIR, Qwt_LIBRARY
#
# Hints: QWT_ROOT (CMake or environment variable) is searched first. The default prefixes of
# scripts/setup (/opt/qwt-<ver>-qt6, ~/.local/opt/qwt-<ver>-qt6) are searched too.
#
# Library names are tried Qt 6 names first (qwt-qt6, qwt6-qt6, then the plain qwt), headers in
# qwt-qt6/, qt6/qwt/, qwt6/, qwt/ or directly in include/. A library that depends on Qt 5 is
# refused: loading Qt 5 and Qt 6 into one process crashes.

include(FindPackageHandleStandardArgs)

# An explicit QWT_ROOT is searched exclusively, so header and library come from the same build.
set(_qwt_hints "")
set(_qwt_exclusive "")
foreach(_root IN ITEMS "${QWT_ROOT}" "$ENV{QWT_ROOT}")
    if(_root)
        list(APPEND _qwt_hints "${_root}")
        set(_qwt_exclusive NO_DEFAULT_PATH)
    endif()
endforeach()
if(NOT _qwt_exclusive)
    file(GLOB _qwt_default_prefixes LIST_DIRECTORIES true
        "/opt/qwt-*-qt6" "$ENV{HOME}/.local/opt/qwt-*-qt6")
    list(APPEND _qwt_hints ${_qwt_default_prefixes})
endif()

find_path(Qwt_INCLUDE_DIR
    NAMES qwt_global.h
    HINTS ${_qwt_hints}
    PATH_SUFFIXES include include/qwt-qt6 include/qt6/qwt include/qwt6 include/qwt qwt-qt6 qt6/qwt qwt
    ${_qwt_exclusive}
    DOC "Directory holding qwt_global.h of a Qt 6 build of Qwt")

find_library(Qwt_LIBRARY
    NAMES qwt-qt6 qwt6-qt6 qwt
    NAMES_PER_DIR
    HINTS ${_qwt_hints}
    PATH_SUFFIXES lib lib64
    ${_qwt_exclusive}
    DOC "The Qwt library built against Qt 6")

set(Qwt_VERSION "")
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
    file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
        REGEX "^#define[ \t]+QWT_VERSION_STR[ \t]+\"[0-9.]+\"")
    string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

# Refuse a Qwt linked against Qt 5: its ELF/Mach-O names the Qt libraries it needs.
set(_qwt_qt_major "")
if(Qwt_LIBRARY AND EXISTS "${Qwt_LIBRARY}")
    get_filename_component(_qwt_real "${Qwt_LIBRARY}" REALPATH)
    file(STRINGS "${_qwt_real}" _qwt_qt_needed REGEX "(libQt[56]Core|QtCore\\.framework)" LIMIT_COUNT 8)
    if(_qwt_qt_needed MATCHES "libQt5Core")
        set(_qwt_qt_major 5)
    elseif(_qwt_qt_needed MATCHES "libQt6Core")
        set(_qwt_qt_major 6)
    endif()
endif()

set(_qwt_reason "")
if(_qwt_qt_major STREQUAL "5")
    string(CONCAT _qwt_reason "${Qwt_LIBRARY} is built against Qt 5, but TorsionBench needs a Qt 6 "
        "build of Qwt (loading Qt 5 and Qt 6 into one process crashes).")
    # Forget the cached hit so that a corrected QWT_ROOT is searched afresh next time.
    unset(Qwt_LIBRARY CACHE)
    set(Qwt_LIBRARY "Qwt_LIBRARY-NOTFOUND")
endif()

find_package_handle_standard_args(Qwt
    REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
    VERSION_VAR Qwt_VERSION
    REASON_FAILURE_MESSAGE "${_qwt_reason} Run scripts/setup to build Qwt 6.3 for Qt 6, or set QWT_ROOT.")

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
    add_library(Qwt::Qwt UNKNOWN IMPORTED)
    set_target_properties(Qwt::Qwt PROPERTIES
        IMPORTED_LOCATION "${Qwt_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
        INTERFACE_COMPILE_DEFINITIONS "QWT_DLL")
    target_link_libraries(Qwt::Qwt INTERFACE Qt6::Widgets Qt6::Svg Qt6::PrintSupport Qt6::Concurrent)
endif()

mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
