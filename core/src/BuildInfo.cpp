#include <torsion/core/BuildInfo.h>

#include "BuildConfig.h"

#include <Eigen/Core>
#include <fftw3.h>
#include <matio.h>
#include <QtGlobal>

#include <sstream>

namespace torsion::core {

BuildInfo buildInfo()
{
    BuildInfo info;
    info.application = TORSION_VERSION_STR;
    info.qt = qVersion();
    info.eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                 "." + std::to_string(EIGEN_MINOR_VERSION);
    // fftw_version reads "fftw-3.3.10-sse2-avx": keep the number.
    std::string fftw = fftw_version;
    if (fftw.rfind("fftw-", 0) == 0)
        fftw = fftw.substr(5);
    info.fftw = fftw;
    int major = 0, minor = 0, release = 0;
    Mat_GetLibraryVersion(&major, &minor, &release);
    info.matio =
        std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
    info.qwtBuild = TORSION_QWT_BUILD_VERSION_STR;
    return info;
}

std::string versionReport(const std::string &program, const std::string &qwtRuntime)
{
    const BuildInfo info = buildInfo();
    std::ostringstream out;
    out << program << ' ' << info.application << '\n'
        << "  Qt     " << info.qt << '\n'
        << "  Qwt    " << (qwtRuntime.empty() ? info.qwtBuild + " (build)" : qwtRuntime) << '\n'
        << "  Eigen  " << info.eigen << '\n'
        << "  FFTW   " << info.fftw << '\n'
        << "  matio  " << info.matio << '\n';
    return out.str();
}

} // namespace torsion::core
