# torsionbench (GUI) and torsionbench-cli (QtCore only: links no GUI module).

# The window and its parts live in a library so that the GUI tests drive the same code.
set(TORSION_APP_SOURCES
    gui/BackgroundTask.cpp
    gui/BackgroundTask.h
    gui/BrowserDock.cpp
    gui/BrowserDock.h
    gui/CampaignDocument.cpp
    gui/CampaignDocument.h
    gui/Commands.cpp
    gui/Commands.h
    gui/DocumentSession.cpp
    gui/FigureCommands.cpp
    gui/FigureCommands.h
    gui/DocumentSession.h
    gui/ComparisonTab.cpp
    gui/ComparisonTab.h
    gui/CoreAdapters.cpp
    gui/CoreAdapters.h
    gui/DesignPanel.cpp
    gui/DesignPanel.h
    gui/DisplayUnitChoices.cpp
    gui/DisplayUnitChoices.h
    gui/CampaignReport.cpp
    gui/CampaignReport.h
    gui/HeadlessExport.cpp
    gui/HeadlessExport.h
    gui/ImportDialog.cpp
    gui/ImportDialogForm.cpp
    gui/ImportDialogPreview.cpp
    gui/ImportDialogSupport.cpp
    gui/ImportDialogSupport.h
    gui/ImportDialog.h
    gui/LogDock.cpp
    gui/LogDock.h
    gui/MainWindow.cpp
    gui/MainWindowExport.cpp
    gui/MainWindow.h
    gui/ModelDock.cpp
    gui/ModelDock.h
    gui/PlotArea.cpp
    gui/PlotArea.h
    gui/PropertiesDock.cpp
    gui/PropertiesDock.h
    gui/RunCache.cpp
    gui/RunCache.h
    gui/RunViewsLoader.cpp
    gui/RunViewsLoader.h
    gui/RunFileTypes.cpp
    gui/RunFileTypes.h
    gui/SpeedCursor.cpp
    gui/SpeedCursor.h
    gui/Settings.cpp
    gui/Settings.h
    gui/SettingsDock.cpp
    gui/SettingsDock.h
    gui/SourceChannelModel.cpp
    gui/SourceChannelModel.h
    gui/Translations.cpp
    gui/Translations.h
    gui/UnitsMenu.cpp
    gui/UnitsMenu.h
    gui/UserPrompt.cpp
    gui/UserPrompt.h
)
add_library(torsion_app STATIC ${TORSION_APP_SOURCES})
add_library(torsion::app ALIAS torsion_app)
target_include_directories(torsion_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/gui")
target_link_libraries(torsion_app PUBLIC torsion::widgets torsion::core PRIVATE torsion::options)
set_target_properties(torsion_app PROPERTIES AUTOMOC ON)

# Translations: the .ts files are sources (update them with the target
# `torsion_app_lupdate`); the .qm files are build outputs embedded under ":/i18n".
# lupdate reads the app and the widgets sources, where the user-visible strings are.
get_target_property(_widgets_sources torsion_widgets SOURCES)
list(TRANSFORM _widgets_sources PREPEND "${PROJECT_SOURCE_DIR}/widgets/")
qt_add_translations(torsion_app
    TS_FILES
        "${PROJECT_SOURCE_DIR}/translations/torsionbench_en.ts"
        "${PROJECT_SOURCE_DIR}/translations/torsionbench_ja.ts"
    SOURCES ${TORSION_APP_SOURCES} gui/main.cpp ${_widgets_sources}
    RESOURCE_PREFIX "/i18n"
    LUPDATE_OPTIONS -no-obsolete -locations none)

add_executable(torsionbench gui/main.cpp)
target_link_libraries(torsionbench PRIVATE torsion::app torsion::allocator torsion::options)

add_executable(torsionbench-cli
    cli/main.cpp
    cli/CliCommon.cpp
    cli/CliCommon.h
)
# Sub-commands, one file per area (each registers itself with TORSION_CLI_COMMAND).
# --- signal / damper (orders, identify, track)
target_sources(torsionbench-cli PRIVATE
    cli/RunCommands.cpp
)
# --- io (inspect, import)
target_sources(torsionbench-cli PRIVATE
    cli/ImportCommands.cpp
)
# --- crankshaft (modes, frf, predict, design)
target_sources(torsionbench-cli PRIVATE
    cli/CrankshaftCommands.cpp
    cli/DesignCommands.cpp
    cli/PredictUncertainty.cpp
    cli/PredictUncertainty.h
)
# --- campaign (demo, campaign, fit-fluid, batch, merge)
target_sources(torsionbench-cli PRIVATE
    cli/BatchCommands.cpp
    cli/CampaignCommands.cpp
    cli/FluidCommands.cpp
)
target_include_directories(torsionbench-cli PRIVATE cli)
target_link_libraries(torsionbench-cli PRIVATE torsion::core torsion::allocator torsion::options)

install(TARGETS torsionbench torsionbench-cli RUNTIME DESTINATION bin)
