#!/usr/bin/python3
"""Writes the audio and HDF5 test files of tst_audioreader / tst_hdf5reader / tst_hostileinputs.

Run once from the repository root (needs python3-soundfile, python3-h5py, numpy and sox):

    tests/data/tools/make_audio_hdf5_fixtures.py

Outputs (committed, each a few kB):
  tests/data/import/audio_*.{wav,flac,aiff,w64,rf64,caf}, hdf5_*.h5, hdf5_matlab73.mat
  tests/data/bad/audio_*.wav, hdf5_*.h5

Every sample value follows a formula that the C++ tests evaluate independently (see the
functions below and the same formulas in tests/core/tst_audioreader.cpp / tst_hdf5reader.cpp).
Three independent writers are used: libsndfile through python3-soundfile, sox (from raw
little-endian sample codes written here), and bytes packed by hand (struct) for the hostile WAVs.
HDF5 files come from h5py.
"""

import os
import struct
import subprocess
import tempfile

import h5py
import numpy as np
import soundfile as sf

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
IMPORT = os.path.join(ROOT, "data", "import")
BAD = os.path.join(ROOT, "data", "bad")


# --- sample-code formulas (mirrored in tst_audioreader.cpp) -----------------------------------

def code16(i, c):
    """16-bit code of frame i, channel c (0-based): full-scale extremes first, then a
    pseudo-random walk over the whole range."""
    if i == 0:
        return -32768 if c == 0 else 32767
    if i == 1:
        return 32767 if c == 0 else -32768
    return (i * 7919 + c * 12345) % 65536 - 32768


def code24(i, c):
    if i == 0:
        return -8388608
    if i == 1:
        return 8388607
    return (i * 104729 + c * 999331) % 16777216 - 8388608


def float_value(i, c):
    """32-bit float samples, exactly representable, beyond +-1 on purpose (stored as is)."""
    return (i - 500) / 64.0 if c == 0 else -3.0 + i / 1024.0


def codes(fn, frames, channels):
    return np.array([[fn(i, c) for c in range(channels)] for i in range(frames)])


def write_soundfile(path, data, rate, subtype, fmt=None, strings=None):
    with sf.SoundFile(path, "w", samplerate=rate, channels=data.shape[1], subtype=subtype,
                      format=fmt) as f:
        for key, value in (strings or {}).items():
            setattr(f, key, value)
        f.write(data)


def sox_from_raw(path, frames, channels, bits, rate, fn):
    """sox as a second, independent WAV/AIFF writer: raw little-endian signed codes -> file."""
    fmt = {16: "<h", 24: None, 32: "<i"}[bits]
    with tempfile.NamedTemporaryFile(suffix=".raw", delete=False) as raw:
        for i in range(frames):
            for c in range(channels):
                v = fn(i, c)
                if bits == 24:
                    raw.write(struct.pack("<i", v)[:3])
                else:
                    raw.write(struct.pack(fmt, v))
        raw_path = raw.name
    try:
        subprocess.run(["sox", "-t", "raw", "-r", str(rate), "-e", "signed-integer", "-b",
                        str(bits), "-c", str(channels), "-L", raw_path, "-b", str(bits), path],
                       check=True)
    finally:
        os.unlink(raw_path)


def riff_wav(fmt_chunk, data, declared_data_size=None):
    """A RIFF/WAVE file packed byte by byte: 'fmt ' chunk body as given, then 'data'. The RIFF
    and data sizes are those of a complete file unless declared_data_size says otherwise (the
    header a recorder writes before the samples)."""
    size = len(data) if declared_data_size is None else declared_data_size
    riff_size = 4 + 8 + len(fmt_chunk) + 8 + size
    return (b"RIFF" + struct.pack("<I", riff_size) + b"WAVE" + b"fmt " +
            struct.pack("<I", len(fmt_chunk)) + fmt_chunk + b"data" + struct.pack("<I", size) +
            data)


def pcm_fmt(channels, rate, bits, tag=1):
    block = channels * bits // 8
    return struct.pack("<HHIIHH", tag, channels, rate, rate * block, block, bits)


