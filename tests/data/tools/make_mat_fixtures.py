#!/usr/bin/python3
"""Writes the foreign MATLAB .mat fixtures of tst_matreader into tests/data/import/.

Run once from the repository root (python3-scipy, python3-h5py, python3-numpy):

    tests/data/tools/make_mat_fixtures.py

The files are written by independent tools, not by TorsionBench or libmatio: v5 files by
scipy.io.savemat (uncompressed and zlib-compressed), the v7.3 file by h5py as MATLAB lays it out
(an HDF5 file with a 512-byte user block whose first 128 bytes are the MAT header "MATLAB 7.3
MAT-file ...", version 0x0200 and endian mark "IM"; every dataset and group carries a
MATLAB_class attribute; arrays are stored with their dimensions reversed, because MATLAB is
column-major and HDF5 row-major).

Every number comes from the formulas below, which tests/core/tst_matreader.cpp evaluates too:
    wave(c, i)  = sin(0.05 * (i + 1) + 0.7 * c) * (1 + 0.1 * c) + 0.01 * i
    raw16(i)    = (37 * i) % 2001 - 1000          (int16 counts; scaled: raw16 * 0.001 - 0.5)
with i = 0 .. n-1 the sample index and c a channel number given per variable.
"""

import os
import sys

import h5py
import numpy as np
import scipy.io
import scipy.sparse

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "import")
BAD = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bad")


def wave(c, n):
    i = np.arange(n, dtype=np.float64)
    return np.sin(0.05 * (i + 1) + 0.7 * c) * (1 + 0.1 * c) + 0.01 * i


def raw16(n):
    i = np.arange(n, dtype=np.int64)
    return ((37 * i) % 2001 - 1000).astype(np.int16)


def col(x):
    return np.asarray(x).reshape(-1, 1)


N = 50


def v5_content():
    """Every layout the reader documents, in one v5 file."""
    struct_array = np.zeros((1, 3), dtype=[("name", object), ("unit", object), ("dt", object),
                                           ("values", object)])
    for k in range(3):
        struct_array[0, k] = ("ch%d" % (k + 1), "rpm", 0.01 * (k + 1), col(wave(10 + k, 20 + k)))
    signals = np.zeros((1, 2), dtype=[("values", object), ("label", object),
                                      ("dimensions", object)])
    for k in range(2):
        signals[0, k] = (col(wave(30 + k, 20)), "ab"[k], 1.0)
    return {
        # Top level: a time vector, vectors of several classes and shapes, a matrix.
        "t": col(np.arange(N) * 0.001),
        "casing": col(wave(0, N)),
        "ring": wave(1, N).astype(np.float32).reshape(1, -1),
        "counts": col(np.arange(N) * 3 - 7).astype(np.int32),
        "M": np.column_stack([wave(2 + j, N) for j in range(3)]),
        "flag": col(np.arange(N) % 2 == 1),
        # Metadata: a numeric scalar, a char variable, a meta struct.
        "gain": 2.5,
        "operator": "J. Smith",
        "meta": {"engine": "MAN 6L32/44", "speed_rpm": 750.0},
        # One struct per channel: int16 counts with a scale and offset, a sample rate, a unit.
        "tacho": {"data": col(raw16(60)), "scale": 0.001, "offset": -0.5, "fs": 2000.0,
                  "unit": "V", "name": "Tacho 1", "t0": 0.25},
        # A struct of vectors sharing the struct's sampling fields.
        "sig": {"dt": 0.002, "unit": "rad", "ring": col(wave(5, 40)), "casing": col(wave(6, 40))},
        # A struct of channel structs.
        "rig": {"front": {"values": col(wave(7, 30)), "dt": 0.001, "units": "deg"},
                "rear": {"y": col(wave(8, 30)), "sample_rate": 500.0, "label": "Rear flange"}},
        # A struct array, one element per channel.
        "data": struct_array,
        # Simcenter Testlab (LMS) export: an abscissa struct and an ordinate struct.
        "Signal_0": {
            "x_values": {"start_value": 0.1, "increment": 1.0 / 1024,
                         "number_of_values": np.int32(64), "quantity": {"label": "s"}},
            "y_values": {"values": np.column_stack([wave(20 + j, 64) for j in range(2)]),
                         "quantity": {"label": "g"}},
            "function_record": {"name": "Point1", "type": "Time"},
        },
        "Signal_1": {
            "x_values": {"start_value": 0.0, "increment": 0.5e-3,
                         "number_of_values": np.int32(64)},
            "y_values": {"values": col(wave(22, 64)), "quantity": {"label": "Pa"}},
            "function_record": {"name": "Mic"},
        },
        # Testlab with an explicit (uneven) abscissa, and a spectrum (abscissa in Hz).
        "Signal_2": {
            "x_values": {"values": col(0.5 + 0.001 * np.arange(16) ** 2),
                         "quantity": {"label": "s"}},
            "y_values": {"values": col(wave(23, 16)), "quantity": {"label": "N"}},
        },
        "Spectrum": {
            "x_values": {"start_value": 0.0, "increment": 2.5, "quantity": {"label": "Hz"}},
            "y_values": {"values": col(wave(24, 32)), "quantity": {"label": "g"}},
        },
        # Simulink "structure with time".
        "yout": {"time": col(np.arange(20) * 0.05), "signals": signals, "blockName": "model/Out"},
        # A timeseries-like struct with its own time vector.
        "ts": {"Time": col(0.2 + np.arange(30) * 0.01), "Data": col(wave(40, 30)),
               "Name": "speed", "Units": "rpm"},
        # What is not a channel: complex, cell, sparse, 3-D.
        "z": col(wave(50, N) + 1j * wave(51, N)),
        "notes": np.array([["first", "second"]], dtype=object),
        "sp": scipy.sparse.csc_matrix(np.eye(5)),
        "cube": np.arange(8, dtype=np.float64).reshape(2, 2, 2),
    }


