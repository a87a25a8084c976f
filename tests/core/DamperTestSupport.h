#pragma once
// Small helpers shared by the damper tests: exception probes that report what was thrown.

#include <torsion/core/Error.h>

#include <QString>

namespace torsion::test {

/// Runs f and returns the field of the InputError it threw, "<none>" if it returned normally
/// and "<other: what>" for any other exception.
template <typename F> [[nodiscard]] QString inputErrorField(F &&f)
{
    try {
        (void)f();
    } catch (const torsion::core::InputError &e) {
        return QString::fromStdString(e.location().field);
    } catch (const std::exception &e) {
        return QStringLiteral("<other: %1>").arg(QString::fromUtf8(e.what()));
    }
    return QStringLiteral("<none>");
}

/// True when f throws ComputationError.
template <typename F> [[nodiscard]] bool throwsComputationError(F &&f)
{
    try {
        (void)f();
    } catch (const torsion::core::ComputationError &) {
        return true;
    } catch (...) {
        return false;
    }
    return false;
}

} // namespace torsion::test
