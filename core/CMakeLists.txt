# torsion::core - numerics, data model and file formats. QtCore at most: never QtGui/QtWidgets.
add_library(torsion_core STATIC)
add_library(torsion::core ALIAS torsion_core)

configure_file(src/BuildConfig.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/BuildConfig.h" @ONLY)

target_sources(torsion_core PRIVATE
    include/torsion/core/BuildInfo.h
    include/torsion/core/Error.h
    src/BuildInfo.cpp
    src/Error.cpp
    src/FiniteIncreasing.h
    src/FiniteIncreasing.cpp
)

# --- io: run model, run CSV v1 / MAT importers, ring and fluid catalogue ---------------------------
target_sources(torsion_core PRIVATE
    include/torsion/core/io/JsonText.h
    include/torsion/core/io/Run.h
    include/torsion/core/io/RunCsv.h
    include/torsion/core/io/RunFile.h
    include/torsion/core/io/RunMat.h
    src/io/JsonText.cpp
    src/io/NumberText.h
    src/io/Run.cpp
    src/io/RunCsv.cpp
    src/io/LineEnds.h
    src/io/PulseRowScan.h
    src/io/EdgeScratch.h
    src/io/EdgeScratch.cpp
    src/io/RunCsvParser.h
    src/io/PulseCsvChunks.h
    src/io/PulseCsvChunks.cpp
    src/io/PulseCsvReader.cpp
    src/io/RunFile.cpp
    src/io/MatSupport.h
    src/io/MatSupport.cpp
    src/io/RunMat.cpp
    include/torsion/core/io/SourceChannels.h
    include/torsion/core/io/RunReader.h
    include/torsion/core/io/Units.h
    include/torsion/core/io/ImportProfile.h
    src/io/RunReader.cpp
    src/io/Units.cpp
    src/io/ImportProfile.cpp
    src/io/RunImportSupport.h
    src/io/RunImport.cpp
    src/io/SuggestProfile.cpp
)

# --- analysis: analyseRun, the one run analysis (the glue io -> signal -> damper) ----------------
target_sources(torsion_core PRIVATE
    include/torsion/core/analysis/AnalysisJson.h
    include/torsion/core/analysis/RunAnalysis.h
    include/torsion/core/analysis/RunFileAnalysis.h
    include/torsion/core/analysis/RunCuts.h
    src/analysis/AnalysisDetail.h
    src/analysis/AnalysisJson.cpp
    src/analysis/DamperPoints.cpp
    src/analysis/RunAnalysis.cpp
    src/analysis/RunFileAnalysis.cpp
    src/analysis/WaveformStream.h
    src/analysis/WaveformStream.cpp
    src/analysis/RunCuts.cpp
    src/analysis/RunChannels.cpp
    src/analysis/RunInputs.cpp
    src/analysis/RunSpectra.cpp
    src/analysis/RunViewData.cpp
)

# --- io readers: one file per format behind RunReader (RunReader.h), registered in RunReader.cpp --
target_sources(torsion_core PRIVATE
    src/io/readers/NativeRunChannels.h
    src/io/readers/NativeRunChannels.cpp
    src/io/readers/RunCsvReader.cpp
    src/io/readers/DelimitedText.h
    src/io/readers/DelimitedTextSupport.h
    src/io/readers/DelimitedTextSupport.cpp
    src/io/readers/DelimitedLayout.cpp
    src/io/readers/DelimitedColumns.cpp
    src/io/readers/DelimitedRows.cpp
    src/io/readers/DelimitedTextReader.cpp
    src/io/readers/Uff58Format.h
    src/io/readers/Uff58Text.cpp
    src/io/readers/Uff58Records.cpp
    src/io/readers/Uff58Values.cpp
    src/io/readers/Uff58Reader.cpp
    src/io/readers/TdmsFormat.h
    src/io/readers/TdmsLayout.cpp
    src/io/readers/TdmsReader.cpp
    src/io/readers/AudioReader.cpp
    src/io/readers/SndFile.h
    src/io/readers/SndFile.cpp
    src/io/readers/Hdf5Support.h
    src/io/readers/Hdf5Support.cpp
    src/io/readers/Hdf5Catalogue.cpp
    src/io/readers/Hdf5Reader.cpp
    src/io/readers/MatListing.h
    src/io/readers/MatVariables.cpp
    src/io/readers/MatLister.cpp
    src/io/readers/MatReader.cpp
)
# The MAT readers inflate zlib-compressed v5 variables themselves to check them before libmatio
# reads them (MatSupport.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(torsion_core PRIVATE ZLIB::ZLIB)

# --- signal: pulses -> speed -> displacement, angle-domain resampling, FFTW harmonics, tracks -----
target_sources(torsion_core PRIVATE
    include/torsion/core/signal/AngleTrack.h
    include/torsion/core/signal/PulseDecoder.h
    include/torsion/core/signal/PulseRepairPass.h
    include/torsion/core/signal/PulseGeometryPass.h
    include/torsion/core/signal/SyntheticPulses.h
    include/torsion/core/signal/TorsionalDisplacement.h
    include/torsion/core/signal/AngleResampler.h
    include/torsion/core/signal/RealFft.h
    include/torsion/core/signal/OrderAnalysis.h
    include/torsion/core/signal/OrderTrackStream.h
    include/torsion/core/signal/ResampleStream.h
    include/torsion/core/signal/CycleMeanStream.h
    src/signal/SignalDetail.h
    src/signal/AngleTrack.cpp
    src/signal/PulseDecoder.cpp
    src/signal/PulseRepair.h
    src/signal/PulseRepair.cpp
    src/signal/PulseGeometry.cpp
    src/signal/SyntheticPulses.cpp
    src/signal/TorsionalDisplacement.cpp
    src/signal/AngleResampler.cpp
    src/signal/RealFft.cpp
    src/signal/ExactFmod.h
    src/signal/OrderAnalysis.cpp
    src/signal/OrderTrackDetail.h
    src/signal/OrderTrackStream.cpp
    src/signal/ResampleStream.cpp
    src/signal/CycleMeanStream.cpp
)

# --- damper: identification (Eqs. 5-6) with uncertainty, geometry, fluid (Maxwell) models --------
target_sources(torsion_core PRIVATE
    include/torsion/core/damper/DamperCatalogue.h
    include/torsion/core/damper/DamperGeometry.h
    include/torsion/core/damper/DamperIdentification.h
    include/torsion/core/damper/MaxwellFit.h
    include/torsion/core/damper/MaxwellFluid.h
    src/damper/DamperCatalogue.cpp
    src/damper/DamperGeometry.cpp
    src/damper/DamperIdentification.cpp
    src/damper/DamperValidation.h
    src/damper/MaxwellFit.cpp
    src/damper/MaxwellFluid.cpp
)
# The ring/fluid catalogue (data, not code) as a Qt resource: QtCore only, resource path
# ":/torsion/catalogue/damper_catalogue.json".
qt_add_resources(torsion_core torsion_damper_catalogue
    PREFIX "/torsion"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES "${PROJECT_SOURCE_DIR}/resources/catalogue/damper_catalogue.json")

# --- crankshaft: model file, free vibration, transfer-matrix forced response, excitation ---------
target_sources(torsion_core PRIVATE
    include/torsion/core/crankshaft/Campbell.h
    include/torsion/core/crankshaft/CrankshaftModel.h
    include/torsion/core/crankshaft/DesignSearch.h
    include/torsion/core/crankshaft/EngineExcitation.h
    include/torsion/core/crankshaft/ForcedResponse.h
    include/torsion/core/crankshaft/FreeVibration.h
    include/torsion/core/crankshaft/ModelEdit.h
    include/torsion/core/crankshaft/ModelFile.h
    include/torsion/core/crankshaft/ModelSummary.h
    include/torsion/core/crankshaft/OrderSweep.h
    include/torsion/core/crankshaft/Prediction.h
    include/torsion/core/crankshaft/PredictionUncertainty.h
    include/torsion/core/crankshaft/ResponseUncertainty.h
    src/crankshaft/Campbell.cpp
    src/crankshaft/CrankshaftModel.cpp
    src/crankshaft/DamperFluidLaw.cpp
    src/crankshaft/DamperFluidLaw.h
    src/crankshaft/DesignSearch.cpp
    src/crankshaft/PeakSynthesis.h
    src/crankshaft/DesignSearchJson.cpp
    src/crankshaft/EngineExcitation.cpp
    src/crankshaft/ForcedResponse.cpp
    src/crankshaft/FreeVibration.cpp
    src/crankshaft/ModelEdit.cpp
    src/crankshaft/ModelFile.cpp
    src/crankshaft/ModelSummary.cpp
    src/crankshaft/OrderSweep.cpp
    src/crankshaft/Prediction.cpp
    src/crankshaft/PredictionUncertainty.cpp
    src/crankshaft/ResponseUncertainty.cpp
)
# Default engine model and the synthetic gas-torque harmonic table, as ":/torsion/..." resources.
qt_add_resources(torsion_core "torsion_crankshaft_resources"
    PREFIX "/torsion"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES
        "${PROJECT_SOURCE_DIR}/resources/models/default_engine.json"
        "${PROJECT_SOURCE_DIR}/resources/excitation/gas_harmonics_synthetic.csv"
)

# --- campaign: campaign file, synthetic measurement generator, analysis, fluid-law fit ------------
target_sources(torsion_core PRIVATE
    include/torsion/core/campaign/Campaign.h
    include/torsion/core/campaign/CampaignAnalysis.h
    include/torsion/core/campaign/CampaignBatch.h
    include/torsion/core/campaign/DamperSourceFile.h
    include/torsion/core/campaign/DemoCampaign.h
    include/torsion/core/campaign/FigureSpec.h
    include/torsion/core/campaign/FluidFit.h
    include/torsion/core/campaign/FluidLawFile.h
    include/torsion/core/campaign/MeasuredVsComputed.h
    src/campaign/Campaign.cpp
    src/campaign/CampaignJsonReader.h
    src/campaign/CampaignAnalysis.cpp
    src/campaign/CampaignBatch.cpp
    src/campaign/CampaignFigures.cpp
    src/campaign/CampaignFigures.h
    src/campaign/DamperSourceFile.cpp
    src/campaign/DemoCampaign.cpp
    src/campaign/FigureSpec.cpp
    src/campaign/FluidFit.cpp
    src/campaign/FluidFitJson.cpp
    src/campaign/FluidLawFile.cpp
    src/campaign/MeasuredVsComputed.cpp
    src/campaign/FluidLawCurves.cpp
    src/ParallelFor.h
)

# --- project (reliability): crash-safe saves, autosave and crash recovery -------------------------
target_sources(torsion_core PRIVATE
    include/torsion/core/project/DocumentAutosave.h
    include/torsion/core/project/SafeSave.h
    src/project/DocumentAutosave.cpp
    src/project/SafeSave.cpp
)

target_include_directories(torsion_core
    PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
    PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" src)
target_link_libraries(torsion_core
    PUBLIC Qt6::Core Eigen3::Eigen
    PRIVATE PkgConfig::FFTW3 torsion::matio torsion::hdf5 torsion::options)
# libsndfile's header only: the library is loaded with the first audio file read
# (src/io/readers/SndFile.h), not linked.
target_include_directories(torsion_core SYSTEM PRIVATE
    $<TARGET_PROPERTY:PkgConfig::SNDFILE,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(torsion_core PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
