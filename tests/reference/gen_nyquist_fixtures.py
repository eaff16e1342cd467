#!/usr/bin/env python3
"""Regenerate tests/fixtures/nyquist.json: the Nyquist criterion and the compressed curve drawn by
python-control 0.10.2's nyquist_plot, for crate/tests/lti_nyquist.rs.

Per loop L (unity negative feedback):
  num, den     L(s)
  omega        the frequencies (rad/s) given to python-control
  count        control.nyquist_response(L, omega).count (net clockwise encirclements N)
  P            open-loop poles with Re > 0 (control.poles(L))
  Z            closed-loop poles with Re > 0 (control.poles(control.feedback(L, 1)))
  M            the drawn radius by servodyn's rule: 2 * max(1, |L| at every crossing of the negative
               real axis), clipped to [2, 15]; |L| there = 1/GM for each gain margin of
               control.stability_margins(L, returnall=True)
  curve        control.nyquist_plot(L, omega, max_curve_magnitude=M, max_curve_offset=0,
               mirror_style=False): "w" = Im s of the contour points on the imaginary axis, "re",
               "im" the drawn (compressed) point there (the data of the scaled line), "compressed"
               whether the point is drawn in the scaled style (the regular line is masked there)
Run:  MPLBACKEND=Agg python3 tests/reference/gen_nyquist_fixtures.py
"""

import json
import os

import control
import numpy as np

import refutil

LOOPS = {
    # The pneumatic motor z/Q at p = 6 with P, Kp = 300 (gen_loop_fixtures.py lpm_p6_p): type 1.
    "lpm_p6_p": ([18000.0], [5.952380952380953, 77.4259523809524, 3600.585, 0.0]),
    # 10/(s+1)^3: GM of 1/(s+1)^3 is 8, so two closed-loop poles in the right half plane.
    "third_order_k10": ([10.0], [1.0, 3.0, 3.0, 1.0]),
    # A high-gain lag: no crossing of the negative real axis, |L(0)| = 100 compressed.
    "lag_k100": ([100.0], [0.1, 1.1, 1.0]),
    # 2/(s - 1): P = 1, the closed loop s + 1 is stable (one counter-clockwise encirclement).
    "unstable_k2": ([2.0], [1.0, -1.0]),
}


def rhp(values):
    return int(sum(1 for p in np.atleast_1d(values) if p.real > 1e-9))


def build(name, num, den):
    L = control.tf(num, den)
    omega = np.logspace(-3, 3, 241)
    resp = control.nyquist_response(L, omega=omega)
    gm = np.atleast_1d(control.stability_margins(L, returnall=True)[0])
    reach = max([1.0] + [1.0 / g for g in gm if np.isfinite(g) and g > 0])
    M = float(np.clip(2.0 * reach, 2.0, 15.0))
    cp = control.nyquist_plot(L, omega=omega, max_curve_magnitude=M, max_curve_offset=0,
                              mirror_style=False, arrows=0)
    regular = cp.lines[0, 0][0]
    # Without a scaled section python-control draws no scaled line: the regular one holds it all.
    drawn = cp.lines[0, 1][0] or regular
    scaled_x, scaled_y = drawn.get_xdata(orig=True), drawn.get_ydata(orig=True)
    contour = resp.contour
    on_axis = np.isclose(contour.real, 0)
    return {
        "name": name, "num": num, "den": den, "omega": omega,
        "count": int(resp.count), "P": rhp(control.poles(L)),
        "Z": rhp(control.poles(control.feedback(L, 1))), "M": M,
        "curve": {
            "w": contour.imag[on_axis],
            "re": np.ma.getdata(scaled_x)[on_axis],
            "im": np.ma.getdata(scaled_y)[on_axis],
            "compressed": np.ma.getmaskarray(regular.get_xdata(orig=True))[on_axis],
        },
    }


def main():
    out = {"generator": "tests/reference/gen_nyquist_fixtures.py", "versions": refutil.versions(),
           "loops": [build(k, *v) for k, v in LOOPS.items()]}
    path = os.path.join(os.path.dirname(__file__), "..", "fixtures", "nyquist.json")
    with open(path, "w") as f:
        json.dump(refutil.clean(out), f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
