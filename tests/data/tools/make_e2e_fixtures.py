#!/usr/bin/python3
"""One synthetic two-point run, written by independent writers in every format that has one on
Debian, plus its run CSV v1 twins (tests/core/tst_importendtoend.cpp reads them all and checks
that every import identifies the same k and c as the twin).

The run: a steady 1500 r/min, 4 engine cycles (0.32 s) sampled at 10 kHz, 8 cycles of 360-stripe
tape edges; the casing's torsional displacement has
orders 4.5, 6, 7.5 and 9, the ring's follows from a damper with k = 2e5 N m/rad, c = 200 N m s/rad
and a ring inertia of 0.1 kg m^2: r = (k + j w c) / (k + j w c - I w^2) (README sign convention).

Written (tests/data/e2e/):
  twin_sampled.csv   run CSV v1, casing/ring in rad, speed_rpm metadata      (the sampled twin)
  twin_pulses.csv    run CSV v1 pulse layout, edge_s = ticks / 80 MHz           (the pulse twin)
  dewesoft.csv       ';' separated, decimal comma, Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm]
  recorder.wav       float32 WAV (python3-soundfile): casing, ring in deg / 10, speed in rpm / 2000
  recorder_sox.wav   the same samples re-written by sox as 32-bit float (a second, independent writer)
  rig.h5             h5py: /sampled/casing, /sampled/ring [deg] with dt, /counters/casing, /counters/ring
                     as uint64 80 MHz counter ticks with counter_clock_Hz and pulses_per_rev attributes
  rig_v5.mat         scipy savemat v5: struct channels {data, dt, unit} casing/ring in deg, speed in rpm
Requires python3-numpy, python3-scipy, python3-h5py, python3-soundfile, sox
(scripts/setup --with-fixtures). Run from anywhere; overwrites the files.
"""
import math
import os
import subprocess

import h5py
import numpy as np
import scipy.io
import soundfile

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e")
SPEED_RPM = 1500.0
OMEGA = SPEED_RPM * 2.0 * math.pi / 60.0          # rad/s
FS = 10000.0                                       # Hz
CYCLES = 4
DURATION = CYCLES * 2.0 * 60.0 / SPEED_RPM          # s, 4-stroke cycle = 2 revolutions
K, C, I = 2.0e5, 200.0, 0.1
ORDERS = [(4.5, 1.2e-3, 0.3), (6.0, 2.0e-3, 1.1), (7.5, 0.8e-3, -0.4), (9.0, 0.5e-3, 2.0)]
STRIPES = 360
PULSE_CYCLES = 8  # the stripe-geometry correction averages over at least 8 whole revolutions
CLOCK_HZ = 80.0e6
TICK0 = 123456789


def ring_factor(order):
    w = order * OMEGA
    z = complex(K, w * C)
    return z / (z - I * w * w)


def displacement(t, ring):
    phi = np.zeros_like(t)
    for n, a, psi in ORDERS:
        ph = complex(a * math.cos(psi), a * math.sin(psi))
        if ring:
            ph *= ring_factor(n)
        phi += abs(ph) * np.cos(n * OMEGA * t + math.atan2(ph.imag, ph.real))
    return phi


def d_displacement(t, ring):
    d = np.zeros_like(t)
    for n, a, psi in ORDERS:
        ph = complex(a * math.cos(psi), a * math.sin(psi))
        if ring:
            ph *= ring_factor(n)
        d -= abs(ph) * n * OMEGA * np.sin(n * OMEGA * t + math.atan2(ph.imag, ph.real))
    return d


def edge_ticks(ring):
    """Stripe edges where OMEGA t + phi(t) = 2 pi k / STRIPES, as 80 MHz counter ticks."""
    n_edges = int(PULSE_CYCLES * 2 * STRIPES)
    target = 2.0 * math.pi * np.arange(1, n_edges + 1) / STRIPES
    t = target / OMEGA
    for _ in range(30):
        f = OMEGA * t + displacement(t, ring) - target
        t -= f / (OMEGA + d_displacement(t, ring))
    return (TICK0 + np.round(t * CLOCK_HZ)).astype(np.uint64)


