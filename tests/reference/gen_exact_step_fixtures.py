"""Exact step figures of seeded random systems -> tests/fixtures/exact_step.json.

The systems (``systems()``, seed 12): 240 SISO systems of order 1-12, a cascade of first- and
second-order sections so the state-space matrices are well scaled and written exactly as the core
reads them (``{"ss": {"a", "b", "c", "d"}}``). Poles: the slowest at w0 = 10^U(-1, 1) rad/s, the
fastest at w0*S with a time-scale spread S = 10^U(0, 6); complex pairs with damping
zeta = 10^U(-2, 0) (down to 0.01). Zeros: none up to as many as poles (biproper, D != 0, about one
system in five); real or complex zeros within 1.5 decades below to 1 decade above the poles of their
section (large overshoot), draws with max |G(jw)| > 1000 drawn again;
a quarter of them in the right half-plane (non-minimum phase: undershoot), and complex pairs.
Each section has DC gain 1, the whole system DC gain +-1.

The reference (independent of the core's algorithm): the step response and its derivatives at any
instant from ``scipy.linalg.expm`` of the augmented matrix [[A, B], [0, 0]]*t (y = C x + D,
y' = C e^{At} B, y'' = C A e^{At} B, y''' = C A^2 e^{At} B); the horizon from the modal bound
|y - y_inf| <= sum_i |r_i| e^{Re p_i t} (eigen-decomposition, scipy.linalg.eig) below 1e-6 of the
narrowest band; the modal expansion (eigen-decomposition) instead where it agrees with the exponential to 1e-12
at 40 instants; bracketing on 30 000 uniform instants plus 3 000 per decade from 1e-4/max|p|
(exact propagation by e^{M dt}); every crossing
(y = level) and extremum (y' = 0) refined by ``scipy.optimize.brentq`` (rtol 4 eps). Definitions
are python-control's ``step_info`` ones read on the exact response (see docs/analysis.md).
Figures whose value is ill-posed at the 1e-9 level (an extremum within 1e-9 of the level or band
edge that decides it; two peaks equal within 1e-9) are written as "ill_posed" with the reason, and
the Rust test skips only those.

python-control's ``step_info`` on its default grid (``control.step_response``) is written next to
the exact values for the comparison table in docs/analysis.md.
"""

import json
import math
import os

# One BLAS thread: the matrices are tiny, and threads contend (expm 100x slower otherwise).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import control  # noqa: E402 - after the thread settings
import numpy as np  # noqa: E402
import scipy.linalg as la  # noqa: E402
import scipy.optimize as so  # noqa: E402

from refutil import clean, versions  # noqa: E402

SEED = 12
COUNT = int(os.environ.get("COUNT", 240))
EPS = np.finfo(float).eps
GRID = 30_000
CASES = [  # (name, settling band, rise low, rise high)
    ("default", 0.02, 0.1, 0.9),
    ("wide", 0.05, 0.05, 0.95),
]
OUT = os.environ.get("OUT", os.path.join(os.path.dirname(__file__), "..", "fixtures", "exact_step.json"))


def section(poles, zeros):
    """(A, B, C, D) of prod(s - z)/prod(s - p), scaled to DC gain 1, well-scaled states."""
    den = np.real(np.poly(poles))
    num = np.real(np.poly(zeros)) if len(zeros) else np.array([1.0])
    num = num * den[-1] / num[-1]
    num = np.concatenate([np.zeros(len(den) - len(num)), num])
    d = num[0]
    if len(poles) == 1:
        a0 = den[1]
        return (np.array([[-a0]]), np.array([1.0]), np.array([num[1] - d * a0]), d)
    a1, a0 = den[1], den[2]
    w = math.sqrt(a0)
    # Companion form under the similarity diag(1/w, 1): entries of the size of w, not w^2.
    A = np.array([[0.0, w], [-a0 / w, -a1]])
    C = np.array([(num[2] - d * a0) / w, num[1] - d * a1])
    return (A, np.array([0.0, 1.0]), C, d)


def series(s1, s2):
    """s1 then s2."""
    A1, B1, C1, D1 = s1
    A2, B2, C2, D2 = s2
    n1, n2 = len(B1), len(B2)
    A = np.zeros((n1 + n2, n1 + n2))
    A[:n1, :n1] = A1
    A[n1:, :n1] = np.outer(B2, C1)
    A[n1:, n1:] = A2
    return (A, np.concatenate([B1, B2 * D1]), np.concatenate([D2 * C1, C2]), D2 * D1)