def make_audio():
    strings = {"title": "run 7 casing/ring", "comment": "two-point, 60 stripes",
               "artist": "test bench 2", "date": "2026-12-17", "software": "soundfile fixture"}
    write_soundfile(os.path.join(IMPORT, "audio_pcm16_2ch.wav"), codes(code16, 1000, 2)
                    .astype(np.int16), 8000, "PCM_16", strings=strings)
    # int32 input to a 24-bit file: libsndfile keeps the top 24 bits, so shift the codes up.
    write_soundfile(os.path.join(IMPORT, "audio_pcm24_1ch.wav"),
                    (codes(code24, 600, 1) * 256).astype(np.int32), 48000, "PCM_24")
    write_soundfile(os.path.join(IMPORT, "audio_float32_2ch.wav"),
                    codes(float_value, 1000, 2).astype(np.float32), 10000, "FLOAT")
    write_soundfile(os.path.join(IMPORT, "audio_pcm16_2ch.flac"),
                    codes(code16, 2000, 2).astype(np.int16), 44100, "PCM_16",
                    strings={"title": "flac fixture", "artist": "test bench 2"})
    write_soundfile(os.path.join(IMPORT, "audio_pcm16_1ch.w64"),
                    codes(code16, 300, 1).astype(np.int16), 12000, "PCM_16", fmt="W64")
    write_soundfile(os.path.join(IMPORT, "audio_pcm16_1ch.rf64"),
                    codes(code16, 300, 1).astype(np.int16), 12000, "PCM_16", fmt="RF64")
    write_soundfile(os.path.join(IMPORT, "audio_pcm24_1ch.caf"),
                    (codes(code24, 300, 1) * 256).astype(np.int32), 96000, "PCM_24", fmt="CAF")
    sox_from_raw(os.path.join(IMPORT, "audio_sox_pcm16_2ch.wav"), 500, 2, 16, 16000, code16)
    # 3 channels, 24 bit: sox writes WAVE_FORMAT_EXTENSIBLE.
    sox_from_raw(os.path.join(IMPORT, "audio_sox_pcm24_3ch.wav"), 400, 3, 24, 25600, code24)
    sox_from_raw(os.path.join(IMPORT, "audio_sox_pcm16_2ch.aiff"), 500, 2, 16, 16000, code16)


