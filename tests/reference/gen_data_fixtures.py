#!/usr/bin/env python3
"""Reference values for servodyn's measured-against-simulated comparison (crate/src/data/).

Writes tests/fixtures/data_metrics.json and the CSV it refers to,
tests/fixtures/data/step_measured.csv. Run from the repository root:

    python3 tests/reference/gen_data_fixtures.py

Synthetic signals with fixed-seed noise and a small unmodelled effect stand in for measured
records; "simulated" records are the model with slightly different parameters on another,
partly overlapping time grid. The reference computation is plain numpy, written independently
of the Rust code from the definitions in crate/src/data/compare.rs:

    overlap  = [max(t_m[0], t_s[0]), min(t_m[-1], t_s[-1])], measured samples inside it
    yhat     = np.interp(t_m[inside], t_s, y_s)          (linear interpolation)
    e        = y - yhat
    fit %    = 100 (1 - ||e|| / ||y - mean(y)||)          (MATLAB compare / python-control)
    max err% = 100 max|e| / (max y - min y)
    rmse     = sqrt(mean(e^2))
    rel err% = 100 ||e|| / ||y||                          (pass when <= 10 %)

and np.gradient(y, t) (second-order central differences on a non-uniform grid, first-order
at the ends) as the reference for the numerical derivative.
"""

import json
import pathlib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"
CSV_NAME = "data/step_measured.csv"


def first_order(t, gain, tau):
    return gain * (1.0 - np.exp(-np.clip(t, 0.0, None) / tau))


def second_order(t, gain, zeta, wn):
    t = np.clip(t, 0.0, None)
    wd = wn * np.sqrt(1.0 - zeta**2)
    phi = np.arccos(zeta)
    return gain * (1.0 - np.exp(-zeta * wn * t) * np.sin(wd * t + phi) / np.sqrt(1.0 - zeta**2))


def metrics(t_m, y_m, t_s, y_s):
    start, end = max(t_m[0], t_s[0]), min(t_m[-1], t_s[-1])
    inside = (t_m >= start) & (t_m <= end)
    y = y_m[inside]
    yhat = np.interp(t_m[inside], t_s, y_s)
    e = y - yhat
    rel = 100.0 * np.linalg.norm(e) / np.linalg.norm(y)
    return {
        "overlap": {
            "start": float(start),
            "end": float(end),
            "first": int(np.argmax(inside)),
            "count": int(inside.sum()),
        },
        "fit_percent": float(100.0 * (1.0 - np.linalg.norm(e) / np.linalg.norm(y - y.mean()))),
        "max_error_percent": float(100.0 * np.abs(e).max() / (y.max() - y.min())),
        "rmse": float(np.sqrt(np.mean(e**2))),
        "relative_error_percent": float(rel),
        "passes": bool(rel <= 10.0),
        "residual_first": float(e[0]),
        "residual_last": float(e[-1]),
    }


def case(name, t_m, y_m, t_s, y_s):
    out = {"name": name, "t_m": t_m.tolist(), "y_m": y_m.tolist(),
           "t_s": t_s.tolist(), "y_s": y_s.tolist()}
    out.update(metrics(t_m, y_m, t_s, y_s))
    return out


def main():
    rng = np.random.default_rng(20261212)
    cases = []

    # 1. First-order displacement step (cm), a 3 % slower model, simulation starting earlier and
    #    ending before the measurement (partial overlap), unmodelled slow creep.
    t_m = np.linspace(0.0, 2.0, 401)
    y_m = first_order(t_m, 10.0, 0.2) + 0.15 * t_m + rng.normal(0.0, 0.1, t_m.size)
    t_s = np.arange(-0.05, 1.5 + 1e-12, 0.01)
    cases.append(case("first_order_partial_overlap", t_m, y_m, t_s, first_order(t_s, 10.0, 0.206)))

    # 2. Underdamped second order on a jittered (non-uniform) measured grid; simulation on a
    #    uniform grid covering more than the measurement.
    t_m = np.sort(np.linspace(0.0, 3.0, 600) + rng.uniform(0.0, 0.004, 600))
    y_m = second_order(t_m, 30.0, 0.35, 8.0) + rng.normal(0.0, 0.3, t_m.size)
    t_s = np.linspace(-0.1, 3.5, 721)
    cases.append(case("second_order_nonuniform", t_m, y_m, t_s, second_order(t_s, 30.0, 0.4, 7.6)))

    # 3. A velocity pulse (cm/s) against a poor model: fails the 10 % criterion.
    t_m = np.linspace(0.0, 1.0, 251)
    y_m = 40.0 * np.sin(np.pi * t_m) ** 2 + rng.normal(0.0, 0.5, t_m.size)
    t_s = np.linspace(0.0, 1.0, 101)
    cases.append(case("pulse_poor_model", t_m, y_m, t_s, 32.0 * np.sin(np.pi * (t_s - 0.05)) ** 2))

    # Numerical derivative on a non-uniform grid.
    t_g = np.cumsum(rng.uniform(0.5e-3, 1.5e-3, 200))
    y_g = np.sin(20.0 * t_g) + 0.3 * t_g**2
    gradient = {"t": t_g.tolist(), "y": y_g.tolist(), "dy": np.gradient(y_g, t_g).tolist()}

    # An acquisition-style CSV: BOM, CRLF, semicolons, decimal comma, units, a comment, values
    # rounded as a logger prints them. The reference uses the rounded values as read back.
    t_c = np.linspace(0.0, 1.0, 201)
    z_c = first_order(t_c, 25.0, 0.12) + rng.normal(0.0, 0.05, t_c.size)
    lines = ["# servodyn synthetic record: LPM step, 200 Hz", "Zeit [s];Weg [cm];Strom [A]"]
    lines += [f"{t:.3f};{z:.4f};0,5".replace(".", ",") for t, z in zip(t_c, z_c)]
    (FIXTURES / CSV_NAME).write_bytes(b"\xef\xbb\xbf" + ("\r\n".join(lines) + "\r\n").encode())
    t_read = np.array([float(f"{t:.3f}") for t in t_c])
    z_read = np.array([float(f"{z:.4f}") for z in z_c])
    t_s = np.linspace(0.0, 1.2, 121)
    csv_case = {"file": CSV_NAME, "t_s": t_s.tolist(), "y_s": first_order(t_s, 24.5, 0.125).tolist()}
    csv_case.update(metrics(t_read, z_read, t_s, np.array(csv_case["y_s"])))

    out = {
        "generator": "tests/reference/gen_data_fixtures.py",
        "numpy": np.__version__,
        "cases": cases,
        "gradient": gradient,
        "csv_case": csv_case,
    }
    (FIXTURES / "data_metrics.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
