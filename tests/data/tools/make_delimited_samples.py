#!/usr/bin/env python3
"""Writes the delimited-text sample exports of tests/data/import/ and the hostile files
tests/data/bad/delimited_*. Run once from the repository root; the outputs are committed and the
test suite does not need Python.

The files mimic the layouts acquisition systems write (Dewesoft, catman, LabVIEW, plain
whitespace columns, a quoted CSV with absolute time stamps, a German date-time export, a BOM +
CRLF file). Every value comes from a closed formula that tst_delimitedtextreader.cpp evaluates
again (values are printed with 6 decimals, so the test compares with atol 5e-7).
"""
import math
import os

IMPORT = "tests/data/import"
BAD = "tests/data/bad"


def casing_deg(i):
    return 0.5 * math.sin(2 * math.pi * 0.05 * i)


def ring_deg(i):
    return 0.3 * math.sin(2 * math.pi * 0.05 * i - 0.4)


def speed_rpm(i):
    return 1500.0 + 2.5 * i


def fmt(x, comma=False):
    s = "%.6f" % x
    return s.replace(".", ",") if comma else s


def write(path, text, newline="\n"):
    with open(path, "w", encoding="utf-8", newline=newline) as f:
        f.write(text)


def dewesoft():
    # Semicolon fields, decimal commas, a short key;value preamble and a blank line.
    lines = [
        "Dewesoft data export",
        "Start time;01.03.2024 12:00:00",
        "Sample rate;1000;Hz",
        "Test;TV damper run-up 3",
        "",
        "Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm]",
    ]
    for i in range(40):
        lines.append(";".join([fmt(i * 0.001, True), fmt(casing_deg(i), True),
                               fmt(ring_deg(i), True), fmt(speed_rpm(i), True)]))
    write(f"{IMPORT}/dewesoft_semicolon.csv", "\n".join(lines) + "\n")


def catman():
    # Tab fields, '.' decimals, "key: value" preamble, names row + units row, no time column:
    # the sample rate of the preamble gives dt.
    lines = [
        "catman ASCII export",
        "File: C:\\Data\\run_0815.bin",
        "Date: 2024-03-01",
        "Operator = Mueller",
        "Sample rate: 2400 Hz",
        "",
        "Casing\tRing\tSpeed",
        "deg\tdeg\trpm",
    ]
    for i in range(30):
        lines.append("\t".join([fmt(casing_deg(i)), fmt(ring_deg(i)), fmt(speed_rpm(i))]))
    write(f"{IMPORT}/catman_units.txt", "\n".join(lines) + "\n")


def labview():
    # LabVIEW measurement text: two header blocks, X_Value time column, a Comment column that
    # carries text on one row only.
    lines = [
        "LabVIEW Measurement\t",
        "Writer_Version\t2",
        "Reader_Version\t2",
        "Separator\tTab",
        "Decimal_Separator\t.",
        "Multi_Headings\tNo",
        "X_Columns\tOne",
        "Time_Pref\tRelative",
        "Operator\tlab",
        "Date\t2024/03/01",
        "Time\t12:00:00.0000000000000000",
        "***End_of_Header***\t",
        "\t",
        "Channels\t2\t",
        "Samples\t25\t25\t",
        "Date\t2024/03/01\t2024/03/01\t",
        "Time\t12:00:00.0000000000000000\t12:00:00.0000000000000000\t",
        "X_Dimension\tTime\tTime\t",
        "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t",
        "Delta_X\t0.000500\t0.000500\t",
        "***End_of_Header***\t\t\t",
        "X_Value\tcasing\tring\tComment",
    ]
    for i in range(25):
        row = [fmt(i * 0.0005), fmt(casing_deg(i)), fmt(ring_deg(i))]
        if i == 10:
            row.append("valve opened")
        lines.append("\t".join(row))
    write(f"{IMPORT}/labview_header.txt", "\n".join(lines) + "\n")


def whitespace():
    # Runs of blanks, leading blanks, '%' comments with a dt line, units glued to the names.
    lines = ["% whitespace-separated export", "% dt = 0.002 s", "   time[s]      casing[deg]        ring[deg]"]
    for i in range(20):
        lines.append("  %8.3f  %15s  %15s" % (i * 0.002, fmt(casing_deg(i)), fmt(ring_deg(i))))
    write(f"{IMPORT}/whitespace_columns.dat", "\n".join(lines) + "\n")


