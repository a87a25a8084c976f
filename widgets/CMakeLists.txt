# torsion::widgets - reusable Qt Widgets + Qwt views over core results. Never computes physics.
add_library(torsion_widgets STATIC)
add_library(torsion::widgets ALIAS torsion_widgets)

target_sources(torsion_widgets PRIVATE
    include/torsion/widgets/AmplitudeCurveView.h
    include/torsion/widgets/DesignView.h
    include/torsion/widgets/DisplayUnits.h
    include/torsion/widgets/DynamicCharacteristicsView.h
    include/torsion/widgets/Figure.h
    include/torsion/widgets/FigureExporter.h
    include/torsion/widgets/FitResidualView.h
    include/torsion/widgets/GridRasterData.h
    include/torsion/widgets/EvenlySpaced.h
    include/torsion/widgets/LevelOfDetailSeries.h
    include/torsion/widgets/MeasuredComputedView.h
    include/torsion/widgets/ModelView.h
    include/torsion/widgets/OrderMapView.h
    include/torsion/widgets/OrderSpectrumView.h
    include/torsion/widgets/OrderTrackView.h
    include/torsion/widgets/PlotView.h
    include/torsion/widgets/SeriesLegend.h
    include/torsion/widgets/ShaftLoadView.h
    include/torsion/widgets/ShaftModelTableModel.h
    include/torsion/widgets/ViewData.h
    include/torsion/widgets/ViewStyle.h
    include/torsion/widgets/WaveformView.h
    include/torsion/widgets/WidgetsInfo.h
    src/AmplitudeCurveView.cpp
    src/DesignView.cpp
    src/DisplayUnits.cpp
    src/DynamicCharacteristicsView.cpp
    src/FigureExporter.cpp
    src/FitResidualView.cpp
    src/GridRasterData.cpp
    src/LevelOfDetailSeries.cpp
    src/MeasuredComputedView.cpp
    src/ModelView.cpp
    src/OrderMapView.cpp
    src/OrderSpectrumView.cpp
    src/OrderTrackView.cpp
    src/PlotView.cpp
    src/SeriesLegend.cpp
    src/ShaftLoadView.cpp
    src/ShaftModelTableModel.cpp
    src/ViewStyle.cpp
    src/WaveformView.cpp
    src/WidgetsInfo.cpp
)
target_include_directories(torsion_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# Only what the views use: Qt Widgets (QtGui's QPdfWriter comes with it), Qt Svg (SVG export),
# Qwt, and core for one type: the model table names the core::ModelQuantity each cell edits.
# The views take no core results (app/gui/CoreAdapters maps them onto ViewData).
target_link_libraries(torsion_widgets
    PUBLIC torsion::core Qt6::Widgets Qt6::Svg Qwt::Qwt
    PRIVATE torsion::options)
set_target_properties(torsion_widgets PROPERTIES AUTOMOC ON)
