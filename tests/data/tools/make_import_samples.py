#!/usr/bin/env python3
"""Writes tests/data/import/gui_dewesoft_semicolon.csv once (committed; the tests do not need Python).

A Dewesoft-style text export: semicolon separated, decimal commas, CRLF line ends, one header
line "Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm]". The values follow the closed
forms below, written with a fixed number of decimals (tests/app/tst_importdialog.cpp evaluates
the same formulas and compares within half a unit of the last decimal):

    t_i       = i * DT                                   (i = 0 .. N-1)        4 decimals
    casing(t) = 0.8 sin(2 pi 30 t) + 0.1 sin(2 pi 90 t)  [deg]                 6 decimals
    ring(t)   = 1.5 sin(2 pi 30 t - 0.4)                 [deg]                 6 decimals
    speed(t)  = 1800 + 120 t                             [rpm]                 3 decimals
"""
import math
from pathlib import Path

N = 400
DT = 0.0005


def casing_deg(t):
    return 0.8 * math.sin(2 * math.pi * 30 * t) + 0.1 * math.sin(2 * math.pi * 90 * t)


def ring_deg(t):
    return 1.5 * math.sin(2 * math.pi * 30 * t - 0.4)


def speed_rpm(t):
    return 1800 + 120 * t


def cell(value, decimals):
    text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]  # no "-0,000000"
    return text.replace(".", ",")


def main():
    out = Path(__file__).resolve().parent.parent / "import" / "gui_dewesoft_semicolon.csv"
    lines = ["Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm]"]
    for i in range(N):
        t = i * DT
        lines.append(";".join([cell(t, 4), cell(casing_deg(t), 6), cell(ring_deg(t), 6),
                               cell(speed_rpm(t), 3)]))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(("\r\n".join(lines) + "\r\n").encode("ascii"))
    print(f"wrote {out} ({N} rows)")


if __name__ == "__main__":
    main()
