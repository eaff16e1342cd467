"""Exact frequency figures of the exact-step systems -> tests/fixtures/exact_frequency.json.

The systems are those of gen_exact_step_fixtures.py (same seed, same 240 state-space models G),
each taken as a loop L = K*G with a seeded loop gain K = 10^U(-0.5, 1.5) (seed 1212), so that
|L| crosses 1 away from the flat low-frequency plateau |G(0)| = 1 of the step systems.

The reference, independent of the core's algorithm: L(jw) = C (jwI - A)^-1 B K + D K; sign
changes bracketed on 400 log-spaced points per decade over [1e-6 min|p|, 1e6 max|p|] (numpy,
complex LU solve with A balanced by scipy.linalg.matrix_balance) and refined by
scipy.optimize.brentq (xtol 1e-300, rtol 4 eps) on L evaluated with mpmath at 40 digits from the
fixture's matrices (exact binary floats), so the reference carries no rounding of its own; the
resonance's slope d|G|^2/dw = 2 Re(conj(G) dG/dw), dG/dw = -j C (jwI - A)^-2 B, likewise:
- gain crossovers: ln|L| = 0; phase margin (deg) mod(angle L, 360) - 180 there;
- phase crossovers: Im L = 0 with Re L < 0 (w = 0 counts when L(0) < 0); gain margin 1/|L|;
  only where |L| >= 1e-10 max|L| over the grid (the core's floor: 200 dB below the loop's
  largest gain a crossing decides nothing); within a factor 10 of that floor marked ill-posed;
- the selected margins by python-control's rule (smallest |ln GM|, smallest |PM|);
- bandwidth of G: the first frequency with |G| < |G(0)| 10^(-3/20) (python-control's definition);
- resonance of G: the global maximum of |G| on the grid, refined on the root of
  d|G|^2/dw = 2 Re(conj(G) dG/dw); null when the maximum is at an end of the grid.
A figure whose value is ill-conditioned at the 1e-10 level in double precision is marked
"ill_posed" with the reason, and the Rust test skips only those: a crossing whose frequency
moves by more than 1e-12 relative when A, B, C, D are rounded (eps times the componentwise
condition of L, |C||M^-1||A||M^-1 B| + |C M^-1||B| + |C||M^-1 B| + |D| over |L| with
M = jwI - A, over the slope of the crossing function per unit of ln w: what any backward-stable
evaluation in double precision can promise); a resonance whose peak is within 1e-6 of the grid's
ends (a flat top); two candidate margins whose selection keys tie within 1e-9.

python-control's own stability_margins (method 'best', polynomial roots on the transfer
function) and bandwidth are written next to the exact values, for comparison.
"""

import json
import math
import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import control  # noqa: E402
import mpmath as mp  # noqa: E402
import numpy as np  # noqa: E402
import scipy.linalg as la  # noqa: E402
import scipy.optimize as so  # noqa: E402

from gen_exact_step_fixtures import systems  # noqa: E402
from refutil import clean, versions  # noqa: E402

SEED = 1212
EPS = np.finfo(float).eps
PER_DECADE = 400
MOVE_ILL = 1e-12
PHASE_FLOOR = 1e-10
mp.mp.dps = 40
OUT = os.environ.get("OUT", os.path.join(os.path.dirname(__file__), "..", "fixtures",
                                         "exact_frequency.json"))


class Loop:
    """K*G(jw) and its w-derivative at any w: numpy for the bracketing grid (balanced A, complex
    LU solve), mpmath at 40 digits on the raw matrices for every refined value."""

    def __init__(self, s, k):
        A = np.array(s["a"])
        As, (sc, _) = la.matrix_balance(A, permute=False, separate=True)
        self.A, self.B = As, np.array(s["b"]) / sc
        self.C, self.D, self.k = np.array(s["c"]) * sc, s["d"], k
        self.I = np.eye(len(self.B))
        self.raw = [np.array(s[x]) for x in "abc"]
        self.mA = mp.matrix(s["a"])
        self.mB = mp.matrix(s["b"])
        self.mC = mp.matrix([s["c"]])
        self.mk = mp.mpf(k)

    def grid_g(self, w):
        """G(jw) (without K) in double precision, for the bracketing grid."""
        return complex(self.C @ np.linalg.solve(1j * w * self.I - self.A, self.B) + self.D)

    def mp_g(self, w):
        """(G(jw), dG/dw) at 40 digits."""
        n = self.mA.rows
        m = mp.mpc(0, w) * mp.eye(n) - self.mA
        x = mp.lu_solve(m, self.mB)
        y = mp.lu_solve(m, x)
        return (self.mC * x)[0] + self.D, -1j * (self.mC * y)[0]

    def g(self, w):
        return complex(self.mp_g(w)[0])

    def dg(self, w):
        return complex(self.mp_g(w)[1])

    def l(self, w):
        return self.k * self.g(w)

    def move(self, w, lnmag_slope):
        """Relative frequency change of a crossing at w when the data are rounded: eps times L's
        componentwise condition over the slope (per unit of ln w) of a crossing function whose
        error is that relative error of L."""
        A, B, C = self.raw
        m = 1j * w * np.eye(len(B)) - A
        mi = np.linalg.inv(m)
        xb = mi @ B
        size = (np.abs(C) @ np.abs(mi) @ np.abs(A) @ np.abs(xb) + np.abs(C @ mi) @ np.abs(B)
                + np.abs(C) @ np.abs(xb) + abs(self.D))
        cond = size / abs(self.grid_g(w))
        return EPS * cond / max(abs(lnmag_slope), 1e-300)


def root(f, a, b):
    return so.brentq(f, a, b, xtol=1e-300, rtol=4 * EPS, maxiter=500)