def quoted_datetime():
    # Quoted fields, a comma inside quotes, a repeated header text, ISO time stamps with a blank
    # between date and time, crossing midnight into a leap day.
    lines = ['"Timestamp","Casing angle [deg]","Ring, inertia side [deg]","Speed [rpm]","Speed [rpm]"']
    base = (23 * 3600 + 59 * 60 + 59) * 1000 + 990  # ms of 2024-02-28 23:59:59.990
    for i in range(12):
        ms = base + 5 * i
        day = 28 + ms // 86400000
        ms %= 86400000
        stamp = "2024-02-%02d %02d:%02d:%02d.%03d" % (day, ms // 3600000, ms // 60000 % 60,
                                                     ms // 1000 % 60, ms % 1000)
        lines.append(",".join(['"%s"' % stamp, '"%s"' % fmt(casing_deg(i)), fmt(ring_deg(i)),
                               fmt(speed_rpm(i)), '"%s"' % fmt(speed_rpm(i) + 1.0)]))
    write(f"{IMPORT}/quoted_datetime.csv", "\n".join(lines) + "\n")


def german_datetime():
    # Day-first German date-times with a decimal-comma fraction, semicolon fields.
    lines = ["Datum/Zeit;Drehzahl;Winkel Gehaeuse", ";U/min;deg"]
    for i in range(10):
        ms = 250 * i
        lines.append("13.03.2024 08:15:%02d,%03d;%s;%s" % (ms // 1000, ms % 1000,
                                                        fmt(speed_rpm(i), True),
                                                        fmt(casing_deg(i), True)))
    write(f"{IMPORT}/german_datetime.csv", "\n".join(lines) + "\n")


def crlf_bom():
    lines = ["Time (s),Casing (deg),Ring (deg)"]
    for i in range(15):
        lines.append(",".join([fmt(i * 0.01), fmt(casing_deg(i)), fmt(ring_deg(i))]))
    with open(f"{IMPORT}/crlf_bom.csv", "wb") as f:
        f.write(b"\xef\xbb\xbf" + ("\r\n".join(lines) + "\r\n").encode())


def bad():
    write(f"{BAD}/delimited_nonnumeric_cell.csv",
          "Time [s],casing [deg],ring [deg]\n0.000,0.1,0.2\n0.001,abc,0.2\n0.002,0.3,0.2\n")
    write(f"{BAD}/delimited_ragged_row.csv",
          "Time [s];casing [deg];ring [deg]\n0,000;0,1;0,2\n0,001;0,1\n0,002;0,3;0,2\n")
    write(f"{BAD}/delimited_empty_cell.csv",
          "Time [s],casing [deg],ring [deg]\n0.000,0.1,0.2\n0.001,,0.2\n0.002,0.3,0.2\n")
    with open(f"{BAD}/delimited_utf16.csv", "wb") as f:
        f.write("Time [s],casing [deg]\n0.0,0.1\n0.001,0.2\n".encode("utf-16"))
    write(f"{BAD}/delimited_header_only.csv", "Time [s];casing [deg];ring [deg]\n")
    write(f"{BAD}/delimited_empty.csv", "")
    write(f"{BAD}/delimited_nonmonotonic_time.csv",
          "Time [s],casing [deg]\n0.000,0.1\n0.002,0.2\n0.001,0.3\n0.003,0.4\n")
    write(f"{BAD}/delimited_nan.txt", "Time [s]\tcasing [deg]\n0.000\t0.1\n0.001\tNaN\n")
    write(f"{BAD}/delimited_long_row.csv",
          "Time [s],casing [deg]\n0.000,0.1\n0.001,0.2,0.7\n0.002,0.3\n")
    write(f"{BAD}/delimited_point_in_comma_file.csv",
          "Time [s];casing [deg]\n0,000;0,1\n0,001;0,2\n0,002;0.3\n")
    write(f"{BAD}/delimited_blank_column_ok.txt",
          "X_Value\tcasing [deg]\tring [deg]\n\t0.1\t0.2\n\t0.15\t0.25\n")


if __name__ == "__main__":
    os.makedirs(IMPORT, exist_ok=True)
    dewesoft()
    catman()
    labview()
    whitespace()
    quoted_datetime()
    german_datetime()
    crlf_bom()
    bad()
