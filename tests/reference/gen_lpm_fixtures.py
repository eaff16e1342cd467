#!/usr/bin/env python3
"""Regenerate tests/fixtures/lpm.json: the study's linear pneumatic motor (LPM).

Model (issue 3; units daN, cm, s):
    m z'' + b_m z' + F = A dp                  (load: mass m, viscous b_m, resisting force F)
    Q = A z' + a_m dp + c d(dp)/dt,  c = V/(chi p)   (chamber: flow Q, leakage a_m, compressibility)
Laplace transform with zero initial state, eliminated with sympy (derive_tfs below, sympy.solve):
    z/Q = A / (s [c m s^2 + (c b_m + m a_m) s + (A^2 + a_m b_m)])                 (F = 0)
    z/F = -(c s + a_m) / (s [c m s^2 + (c b_m + m a_m) s + (A^2 + a_m b_m)])       (Q = 0)
    velocity v/Q = s z/Q = A / (c m s^2 + (c b_m + m a_m) s + (A^2 + a_m b_m))   (s cancelled
    symbolically, not numerically), acceleration a/Q = s^2 z/Q = A s / (same).
p = 1 daN/cm^2 reproduces the study's printed form (which drops p).

Per parameter set (what each number is, how computed):
  params            A [cm^2], V [cm^3], m [daN s^2/cm], b_m [daN s/cm], a_m [cm^5/(daN s)], chi [-],
                    p [daN/cm^2], c = V/(chi p) [cm^5/daN]
  tf_z_Q, tf_v_Q, tf_a_Q, tf_z_F: {"num", "den"} coefficients, highest power first
  poles             control.poles(z/Q), sorted [re, im]; wn, zeta of the quadratic factor
                    (wn = sqrt((A^2+a_m b_m)/(c m)), zeta = (c b_m + m a_m)/(2 c m wn))
  zeros_z_F         control.zeros(z/F)
  dcgain_v_Q        control.dcgain(v/Q) [cm/s per cm^3/s]; dcgain_z_F_rate = lim s->0 s z/F
                    = -a_m/(A^2 + a_m b_m) [cm/s per daN] (creep velocity under a constant force)
  step              t (uniform, from 0, horizon 12/|Re p| rounded up to 1/2/5 x 10^k, 1000 steps), and the
                    responses to a flow step of Q0 = 50 cm^3/s: z [cm], v [cm/s], a [cm/s^2] =
                    Q0 * control.step_response(tf_*_Q, T=t).outputs (exact ZOH, matrix exponential)
  step_F            z [cm] for a resisting-force step F0 = 20 daN with Q = 0:
                    F0 * control.step_response(tf_z_F, T=t).outputs
  step_info_v       control.step_info(v, T=t, yfinal=Q0*dcgain_v_Q) (10-90 %, 2 %, index based)
  bode_z_Q          w (300 log-spaced, 1e-1..1e3 rad/s), |G|, 20log10|G|, phase [deg]
                    (refutil.bode: python-control unwrap + bode_plot starting rule, integrator at -90)
  resonance_v_Q     refutil.resonance of v/Q (null when |v/Q| is monotone)

Run:  python3 tests/reference/gen_lpm_fixtures.py
"""

import math
import os
import sys as _sys

import control
import numpy as np
import sympy as sp

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refutil  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "lpm.json")

Q0 = 50.0   # flow step [cm^3/s]
F0 = 20.0   # resisting-force step [daN]

BASE = dict(A=60.0, V=500.0, m=0.1, b_m=1.3, a_m=0.45, chi=1.4)
# name, parameter overrides of BASE; p is always given
SETS = [
    ("base_p1", dict(p=1.0)),
    ("base_p6", dict(p=6.0)),
    ("table1_A70_p6", dict(A=70.0, p=6.0)),
    ("table1_A80_p6", dict(A=80.0, p=6.0)),
    ("table1_V700_p6", dict(V=700.0, p=6.0)),
    ("table1_V1000_p6", dict(V=1000.0, p=6.0)),
    ("table1_m0p35_p6", dict(m=0.35, p=6.0)),
    ("table1_m0p6_p6", dict(m=0.6, p=6.0)),
    ("mid_range_p6", dict(A=70.0, V=700.0, m=0.3, b_m=1.0, a_m=0.3, p=6.0)),
    ("heavy_large_p1", dict(A=50.0, V=1000.0, m=0.6, b_m=0.8, a_m=0.2, p=1.0)),
    ("light_stiff_p6", dict(A=80.0, V=500.0, m=0.1, b_m=1.8, a_m=0.7, p=6.0)),
]


def derive_tfs():
    """Eliminate dp from the two Laplace-domain equations with sympy; returns the coefficient
    lists (as sympy expressions of the parameters) of z/Q (F = 0) and z/F (Q = 0), and checks them
    against the closed forms in the module docstring."""
    s, A, m, b, a, c = sp.symbols("s A m b_m a_m c", positive=True)
    Z, P, Qs, Fs = sp.symbols("Z P Q F")
    load = sp.Eq(m * s ** 2 * Z + b * s * Z + Fs, A * P)
    chamber = sp.Eq(Qs, A * s * Z + a * P + c * s * P)
    sol = sp.solve([load, chamber], [Z, P], dict=True)[0]
    z_q = sp.simplify(sp.diff(sol[Z], Qs))
    z_f = sp.simplify(sp.diff(sol[Z], Fs))
    quad = c * m * s ** 2 + (c * b + m * a) * s + (A ** 2 + a * b)
    assert sp.simplify(z_q - A / (s * quad)) == 0
    assert sp.simplify(z_f + (c * s + a) / (s * quad)) == 0

    def coeffs(expr):
        num, den = sp.fraction(sp.together(expr))
        num_p, den_p = sp.Poly(sp.expand(num), s), sp.Poly(sp.expand(den), s)
        lead = den_p.LC()
        return ([sp.simplify(k / lead) for k in num_p.all_coeffs()],
                [sp.simplify(k / lead) for k in den_p.all_coeffs()])

    syms = (A, m, b, a, c)
    f_zq = sp.lambdify(syms, coeffs(z_q))
    f_zf = sp.lambdify(syms, coeffs(z_f))
    return f_zq, f_zf, {"z_Q": str(z_q), "z_F": str(z_f)}