def write_v5():
    content = v5_content()
    scipy.io.savemat(os.path.join(OUT, "mat_v5_layouts.mat"), content, format="5",
                     do_compression=False, oned_as="column")
    scipy.io.savemat(os.path.join(OUT, "mat_v5_layouts_z.mat"), content, format="5",
                     do_compression=True, oned_as="column")
    # Plain vectors sampled by a top-level sample rate (no time vector).
    scipy.io.savemat(os.path.join(OUT, "mat_v5_plain_fs.mat"),
                     {"fs": 1000.0, "x1": col(wave(60, 25)), "x2": col(wave(61, 25)),
                      "title": "plain vectors"},
                     format="5", do_compression=False, oned_as="column")
    write_unusable_sampling()


def write_unusable_sampling():
    """Sampling fields that state no usable interval: a subnormal sample rate (positive, but
    its reciprocal overflows), a zero interval and a negative rate, at the top level and in
    channel structs. The fuzzer found the first one (fuzz/regressions/mat_catalogue/)."""
    scipy.io.savemat(os.path.join(OUT, "mat_v5_unusable_sampling.mat"),
                     {"fs": 5e-324, "x1": col(wave(62, 12)),
                      "s1": {"data": col(wave(63, 10)), "fs": 5e-324},
                      "s2": {"data": col(wave(64, 11)), "dt": 0.0, "sample_rate": -100.0},
                      "s3": {"data": col(wave(65, 13)), "dt": 0.0, "fs": 250.0}},
                     format="5", do_compression=False, oned_as="column")


# --- v7.3 ------------------------------------------------------------------------------------

def ascii_attribute(obj, key, text):
    """A scalar fixed-length ASCII string attribute, NUL-terminated type of exactly the text's
    length, as MATLAB writes MATLAB_class (h5py's default would be NUL-padded)."""
    tid = h5py.h5t.C_S1.copy()
    tid.set_size(len(text))
    tid.set_strpad(h5py.h5t.STR_NULLTERM)
    attr = h5py.h5a.create(obj.id, key.encode(), tid, h5py.h5s.create(h5py.h5s.SCALAR))
    attr.write(np.array(text.encode(), dtype="S%d" % len(text)), mtype=tid)


def mclass(obj, name):
    ascii_attribute(obj, "MATLAB_class", name)


def h5matrix(parent, name, array, cls):
    """A MATLAB array (2-D, column-major) as an HDF5 dataset with reversed dimensions."""
    a = np.asarray(array)
    if a.ndim == 0:
        a = a.reshape(1, 1)
    if a.ndim == 1:
        a = a.reshape(-1, 1)
    ds = parent.create_dataset(name, data=np.ascontiguousarray(a.T))
    mclass(ds, cls)
    return ds