def make_bad_audio():
    # A WAV header that declares 0 channels (block align 0), with 4 data bytes.
    with open(os.path.join(BAD, "audio_zero_channels.wav"), "wb") as f:
        f.write(riff_wav(struct.pack("<HHIIHH", 1, 0, 8000, 0, 0, 16), b"\x00\x01\x02\x03"))
    # A recorder that lost power: the data chunk declares 1000 frames of 16-bit mono, the file
    # holds 10 complete frames and one stray byte. Codes: code16(i, 0) for i = 0..9.
    data = b"".join(struct.pack("<h", code16(i, 0)) for i in range(10)) + b"\x7f"
    with open(os.path.join(BAD, "audio_truncated.wav"), "wb") as f:
        f.write(riff_wav(pcm_fmt(1, 8000, 16), data, declared_data_size=2000))
    # The same cut-short recording as AIFF (big-endian): COMM declares 1000 frames, SSND holds 10.
    codes_be = b"".join(struct.pack(">h", code16(i, 0)) for i in range(10))
    rate80 = struct.pack(">HQ", 16383 + 12, 8000 << (63 - 12))  # 8000 Hz as 80-bit extended
    comm = b"COMM" + struct.pack(">IhIh", 18, 1, 1000, 16) + rate80
    ssnd = b"SSND" + struct.pack(">III", 8 + 2000, 0, 0) + codes_be
    with open(os.path.join(BAD, "audio_truncated.aiff"), "wb") as f:
        f.write(b"FORM" + struct.pack(">I", 4 + len(comm) + 16 + 2000) + b"AIFF" + comm + ssnd)
    # A FLAC stream cut in the middle of its frames (soundfile wrote it whole).
    flac = open(os.path.join(IMPORT, "audio_pcm16_2ch.flac"), "rb").read()
    with open(os.path.join(BAD, "audio_truncated.flac"), "wb") as f:
        f.write(flac[:len(flac) // 2])
    # Not audio at all, named .wav.
    with open(os.path.join(BAD, "audio_text_named_wav.wav"), "wb") as f:
        f.write(b"time_s,casing_rad\n0,0.5\n0.001,0.25\n")
    # A 32-bit float WAV with a NaN in frame 2 (IEEE float, format tag 3).
    values = [0.5, -0.25, float("nan"), 1.0]
    with open(os.path.join(BAD, "audio_float_nan.wav"), "wb") as f:
        f.write(riff_wav(pcm_fmt(1, 8000, 32, tag=3),
                         b"".join(struct.pack("<f", v) for v in values)))


# --- HDF5 (mirrored in tst_hdf5reader.cpp) ----------------------------------------------------

def make_hdf5():
    n = 1000
    i = np.arange(n)
    path = os.path.join(IMPORT, "hdf5_run.h5")
    with h5py.File(path, "w") as f:
        f.attrs["title"] = "bench run 7"
        f.attrs["test_id"] = np.int32(7)
        f.attrs["ring_inertia_kg_m2"] = 0.031
        f.attrs["gains"] = np.array([1.0, 2.5, -3.0])
        f.attrs["long_array"] = np.arange(100, dtype=np.int16)
        f.attrs.create("operator", np.bytes_("A. Tester"))  # fixed-length string
        run = f.create_group("run")
        run.attrs["dt"] = 2e-4
        run.attrs["t0"] = 0.5
        run.attrs["operator"] = "B"
        casing = run.create_dataset("casing", data=i / 256.0 - 2.0)
        casing.attrs["units"] = "deg"
        casing.attrs["sensor"] = "encoder 1"
        ring = run.create_dataset("ring", data=((i * 31) % 2001 - 1000).astype(np.int16))
        ring.attrs["unit"] = "mrad"
        ring.attrs["sampling_rate"] = 5000.0
        speed = run.create_dataset("speed", data=(i * 0.5).astype(np.float32), chunks=(128,),
                                   compression="gzip", compression_opts=6, shuffle=True)
        speed.attrs["Unit"] = "rpm"
        big = run.create_dataset("be_int64", data=(i * 1000003 - 7).astype(">i8"))
        big.attrs["unit_string"] = "V"

        sampled = f.create_group("sampled")
        m = 500
        j = np.arange(m)
        t = sampled.create_dataset("time", data=j / 1024.0)
        t.attrs["units"] = "s"
        sampled.create_dataset("pos", data=(j % 7).astype(np.uint32))
        matrix = np.array([[c * 1000.0 + r for c in range(3)] for r in range(m)])
        md = sampled.create_dataset("matrix", data=matrix, chunks=(100, 3), compression="gzip")
        md.attrs["units"] = np.array(["rad", "rad/s", "V"], dtype=h5py.string_dtype())
        sampled.create_dataset("wide", data=np.array([j * 2.0, -j * 1.0]))
        sampled.create_dataset("short", data=np.arange(10, dtype=np.float64))

        meta = f.create_group("meta")
        meta.create_dataset("notes", data=np.array(["first", "second"],
                                                   dtype=h5py.string_dtype()))
        rec = np.zeros(3, dtype=[("a", "<i4"), ("b", "<f8")])
        meta.create_dataset("records", data=rec)
        meta.create_dataset("speed_rpm", data=1500.0)  # scalar: file metadata
        meta.create_dataset("flags", data=np.array([True, False, True]))
        meta.create_dataset("cube", data=np.zeros((2, 2, 2)))

    # A wide gzip-chunked int16 table: read column-wise (reader option), its 2000 columns need
    # several row blocks in the reader. Value (r * 7 + c) % 1000.
    r, c = np.meshgrid(np.arange(300), np.arange(2000), indexing="ij")
    with h5py.File(os.path.join(IMPORT, "hdf5_blocks.h5"), "w") as f:
        f.create_dataset("table", data=((r * 7 + c) % 1000).astype(np.int16), chunks=(50, 500),
                         compression="gzip", shuffle=True)

    # MATLAB v7.3: HDF5 behind a 512-byte user block that starts with the 128-byte MAT header.
    mat = os.path.join(IMPORT, "hdf5_matlab73.mat")
    with h5py.File(mat, "w", userblock_size=512) as f:
        d = f.create_dataset("casing_rad", data=np.arange(5, dtype=np.float64).reshape(1, 5))
        d.attrs["MATLAB_class"] = np.bytes_("double")
    text = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Thu Dec 17 03:00:00 2026 " \
           b"HDF5 schema 1.00 ."
    header = text.ljust(116, b" ") + b"\x00" * 8 + struct.pack("<H", 0x0200) + b"IM"
    with open(mat, "r+b") as f:
        f.write(header)


def make_bad_hdf5():
    with h5py.File(os.path.join(BAD, "hdf5_string_dataset.h5"), "w") as f:
        f.create_dataset("x", data=np.array([0.5, 0.25, -1.0]))
        f.create_dataset("names", data=np.array(["casing", "ring"], dtype=h5py.string_dtype()))
    good = os.path.join(BAD, "hdf5_truncated.h5")
    with h5py.File(good, "w") as f:
        f.create_dataset("x", data=np.arange(2000, dtype=np.float64))
    with open(good, "r+b") as f:
        f.truncate(os.path.getsize(good) // 2)
    with h5py.File(os.path.join(BAD, "hdf5_nan.h5"), "w") as f:
        f.create_dataset("x", data=np.array([0.5, np.nan, 1.0]))
    # 1e12 doubles declared, no chunk written: a few kB on disk, 8 TB if read.
    with h5py.File(os.path.join(BAD, "hdf5_huge_declared.h5"), "w") as f:
        f.create_dataset("x", shape=(10 ** 12,), chunks=(4096,), dtype="f8")
    # A writer that stopped after 2 of 5 chunks: the rest reads as the fill value 0.
    with h5py.File(os.path.join(BAD, "hdf5_partly_written.h5"), "w") as f:
        d = f.create_dataset("x", shape=(10,), chunks=(2,), dtype="f8")
        d[0:4] = [1.0, 2.0, 3.0, 4.0]
    with open(os.path.join(BAD, "hdf5_not_hdf5.h5"), "wb") as f:
        f.write(b"\x89HDF\r\n\x1a\n" + b"\x00" * 40)


def main():
    os.makedirs(IMPORT, exist_ok=True)
    os.makedirs(BAD, exist_ok=True)
    make_audio()
    make_bad_audio()
    make_hdf5()
    make_bad_hdf5()


if __name__ == "__main__":
    main()
