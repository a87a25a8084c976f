#pragma once

#include <string>

namespace torsion::core {

/// Versions of TorsionBench and of the libraries it runs with.
/// Runtime values where the library reports one (Qt, FFTW, matio); compile-time values otherwise
/// (Eigen is header-only; Qwt is reported by the widgets layer, the core only knows the version
/// the build was configured against).
struct BuildInfo
{
    std::string application; ///< TorsionBench version, e.g. "0.1.0"
    std::string qt;          ///< qVersion() at run time
    std::string eigen;       ///< EIGEN_WORLD.MAJOR.MINOR of the headers compiled in
    std::string fftw;        ///< fftw_version at run time
    std::string matio;       ///< Mat_GetLibraryVersion at run time
    std::string qwtBuild;    ///< Qwt version found when the build was configured
};

/// Collects the version strings. Thread-safe.
[[nodiscard]] BuildInfo buildInfo();

/// Multi-line human-readable report of buildInfo() prefixed with the program name.
/// `qwtRuntime` overrides the configured Qwt version when the caller links Qwt.
[[nodiscard]] std::string versionReport(const std::string &program,
                                        const std::string &qwtRuntime = {});

} // namespace torsion::core