def h5char(parent, name, text):
    codes = np.array([[ord(ch)] for ch in text], dtype=np.uint16)  # 1xN char -> HDF5 (N, 1)
    ds = parent.create_dataset(name, data=codes)
    mclass(ds, "char")
    ds.attrs.create("MATLAB_int_decode", np.int32(2))
    return ds


def h5struct(parent, name, fields):
    g = parent.create_group(name)
    mclass(g, "struct")
    # MATLAB lists the field order in MATLAB_fields: a variable-length array of characters each.
    vlen = h5py.vlen_dtype(np.dtype("S1"))
    order = np.empty(len(fields), dtype=object)
    for k, key in enumerate(fields):
        order[k] = np.array(list(key), dtype="S1")
    g.attrs.create("MATLAB_fields", order, dtype=vlen)
    for key, value in fields.items():
        write_h5_value(g, key, value)
    return g


def h5struct_array(parent, name, elements):
    """A 1xN struct array as MATLAB writes it in v7.3: a group (MATLAB_class "struct") whose
    fields are Nx1 datasets of object references (MATLAB's 1xN, reversed) to the element values,
    which live in the file's "#refs#" group."""
    root = parent.file
    refs = root["#refs#"] if "#refs#" in root else root.create_group("#refs#")
    g = parent.create_group(name)
    mclass(g, "struct")
    keys = list(elements[0].keys())
    vlen = h5py.vlen_dtype(np.dtype("S1"))
    order = np.empty(len(keys), dtype=object)
    for k, key in enumerate(keys):
        order[k] = np.array(list(key), dtype="S1")
    g.attrs.create("MATLAB_fields", order, dtype=vlen)
    for key in keys:
        r = np.empty((len(elements), 1), dtype=h5py.ref_dtype)
        for k, element in enumerate(elements):
            target = "%s_%s_%d" % (name, key, k)
            write_h5_value(refs, target, element[key])
            r[k, 0] = refs[target].ref
        g.create_dataset(key, data=r)
    return g


def write_h5_value(parent, name, value):
    if isinstance(value, list):
        h5struct_array(parent, name, value)
    elif isinstance(value, dict):
        h5struct(parent, name, value)
    elif isinstance(value, str):
        h5char(parent, name, value)
    else:
        a = np.asarray(value)
        cls = {np.dtype(np.float64): "double", np.dtype(np.float32): "single",
               np.dtype(np.int16): "int16", np.dtype(np.int32): "int32",
               np.dtype(np.uint8): "uint8"}[a.dtype]
        h5matrix(parent, name, a, cls)


def write_v73():
    path = os.path.join(OUT, "mat_v73_layouts.mat")
    with h5py.File(path, "w", userblock_size=512, libver="earliest") as f:
        content = {
            "t": col(np.arange(N) * 0.001),
            "casing": col(wave(0, N)),
            "ring": wave(1, N).astype(np.float32).reshape(1, -1),
            "counts": col(np.arange(N) * 3 - 7).astype(np.int32),
            "M": np.column_stack([wave(2 + j, N) for j in range(3)]),
            "gain": np.float64(2.5),
            "operator": "J. Smith",
            "meta": {"engine": "MAN 6L32/44", "speed_rpm": np.float64(750.0)},
            "tacho": {"data": col(raw16(60)), "scale": np.float64(0.001),
                      "offset": np.float64(-0.5), "fs": np.float64(2000.0), "unit": "V",
                      "name": "Tacho 1", "t0": np.float64(0.25)},
            "sig": {"dt": np.float64(0.002), "unit": "rad", "ring": col(wave(5, 40)),
                    "casing": col(wave(6, 40))},
            "data": [{"name": "ch%d" % (k + 1), "unit": "rpm", "dt": np.float64(0.01 * (k + 1)),
                      "values": col(wave(10 + k, 20 + k))} for k in range(3)],
            "yout": {"time": col(np.arange(20) * 0.05),
                     "signals": [{"values": col(wave(30 + k, 20)), "label": "ab"[k],
                                  "dimensions": np.float64(1.0)} for k in range(2)],
                     "blockName": "model/Out"},
            "Signal_0": {
                "x_values": {"start_value": np.float64(0.1), "increment": np.float64(1.0 / 1024),
                             "number_of_values": np.int32(64), "quantity": {"label": "s"}},
                "y_values": {"values": np.column_stack([wave(20 + j, 64) for j in range(2)]),
                             "quantity": {"label": "g"}},
                "function_record": {"name": "Point1", "type": "Time"},
            },
        }
        for key, value in content.items():
            write_h5_value(f, key, value)
        # A complex vector: MATLAB stores it as a compound of real and imag.
        z = np.zeros((1, N), dtype=[("real", "<f8"), ("imag", "<f8")])
        z["real"] = wave(50, N)
        z["imag"] = wave(51, N)
        ds = f.create_dataset("z", data=z)
        mclass(ds, "double")
    header = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Thu Dec 17 03:00:00 2026 " \
             b"HDF5 schema 1.00 ."
    header = header.ljust(116, b" ") + b"\0" * 8 + b"\x00\x02" + b"IM"
    assert len(header) == 128
    with open(path, "r+b") as f:
        f.write(header)