def sign_roots(f, w, v):
    """Roots of f inside every grid interval where the sampled v (double precision) changes
    sign and f (40 digits) confirms it; a sign change of v that f does not show is rounding."""
    out = []
    for i in range(len(w) - 1):
        if v[i] != 0.0 and v[i + 1] != 0.0 and (v[i] < 0) != (v[i + 1] < 0):
            fa, fb = f(w[i]), f(w[i + 1])
            if fa != 0.0 and fb != 0.0 and (fa < 0) != (fb < 0):
                out.append(root(f, w[i], w[i + 1]))
    return out


def slope(f, w):
    """d f / d ln w at w (central difference, relative step 1e-6)."""
    h = 1e-6
    return (f(w * (1 + h)) - f(w * (1 - h))) / (2 * h)


def figures(s, k):
    L = Loop(s, k)
    p = np.abs(np.linalg.eigvals(np.array(s["a"])))
    w = np.geomspace(1e-6 * p.min(), 1e6 * p.max(),
                     int(math.ceil(math.log10(1e12 * p.max() / p.min()) * PER_DECADE)) + 1)
    g = np.array([L.grid_g(wi) for wi in w])
    lmag = np.log(np.abs(k * g))

    def lnmag(x):
        return math.log(abs(L.l(x)))

    def imag(x):
        return L.l(x).imag

    gains = []
    for wc in sign_roots(lnmag, w, lmag):
        pm = math.degrees(np.angle(L.l(wc))) % 360.0 - 180.0
        ill = ("ill-conditioned in double precision"
               if L.move(wc, slope(lnmag, wc)) > MOVE_ILL else None)
        gains.append({"frequency": wc, "margin": pm, "ill_posed": ill})
    phases = []
    g0 = k * (s["d"] - np.array(s["c"]) @ np.linalg.solve(np.array(s["a"]), np.array(s["b"])))
    if g0 < 0:
        phases.append({"frequency": 0.0, "margin": 1.0 / abs(g0), "ill_posed": None})
    floor = PHASE_FLOOR * np.max(np.abs(k * g))
    for wp in sign_roots(imag, w, (k * g).imag):
        lp = L.l(wp)
        if lp.real < 0 and abs(lp) >= 0.1 * floor:
            ill = ("ill-conditioned in double precision"
                   if L.move(wp, slope(imag, wp) / abs(lp)) > MOVE_ILL else None)
            if abs(lp) < 10 * floor:
                ill = "within a factor 10 of the phase-crossing floor"
            phases.append({"frequency": wp, "margin": 1.0 / abs(lp), "ill_posed": ill})

    def pick(items, key):
        if not items:
            return None
        ranked = sorted(items, key=key)
        best = dict(ranked[0])
        if len(ranked) > 1 and abs(key(ranked[1]) - key(ranked[0])) <= 1e-9:
            best["ill_posed"] = "two crossings tie in python-control's selection"
        return best

    out = {
        "k": k,
        "gain_crossings": gains,
        "phase_crossings": phases,
        "phase_margin": pick(gains, lambda c: abs(c["margin"])),
        "gain_margin": pick(phases, lambda c: abs(math.log(c["margin"]))),
    }
    # Bandwidth of G: the first grid point below the level, refined with its predecessor.
    level = abs(g0 / k) * 10 ** (-3 / 20)
    below = np.nonzero(np.abs(g) < level)[0]
    bw = None
    if len(below) and below[0] > 0:
        i = int(below[0])
        f = (lambda x: abs(L.g(x)) - level)
        wb = root(f, w[i - 1], w[i])
        bw = {"frequency": wb,
              "ill_posed": ("ill-conditioned in double precision"
                            if L.move(wb, slope(f, wb) / level) > MOVE_ILL else None)}
    out["bandwidth"] = bw
    # Resonance of G.
    mag = np.abs(g)
    i = int(np.argmax(mag))
    res = None
    if 0 < i < len(w) - 1:
        def sl(x):
            return (np.conj(L.g(x)) * L.dg(x)).real
        a, b = w[i - 1], w[i + 1]
        if sl(a) > 0 > sl(b):
            wr = root(sl, a, b)
            pk = abs(L.g(wr))
            flat = pk <= (1 + 1e-6) * max(mag[0], mag[-1])
            res = {"frequency": wr, "peak": pk, "dc_gain": abs(g0 / k),
                   "ill_posed": "flat top" if flat else None}
    out["resonance"] = res
    # python-control on the transfer function (polynomial roots), for comparison.
    ss = control.ss(np.array(s["a"]), np.array(s["b"]).reshape(-1, 1),
                    (k * np.array(s["c"])).reshape(1, -1), [[k * s["d"]]])
    gm, pm, _, wpc, wgc, _ = control.stability_margins(ss)
    out["python_control"] = {"gain_margin": gm, "phase_margin": pm, "phase_crossover": wpc,
                             "gain_crossover": wgc}
    return out


def main():
    rng = np.random.default_rng(SEED)
    cases = []
    for s in systems():
        k = float(10 ** rng.uniform(-0.5, 1.5))
        f = figures(s, k)
        cases.append({"name": s["name"], "a": s["a"], "b": s["b"], "c": s["c"], "d": s["d"],
                      "exact": f})
        print(s["name"], len(f["gain_crossings"]), len(f["phase_crossings"]),
              f["bandwidth"] and f["bandwidth"]["frequency"],
              f["resonance"] and f["resonance"]["frequency"], flush=True)
    with open(OUT, "w") as fh:
        json.dump(clean({"versions": versions(), "seed": SEED, "systems": cases}), fh, indent=1)


if __name__ == "__main__":
    main()
