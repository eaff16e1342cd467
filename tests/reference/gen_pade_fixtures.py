#!/usr/bin/env python3
"""Regenerate tests/fixtures/pade.json: Padé approximations of a dead time and their phase error.

  num, den   control.pade(T, n) (python-control 0.10.2; normalised so that den[0] = 1)
  max_phase_error_deg   max over the band of |unwrap(angle(P(jw))) + w*T| in degrees, on a
             log grid of 400 000 points from 1e-4/T to w_max (numpy.unwrap, so the phase is
             continuous from where it is ~0); P(jw) evaluated with numpy.polyval
  max_magnitude_error   max | |P(jw)| - 1 | over the band (rounding only: P is all-pass)

Run:  python3 tests/reference/gen_pade_fixtures.py
"""

import json
import math
import os

import control
import numpy as np
import scipy

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "pade.json")


def errors(num, den, T, w_min, w_max, n=400_000):
    w = np.logspace(math.log10(min(w_min, 1e-4 / T)), math.log10(w_max), n)
    p = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
    phase = np.unwrap(np.angle(p))
    band = w >= w_min
    err = np.degrees(np.abs(phase + w * T))[band]
    k = int(np.argmax(err))
    mag = np.abs(np.abs(p[band]) - 1.0)
    return float(err[k]), float(w[band][k]), float(np.max(mag))


def main():
    cases = []
    for T in [0.05, 1.0, 2.5]:
        for n in range(1, 11):
            num, den = control.pade(T, n)
            bands = []
            for w_min, w_max in [(0.01 / T, 1.0 / T), (0.01 / T, 10.0 / T), (1.0 / T, 30.0 / T)]:
                e, at, m = errors(num, den, T, w_min, w_max)
                bands.append({"w_min": w_min, "w_max": w_max, "max_phase_error_deg": e,
                              "at_frequency": at, "max_magnitude_error": m})
            cases.append({"delay": T, "order": n, "num": [float(c) for c in num],
                          "den": [float(c) for c in den], "bands": bands})
    data = {"generator": "tests/reference/gen_pade_fixtures.py",
            "versions": {"control": control.__version__, "scipy": scipy.__version__,
                         "numpy": np.__version__},
            "cases": cases}
    with open(OUT, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
