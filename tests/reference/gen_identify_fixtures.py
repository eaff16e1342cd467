"""Reference fits for servodyn's parameter identification (crate/src/identify/).

Regenerate with `python3 tests/reference/gen_identify_fixtures.py` from the repository root; it
writes tests/fixtures/identify.json. Needs numpy and scipy (versions are recorded in the file).

Each case is a complete `servodyn fit` request (system description, parameters with start and
bounds, the measured record as CSV text, the input signal, the fitted characteristic) plus what
`scipy.optimize.least_squares(method='trf', jac='2-point', default tolerances)` finds for the
same problem: the optimum x, the cost ½‖r‖², nfev, and the standard errors
√(s²·diag((JᵀJ)⁻¹)), s² = ‖r‖²/(m − n), from scipy's Jacobian at the optimum (numpy SVD).

The model is reproduced here independently of the Rust core: each structure is written as its
closed-form transfer function (scipy.signal.TransferFunction, converted by scipy.signal.tf2ss),
and its response to the step input `amplitude·H(t − t_start)` with dead time T_t is evaluated
exactly at each measured time t as y = C·x(t') + D, t' = t − t_start − T_t ≥ 0 (0 before), with
x(t') = ∫₀^t' e^{Aτ} dτ·B taken from the matrix exponential of the augmented matrix
[[A, B], [0, 0]]·t' (scipy.linalg.expm; Van Loan, IEEE TAC 23, 1978). The Rust core instead
simulates on a uniform grid by exact discretisation and, for the pneumatic motor, with its own
end-stop simulation (RK4); the agreement of the two is what the Rust test checks.

Residuals are simulated − measured at the measured times, as in the core. The measured data are
the same model at the "truth" values plus seeded Gaussian noise (numpy default_rng).

Cases:
- pt2_step: PT2 K/(T²s² + 2ζTs + 1) (block "pt2"), fit K, T, ζ to a noisy unit step.
- pt1_dead_time: PT1 K/(Ts + 1) in series with a dead time T_t, step of 2 at t = 0.1 s, fit K,
  T, T_t.
- it2_dead_time: IT2 K_I/(s(T²s² + 2ζTs + 1)) with ζ = 0.5 and a dead time, fit K_I, T, T_t.
- lpm_velocity: the pneumatic motor's v/Q = A/(c·m·s² + (c·b_m + m·a_m)·s + A² + a_m·b_m),
  c = V/(χp) (study eq. 2, defaults A = 60, V = 500, a_m = 0.45, χ = 1.4, p = 6, F = 0), fit m and
  b_m to a noisy velocity step of Q = 50 cm³/s (no end stop reached: z stays below 1 cm).
"""

import json
import pathlib

import numpy as np
import scipy
import scipy.linalg
import scipy.signal
from scipy.optimize import least_squares

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fixtures" / "identify.json"


def step_at(tf, t, amplitude, delay):
    """Exact response of `tf` to amplitude·H(t − delay) at the times t."""
    a, b, c, d = scipy.signal.tf2ss(tf.num, tf.den)
    n = a.shape[0]
    aug = np.zeros((n + 1, n + 1))
    aug[:n, :n] = a
    aug[:n, n] = b[:, 0]
    y = np.zeros_like(t)
    for i, ti in enumerate(t):
        tau = ti - delay
        if tau < 0:
            continue
        x = scipy.linalg.expm(aug * tau)[:n, n]
        y[i] = amplitude * (float(c[0] @ x) + float(d[0, 0]))
    return y


def pt2(p):
    k, tt, z = p
    return scipy.signal.TransferFunction([k], [tt * tt, 2 * z * tt, 1.0])


def pt1(p):
    k, tt = p[:2]
    return scipy.signal.TransferFunction([k], [tt, 1.0])


def it2(p):
    ki, tt = p[:2]
    return scipy.signal.TransferFunction([ki], [tt * tt, 2 * 0.5 * tt, 1.0, 0.0])


LPM = {"A": 60.0, "V": 500.0, "a_m": 0.45, "chi": 1.4, "p": 6.0}


def lpm_velocity(p):
    m, bm = p
    c = LPM["V"] / (LPM["chi"] * LPM["p"])
    area, am = LPM["A"], LPM["a_m"]
    return scipy.signal.TransferFunction([area], [c * m, c * bm + m * am, area * area + am * bm])


