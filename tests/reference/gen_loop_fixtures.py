#!/usr/bin/env python3
"""Regenerate tests/fixtures/loops.json: unity-feedback loops plant x controller (issues 4 and 5).

Plants
  lpm_p6      linear pneumatic motor z/Q at A=60 cm^2, V=500 cm^3, m=0.1 daN s^2/cm, b_m=1.3 daN s/cm,
              a_m=0.45 cm^5/(daN s), chi=1.4, p=6 daN/cm^2 (see gen_lpm_fixtures.py): input flow Q
              [cm^3/s], output displacement z [cm]; the controller maps position error [cm] to Q.
  third_order 1/((s+1)(0.5 s+1)(0.2 s+1))
Controllers (C(s); the whole loop is L = C G, closed loop T = control.feedback(L, 1) = L/(1+L))
  P      Kp
  PI     Kp + Ki/s
  PD     Kp + Kd s/(1 + s Kd/(N Kp))                        (derivative filter time Td/N, Td = Kd/Kp)
  PID    Kp + Ki/s + Kd s/(1 + s Kd/(N Kp)), N = 10         (parallel form)
  PD2    (Kp + Kd s + Kdd s^2) / (tau s + 1)^2              (the whole law filtered, tau stated)
Per loop (what each number is, how computed):
  controller/loop/closed_loop  {"num","den"} of C, L = C*G (control series product, not reduced),
              T = control.feedback(L, 1)
  poles       control.poles(T) sorted [re, im]; zeros: control.zeros(T)
  dcgain      control.dcgain(T)
  step        control.step_response(T, T=t) on the stated grid (horizon 9/slowest |Re p|, doubled
              until settled to 5e-4, 1000 steps)
  step_info   control.step_info(y, T=t, yfinal=dcgain)  (10-90 %, 2 %, index based); null if T unstable
  margins     control.stability_margins(L) (polynomial method), cross-checked against exact root
              finding (refutil.delay_margins); delay_margin = PM[rad]/w_gc
  bandwidth   -3 dB bandwidth of T (gen_lti_fixtures.bandwidth = control.bandwidth algorithm with
              |dcgain|)
  root_locus  gains k (multipliers of the nominal loop: roots of den_L + k num_L = poles of 1 + k L):
              "k" list, "loci" = control.root_locus_map(L, gains=k).loci (python-control's branch
              order, rows = k), "pole_sets" = the same roots sorted by (re, im) per k
  frequency   w (the loop's automatic grid, as gen_lti_fixtures.freq_grid) and Bode mag_db/phase_deg
              of L, S = 1/(1+L), T = L/(1+L) (frequency_views)
parameter_loci  closed-loop poles of the P loop on the pneumatic motor against A, V and m
              (parameter_loci)
Run:  python3 tests/reference/gen_loop_fixtures.py
"""

import os
import sys as _sys

import control
import numpy as np

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refutil  # noqa: E402
from gen_lti_fixtures import bandwidth, check_margins, freq_grid, lpm_tf, time_grid  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "loops.json")
s = control.tf("s")
K_LIST = np.concatenate([[0.0], np.logspace(-2, 2, 41)])

PLANTS = {
    "lpm_p6": (lpm_tf(60, 500, 0.1, 1.3, 0.45, 1.4, 6.0),
               "LPM z/Q, A=60, V=500, m=0.1, b_m=1.3, a_m=0.45, chi=1.4, p=6 (daN-cm-s)"),
    "third_order": (1 / ((s + 1) * (0.5 * s + 1) * (0.2 * s + 1)), "1/((s+1)(0.5s+1)(0.2s+1))"),
}


def controller(kind, g):
    if kind == "P":
        return control.tf([g["Kp"]], [1.0])
    if kind == "PI":
        return g["Kp"] + g["Ki"] / s
    if kind == "PD":
        return g["Kp"] + g["Kd"] * s / (1 + s * g["Kd"] / (g["N"] * g["Kp"]))
    if kind == "PID":
        return g["Kp"] + g["Ki"] / s + g["Kd"] * s / (1 + s * g["Kd"] / (g["N"] * g["Kp"]))
    if kind == "PD2":
        return (g["Kp"] + g["Kd"] * s + g["Kdd"] * s ** 2) / (g["tau"] * s + 1) ** 2
    raise ValueError(kind)


LOOPS = [
    ("lpm_p6", "P", {"Kp": 300.0}),
    ("lpm_p6", "PI", {"Kp": 300.0, "Ki": 300.0}),
    ("lpm_p6", "PD", {"Kp": 300.0, "Kd": 10.0, "N": 10.0}),
    ("lpm_p6", "PID", {"Kp": 300.0, "Ki": 200.0, "Kd": 10.0, "N": 10.0}),
    ("lpm_p6", "PD2", {"Kp": 300.0, "Kd": 10.0, "Kdd": 0.3, "tau": 0.005}),
    ("third_order", "P", {"Kp": 2.0}),
    ("third_order", "PI", {"Kp": 1.5, "Ki": 0.8}),
    ("third_order", "PD", {"Kp": 2.0, "Kd": 0.5, "N": 10.0}),
    ("third_order", "PID", {"Kp": 2.0, "Ki": 1.0, "Kd": 0.5, "N": 10.0}),
    ("third_order", "PD2", {"Kp": 2.0, "Kd": 1.0, "Kdd": 0.1, "tau": 0.02}),
]


def tfdict(g):
    return {"num": np.asarray(g.num[0][0], float), "den": np.asarray(g.den[0][0], float)}


