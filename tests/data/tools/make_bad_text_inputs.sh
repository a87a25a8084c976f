#!/usr/bin/env bash
# Writes the text files of the hostile-input corpus tests/data/bad/ (and the JSON/CSV fuzz seeds).
# The files are committed; rerun only to change them:  tests/data/tools/make_bad_text_inputs.sh
# Expected errors / repairs of every file: tests/data/bad/expected.json (read by tst_hostileinputs).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
bad=$root/tests/data/bad
mkdir -p "$bad"
cd "$bad"
w() { printf "$2" >"$1"; }   # w FILE FORMAT: printf escapes give exact bytes

# --- run CSV v1 ------------------------------------------------------------------------------
: >csv_empty.csv
w csv_header_only.csv 'time_s,casing_rad,ring_rad\n'
w csv_metadata_only.csv '# torsionbench-run: 1\n# ring: No.03-L\n'
w csv_bom.csv '\xef\xbb\xbftime_s,casing_rad\n0,0.5\n0.001,0.25\n'
w csv_crlf.csv '# ring: No.03-L\r\ntime_s,casing_rad\r\n0,0.5\r\n0.001,0.25\r\n'
w csv_cr_only.csv 'time_s,casing_rad\r0,0.5\r0.001,0.25\r'
w csv_no_final_newline.csv 'time_s,casing_rad\n0,0.5\n0.001,0.25'
w csv_utf16le_bom.csv '\xff\xfet\x00i\x00m\x00e\x00_\x00s\x00,\x00c\x00a\x00s\x00i\x00n\x00g\x00_\x00r\x00a\x00d\x00\n\x000\x00,\x000\x00\n\x00'
w csv_utf16le_nobom.csv 't\x00i\x00m\x00e\x00_\x00s\x00,\x00c\x00a\x00s\x00i\x00n\x00g\x00_\x00r\x00a\x00d\x00\n\x000\x00,\x000\x00\n\x00'
w csv_latin1_metadata.csv '# ring: No.03-L\n# notes: Oltemperatur 60 \xb0C\ntime_s,casing_rad\n0,0.5\n0.001,0.25\n'
w csv_decimal_comma.csv 'time_s,casing_rad\n0,0,5\n0,001,0,25\n'
w csv_semicolon_decimal_comma.csv 'time_s;casing_rad\n0;0,5\n0,001;0,25\n'
w csv_1e400.csv 'time_s,casing_rad\n0,0.5\n0.001,1e400\n'
w csv_minus_2e-324.csv 'time_s,casing_rad\n0,0.5\n0.001,-2e-324\n'
w csv_nan.csv 'time_s,casing_rad\n0,0.5\n0.001,nan\n'
w csv_minus_nan_ind.csv 'time_s,casing_rad\n0,0.5\n0.001,-nan(ind)\n'
w csv_1_qnan.csv 'time_s,casing_rad\n0,0.5\n0.001,1.#QNAN\n'
w csv_inf.csv 'time_s,casing_rad\n0,0.5\n0.001,inf\n'
w csv_na_cell.csv 'time_s,casing_rad\n0,0.5\n0.001,#N/A\n'
w csv_na_first_cell.csv 'time_s,casing_rad\n0,0.5\n#N/A,0.75\n0.002,0.25\n'
w csv_empty_field.csv 'time_s,casing_rad,ring_rad\n0,0.5,0.1\n0.001,,0.2\n'
w csv_ragged_short.csv 'time_s,casing_rad,ring_rad\n0,0.5,0.1\n0.001,0.25\n'
w csv_ragged_long.csv 'time_s,casing_rad\n0,0.5\n0.001,0.25,0.125\n'
w csv_duplicate_time.csv 'time_s,casing_rad\n0,0.5\n0.001,0.25\n0.001,0.125\n'
w csv_nonmonotonic_time.csv 'time_s,casing_rad\n0,0.5\n0.002,0.25\n0.001,0.125\n'
w csv_pulse_duplicate_edge.csv 'channel,edge_s\ncasing,0.001\ncasing,0.002\nring,0.0015\ncasing,0.002\n'
w csv_pulse_nonmonotonic_edge.csv 'channel,edge_s\ncasing,0.001\ncasing,0.003\nring,0.0015\nring,0.0025\ncasing,0.002\n'
w csv_pulses_ok.csv '# pulses_per_rev_casing: 60\nchannel,edge_s\ncasing,0.001\nring,0.0015\ncasing,0.002\nring,0.0025\n'
w csv_metadata_bad_number.csv '# ring_inertia_kg_m2: 0,03029\ntime_s,casing_rad\n0,0.5\n0.001,0.25\n'
w csv_unknown_unit.csv 'time_s,casing_deg\n0,0.5\n0.001,0.25\n'