def build(name, over, f_zq, f_zf):
    p = dict(BASE, **over)
    A, V, m, b_m, a_m, chi, pr = p["A"], p["V"], p["m"], p["b_m"], p["a_m"], p["chi"], p["p"]
    c = V / (chi * pr)
    quad = [c * m, c * b_m + m * a_m, A ** 2 + a_m * b_m]
    z_q = control.tf([A], quad + [0.0])
    v_q = control.tf([A], quad)
    a_q = control.tf([A, 0.0], quad)
    z_f = control.tf([-c, -a_m], quad + [0.0])
    # sympy-derived coefficients (monic) must equal the hand forms (monic), rel 1e-12
    for f, g in ((f_zq, z_q), (f_zf, z_f)):
        num_s, den_s = f(A, m, b_m, a_m, c)
        lead = g.den[0][0][0]
        num_h = np.trim_zeros(np.asarray(g.num[0][0], float) / lead, "f")
        den_h = np.asarray(g.den[0][0], float) / lead
        assert np.allclose(np.asarray(num_s, float), num_h, rtol=1e-12, atol=0), name
        assert np.allclose(np.asarray(den_s, float), den_h, rtol=1e-12, atol=0), name

    wn = math.sqrt(quad[2] / quad[0])
    zeta = quad[1] / (2 * quad[0] * wn)
    poles = np.asarray(control.poles(z_q), complex)
    sigma = min(abs(x.real) for x in poles if abs(x) > 1e-9)
    t_end = refutil.nice_ceil(12.0 / sigma)
    t = np.arange(1001) * (t_end / 1000)
    z = Q0 * np.asarray(control.step_response(z_q, T=t).outputs)
    v = Q0 * np.asarray(control.step_response(v_q, T=t).outputs)
    acc = Q0 * np.asarray(control.step_response(a_q, T=t).outputs)
    zf = F0 * np.asarray(control.step_response(z_f, T=t).outputs)
    dc_v = float(control.dcgain(v_q))
    w = np.logspace(-1, 3, 300)

    # self-checks
    assert abs(v[-1] - Q0 * dc_v) < 1e-4 * abs(Q0 * dc_v), name          # settled velocity
    assert abs(acc[-1]) < 1e-3 * np.max(np.abs(acc)), name                # acceleration -> 0
    dt = t[1] - t[0]
    dz = np.gradient(z, dt)                                                # central differences
    assert np.max(np.abs(dz[1:-1] - v[1:-1])) < 1e-2 * np.max(np.abs(v)), name
    rate_f = -a_m / (A ** 2 + a_m * b_m)
    # final slope of the force response = creep velocity F0*rate_f, to within what is left of the
    # transient at the horizon (e^-12 of the largest velocity)
    vf = np.diff(zf) / dt
    assert abs(vf[-1] - F0 * rate_f) < 2e-4 * np.max(np.abs(vf)), name
    bz = refutil.bode(z_q, w)
    assert abs(bz["phase_deg"][0] + 90) < 5, name

    info = refutil.step_info(v, t, Q0 * dc_v)
    return {
        "name": name,
        "params": dict(p, c=c),
        "tf_z_Q": {"num": [A], "den": quad + [0.0]},
        "tf_v_Q": {"num": [A], "den": quad},
        "tf_a_Q": {"num": [A, 0.0], "den": quad},
        "tf_z_F": {"num": [-c, -a_m], "den": quad + [0.0]},
        "poles": refutil.complex_pairs(poles),
        "wn": wn, "zeta": zeta,
        "zeros_z_F": refutil.complex_pairs(control.zeros(z_f)),
        "dcgain_v_Q": dc_v,
        "dcgain_z_F_rate": rate_f,
        "step": {"Q0": Q0, "t": t, "z": z, "v": v, "a": acc},
        "step_F": {"F0": F0, "t": t, "z": zf},
        "step_info_v": info,
        "bode_z_Q": bz,
        "resonance_v_Q": refutil.resonance(v_q, w[0], w[-1]),
    }


def main():
    f_zq, f_zf, exprs = derive_tfs()
    sets = [build(n, o, f_zq, f_zf) for n, o in SETS]
    data = {
        "generator": "tests/reference/gen_lpm_fixtures.py",
        "versions": dict(refutil.versions(), sympy=sp.__version__),
        "units": {"A": "cm^2", "V": "cm^3", "m": "daN s^2/cm", "b_m": "daN s/cm",
                  "a_m": "cm^5/(daN s)", "chi": "1", "p": "daN/cm^2", "c": "cm^5/daN",
                  "Q": "cm^3/s", "F": "daN", "z": "cm", "v": "cm/s", "a": "cm/s^2", "t": "s",
                  "w": "rad/s", "phase": "deg"},
        "sympy_derivation": exprs,
        "sets": sets,
    }
    size = refutil.write_json(OUT, data)
    print(f"wrote {len(sets)} parameter sets, {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
