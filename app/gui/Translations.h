#pragma once

#include <QString>

class QCoreApplication;

namespace torsion::app {

/// Installs the TorsionBench translation (embedded ":/i18n/torsionbench_<lang>.qm") and Qt's
/// own for `language` ("en", "ja"), or for the system locale when `language` is empty.
/// Returns the language actually loaded ("en" when only the source strings are used).
QString installTranslations(QCoreApplication &app, const QString &language);

} // namespace torsion::app
