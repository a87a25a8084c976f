#!/usr/bin/env python3
"""Writes the UFF dataset 58 / 58b hostile inputs of tests/data/bad/ (manifest
expected-uff58.json), byte by byte from the published record layout, independently of the
reader and of the C++ test writer. Run once from the repository root:

    python3 tests/data/tools/make_uff58_inputs.py

Record formats used (dataset 58): record 6 Format(2(I5,I10),2(1X,10A1,I10,I4)), record 7
Format(3I10,3E13.5), records 8-11 Format(I10,3I5,2(1X,20A1)), record 12 6E13.5 (real single)
or 4E20.12 (real double); 58b identifier Format(I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12).
"""

import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bad")


def axis(specific, label, unit):
    return "%10d%5d%5d%5d %-20s %-20s\n" % (specific, 0, 0, 0, label, unit)


def header(name, ordinate_type, count, even, xmin, dx, unit="deg", xunit="s"):
    """Records 1-11 of a time response (function type 1)."""
    text = name + "\nNONE\n17-DEC-26 02:30:00\nNONE\nNONE\n"
    text += "%5d%10d%5d%10d %-10s%10d%4d %-10s%10d%4d\n" % (
        1, 1, 0, 0, "NONE", 1, 4, "NONE", 0, 0)
    text += "%10d%10d%10d%13.5E%13.5E%13.5E\n" % (ordinate_type, count, 1 if even else 0,
                                                   xmin, dx, 0.0)
    text += axis(17, "Time", xunit) + axis(8, "Angle", unit)
    text += axis(0, "NONE", "NONE") + axis(0, "NONE", "NONE")
    return text


def e13_lines(values):
    out = ""
    for i in range(0, len(values), 6):
        out += "".join("%13.5E" % v for v in values[i:i + 6]) + "\n"
    return out


def ascii58(name, values, declared=None, terminator=True, xmin=0.0, dx=1e-3, xunit="s",
            abscissa=None):
    """abscissa: the x values of an uneven abscissa (pairs x, y in record 12), else even."""
    text = "    -1\n    58\n" + header(name, 2, len(values) if declared is None else declared,
                                       abscissa is None, xmin, dx, xunit=xunit)
    if abscissa is None:
        text += e13_lines(values)
    else:
        text += e13_lines([v for pair in zip(abscissa, values) for v in pair])
    if terminator:
        text += "    -1\n"
    return text.encode("ascii")


def binary58(name, values, fmt, order=1, declared_count=None, declared_bytes=None,
             keep_bytes=None, terminator=True):
    """fmt: 'f' (4-byte, type 2) or 'd' (8-byte, type 4); order 1 little, 2 big endian."""
    endian = {1: "<", 2: ">"}.get(order, "<")
    data = b"".join(struct.pack(endian + fmt, v) for v in values)
    nbytes = len(data) if declared_bytes is None else declared_bytes
    if keep_bytes is not None:
        data = data[:keep_bytes]
    count = len(values) if declared_count is None else declared_count
    ident = "%6d%c%6d%6d%12d%12d%6d%6d%12d%12d\n" % (58, "b", order, 2, 11, nbytes, 0, 0, 0, 0)
    text = ("    -1\n" + ident + header(name, 2 if fmt == "f" else 4, count, True, 0.0,
                                        5e-4)).encode("ascii")
    text += data
    if terminator:
        text += b"    -1\n"
    return text


def dataset151():
    return ("    -1\n   151\ncrank_v3.mf1\nDamper rig, run 7\nI-DEAS Test\n"
            "%-10s%-10s%10d%10d%10d\n%-10s%-10s\nI-DEAS Test\n%-10s%-10s\n    -1\n" % (
                "17-DEC-26", "02:30:00", 1, 0, 0, "17-DEC-26", "02:31:00", "17-DEC-26",
                "02:32:00")).encode("ascii")


def dataset164():
    return (b"    -1\n   164\n         1  SI - mks (Newton)  2\n"
            b"  1.00000000000000000D+00  1.00000000000000000D+00  1.00000000000000000D+00\n"
            b"  2.73150000000000000D+02\n    -1\n")


def write(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def main():
    eighths = [0.125 * k for k in range(-3, 5)]  # exact in E13.5 and in float
    # Record 7 declares 8 values, record 12 holds 7.
    write("uff58_count_mismatch.uff", ascii58("casing", eighths[:7], declared=8))
    # 58b: 100 values (400 bytes) declared, 40 bytes present, no closing -1.
    write("uff58_truncated_binary.uff",
          binary58("ring", [0.5] * 100, "f", keep_bytes=40, terminator=False))
    # 58b byte-ordering code 3 (only 1 = little, 2 = big endian exist).
    write("uff58_bad_byte_order.uff", binary58("ring", eighths, "f", order=3))
    # The closing -1 of the last dataset is missing.
    write("uff58_missing_terminator.uff", ascii58("casing", eighths, terminator=False))
    # Record 7: the number of values is not a number.
    bad7 = ascii58("casing", eighths).replace(b"         2         8         1",
                                               b"         2     eight         1")
    write("uff58_bad_record7.uff", bad7)
    # 58b declaring 999999999 values (4 GB): refused from the file size, no allocation.
    write("uff58_huge_count.uff",
          binary58("ring", eighths, "f", declared_count=999999999,
                   declared_bytes=4 * 999999999))
    # A valid file: header 151, units 164 (skipped with a warning), ASCII 58, 58b big endian.
    write("uff58_ok_mixed.uff",
          dataset151() + dataset164() + ascii58("casing", eighths) +
          binary58("ring", [0.25, -0.5, 1.5], "d", order=2))
    # Abscissas that a double cannot hold in seconds, or whose step vanishes there.
    write("uff58_abscissa_overflow.uff",
          ascii58("casing", eighths, xmin=1.0e307, dx=1.0, xunit="min"))
    write("uff58_abscissa_step_vanishes.uff",
          ascii58("casing", eighths, dx=1.0e-320, xunit="ns"))
    write("uff58_uneven_abscissa_overflow.uff",
          ascii58("casing", eighths[:3], abscissa=[0.0, 1.0, 1.0e307], xunit="min"))


if __name__ == "__main__":
    main()
