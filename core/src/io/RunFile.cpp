#include <torsion/core/Error.h>
#include <torsion/core/io/RunCsv.h>
#include <torsion/core/io/RunFile.h>
#include <torsion/core/io/RunMat.h>

#include <QFile>

namespace torsion::core {

Run loadRun(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw InputError({path.toStdString(), 0, 0, {}},
                         "cannot open run file: " + file.errorString().toStdString());
    // MAT v5 and v7.3 files start with a 116-byte text header "MATLAB 5.0 MAT-file"; a v7.3
    // file is HDF5 with that header in its 512-byte user block.
    const QByteArray head = file.peek(512);
    file.close();
    const bool mat = head.startsWith("MATLAB") || head.startsWith("\x89HDF") ||
                     path.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive);
    return mat ? readRunMat(path) : readRunCsv(path);
}

} // namespace torsion::core
