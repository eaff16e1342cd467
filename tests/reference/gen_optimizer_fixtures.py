#!/usr/bin/env python3
"""Reference results for servodyn's generic optimisers (crate/src/optimize/).

Regenerate with `python3 tests/reference/gen_optimizer_fixtures.py` from the repository root;
it writes tests/fixtures/optimizer.json. Needs numpy and scipy (versions are recorded in the file).

Problems and what they check:
- Nelder–Mead (`scipy.optimize.minimize(method='Nelder-Mead')`, Lagarias coefficients, scipy's
  initial simplex, bounds by clipping): Rosenbrock 2-D and 4-D, a quadratic whose unconstrained
  optimum lies outside its box (one bound active at the optimum), Himmelblau from a stated start,
  and Rosenbrock 2-D in a box that cuts off (1, 1) with scipy's default tolerances.
- A constrained problem (x + y <= 4) solved by SLSQP, the reference for the constrained
  Nelder–Mead (adaptive exact penalty) — the same optimum, reached by another method.
- Least squares (`scipy.optimize.least_squares(method='trf')`, '2-point' Jacobian, default
  ftol = xtol = gtol = 1e-8, and again with 1e-15 for a fully converged optimum): an
  exponential-decay fit and a damped-sine (PT2 step) fit on synthetic noisy data from a fixed
  seed (the data are written into the fixture), the PT2 fit once with loose bounds and once with
  the damping bound active.
  Standard errors: sqrt(diag((J^T J)^-1) * s^2), s^2 = ||r||^2 / (m - n), J = res.jac at the
  optimum, (J^T J)^-1 through the SVD of J — the same definition the Rust code documents.
"""

import json
import pathlib

import numpy as np
import scipy
from scipy.optimize import least_squares, minimize

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fixtures" / "optimizer.json"


def rosenbrock(x):
    x = np.asarray(x)
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


def shifted_quadratic(x):
    # Unconstrained optimum (3, 0.5) lies outside the box [0, 2] x [0, 2]: optimum (2, 0.5).
    return float((x[0] - 3.0) ** 2 + (x[1] - 0.5) ** 2 + 0.5 * (x[0] - 3.0) * (x[1] - 0.5))


def himmelblau(x):
    return float((x[0] ** 2 + x[1] - 11.0) ** 2 + (x[0] + x[1] ** 2 - 7.0) ** 2)


OBJECTIVES = {
    "rosenbrock": rosenbrock,
    "shifted_quadratic": shifted_quadratic,
    "himmelblau": himmelblau,
}


def nelder_mead_case(name, objective, x0, bounds, xatol, fatol, maxiter):
    kw = {}
    if bounds is not None:
        kw["bounds"] = list(zip(bounds[0], bounds[1]))
    res = minimize(
        OBJECTIVES[objective],
        np.array(x0, dtype=float),
        method="Nelder-Mead",
        options={"xatol": xatol, "fatol": fatol, "maxiter": maxiter, "maxfev": maxiter},
        **kw,
    )
    assert res.success, (name, res.message)
    return {
        "name": name,
        "objective": objective,
        "x0": list(x0),
        "lower": None if bounds is None else bounds[0],
        "upper": None if bounds is None else bounds[1],
        "xatol": xatol,
        "fatol": fatol,
        "max_iterations": maxiter,
        "x": res.x.tolist(),
        "fun": float(res.fun),
        "nit": int(res.nit),
        "nfev": int(res.nfev),
    }


def constrained_case():
    # minimise (x-3)^2 + (y-2)^2 subject to x + y - 4 <= 0, 0 <= x, y <= 5: optimum (2.5, 1.5).
    x0 = [0.5, 0.5]
    res = minimize(
        lambda x: (x[0] - 3.0) ** 2 + (x[1] - 2.0) ** 2,
        np.array(x0),
        method="SLSQP",
        bounds=[(0.0, 5.0), (0.0, 5.0)],
        constraints=[{"type": "ineq", "fun": lambda x: 4.0 - x[0] - x[1]}],
        options={"ftol": 1e-12},
    )
    assert res.success, res.message
    return {
        "name": "disc_below_line",
        "x0": x0,
        "lower": [0.0, 0.0],
        "upper": [5.0, 5.0],
        "x": res.x.tolist(),
        "fun": float(res.fun),
        "method": "SLSQP",
    }


def exp_decay(p, t):
    a, tau, c = p
    return a * np.exp(-t / tau) + c


def pt2_step(p, t):
    k, wn, zeta = p
    wd = wn * np.sqrt(1.0 - zeta**2)
    return k * (1.0 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / np.sqrt(1.0 - zeta**2) * np.sin(wd * t)))


