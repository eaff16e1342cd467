#!/usr/bin/env python3
"""Regenerate tests/fixtures/control.json: the loop channels of issue 5 that loops.json does not
cover — two-degree-of-freedom laws, a PT1 transducer in the feedback path, the load-force
disturbance input — built by python-control block algebra from transfer functions (independent of
servodyn's state-space assembly).

Plant: the LPM at A=60, V=500, m=0.1, b_m=1.3, a_m=0.45, chi=1.4, p=6 (daN-cm-s),
  P  = z/Q = A/(s [c m s^2 + (c b_m + m a_m) s + A^2 + a_m b_m]),  c = V/(chi p)
  Pd = z/F = -(c s + a_m)/(s [same bracket])
Law u = C_r r - C_y y (servodyn's PID: Kp (b r - y) + Ki/s e + Kd s/(Tf s + 1) (c r - y),
  Tf = Kd/(N Kp)); sensor H = 1/(T_s s + 1) (T_s = 0 for unity feedback).
Channels (control.feedback / series products, no reduction):
  z/r = C_r P / (1 + C_y H P)     = C_r * control.feedback(P, C_y * H)
  u/r = C_r / (1 + C_y H P)       = C_r * control.feedback(1, C_y * H * P)
  z/d = Pd / (1 + C_y H P)        = Pd * control.feedback(1, C_y * H * P)
Each: control.step_response on t = 0..t_end (n samples), and the closed-loop poles.
Run:  python3 tests/reference/gen_control_fixtures.py
"""

import os
import sys as _sys

import control
import numpy as np

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refutil  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "control.json")
s = control.tf("s")
A, V, M, BM, AM, CHI, P0 = 60.0, 500.0, 0.1, 1.3, 0.45, 1.4, 6.0
C = V / (CHI * P0)
BRACKET = [C * M, C * BM + M * AM, A ** 2 + AM * BM, 0.0]
PLANT = control.tf([A], BRACKET)
PLANT_D = control.tf([-C, -AM], BRACKET)

CASES = [
    # name, gains, b, c, sensor T_s, t_end, n
    ("pid_2dof", {"K_P": 300.0, "K_I": 200.0, "K_D": 10.0, "N": 10.0}, 0.5, 0.0, 0.0, 10.0, 2001),
    ("pid_sensor", {"K_P": 300.0, "K_I": 200.0, "K_D": 10.0, "N": 10.0}, 1.0, 1.0, 0.005, 10.0,
     2001),
    ("pi_sensor_2dof", {"K_P": 200.0, "K_I": 50.0, "K_D": 0.0, "N": 10.0}, 0.0, 1.0, 0.02, 60.0,
     3001),
]


def law(g, b, c):
    kp, ki, kd, n = g["K_P"], g["K_I"], g["K_D"], g["N"]
    d = kd * s / (kd / (n * kp) * s + 1) if kd != 0 else 0 * s
    cy = kp + ki / s + d
    cr = b * kp + ki / s + c * d
    return cr, cy


def build(name, gains, b, c, ts, t_end, n):
    print(name, flush=True)
    cr, cy = law(gains, b, c)
    h = control.tf([1.0], [ts, 1.0]) if ts > 0 else control.tf([1.0], [1.0])
    t = np.linspace(0.0, t_end, n)
    zr = cr * control.feedback(PLANT, cy * h)
    ur = cr * control.feedback(control.tf([1.0], [1.0]), cy * h * PLANT)
    zd = PLANT_D * control.feedback(control.tf([1.0], [1.0]), cy * h * PLANT)
    out = {"name": name, "gains": gains, "b": b, "c": c, "sensor_T": ts, "t": t}
    for key, g in (("z_r", zr), ("u_r", ur), ("z_d", zd)):
        out[key] = np.asarray(control.step_response(g, T=t).outputs)
    # validation: the loop is stable and z/r settles to 1 (integral action), z/d to 0 (1e-3 of its peak)
    poles = control.poles(control.feedback(cy * h * PLANT, 1))
    assert np.all(np.real(poles) < 0), name
    zd_peak = np.max(np.abs(out["z_d"]))
    assert abs(out["z_r"][-1] - 1) < 1e-3 and abs(out["z_d"][-1]) < 1e-3 * zd_peak, name
    out["loop_poles"] = refutil.complex_pairs(poles)
    return out


def main():
    data = {"generator": "tests/reference/gen_control_fixtures.py", "versions": refutil.versions(),
            "plant": {"A": A, "V": V, "m": M, "b_m": BM, "a_m": AM, "chi": CHI, "p": P0},
            "cases": [build(*c) for c in CASES]}
    size = refutil.write_json(OUT, data)
    print(f"wrote {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