def fmt(x):
    return repr(float(x))


def main():
    os.makedirs(OUT, exist_ok=True)
    n = int(round(DURATION * FS))
    t = np.arange(n) / FS
    casing = displacement(t, False)
    ring = displacement(t, True)
    casing_deg = np.degrees(casing)
    ring_deg = np.degrees(ring)
    speed = np.full(n, SPEED_RPM)

    with open(os.path.join(OUT, "twin_sampled.csv"), "w", newline="\n") as f:
        f.write("# torsionbench-run: 1\n# speed_rpm: 1500\n# ring_inertia_kg_m2: 0.1\n")
        f.write("# notes: synthetic end-to-end twin (tests/data/tools/make_e2e_fixtures.py)\n")
        f.write("time_s,casing_rad,ring_rad\n")
        for i in range(n):
            f.write(f"{fmt(t[i])},{fmt(casing[i])},{fmt(ring[i])}\n")

    with open(os.path.join(OUT, "dewesoft.csv"), "w", newline="\r\n") as f:
        f.write("Time [s];TV casing [deg];TV ring [deg];Engine speed [rpm]\n")
        for i in range(n):
            cells = [fmt(t[i]), fmt(casing_deg[i]), fmt(ring_deg[i]), fmt(speed[i])]
            f.write(";".join(c.replace(".", ",") for c in cells) + "\n")

    audio = np.stack([casing_deg / 10.0, ring_deg / 10.0, speed / 2000.0], axis=1).astype(np.float32)
    wav = os.path.join(OUT, "recorder.wav")
    soundfile.write(wav, audio, int(FS), subtype="FLOAT")
    subprocess.run(["sox", wav, "-b", "32", "-e", "floating-point",
                    os.path.join(OUT, "recorder_sox.wav")], check=True)

    tc, tr = edge_ticks(False), edge_ticks(True)
    with open(os.path.join(OUT, "twin_pulses.csv"), "w", newline="\n") as f:
        f.write("# torsionbench-run: 1\n# pulses_per_rev_casing: 360\n# pulses_per_rev_ring: 360\n")
        f.write("# ring_inertia_kg_m2: 0.1\n")
        f.write("channel,edge_s\n")
        for name, ticks in (("casing", tc), ("ring", tr)):
            for k in ticks:
                f.write(f"{name},{fmt(float(k) / CLOCK_HZ)}\n")

    with h5py.File(os.path.join(OUT, "rig.h5"), "w") as h:
        h.attrs["rig"] = "synthetic two-point rig"
        h.attrs["ring_inertia"] = 0.1
        g = h.create_group("sampled")
        for name, data in (("casing", casing_deg), ("ring", ring_deg), ("speed", speed)):
            d = g.create_dataset(name, data=data)
            d.attrs["unit"] = "rpm" if name == "speed" else "deg"
            d.attrs["dt"] = 1.0 / FS
        c = h.create_group("counters")
        for name, ticks in (("casing", tc), ("ring", tr)):
            d = c.create_dataset(name, data=ticks)
            d.attrs["unit"] = "ticks"
            d.attrs["counter_clock_Hz"] = CLOCK_HZ
            d.attrs["pulses_per_rev"] = STRIPES

    scipy.io.savemat(os.path.join(OUT, "rig_v5.mat"), {
        "casing": {"data": casing_deg.reshape(-1, 1), "dt": 1.0 / FS, "unit": "deg"},
        "ring": {"data": ring_deg.reshape(-1, 1), "dt": 1.0 / FS, "unit": "deg"},
        "speed": {"data": speed.reshape(-1, 1), "dt": 1.0 / FS, "unit": "rpm"},
        "operator": "synthetic",
    }, format="5")


if __name__ == "__main__":
    main()