def standard_errors(jac, resid, n):
    m = jac.shape[0]
    s2 = float(resid @ resid) / (m - n)
    _, sv, vt = np.linalg.svd(jac, full_matrices=False)
    assert sv[-1] > max(m, n) * np.finfo(float).eps * sv[0]
    cov = (vt.T / sv**2) @ vt * s2
    return np.sqrt(np.diag(cov)).tolist()


def case(name, system, keys, tf_of, delay_of, truth, x0, lower, upper, t, amplitude, t_start, sigma,
         seed, characteristic, header):
    """One fit: data from `truth` + noise, scipy's optimum from x0; and the Rust request."""
    model = lambda p: step_at(tf_of(p), t, amplitude, t_start + delay_of(p))  # noqa: E731
    rng = np.random.default_rng(seed)
    y = model(truth) + sigma * rng.standard_normal(t.size)
    fun = lambda p: model(p) - y  # noqa: E731
    res = least_squares(fun, np.array(x0, float), bounds=(lower, upper), method="trf", jac="2-point")
    assert res.success, (name, res.message)
    csv = header + "\n" + "".join(f"{ti!r},{yi!r}\n" for ti, yi in zip(t.tolist(), y.tolist()))
    request = {
        "system": system,
        "parameters": [
            {"key": k, "start": s, "lower": lo, "upper": hi} for k, s, lo, hi in zip(keys, x0, lower, upper)
        ],
        "data": {"csv": csv},
        "input": {"signal": {"kind": "step", "base": 0.0, "amplitude": amplitude, "t_start": t_start}},
        "fit": [characteristic],
    }
    se = standard_errors(res.jac, res.fun, len(x0))
    print(name, res.x, res.cost, res.nfev, se)
    return {
        "name": name,
        "truth": truth,
        "noise_sigma": sigma,
        "seed": seed,
        "request": request,
        "x": res.x.tolist(),
        "cost": float(res.cost),
        "nfev": int(res.nfev),
        "standard_errors": se,
    }


def main():
    no_delay = lambda p: 0.0  # noqa: E731
    block = lambda kind, **params: {"block": {"kind": kind, "params": params}}  # noqa: E731
    t4 = np.round(np.arange(201) * 0.02, 12)
    cases = [
        case("pt2_step", {"blocks": block("pt2")}, ["b0.K", "b0.T", "b0.zeta"], pt2, no_delay,
             [2.0, 0.25, 0.35], [1.5, 0.4, 0.6], [0.1, 0.01, 0.05], [10.0, 2.0, 2.0],
             t4, 1.0, 0.0, 0.02, 7001, "displacement", "t [s],z [cm]"),
        case("pt1_dead_time", {"blocks": {"series": [block("pt1"), block("dead_time")]}},
             ["b0.K", "b0.T", "b1.T_t"], pt1, lambda p: p[2],
             [1.5, 0.5, 0.23], [1.0, 0.3, 0.1], [0.1, 0.05, 0.0], [5.0, 3.0, 1.0],
             t4, 2.0, 0.1, 0.02, 7002, "displacement", "t [s],z [cm]"),
        case("it2_dead_time", {"blocks": {"series": [block("it2", zeta=0.5), block("dead_time")]}},
             ["b0.K_I", "b0.T", "b1.T_t"], it2, lambda p: p[2],
             [0.8, 0.2, 0.15], [0.5, 0.35, 0.05], [0.05, 0.02, 0.0], [5.0, 2.0, 1.0],
             t4, 1.0, 0.0, 0.01, 7003, "displacement", "t [s],z [cm]"),
        case("lpm_velocity", {"model": "lpm", "params": {"F": 0.0}}, ["m", "b_m"], lpm_velocity, no_delay,
             [0.3, 1.5], [0.2, 1.0], [0.1, 0.8], [0.6, 1.8],
             np.round(np.arange(301) * 0.004, 12), 50.0, 0.0, 0.01, 7004, "velocity", "t [s],v [cm/s]"),
    ]
    data = {
        "generator": "tests/reference/gen_identify_fixtures.py",
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "cases": cases,
    }
    OUT.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
