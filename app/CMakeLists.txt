# torsionbench (GUI) and torsionbench-cli (QtCore only: links no GUI module).

# The window and its parts live in a library so that the GUI tests drive the same code.
add_library(torsion_app STATIC
    gui/MainWindow.cpp
    gui/MainWindow.h
)
add_library(torsion::app ALIAS torsion_app)
target_include_directories(torsion_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/gui")
target_link_libraries(torsion_app PUBLIC torsion::widgets torsion::core PRIVATE torsion::options)
set_target_properties(torsion_app PROPERTIES AUTOMOC ON)

add_executable(torsionbench gui/main.cpp)
target_link_libraries(torsionbench PRIVATE torsion::app torsion::options)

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
# --- crankshaft (modes, frf, predict)
target_sources(torsionbench-cli PRIVATE
    cli/CrankshaftCommands.cpp
)
# --- campaign (demo, campaign)
target_sources(torsionbench-cli PRIVATE
    cli/CampaignCommands.cpp
)
target_include_directories(torsionbench-cli PRIVATE cli)
target_link_libraries(torsionbench-cli PRIVATE torsion::core torsion::options)

install(TARGETS torsionbench torsionbench-cli RUNTIME DESTINATION bin)