def frequency_views(loop, w):
    """Bode data (refutil.bode) of the loop L, the sensitivity S = 1/(1+L) and the complementary
    sensitivity T = L/(1+L), each evaluated exactly as a rational function at the loop's
    frequency grid (control.feedback(1, L) and control.feedback(L, 1))."""
    sens = control.feedback(control.tf([1.0], [1.0]), loop)
    comp = control.feedback(loop, 1)
    views = {}
    for key, g in (("L", loop), ("S", sens), ("T", comp)):
        b = refutil.bode(g, w)
        views[key] = {"mag_db": b["mag_db"], "phase_deg": b["phase_deg"]}
    # S + T = 1 at every frequency (1e-9)
    gs, gt = refutil.freq_resp(sens, w), refutil.freq_resp(comp, w)
    assert np.max(np.abs(gs + gt - 1)) < 1e-9
    return dict(w=w, **views)


def parameter_loci():
    """Closed-loop poles of the P loop (Kp = 300) on the pneumatic motor (p = 6, base point) while
    one constructive parameter moves: A over 50..80 cm^2 and V over 500..1000 cm^3 and m over
    0.1..0.6 daN s^2/cm (31 values each, numpy.linspace); poles = control.poles(
    control.feedback(300 * lpm_tf(...), 1)), sorted (re, im) per value."""
    base = dict(A=60.0, V=500.0, m=0.1, b_m=1.3, a_m=0.45, chi=1.4, p=6.0)
    out = []
    for par, lo, hi in (("A", 50.0, 80.0), ("V", 500.0, 1000.0), ("m", 0.1, 0.6)):
        vals = np.linspace(lo, hi, 31)
        sets = []
        for v in vals:
            q = dict(base, **{par: float(v)})
            g = lpm_tf(q["A"], q["V"], q["m"], q["b_m"], q["a_m"], q["chi"], q["p"])
            sets.append(refutil.complex_pairs(control.poles(control.feedback(300.0 * g, 1))))
        out.append({"parameter": par, "values": vals, "base": base, "Kp": 300.0,
                    "pole_sets": sets})
    return out


def build(plant_name, kind, gains):
    name = f"{plant_name}_{kind.lower()}"
    print(name, flush=True)
    g = PLANTS[plant_name][0]
    c = controller(kind, gains)
    loop = c * g
    cl = control.feedback(loop, 1)
    poles = np.asarray(control.poles(cl), complex)
    zeros = np.asarray(control.zeros(cl), complex)
    dc = complex(control.dcgain(cl))
    unstable = bool(np.any(poles.real > 1e-9))
    t = time_grid(poles, 0.0, {})
    y = np.asarray(control.step_response(cl, T=t).outputs)
    while not unstable and abs(y[-1] - dc.real) > 5e-4 * abs(dc.real):
        t = time_grid(poles, 0.0, {"t_end": 2 * t[-1]})
        y = np.asarray(control.step_response(cl, T=t).outputs)

    lp, lz = np.asarray(control.poles(loop), complex), np.asarray(control.zeros(loop), complex)
    w = freq_grid(lp, lz, 0.0, {})
    margins = refutil.control_margins(loop)
    exact, wc_all, w180_all = refutil.delay_margins(loop, 0.0, w[0] / 100, w[-1] * 100)
    check_margins(name, margins, exact)

    rl = control.root_locus_map(loop, gains=K_LIST)
    loci = np.asarray(rl.loci, complex)
    # validation: k = 1 of the locus are the closed-loop poles (nearest match, 1e-7 relative)
    k1 = loci[int(np.argmin(np.abs(K_LIST - 1.0)))]
    for p in poles:
        assert np.min(np.abs(k1 - p)) <= 1e-7 * max(1.0, abs(p)), (name, p)
    # k = 0 are the open-loop poles
    for p in lp:
        assert np.min(np.abs(loci[0] - p)) <= 1e-7 * max(1.0, abs(p)), (name, p)
    if not unstable:
        assert abs(y[-1] - dc.real) <= 5e-4 * abs(dc.real), name

    return {
        "name": name,
        "plant": plant_name,
        "controller_kind": kind,
        "gains": gains,
        "controller": tfdict(c),
        "loop": tfdict(loop),
        "closed_loop": tfdict(cl),
        "poles": refutil.complex_pairs(poles),
        "zeros": refutil.complex_pairs(zeros[np.isfinite(zeros)]),
        "dcgain": dc.real,
        "stable": not unstable,
        "step": {"t": t, "y": y},
        "step_info": None if unstable else refutil.step_info(y, t, dc.real),
        "margins": margins,
        "all_gain_crossovers": wc_all,
        "all_phase_crossovers": w180_all,
        "bandwidth": bandwidth(name, cl),
        "frequency": frequency_views(loop, w),
        "root_locus": {"k": K_LIST,
                       "loci": [[[z.real, z.imag] for z in row] for row in loci],
                       "pole_sets": [refutil.complex_pairs(row) for row in loci]},
    }


def main():
    loops = [build(*e) for e in LOOPS]
    data = {"generator": "tests/reference/gen_loop_fixtures.py", "versions": refutil.versions(),
            "plants": {k: dict(tfdict(v[0]), description=v[1]) for k, v in PLANTS.items()},
            "loops": loops, "parameter_loci": parameter_loci()}
    size = refutil.write_json(OUT, data)
    print(f"wrote {len(loops)} loops, {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
