#include <torsion/core/io/ImportProfile.h>
#include <torsion/core/io/RunFile.h>

namespace torsion::core {

Run loadRun(const QString &path)
{
    return loadRunFile(path).run;
}

} // namespace torsion::core
