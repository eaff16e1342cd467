#!/usr/bin/env python3
"""Regenerate tests/fixtures/optim.json: reference optima for the assisted optimisation (issue 5).

1. "ise" cases: PI controller C = Kp + Ki/s on the PT2 plant G = 1/(s^2 + s + 1)
   (K = 1, wn = 1 rad/s, zeta = 0.5), unit step reference.
     objective ISE(Kp, Ki) = trapezoid sum (numpy.trapezoid) of e(t_k)^2, e = 1 - y, on the grid
       t_k = k * 0.01 s, k = 0..2000 (horizon 20 s); y = control.step_response(T_cl, T=t) with
       T_cl = control.feedback(C G, H) (exact ZOH samples); a closed loop with a pole Re >= 0
       scores 1e6.  "ise_exact" at the optimum is the exact integral over [0, 20] s (finite-horizon
       Gramian from a Lyapunov solution and expm, see ise_exact) to show the quadrature error.
     bounds by clipping: the objective is evaluated at numpy.clip(x, lower, upper); the reported
       optimum "x" is the clipped point ("x_raw" is what Nelder-Mead returned).
     optimiser scipy.optimize.minimize(method='Nelder-Mead', options xatol=1e-10, fatol=1e-12,
       maxiter=5000, maxfev=10000), scipy's default initial simplex (x0 and x0 with each
       coordinate multiplied by 1.05); start x0 stated.
   cases: "pt2_pi_ise_bounded" (H = 1, bounds [0, 10]^2: the optimum lies on Kp = 10, because the
          ISE of this loop falls monotonically with Kp), "pt2_pi_ise_sensor" (H = 1/(0.1 s + 1), a
          PT1 transducer in the feedback path, bounds [0, 20]^2: interior optimum).
   "objective_samples": the objective at fixed (Kp, Ki) points, to test the objective alone
   (unstable points carry stable = false and the 1e6 penalty).
2. "fit_pt2": scipy.optimize.least_squares fit of y = K wn^2/(s^2 + 2 zeta wn s + wn^2) step
   response (control.step_response on the data grid) to synthetic data: true (K, wn, zeta) =
   (2, 3, 0.35), t = 0..5 s in 201 samples, y_data = y_true + 0.02 N(0,1) from
   numpy.random.default_rng(2024) (data included).  least_squares(method='trf', jac='3-point',
   x0 = (1, 1, 0.7), bounds ([0, 0.1, 0.01], [10, 50, 5]), ftol=xtol=gtol=1e-14).  Standard
   errors: sqrt(diag(s^2 (J^T J)^-1)), s^2 = sum(r^2)/(m - n), J = result.jac (finite
   differences, so the standard errors are good to ~1e-6 relative).
Run:  python3 tests/reference/gen_optim_fixtures.py
"""

import os
import sys as _sys

import control
import numpy as np
import scipy.linalg
import scipy.optimize

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refutil  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "optim.json")
s = control.tf("s")
PLANT = control.tf([1.0], [1.0, 1.0, 1.0])
T_GRID = np.arange(2001) * 0.01
NM_OPTIONS = {"xatol": 1e-10, "fatol": 1e-12, "maxiter": 5000, "maxfev": 10000}


def closed_loop(x, sensor):
    kp, ki = x
    return control.feedback((kp + ki / s) * PLANT, sensor)


def ise(x, sensor):
    cl = closed_loop(x, sensor)
    if np.any(np.real(control.poles(cl)) >= 0):
        return 1e6
    e = 1.0 - np.asarray(control.step_response(cl, T=T_GRID).outputs)
    return float(np.trapezoid(e ** 2, T_GRID))


def ise_exact(x, sensor, horizon):
    """Exact int_0^T e(t)^2 dt: e is the impulse response of E(s) = (1 - T_cl(s))/s (the s = 0
    pole-zero pair removed by control.minreal); with a realisation (A, B, C) of it (A stable),
    ISE = C W C^T, W = int_0^T e^{At} B B^T e^{A^T t} dt = P - e^{AT} P e^{A^T T}, where
    A P + P A^T + B B^T = 0 (scipy.linalg.solve_continuous_lyapunov, expm)."""
    cl = closed_loop(x, sensor)
    err = control.minreal((1 - cl) / s, verbose=False)
    ss = control.ss(err)
    a, b, c, d = ss.A, ss.B, ss.C, ss.D
    assert abs(float(d[0, 0])) < 1e-12
    p = scipy.linalg.solve_continuous_lyapunov(a, -b @ b.T)
    phi = scipy.linalg.expm(a * horizon)
    w = p - phi @ p @ phi.T
    return float((c @ w @ c.T)[0, 0])