# --- hostile foreign files (tests/data/bad/mat_foreign_*.mat, manifest expected-mat.json) ----

def write_bad():
    def save(name, content):
        scipy.io.savemat(os.path.join(BAD, name), content, format="5", do_compression=False,
                         oned_as="column")

    save("mat_foreign_cell_and_complex.mat",
         {"notes": np.array([["a", "b"]], dtype=object), "z": col([1 + 2j, 3 - 1j]),
          "good": col([0.5, 0.25])})
    save("mat_foreign_complex_struct_data.mat",
         {"ch": {"data": col([1 + 1j, 2, 3]), "dt": 0.1}, "good": col([1.0, 2.0])})
    save("mat_foreign_nan.mat", {"x": col([1.0, np.nan, 3.0])})
    save("mat_foreign_scaled_overflow.mat", {"s": {"data": col([1e308, 2.0]), "scale": 10.0}})
    # Truncated copies of the layout fixtures (uncompressed, zlib, v7.3).
    for src, dst, keep in (("mat_v5_layouts.mat", "mat_foreign_truncated.mat", 0.6),
                           ("mat_v5_layouts_z.mat", "mat_foreign_truncated_z.mat", 0.6),
                           ("mat_v73_layouts.mat", "mat_foreign_v73_truncated.mat", 0.5)):
        with open(os.path.join(OUT, src), "rb") as f:
            data = f.read()
        with open(os.path.join(BAD, dst), "wb") as f:
            f.write(data[:int(len(data) * keep)])
    # One flipped byte inside the last zlib stream of the compressed fixture (libmatio alone
    # would inflate it into different numbers without noticing).
    with open(os.path.join(OUT, "mat_v5_layouts_z.mat"), "rb") as f:
        data = bytearray(f.read())
    pos, last = 128, None
    while pos + 8 <= len(data):
        kind, size = np.frombuffer(bytes(data[pos:pos + 8]), dtype="<u4").tolist()
        if kind == 15:
            last = (pos + 8, size)
        pos += 8 + size
    start, size = last
    data[start + size // 2] ^= 0x5A
    with open(os.path.join(BAD, "mat_foreign_zlib_corrupt.mat"), "wb") as f:
        f.write(data)
    # A struct whose dimensions claim 1 x 100,000,000 elements in a few bytes: bytes 160..167 are
    # the first variable's dimensions (128-byte header, 8-byte miMATRIX tag, 16-byte array
    # flags element, 8-byte dimensions tag).
    path = os.path.join(BAD, "mat_foreign_struct_huge_dims.mat")
    save("mat_foreign_struct_huge_dims.mat", {"s": {"data": col([1.0, 2.0, 3.0])}})
    with open(path, "r+b") as f:
        f.seek(160)
        assert np.frombuffer(f.read(8), dtype="<i4").tolist() == [1, 1]
        f.seek(164)
        f.write(np.array([100000000], dtype="<i4").tobytes())


def main():
    os.makedirs(OUT, exist_ok=True)
    write_v5()
    write_v73()
    write_bad()
    for name in sorted(os.listdir(OUT)):
        if name.startswith("mat_"):
            print(name, os.path.getsize(os.path.join(OUT, name)), "bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