def random_system(rng, k):
    n = int(rng.integers(1, 13))
    w0 = 10 ** rng.uniform(-1, 1)
    spread = 10 ** rng.uniform(0, 6)
    sections = []
    left = n
    while left > 0:
        pair = left >= 2 and rng.uniform() < 0.6
        first, last = not sections, left <= (2 if pair else 1)
        u = 0.0 if first else (1.0 if last and n > 1 else rng.uniform())
        w = w0 * spread**u
        if pair:
            z = 10 ** rng.uniform(-2, 0)
            wd = w * math.sqrt(1 - z * z)
            sections.append([[complex(-z * w, wd), complex(-z * w, -wd)], []])
        else:
            sections.append([[complex(-w, 0)], []])
        left -= 2 if pair else 1
    biproper = rng.uniform() < 0.2
    m = n if biproper else int(rng.integers(0, n))
    placed = 0
    while placed < m:
        pair_room = [s for s in sections if len(s[0]) - len(s[1]) >= 2]
        pair = m - placed >= 2 and pair_room and rng.uniform() < 0.2
        room = pair_room if pair else [s for s in sections if len(s[0]) > len(s[1])]
        host = room[int(rng.integers(0, len(room)))]
        # Relative to its own section's poles: up to 1.5 decades slower (overshoot) or faster.
        w = abs(host[0][0]) * 10 ** rng.uniform(-1.5, 1)
        if pair:
            z = rng.uniform(0.05, 1)
            wd = w * math.sqrt(1 - z * z)
            group = [complex(-z * w, wd), complex(-z * w, -wd)]
        else:
            group = [complex((1.0 if rng.uniform() < 0.25 else -1.0) * w, 0)]
        host[1].extend(group)
        placed += len(group)
    sys = None
    for poles, zs in sections:
        s = section(poles, zs)
        sys = s if sys is None else series(sys, s)
    A, B, C, D = sys
    sign = -1.0 if rng.uniform() < 0.2 else 1.0
    return {
        "name": f"random_{k:03d}",
        "order": n,
        "zeros": m,
        "spread": spread,
        "a": A.tolist(),
        "b": B.tolist(),
        "c": (sign * C).tolist(),
        "d": sign * D,
    }


def peak_gain(s):
    """max |G(jw)| over 2000 log-spaced frequencies around the poles."""
    A, B, C, D = (np.array(s[k]) for k in "abcd")
    p = np.abs(np.linalg.eigvals(A))
    w = np.geomspace(p.min() / 100, p.max() * 100, 2000)
    n = len(B)
    return max(abs(C @ np.linalg.solve(1j * wi * np.eye(n) - A, B) + D) for wi in w)


def systems():
    """COUNT systems; a draw whose |G(jw)| exceeds 1000 somewhere is drawn again (products of
    many slow zeros give transients of 1e12 around a steady state of 1: no figure is
    meaningful to 1e-9 there)."""
    rng = np.random.default_rng(SEED)
    out = []
    while len(out) < COUNT:
        s = random_system(rng, len(out))
        if peak_gain(s) <= 1e3:
            out.append(s)
    return out


class Response:
    """The response y and its time derivatives dy, ddy, dddy at one instant t, read from
    ``self.at(t)`` (their values at the instants ``t``, in that order)."""

    def y(self, t):
        return float(self.at(t)[0][0])

    def dy(self, t):
        return float(self.at(t)[1][0])

    def ddy(self, t):
        return float(self.at(t)[2][0])

    def dddy(self, t):
        return float(self.at(t)[3][0])


