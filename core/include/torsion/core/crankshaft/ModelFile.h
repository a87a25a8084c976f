#pragma once
// Model file v1: JSON, SI units ("format": "torsionbench-model", "version": 1).
//
// {
//   "format": "torsionbench-model", "version": 1, "name": "...", "description": "...",
//   "assumptions": ["...", ...],
//   "stations": [{"name", "inertia_kg_m2", "damping_Nms_per_rad"?, "cylinder"?, "note"?}, ...],
//   "shafts":   [{"stiffness_Nm_per_rad", "damping_Nms_per_rad"?, "loss_factor"?, "diameter_m"?,
//                 "note"?}, ...],
//   "damper": {"station", "ring_inertia_kg_m2",
//              "stiffness_Nm_per_rad", "damping_Nms_per_rad"            (constant k, c)
//           or "fluid_model": {"ring", "fluid", "relaxation_time_s"?, "lateral_gap_m"?,
//                              "outer_gap_m"?, "inner_gap_m"?}           (k(omega), c(omega))
//              "ring_outer_radius_m"?, "ring_inner_radius_m"?, "ring_width_m"?},
//   "engine": {"cylinders", "bore_m", "stroke_m", "conrod_length_m", "compression_ratio",
//              "reciprocating_mass_kg", "crankcase_pressure_Pa"?, "strokes"?,
//              "firing_order": [1,5,3,6,2,4], "firing_angles_deg"?: [...per cylinder...],
//              "excitation": {"source": "wiebe"|"pressure_trace"|"harmonic_table"|"none",
//                             "imep_Pa"?, "imep_curve"?: [[rpm, Pa], ...],
//                             "wiebe"?: {"start_of_combustion_deg", "duration_deg",
//                                        "shape_factor", "efficiency_factor",
//                                        "polytropic_exponent", "intake_pressure_Pa"},
//                             "file"?: "trace.csv" | "table.csv" | "default"}}
// }
// Unknown keys are ignored (forward compatible); "note" fields are free text.

#include <torsion/core/crankshaft/CrankshaftModel.h>

#include <QByteArray>
#include <QString>

namespace torsion::core {

/// Parses model JSON. `file` is used in error messages and to resolve relative file names of
/// the excitation. Throws InputError with field = JSON pointer of the bad or missing field
/// ("/stations/3/inertia_kg_m2") and validates the physics (validateModel).
/// A damper "fluid_model" is resolved against the ring and fluid catalogue into
/// DamperModel::law (Maxwell k(omega), c(omega)).
[[nodiscard]] CrankshaftModel parseModelJson(const QByteArray &json, const QString &file = {});

/// Reads a model file (see parseModelJson). Throws InputError when unreadable.
[[nodiscard]] CrankshaftModel loadModelFile(const QString &path);

/// `default` -> defaultCrankshaftModel(), anything else -> loadModelFile(path).
[[nodiscard]] CrankshaftModel loadModel(const QString &pathOrDefault);

/// Serialises a model to model-file v1 JSON (a DamperModel::law without fluidReference cannot
/// be stored: its `constant` is written instead).
[[nodiscard]] QByteArray modelToJson(const CrankshaftModel &model);

/// Writes modelToJson atomically (QSaveFile). Throws InputError when it cannot be written.
void saveModelFile(const CrankshaftModel &model, const QString &path);

/// The paper's engine (Kodama & Honda 2018, Table I) as the built-in default, from the Qt
/// resource ":/torsion/models/default_engine.json"; its "assumptions" list every value
/// the paper does not give. Thread-safe (parsed once).
[[nodiscard]] const CrankshaftModel &defaultCrankshaftModel();

} // namespace torsion::core
