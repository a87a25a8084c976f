#pragma once
// Small shaft-line models shared by the crankshaft tests.

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <string>
#include <vector>

namespace torsion::test {

/// Free-free chain of discs `inertias` [kg m^2] joined by `stiffness` [N m/rad], no damping.
inline torsion::core::CrankshaftModel chain(const std::vector<double> &inertias,
                                            const std::vector<double> &stiffness)
{
    torsion::core::CrankshaftModel m;
    for (size_t i = 0; i < inertias.size(); ++i)
        m.stations.push_back({"s" + std::to_string(i), inertias[i], 0.0, 0, {}});
    for (double k : stiffness)
        m.shafts.push_back({k, 0.0, 0.0, 0.0, {}});
    return m;
}

/// Puts a damper ring of inertia `ring` [kg m^2] on constant k [N m/rad], c [N m s/rad] at
/// `station` (index).
inline void addDamper(torsion::core::CrankshaftModel &m, size_t station, double ring, double k,
                      double c)
{
    torsion::core::DamperModel d;
    d.station = m.stations[station].name;
    d.ringInertia_kg_m2 = ring;
    d.constant = {k, c};
    m.damper = d;
}

} // namespace torsion::test