class Exact(Response):
    """y and its first three derivatives of the unit step response at any t. States are
    propagated exactly, z_{k+1} = expm(M dt) z_k with z = [x; 1] and M = [[A, B], [0, 0]]
    (A balanced by scipy.linalg.matrix_balance), on a piecewise-uniform grid (:func:`pieces`);
    between samples z(t) = expm(M (t - t_k)) z_k. (One expm(M t) at a large t is not accurate
    for stiff systems: scaling and squaring of a norm of 1e7 loses digits.) The derivative
    w = x' = e^{At} B is propagated too, w_{k+1} = expm(A dt) w_k, and the derivatives of y are
    read on it: formed as A x + B it cancels to eps*|A|*|x|, far above a late x' (stiff systems)."""

    def __init__(self, A, B, C, D, t_min, T):
        As, (sc, _) = la.matrix_balance(A, permute=False, separate=True)
        self.A, self.B, self.C, self.D = As, B / sc, C * sc, D
        n = len(B)
        self.n = n
        self.M = np.zeros((n + 1, n + 1))
        self.M[:n, :n] = self.A
        self.M[:n, n] = self.B
        ts, zs, ws = [np.array([0.0])], [np.eye(n + 1)[:, n][None, :]], [self.B[None, :]]
        z, w = zs[0][0], ws[0][0]
        for t0, t1, m in pieces(t_min, T):
            step = la.expm(self.M * ((t1 - t0) / m))
            flow = step[:n, :n]
            Z, W = np.empty((m, n + 1)), np.empty((m, n))
            for k in range(m):
                z, w = step @ z, flow @ w
                Z[k], W[k] = z, w
            ts.append(t0 + (t1 - t0) / m * np.arange(1, m + 1))
            zs.append(Z)
            ws.append(W)
        self.t = np.concatenate(ts)
        self.Z = np.concatenate(zs)
        self.W = np.concatenate(ws)
        self.ca = self.C @ self.A

    def outputs(self, Z, W):
        x = Z[:, : self.n]
        return (x @ self.C + self.D, W @ self.C, W @ self.ca, W @ (self.ca @ self.A))

    def grid(self):
        return (self.t,) + self.outputs(self.Z, self.W)

    def at(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        k = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 1)
        E = [la.expm(self.M * (ti - self.t[j])) for ti, j in zip(t, k)]
        Z = np.array([e @ self.Z[j] for e, j in zip(E, k)])
        W = np.array([e[: self.n, : self.n] @ self.W[j] for e, j in zip(E, k)])
        return self.outputs(Z, W)


class Modal(Response):
    """The same closed form by the eigen-decomposition A = V diag(p) V^-1 (scipy.linalg.eig):
    y = y_inf + sum_i r_i e^{p_i t}; used only where it agrees with :class:`Exact` to 1e-12."""

    def __init__(self, A, B, C, y_inf):
        p, vl, vr = la.eig(A, left=True, right=True)
        e0 = np.linalg.solve(A, B)
        r = (C @ vr) * (vl.conj().T @ e0) / np.einsum("ij,ij->j", vl.conj(), vr)
        self.p, self.y_inf = p, y_inf
        self.w = [r * p**j for j in range(4)]

    def at(self, t):
        E = np.exp(np.outer(np.atleast_1d(t), self.p))
        return tuple(np.real(E @ w) + (self.y_inf if j == 0 else 0.0)
                     for j, w in enumerate(self.w))