def ise_case(name, sensor, sensor_desc, lower, upper, x0):
    print(name, flush=True)
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    res = scipy.optimize.minimize(lambda x: ise(np.clip(x, lo, hi), sensor), np.asarray(x0, float),
                                  method="Nelder-Mead", options=NM_OPTIONS)
    x = np.clip(res.x, lo, hi)
    samples = []
    for kp in (0.5, 2.0, 8.0):
        for ki in (0.2, 1.0, 4.0):
            stable = bool(np.all(np.real(control.poles(closed_loop((kp, ki), sensor))) < 0))
            samples.append({"Kp": kp, "Ki": ki, "stable": stable, "ise": ise((kp, ki), sensor)})
    # validation: the optimum beats its neighbours (1e-4 steps inside the bounds)
    f = ise(x, sensor)
    for dx in ([1e-4, 0], [-1e-4, 0], [0, 1e-4], [0, -1e-4]):
        assert ise(np.clip(x + dx, lo, hi), sensor) >= f - 1e-12, (name, dx)
    exact = ise_exact(x, sensor, T_GRID[-1])
    assert abs(exact - f) < 1e-3 * f, (name, exact, f)  # trapezoid O(dt^2) error
    return {
        "name": name,
        "plant": {"num": [1.0], "den": [1.0, 1.0, 1.0]},
        "controller": "Kp + Ki/s",
        "sensor": {"num": np.asarray(sensor.num[0][0], float),
                   "den": np.asarray(sensor.den[0][0], float), "description": sensor_desc},
        "t": {"dt": 0.01, "n": len(T_GRID), "horizon": float(T_GRID[-1])},
        "objective": "ISE = numpy.trapezoid((1 - y)^2, t) of the unit-step response",
        "lower": lo, "upper": hi, "x0": x0,
        "method": "scipy.optimize.minimize Nelder-Mead, clipping to bounds",
        "options": NM_OPTIONS,
        "x": x, "x_raw": res.x, "fun": float(res.fun), "nit": int(res.nit), "nfev": int(res.nfev),
        "success": bool(res.success),
        "active_bounds": [bool(np.isclose(v, l) or np.isclose(v, u)) for v, l, u in zip(x, lo, hi)],
        "ise_exact": exact,
        "closed_loop_poles": refutil.complex_pairs(control.poles(closed_loop(x, sensor))),
        "objective_samples": samples,
    }


def pt2_step(p, t):
    k, wn, zeta = p
    g = control.tf([k * wn ** 2], [1.0, 2 * zeta * wn, wn ** 2])
    return np.asarray(control.step_response(g, T=t).outputs)


def fit_case():
    print("fit_pt2", flush=True)
    true = np.array([2.0, 3.0, 0.35])
    t = np.linspace(0.0, 5.0, 201)
    rng = np.random.default_rng(2024)
    y = pt2_step(true, t) + 0.02 * rng.standard_normal(len(t))
    x0 = np.array([1.0, 1.0, 0.7])
    lower, upper = np.array([0.0, 0.1, 0.01]), np.array([10.0, 50.0, 5.0])
    res = scipy.optimize.least_squares(lambda p: pt2_step(p, t) - y, x0, jac="3-point",
                                       bounds=(lower, upper), method="trf",
                                       ftol=1e-14, xtol=1e-14, gtol=1e-14)
    r = res.fun
    dof = len(t) - len(x0)
    s2 = float(r @ r) / dof
    cov = s2 * np.linalg.inv(res.jac.T @ res.jac)
    se = np.sqrt(np.diag(cov))
    # validation: the estimate is within 4 standard errors of the truth, and gradient ~ 0
    assert np.all(np.abs(res.x - true) < 4 * se), (res.x, se)
    assert np.max(np.abs(res.jac.T @ r)) < 1e-8
    return {
        "model": "K wn^2/(s^2 + 2 zeta wn s + wn^2), unit step, params [K, wn, zeta]",
        "true": true, "noise_sigma": 0.02, "seed": 2024,
        "noise": "numpy.random.default_rng(2024).standard_normal(201) * 0.02 added to the exact step",
        "t": t, "y": y, "x0": x0, "lower": lower, "upper": upper,
        "method": "scipy.optimize.least_squares(method='trf', jac='3-point', ftol=xtol=gtol=1e-14)",
        "x": res.x, "cost": float(res.cost), "residual_sum_squares": float(r @ r), "dof": dof,
        "sigma2": s2, "covariance": cov, "std_errors": se, "nfev": int(res.nfev),
        "status": int(res.status),
    }


def main():
    cases = [
        ise_case("pt2_pi_ise_bounded", control.tf([1.0], [1.0]), "unity feedback",
                 [0.0, 0.0], [10.0, 10.0], [1.0, 1.0]),
        ise_case("pt2_pi_ise_sensor", control.tf([1.0], [0.1, 1.0]), "PT1 transducer, T = 0.1 s",
                 [0.0, 0.0], [20.0, 20.0], [1.0, 1.0]),
    ]
    data = {"generator": "tests/reference/gen_optim_fixtures.py", "versions": refutil.versions(),
            "ise": cases, "fit_pt2": fit_case()}
    size = refutil.write_json(OUT, data)
    print(f"wrote {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