# --- pressure trace CSV ----------------------------------------------------------------------
trace() { # trace FILE BAD_LINE_TEXT: a whole 4-stroke cycle of 72 points with one bad row
    { echo "crank_angle_deg,pressure_Pa"
      for i in $(seq 0 71); do
          if [ "$i" = 5 ] && [ -n "$2" ]; then echo "$2"; else echo "$((i * 10 - 360)),$((100000 + i * 1000))"; fi
      done; } >"$1"
}
trace trace_ok.csv ""
trace trace_nan.csv "-310,nan"
trace trace_decimal_comma.csv "-310,1,5e5"
trace trace_negative_pressure.csv "-310,-5"
trace trace_missing_column.csv "-310"
printf '\xff\xfe0\x00,\x001\x00\n\x00' >trace_utf16.csv
w trace_too_short.csv 'crank_angle_deg,pressure_Pa\n0,1e5\n360,2e5\n'

# --- campaign JSON ---------------------------------------------------------------------------
campaign() { # campaign FILE RUN_PATH VERSION
    cat >"$1" <<JSON
{
  "format": "torsionbench-campaign",
  "version": $3,
  "name": "hostile-input corpus",
  "model": "default",
  "analysis": {"orders": [4.5, 6.0], "block_revolutions": 16, "overlap": 0.5, "window": "hann"},
  "runs": [
    {"path": "$2", "ring": "No.03-L", "fluid": "No.02", "series": "L"}
  ]
}
JSON
}
campaign campaign_ok.json "csv_crlf.csv" 1
campaign campaign_missing_run.json "runs/no_such_run.csv" 1
campaign campaign_bad_version.json "csv_crlf.csv" 7
w campaign_truncated.json '{\n  "format": "torsionbench-campaign",\n  "version": 1,\n  "runs": [\n'
w campaign_utf16.json '\xff\xfe{\x00}\x00'

# --- model JSON (a two-cylinder chain, as in tst_crankshaftmodel) ------------------------------
model() { # model FILE INERTIA_OF_CYLINDER_1 EXTRA_SHAFT
    cat >"$1" <<JSON
{
  "format": "torsionbench-model", "version": 1, "name": "hostile-input corpus",
  "stations": [
    {"name": "casing", "inertia_kg_m2": 0.02},
    {"name": "cylinder 1", "inertia_kg_m2": $2, "cylinder": 1},
    {"name": "cylinder 2", "inertia_kg_m2": 0.04, "cylinder": 2},
    {"name": "flywheel", "inertia_kg_m2": 1.5}
  ],
  "shafts": [
    {"stiffness_Nm_per_rad": 1.0e6},
    {"stiffness_Nm_per_rad": 1.2e6, "damping_Nms_per_rad": 1.0}$3
  ],
  "damper": {"station": "casing", "ring_inertia_kg_m2": 0.03,
             "stiffness_Nm_per_rad": 3e4, "damping_Nms_per_rad": 2e3},
  "engine": {"cylinders": 2, "bore_m": 0.1, "stroke_m": 0.12, "conrod_length_m": 0.2,
             "compression_ratio": 17, "reciprocating_mass_kg": 2.0, "firing_order": [1, 2],
             "excitation": {"source": "wiebe", "imep_Pa": 1.2e6}}
}
JSON
}
model model_ok.json 0.04 ',
    {"stiffness_Nm_per_rad": 2.0e6, "diameter_m": 0.07}'
model model_negative_inertia.json -0.04 ',
    {"stiffness_Nm_per_rad": 2.0e6, "diameter_m": 0.07}'
model model_shaft_count.json 0.04 ''
model model_1e400.json 1e400 ',
    {"stiffness_Nm_per_rad": 2.0e6, "diameter_m": 0.07}'
model model_zero_inertia.json 0 ',
    {"stiffness_Nm_per_rad": 2.0e6, "diameter_m": 0.07}'
