"""Reference for the study's Table 1 (influence coefficients of the pneumatic motor).

Writes tests/fixtures/table1.json.  Setup (the documented servodyn default for Table 1):
  * model z/Q = A / (s*[c*m*s^2 + (c*b_m + m*a_m)*s + (A^2 + a_m*b_m)]), c = V/(chi*p),
    base A = 60 cm^2, V = 500 cm^3, m = 0.1 daN s^2/cm, b_m = 1.3 daN s/cm, a_m = 0.45
    cm^5/(daN s), chi = 1.4, p = 6 daN/cm^2; input: a flow step of Q = 50 cm^3/s;
  * sweeps (the study's): A 60 -> 70 -> 80, V 500 -> 700 -> 1000, m 0.1 -> 0.35 -> 0.6,
    one at a time, the others at the base;
  * figures:
      t_r   time after which the velocity stays within +-5 % of its steady state
            (dense scipy.signal.step on 400 001 samples over 7/|Re p| of the slowest
            non-integrating pole, last exit interpolated linearly);
      a_max largest |acceleration| of the same step (v/Q*s, on the same grid, refined with
            scipy.optimize.minimize_scalar around the grid maximum);
      nu_r  frequency of the resonance peak of |v/Q (j w)| (scipy.optimize.minimize_scalar,
            bounded, on ln w around the dense-grid maximum);
      nu_c  phase-crossover frequency of z/Q (angle = -180 deg; scipy.optimize.brentq on
            Im G(j w) = 0);
  * R_PCF = (PCF_i - PCF_f)/PCF_i, R_PCD = (PCD_i - PCD_f)/PCD_i, C = R_PCD/R_PCF (study eq. 4-5)
    for first -> last of each sweep.
Only numpy and scipy are used (no servodyn code).
"""

import math
import os

import numpy as np
import scipy.optimize
import scipy.signal

from refutil import versions, write_json

BASE = {"A": 60.0, "V": 500.0, "m": 0.1, "b_m": 1.3, "a_m": 0.45, "chi": 1.4, "p": 6.0}
Q0 = 50.0
SWEEPS = {"A": [60.0, 70.0, 80.0], "V": [500.0, 700.0, 1000.0], "m": [0.1, 0.35, 0.6]}
BAND = 0.05


def bracket(p):
    c = p["V"] / (p["chi"] * p["p"])
    return [c * p["m"], c * p["b_m"] + p["m"] * p["a_m"], p["A"] ** 2 + p["a_m"] * p["b_m"]]


def figures(p):
    a2, a1, a0 = bracket(p)
    A = p["A"]
    v_num, den = [A], [a2, a1, a0]  # v/Q
    a_num = [A, 0.0]  # a/Q = s * v/Q
    poles = np.roots(den)
    horizon = 7.0 / np.min(np.abs(poles.real))
    t = np.linspace(0.0, horizon, 400001)
    _, v = scipy.signal.step((v_num, den), T=t)
    _, acc = scipy.signal.step((a_num, den), T=t)
    v, acc = Q0 * v, Q0 * acc
    v_inf = Q0 * A / a0
    outside = np.nonzero(np.abs(v - v_inf) > BAND * abs(v_inf))[0]
    k = outside[-1]
    edge = v_inf + BAND * v_inf if v[k] > v_inf else v_inf - BAND * v_inf
    t_r = t[k] + (edge - v[k]) / (v[k + 1] - v[k]) * (t[k + 1] - t[k])
    # a_max: analytic acceleration of the step, a(t) = Q0 * impulse of v/Q, refined.
    i = int(np.argmax(np.abs(acc)))
    sysv = scipy.signal.lti(v_num, den)

    def neg_abs_acc(tt):
        return -abs(Q0 * scipy.signal.impulse(sysv, T=[0.0, tt])[1][-1])

    lo, hi = t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)]
    res = scipy.optimize.minimize_scalar(neg_abs_acc, bounds=(lo, hi), method="bounded",
                                         options={"xatol": 1e-12})
    a_max = max(-res.fun, float(np.max(np.abs(acc))))
    # nu_r: resonance of |v/Q(jw)|.
    def mag(lw):
        s = 1j * math.exp(lw)
        return abs(A / (a2 * s * s + a1 * s + a0))

    wn = math.sqrt(a0 / a2)
    lws = np.linspace(math.log(wn) - 5, math.log(wn) + 5, 20001)
    mags = np.array([mag(x) for x in lws])
    j = int(np.argmax(mags))
    nu_r = None
    if 0 < j < len(lws) - 1:
        r = scipy.optimize.minimize_scalar(lambda x: -mag(x), bounds=(lws[j - 1], lws[j + 1]),
                                           method="bounded", options={"xatol": 1e-12})
        nu_r = math.exp(r.x)
    # nu_c: Im z/Q(jw) = 0 with Re < 0.
    def im_g(w):
        s = 1j * w
        return (A / (s * (a2 * s * s + a1 * s + a0))).imag

    nu_c = scipy.optimize.brentq(im_g, 0.1 * wn, 10 * wn, xtol=1e-14, rtol=1e-14)
    return {"t_r": t_r, "a_max": a_max, "nu_r": nu_r, "nu_c": nu_c}


def main():
    rows = []
    for key, values in SWEEPS.items():
        figs = []
        for v in values:
            p = dict(BASE)
            p[key] = v
            figs.append(figures(p))
        r_pcf = (values[0] - values[-1]) / values[0]
        r_pcd = {f: (figs[0][f] - figs[-1][f]) / figs[0][f] for f in figs[0]}
        rows.append({"key": key, "values": values, "figures": figs, "r_pcf": r_pcf,
                     "r_pcd": r_pcd, "c": {f: r_pcd[f] / r_pcf for f in r_pcd}})
    out = {"generator": "tests/reference/gen_table1_fixtures.py", "versions": versions(),
           "base": BASE, "Q0": Q0, "band": BAND, "rows": rows}
    here = os.path.dirname(os.path.abspath(__file__))
    write_json(os.path.join(here, "..", "fixtures", "table1.json"), out)


if __name__ == "__main__":
    main()