def pieces(t_min, T):
    """(start, end, steps) of a piecewise-uniform grid from 0: one step to t_min, then 3000
    uniform steps per decade (resolution near 0 for fast modes) until that is coarser than
    T/30 000, then uniform steps of T/30 000 to T."""
    out = [(0.0, t_min, 1)]
    a, fine = t_min, T / GRID
    while 10 * a / (GRID // 10) < fine and 10 * a < T:
        out.append((a, 10 * a, GRID // 10))
        a = 10 * a
    out.append((a, T, max(int(math.ceil((T - a) / fine)), 1)))
    return out


def root(f, a, b):
    return so.brentq(f, a, b, xtol=1e-300, rtol=4 * EPS, maxiter=500)


def sign_change_root(f, t, k):
    """Root of f in [t[k], t[k+1]] (widened by one sample each side when the exact f does not
    change sign there: the grid values come from the modal expansion); None when none."""
    for a, b in ((t[k], t[k + 1]), (t[max(k - 1, 0)], t[min(k + 2, len(t) - 1)])):
        fa, fb = f(a), f(b)
        if fa == 0.0:
            return a
        if fb == 0.0:
            return b
        if (fa < 0) != (fb < 0):
            return root(f, a, b)
    return None


def changes(v):
    """Indices k where v changes sign between k and k+1, above the rounding level of v."""
    floor = 1e-11 * np.max(np.abs(v))
    big = np.abs(v) > floor
    idx = np.nonzero(big)[0]
    return [int(idx[i]) for i in range(len(idx) - 1)
            if idx[i + 1] == idx[i] + 1 and (v[idx[i]] < 0) != (v[idx[i + 1]] < 0)]


def horizon(A, B, C, y_inf, band):
    """Smallest T (bisection on log T) with sum_i |r_i| e^{Re p_i T} <= 1e-6 band |y_inf|."""
    p, vl, vr = la.eig(A, left=True, right=True)
    e0 = np.linalg.solve(A, B)
    r = (C @ vr) * (vl.conj().T @ e0) / np.einsum("ij,ij->j", vl.conj(), vr)
    tol = 1e-6 * band * abs(y_inf)

    def bound(t):
        return np.sum(np.abs(r) * np.exp(p.real * t))

    lo, hi = 0.0, 8.0 / np.min(-p.real)
    while bound(hi) > tol:
        lo, hi = hi, 2 * hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if bound(mid) > tol else (lo, mid)
    return hi


def figures(s):
    A, B = np.array(s["a"]), np.array(s["b"])
    C, D = np.array(s["c"]), s["d"]
    y_inf = D - C @ np.linalg.solve(A, B)
    p = np.linalg.eigvals(A)
    T = horizon(A, B, C, y_inf, 0.02)
    ex = Exact(A, B, C, D, 1e-4 / np.max(np.abs(p)), T)
    t, y, dy, ddy, dddy = ex.grid()
    # The modal form where it agrees with the propagation to 1e-12 (much faster to refine on).
    mo = Modal(A, B, C, y_inf)
    every = max(len(t) // 40, 1)
    if all(np.max(np.abs(u - v[::every])) <= 1e-12 * (np.max(np.abs(v)) + 1e-300)
           for u, v in zip(mo.at(t[::every]), (y, dy, ddy, dddy))):
        ex = mo
    y[0] = D  # y(0+)
    sgn = 1.0 if y_inf > 0 else -1.0
    # Interior extrema of y: brackets where y' changes sign, with the sampled estimate; refined
    # (brentq on y') only where a figure may depend on them: a sampled estimate within 5 % of
    # |y_inf| of the deciding value (sampling misses an extremum by far less).
    brackets = [k + 1 for k in changes(dy[1:])]
    est = {k: (y[k] if abs(dy[k]) < abs(dy[k + 1]) else y[k + 1]) for k in brackets}
    refined = {}

    def refine(k):
        if k not in refined:
            te = sign_change_root(ex.dy, t, k)
            refined[k] = None if te is None else (te, ex.y(te))
        return refined[k]

    scale = abs(y_inf)
    out = {"y_inf": y_inf, "horizon": T}

    def first_reach(level):
        """First t with sgn*(y - level) >= 0; (value, ill-posed reason or None)."""
        if sgn * (0.0 - level) >= 0 or sgn * (y[0] - level) >= 0:
            return 0.0, None
        hit = np.nonzero(sgn * (y - level) >= 0)[0]
        k = int(hit[0]) if len(hit) else len(t) - 1
        tb = t[k] if len(hit) else None
        touch = []
        for j in brackets:
            if j >= k:
                break
            if sgn * (est[j] - level) >= -0.05 * scale:
                e = refine(j)
                if e is None:
                    continue
                if abs(e[1] - level) <= 1e-9 * scale:
                    touch.append(e)
                if sgn * (e[1] - level) >= 0:
                    tb = e[0]
                    break
        if tb is None:
            return None, "not reached"
        lo = t[max(np.searchsorted(t, tb, side="left") - 1, 0)]
        lo = max([e[0] for e in refined.values() if e and lo <= e[0] < tb] + [lo])
        ill = "an extremum touches the level" if touch else None
        return root(lambda x: ex.y(x) - level, lo, tb), ill

    def last_exit(band):
        tol = band * scale
        k_out = np.nonzero(np.abs(y - y_inf) > tol)[0]
        k_last = int(k_out[-1]) if len(k_out) else -1
        cand = [(t[k_last], y[k_last])] if k_last >= 0 else []
        touch = False
        for j in brackets:
            if j >= k_last and abs(est[j] - y_inf) >= 0.5 * tol:
                e = refine(j)
                if e is None:
                    continue
                touch |= abs(abs(e[1] - y_inf) - tol) <= 1e-9 * tol
                if abs(e[1] - y_inf) > tol:
                    cand.append(e)
        if not cand:
            return 0.0, None
        tc, yc = max(cand, key=lambda e: e[0])
        edge = y_inf + tol if yc > y_inf else y_inf - tol
        nxt = t[min(np.searchsorted(t, tc, side="right"), len(t) - 1)]
        hi = min([e[0] for e in refined.values() if e and tc < e[0] <= nxt] + [nxt])
        te = root(lambda x: ex.y(x) - edge, tc, hi)
        return te, ("an extremum touches the band edge" if touch else None)

    def extreme(key, with_limit=True):
        """The refined extremum maximising key(y) among y(0+), the extrema and y_inf."""
        best_est = max([key(D), key(y_inf)] + [key(est[k]) for k in brackets])
        cand = [(0.0, D), (math.inf, y_inf)]
        cand += [e for e in (refine(k) for k in brackets
                             if key(est[k]) >= best_est - 0.05 * scale) if e is not None]
        cand.sort(key=lambda c: -key(c[1]))
        ill = None
        if len(cand) > 1 and abs(key(cand[1][1]) - key(cand[0][1])) <= 1e-9 * scale \
                and cand[1][0] != cand[0][0]:
            ill = "two extrema are equal within 1e-9"
        return cand[0], ill

    for name, band, lo, hi in CASES:
        t_lo, ill_lo = first_reach(lo * y_inf)
        t_hi, ill_hi = first_reach(hi * y_inf)
        ts, ill_s = last_exit(band)
        (tp, pk), ill_p = extreme(abs)
        (_, y_os), _ = extreme(lambda v: sgn * v)
        (_, y_us), _ = extreme(lambda v: -sgn * v)
        at_hi = D if t_hi == 0.0 and y[0] * sgn >= hi * abs(y_inf) else hi * y_inf
        late = [k for k in brackets if t[k + 1] >= t_hi]
        tail = [e[1] for e in (refine(k) for k in late
                               if abs(est[k] - y_inf) >= 1e-6 * scale) if e and e[0] >= t_hi]
        out[name] = {
            "rise_time": t_hi - t_lo,
            "rise_time_ill_posed": ill_lo or ill_hi,
            "settling_time": ts,
            "settling_time_ill_posed": ill_s,
            "overshoot": max(0.0, 100 * (sgn * y_os - abs(y_inf)) / abs(y_inf)),
            "undershoot": -100 * y_us / y_inf if sgn * y_us < 0 else 0.0,
            "peak": abs(pk),
            "peak_time": None if math.isinf(tp) else tp,
            "peak_time_ill_posed": ill_p,
            "settling_min": min([y_inf, at_hi] + tail),
            "settling_max": max([y_inf, at_hi] + tail),
        }
    # a_max: sup |y''| over t > 0 when the acceleration is proper (relative degree >= 2).
    if D == 0.0 and abs(C @ B) <= 1e-14 * np.abs(C).sum() * np.abs(B).sum():
        a0 = float(C @ A @ B)  # y''(0+)
        acc_br = [k + 1 for k in changes(dddy[1:])]
        best = max([abs(a0)] + [abs(ddy[k]) for k in acc_br])
        acc = [(0.0, a0)]
        for k in acc_br:
            if max(abs(ddy[k]), abs(ddy[k + 1])) >= 0.8 * best:
                ta = sign_change_root(ex.dddy, t, k)
                if ta is not None:
                    acc.append((ta, ex.ddy(ta)))
        acc.sort(key=lambda c: -abs(c[1]))
        ill = None
        if len(acc) > 1 and abs(abs(acc[1][1]) - abs(acc[0][1])) <= 1e-9 * abs(acc[0][1]):
            ill = "two acceleration peaks are equal within 1e-9"
        out["a_max"] = {"value": abs(acc[0][1]), "time": acc[0][0], "ill_posed": ill}
    # python-control's step_info on its own default grid, for the comparison table.
    ss = control.ss(A, B.reshape(-1, 1), C.reshape(1, -1), [[D]])
    try:
        info = control.step_info(ss)
        out["python_control"] = {k: info[k] for k in ("RiseTime", "SettlingTime", "Overshoot",
                                                      "Peak", "PeakTime")}
    except Exception as e:  # noqa: BLE001 - recorded, not hidden
        out["python_control"] = {"error": str(e)}
    return out


def main():
    cases = []
    for s in systems():
        f = figures(s)
        # Self-checks: the horizon's last value is within the bound; y(0+) = D.
        assert f["default"]["settling_time"] < f["horizon"]
        cases.append({**s, "exact": f})
        print(s["name"], s["order"], f"{s['spread']:.1e}", f["default"]["rise_time"],
              f["default"]["settling_time"], flush=True)
    with open(OUT, "w") as fh:
        json.dump(clean({"versions": versions(), "seed": SEED, "systems": cases}), fh, indent=1)


if __name__ == "__main__":
    main()
