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
Compensated loops ("compensated", in state space: control.ss of each block): prefilter F, forward correction K_f between the law and the
plant, correction H_c on the measurement after the sensor H_s (H = H_c H_s), PID with b = c = 1:
  L   = C_y K_f P H                  (control.series of the blocks' control.ss)
  z/r = F C_r K_f P / (1 + L)        = F * C_r * K_f * control.feedback(P, C_y * K_f * H)
  u/r = F C_r K_f / (1 + L)          = F * C_r * K_f * control.feedback(1, L)
  z/d = Pd / (1 + L)                 = Pd * control.feedback(1, L)
  poles: control.poles(control.feedback(L, 1)) and those of F; margins: control.stability_margins(L)
  (gain margin, phase margin deg, phase and gain crossovers rad/s, via refutil.control_margins;
  cross-checked by refutil.delay_margins to 1e-6).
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


def lead(k, t, alpha):
    return control.tf([k * t, k], [alpha * t, 1.0])


def pt1(k, t):
    return control.tf([k], [t, 1.0])


COMPENSATED = [
    # name, PID gains, prefilter F, forward K_f, sensor T_s, measurement correction H_c (as the
    # block trees the Rust test builds), t_end, n
    ("pid_lead_forward_pt1_lead_feedback_pt1_prefilter",
     {"K_P": 300.0, "K_I": 200.0, "K_D": 10.0, "N": 10.0},
     {"pt1": [1.0, 0.1]}, {"lead": [1.0, 0.05, 0.2]}, 0.002,
     {"pt1": [1.0, 0.005], "lead": [1.0, 0.02, 0.3]}, 10.0, 2001),
]


def build_compensated(name, gains, pre, fwd, ts, fb, t_end, n):
    print(name, flush=True)
    # State-space block algebra: the same products as transfer functions reach order 10 with
    # no cancellation, and their conversion for step_response loses ~1e-5 of the peak.
    cr, cy = (control.ss(g) for g in law(gains, 1.0, 1.0))
    f = control.ss(pt1(*pre["pt1"]))
    kf = control.ss(lead(*fwd["lead"]))
    h = control.series(control.ss(pt1(1.0, ts)), control.ss(pt1(*fb["pt1"])),
                       control.ss(lead(*fb["lead"])))
    plant, plant_d = control.ss(PLANT), control.ss(PLANT_D)
    loop = control.series(cy, kf, plant, h)
    one = control.ss([], [], [], [[1.0]])
    t = np.linspace(0.0, t_end, n)
    zr = f * cr * kf * control.feedback(plant, cy * kf * h)
    ur = f * cr * kf * control.feedback(one, loop)
    zd = plant_d * control.feedback(one, loop)
    out = {"name": name, "gains": gains, "prefilter": pre, "forward": fwd, "sensor_T": ts,
           "feedback": fb, "t": t}
    for key, g in (("z_r", zr), ("u_r", ur), ("z_d", zd)):
        out[key] = np.asarray(control.step_response(g, T=t).outputs)
    poles = np.concatenate([control.poles(control.feedback(loop, 1)), control.poles(f)])
    assert np.all(np.real(poles) < 0), name
    assert abs(out["z_r"][-1] - 1) < 1e-3, name
    margins = refutil.control_margins(loop)
    check = refutil.delay_margins(loop, 0.0, 1e-2, 1e5)[0]
    for key in ("gain_margin", "phase_margin", "phase_crossover", "gain_crossover"):
        assert abs(margins[key] - check[key]) <= 1e-6 * abs(check[key]), (name, key)
    out["poles"] = refutil.complex_pairs(poles)
    out["margins"] = {k: margins[k] for k in ("gain_margin", "phase_margin", "phase_crossover",
                                              "gain_crossover")}
    print("  margins", out["margins"], flush=True)
    return out


def main():
    data = {"generator": "tests/reference/gen_control_fixtures.py", "versions": refutil.versions(),
            "plant": {"A": A, "V": V, "m": M, "b_m": BM, "a_m": AM, "chi": CHI, "p": P0},
            "cases": [build(*c) for c in CASES],
            "compensated": [build_compensated(*c) for c in COMPENSATED]}
    size = refutil.write_json(OUT, data)
    print(f"wrote {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
