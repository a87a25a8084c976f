# QtTest executables under CTest. Every test runs headless: the helper sets the offscreen
# platform, a fixed locale-independent environment, a timeout and the test-data folder.

set(TORSION_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# torsion_add_test(<name> SOURCES <files...> LIBS <targets...> [GUI] [TIMEOUT <s>] [LABELS <l...>])
function(torsion_add_test name)
    cmake_parse_arguments(ARG "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 120)
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test torsion_testsupport ${ARG_LIBS} torsion::options)
    target_compile_definitions(${name} PRIVATE
        TORSION_TEST_DATA_DIR="${TORSION_TEST_DATA_DIR}"
        TORSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    add_test(NAME ${name} COMMAND ${name})
    set(_labels ${ARG_LABELS})
    if(ARG_GUI)
        list(APPEND _labels gui)
    endif()
    set_tests_properties(${name} PROPERTIES
        TIMEOUT ${ARG_TIMEOUT}
        LABELS "${_labels}"
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;QT_QPA_FONTDIR=/usr/share/fonts/truetype/dejavu;TORSION_TEST_DATA_DIR=${TORSION_TEST_DATA_DIR}")
endfunction()

add_library(torsion_testsupport INTERFACE)
target_include_directories(torsion_testsupport INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/common")

torsion_add_test(tst_buildinfo SOURCES core/tst_buildinfo.cpp LIBS torsion::core)
torsion_add_test(tst_error SOURCES core/tst_error.cpp LIBS torsion::core)
torsion_add_test(tst_allocator SOURCES app/tst_allocator.cpp LIBS torsion::allocator)

# --- io ---------------------------------------------------------------------------------------
torsion_add_test(tst_runcsv SOURCES core/tst_runcsv.cpp LIBS torsion::core)
target_include_directories(tst_runcsv PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
torsion_add_test(tst_edgescratch SOURCES core/tst_edgescratch.cpp core/StreamTestSupport.h
    common/ScopedEnvironment.h
    LIBS torsion::core)
target_include_directories(tst_edgescratch PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
torsion_add_test(tst_pulsecsvreader SOURCES core/tst_pulsecsvreader.cpp core/StreamTestSupport.h LIBS torsion::core)
torsion_add_test(tst_jsontext SOURCES core/tst_jsontext.cpp LIBS torsion::core)
torsion_add_test(tst_delimitedtextreader SOURCES core/tst_delimitedtextreader.cpp LIBS torsion::core)
torsion_add_test(tst_runmat SOURCES core/tst_runmat.cpp LIBS torsion::core torsion::matio)
torsion_add_test(tst_units SOURCES core/tst_units.cpp LIBS torsion::core)
torsion_add_test(tst_runimport SOURCES core/tst_runimport.cpp LIBS torsion::core)
torsion_add_test(tst_uff58reader SOURCES core/tst_uff58reader.cpp common/Uff58TestWriter.h LIBS torsion::core)
torsion_add_test(tst_importendtoend SOURCES core/tst_importendtoend.cpp common/TdmsTestWriter.h
    common/Uff58TestWriter.h LIBS torsion::core)
torsion_add_test(tst_matreader SOURCES core/tst_matreader.cpp LIBS torsion::core)
torsion_add_test(tst_runanalysis SOURCES core/tst_runanalysis.cpp core/RunAnalysisTestSupport.h
    LIBS torsion::core Qt6::Concurrent)
torsion_add_test(tst_analyserun SOURCES core/tst_analyserun.cpp core/RunAnalysisTestSupport.h
    LIBS torsion::core)
torsion_add_test(tst_audioreader SOURCES core/tst_audioreader.cpp LIBS torsion::core)
torsion_add_test(tst_hdf5reader SOURCES core/tst_hdf5reader.cpp LIBS torsion::core)

# --- signal -----------------------------------------------------------------------------------
torsion_add_test(tst_angletrack SOURCES core/tst_angletrack.cpp LIBS torsion::core)
torsion_add_test(tst_cyclemean SOURCES core/tst_cyclemean.cpp LIBS torsion::core)
torsion_add_test(tst_realfft SOURCES core/tst_realfft.cpp LIBS torsion::core)
torsion_add_test(tst_orderanalysis SOURCES core/tst_orderanalysis.cpp LIBS torsion::core)
torsion_add_test(tst_numerickernels SOURCES core/tst_numerickernels.cpp LIBS torsion::core)
target_include_directories(tst_numerickernels PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
torsion_add_test(tst_pulsedecoder SOURCES core/tst_pulsedecoder.cpp LIBS torsion::core)
torsion_add_test(tst_pulserepairpass SOURCES core/tst_pulserepairpass.cpp core/StreamTestSupport.h LIBS torsion::core)
torsion_add_test(tst_ordertracks SOURCES core/tst_ordertracks.cpp LIBS torsion::core)
torsion_add_test(tst_ordertrackstream SOURCES core/tst_ordertrackstream.cpp core/StreamTestSupport.h LIBS torsion::core)
torsion_add_test(tst_runcuts SOURCES core/tst_runcuts.cpp LIBS torsion::core)
torsion_add_test(tst_measuredvscomputed SOURCES core/tst_measuredvscomputed.cpp LIBS torsion::core)
torsion_add_test(tst_runfileanalysis SOURCES core/tst_runfileanalysis.cpp core/StreamTestSupport.h LIBS torsion::core)

# --- damper -----------------------------------------------------------------------------------
foreach(_t IN ITEMS tst_damperidentification tst_dampergeometry tst_maxwellfluid tst_maxwellfit
        tst_dampercatalogue)
    torsion_add_test(${_t} SOURCES core/${_t}.cpp core/DamperTestSupport.h LIBS torsion::core)
endforeach()

# --- crankshaft -------------------------------------------------------------------------------
torsion_add_test(tst_crankshaftmodel SOURCES core/tst_crankshaftmodel.cpp LIBS torsion::core)
torsion_add_test(tst_freevibration SOURCES core/tst_freevibration.cpp LIBS torsion::core)
torsion_add_test(tst_forcedresponse SOURCES core/tst_forcedresponse.cpp LIBS torsion::core)
torsion_add_test(tst_engineexcitation SOURCES core/tst_engineexcitation.cpp LIBS torsion::core)
torsion_add_test(tst_ordersweep SOURCES core/tst_ordersweep.cpp LIBS torsion::core)
torsion_add_test(tst_modeledit SOURCES core/tst_modeledit.cpp LIBS torsion::core)
torsion_add_test(tst_modelsummary SOURCES core/tst_modelsummary.cpp LIBS torsion::core)
torsion_add_test(tst_prediction SOURCES core/tst_prediction.cpp LIBS torsion::core)
torsion_add_test(tst_responseuncertainty SOURCES core/tst_responseuncertainty.cpp LIBS torsion::core)
torsion_add_test(tst_designsearch SOURCES core/tst_designsearch.cpp LIBS torsion::core)

# --- campaign ---------------------------------------------------------------------------------
torsion_add_test(tst_campaignfile SOURCES core/tst_campaignfile.cpp LIBS torsion::core)
torsion_add_test(tst_democampaign SOURCES core/tst_democampaign.cpp LIBS torsion::core)
torsion_add_test(tst_campaignfigures SOURCES core/tst_campaignfigures.cpp LIBS torsion::core)
torsion_add_test(tst_campaignanalysis SOURCES core/tst_campaignanalysis.cpp LIBS torsion::core
    TIMEOUT 300)
torsion_add_test(tst_fluidfit SOURCES core/tst_fluidfit.cpp LIBS torsion::core TIMEOUT 300)

# --- reliability: crash-safe saves, autosave, hostile inputs ---------------------------------
add_executable(save_helper core/save_helper.cpp)
target_link_libraries(save_helper PRIVATE torsion::core torsion::options)
set_target_properties(save_helper PROPERTIES AUTOMOC OFF)
foreach(_t tst_safesave tst_documentautosave)
    torsion_add_test(${_t} SOURCES core/${_t}.cpp LIBS torsion::core)
    target_compile_definitions(${_t} PRIVATE TORSION_SAVE_HELPER="$<TARGET_FILE:save_helper>")
    add_dependencies(${_t} save_helper)
endforeach()
torsion_add_test(tst_hostileinputs SOURCES core/tst_hostileinputs.cpp LIBS torsion::core)
torsion_add_test(tst_readerproperties SOURCES core/tst_readerproperties.cpp LIBS torsion::core)
torsion_add_test(tst_tdmsreader SOURCES core/tst_tdmsreader.cpp common/TdmsTestWriter.h LIBS torsion::core)
# writes the committed hostile TDMS files (tests/data/bad/tdms_*.tdms); not a test
add_executable(make_tdms_inputs data/tools/make_tdms_inputs.cpp)
target_link_libraries(make_tdms_inputs PRIVATE Qt6::Core torsion_testsupport torsion::options)

# --- cli --------------------------------------------------------------------------------------
torsion_add_test(tst_crankshaftcli SOURCES cli/tst_crankshaftcli.cpp LIBS torsion::core)
target_compile_definitions(tst_crankshaftcli PRIVATE
    TORSION_CLI_PATH="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(tst_crankshaftcli torsionbench-cli)
torsion_add_test(tst_designcli SOURCES cli/tst_designcli.cpp LIBS torsion::core)
target_compile_definitions(tst_designcli PRIVATE TORSION_CLI_PATH="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(tst_designcli torsionbench-cli)
torsion_add_test(tst_cli_run SOURCES cli/tst_cli_run.cpp LIBS torsion::core TIMEOUT 300)
target_compile_definitions(tst_cli_run PRIVATE TORSIONBENCH_CLI="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(tst_cli_run torsionbench-cli)
torsion_add_test(tst_campaigncli SOURCES cli/tst_campaigncli.cpp LIBS Qt6::Core TIMEOUT 300)
target_compile_definitions(tst_campaigncli PRIVATE
    TORSION_CLI_PATH="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(tst_campaigncli torsionbench-cli)
torsion_add_test(tst_batchcli SOURCES cli/tst_batchcli.cpp LIBS Qt6::Core TIMEOUT 300)
target_compile_definitions(tst_batchcli PRIVATE TORSION_CLI_PATH="$<TARGET_FILE:torsionbench-cli>")
add_dependencies(tst_batchcli torsionbench-cli)

# --- widgets and app ----------------------------------------------------------------------------
torsion_add_test(tst_plotview SOURCES widgets/tst_plotview.cpp LIBS torsion::widgets GUI)
foreach(_view displayunits levelofdetailseries waveformview orderspectrumview ordermapview curveviews dynamiccharacteristicsview
        fitresidualview designview
        modelview figureexporter overlayviews measuredcomputedview)
    torsion_add_test(tst_${_view} SOURCES widgets/tst_${_view}.cpp widgets/PlotTestSupport.h
        LIBS torsion::widgets GUI)
endforeach()
torsion_add_test(tst_mainwindow SOURCES app/tst_mainwindow.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_runoverlay SOURCES app/tst_runoverlay.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_comparisontab SOURCES app/tst_comparisontab.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_dragdropclipboard SOURCES app/tst_dragdropclipboard.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_commands SOURCES app/tst_commands.cpp app/AppTestSupport.h
    LIBS torsion::app GUI)
torsion_add_test(tst_coreadapters SOURCES app/tst_coreadapters.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_designpanel SOURCES app/tst_designpanel.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_cursors SOURCES app/tst_cursors.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_figuretabs SOURCES app/tst_figuretabs.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_runcache SOURCES app/tst_runcache.cpp app/AppTestSupport.h
    LIBS torsion::app Qt6::Concurrent GUI)
torsion_add_test(tst_runviewsloader SOURCES app/tst_runviewsloader.cpp app/AppTestSupport.h
    LIBS torsion::app GUI)
torsion_add_test(tst_settings SOURCES app/tst_settings.cpp LIBS torsion::app GUI)
torsion_add_test(tst_importdialog SOURCES app/tst_importdialog.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_translations SOURCES app/tst_translations.cpp LIBS torsion::app GUI)
torsion_add_test(tst_headlessexport SOURCES app/tst_headlessexport.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
torsion_add_test(tst_report SOURCES app/tst_report.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
target_compile_definitions(tst_report PRIVATE TORSION_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(tst_report torsionbench)
# Autosave, recovery and the lock in the window; window_helper is the second (crashing) instance.
add_executable(window_helper app/window_helper.cpp)
target_link_libraries(window_helper PRIVATE torsion::app torsion::options)
set_target_properties(window_helper PROPERTIES AUTOMOC OFF)
torsion_add_test(tst_windowautosave SOURCES app/tst_windowautosave.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
target_compile_definitions(tst_windowautosave PRIVATE
    TORSION_WINDOW_HELPER="$<TARGET_FILE:window_helper>")
add_dependencies(tst_windowautosave window_helper)
torsion_add_test(tst_largefileprompt SOURCES app/tst_largefileprompt.cpp app/AppTestSupport.h
    LIBS torsion::app GUI TIMEOUT 300)
target_compile_definitions(tst_headlessexport PRIVATE TORSION_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(tst_headlessexport torsionbench)