MODELS = {"exp_decay": exp_decay, "pt2_step": pt2_step}
# ftol = xtol = gtol for a second, fully converged run (scipy's smallest allowed is machine epsilon).
TIGHT = 1e-15


def standard_errors(jac, resid, n):
    m = jac.shape[0]
    if m <= n:
        return None
    s2 = float(resid @ resid) / (m - n)
    _, sv, vt = np.linalg.svd(jac, full_matrices=False)
    if sv[-1] <= max(m, n) * np.finfo(float).eps * sv[0]:
        return None
    cov = (vt.T / sv**2) @ vt * s2
    return np.sqrt(np.diag(cov)).tolist()


def least_squares_case(name, model, truth, t, sigma, seed, x0, lower, upper):
    rng = np.random.default_rng(seed)
    y = MODELS[model](truth, t) + sigma * rng.standard_normal(t.size)
    fun = lambda p: MODELS[model](p, t) - y  # noqa: E731
    res = least_squares(fun, np.array(x0, dtype=float), bounds=(lower, upper), method="trf", jac="2-point")
    assert res.success, (name, res.message)
    tight = least_squares(
        fun, np.array(x0, dtype=float), bounds=(lower, upper), method="trf", jac="2-point",
        ftol=TIGHT, xtol=TIGHT, gtol=TIGHT, max_nfev=1000,
    )
    return {
        "name": name,
        "model": model,
        "truth": list(truth),
        "noise_sigma": sigma,
        "seed": seed,
        "t": t.tolist(),
        "y": y.tolist(),
        "x0": list(x0),
        "lower": [float(v) if np.isfinite(v) else None for v in lower],
        "upper": [float(v) if np.isfinite(v) else None for v in upper],
        "method": "trf",
        "x": res.x.tolist(),
        "cost": float(res.cost),
        "active_mask": res.active_mask.tolist(),
        "nfev": int(res.nfev),
        "njev": int(res.njev),
        "standard_errors": standard_errors(res.jac, res.fun, len(x0)),
        "tight_tolerance": TIGHT,
        "x_tight": tight.x.tolist(),
        "cost_tight": float(tight.cost),
    }


def main():
    nm = [
        nelder_mead_case("rosenbrock_2d", "rosenbrock", [-1.2, 1.0], None, 1e-8, 1e-8, 5000),
        nelder_mead_case("rosenbrock_4d", "rosenbrock", [1.3, 0.7, 0.8, 1.9], None, 1e-8, 1e-8, 20000),
        nelder_mead_case(
            "shifted_quadratic_box", "shifted_quadratic", [0.5, 1.5], ([0.0, 0.0], [2.0, 2.0]), 1e-8, 1e-8, 5000
        ),
        nelder_mead_case("himmelblau", "himmelblau", [0.0, 0.0], None, 1e-8, 1e-8, 5000),
        nelder_mead_case(
            "rosenbrock_2d_box", "rosenbrock", [-1.2, 1.0], ([-2.0, -2.0], [0.8, 1.5]), 1e-4, 1e-4, 400
        ),
    ]
    inf = np.inf
    ls = [
        least_squares_case(
            "exp_decay", "exp_decay", [2.0, 0.8, 0.3], np.linspace(0.0, 5.0, 60), 0.02, 12345,
            [1.0, 0.3, 0.0], [-inf, -inf, -inf], [inf, inf, inf],
        ),
        least_squares_case(
            "pt2_step", "pt2_step", [1.5, 4.0, 0.3], np.linspace(0.0, 6.0, 120), 0.03, 2024,
            [1.0, 3.0, 0.5], [0.0, 0.5, 0.05], [10.0, 20.0, 0.95],
        ),
        least_squares_case(
            "pt2_step_damping_bound", "pt2_step", [1.5, 4.0, 0.3], np.linspace(0.0, 6.0, 120), 0.03, 2024,
            [1.0, 3.0, 0.5], [0.0, 0.5, 0.35], [10.0, 20.0, 0.95],
        ),
    ]
    data = {
        "generator": "tests/reference/gen_optimizer_fixtures.py",
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "nelder_mead": nm,
        "constrained": [constrained_case()],
        "least_squares": ls,
    }
    OUT.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {OUT}")
    for c in nm:
        print(c["name"], c["x"], c["fun"], c["nit"], c["nfev"])
    for c in ls:
        print(c["name"], c["x"], c["cost"], c["nfev"], c["njev"], c["active_mask"], c["standard_errors"])


if __name__ == "__main__":
    main()
