#!/usr/bin/env python3
"""Reference fixtures for the LHMPD model (servodyn crate/src/models/hydraulic).

An independent Python implementation of the same model — the same readings of the study's
eq. 3 (see the module docs of crate/src/models/hydraulic/mod.rs) and the same parameter
values — integrated with scipy's solve_ivp DOP853 at rtol 1e-10, atol 1e-13 (segment by
segment between the input's edges), plus the linearisation at the quasi-steady motion for
i = 0.06 A (scipy fsolve + a central-difference Jacobian with its own step rule), and the
wall-clock time of solve_ivp RK45 and Radau at rtol 1e-6 over 0.5 s for the benchmark.

Writes tests/fixtures/hydraulic.json. Run: python3 tests/reference/gen_hydraulic_fixtures.py
"""
import json
import math
import os
import platform
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

# Internal units daN-cm-s; mm values converted to cm.
P = dict(k_m=2.0, d=1.0, k_e=0.0454, x0=0.07, m=6e-6, h=0.04, m_s=2e-4, p0=20.0, D=1.6,
         phi=60.0, D_m=6.3, a_m=0.3, b_m=0.3, V=2500.0, M=0.030, E=14000.0, c_d=0.62,
         k=50.0, h_s=0.2, c_fu=0.03, rho=8.7e-7, F=10.0, d_rod=3.6, p_r=1.0, p_tank=0.0,
         v_eps=0.01)


def rhs(t, x, i, p=P):
    """dx/dt of the LHMPD, state [x1, x1', y, y', p_s, z, z'] for current i (A)."""
    x1, v1, y, vy, ps, _z, vz = x
    a1 = math.pi * p["D_m"] ** 2 / 4
    a2 = a1 - math.pi * p["d_rod"] ** 2 / 4
    r = min(1.0, max(-1.0, x1 / p["x0"]))
    dp = p["p0"] * 2 * r / (1 + r * r)
    p0_p1 = (p["p0"] - dp) / 2  # p1 + p2 = p0
    cd2 = p["c_d"] ** 2
    acc1 = (p["k_m"] * i - p["h"] * v1 - p["k_e"] * x1
            - 2 * cd2 * math.pi * p["d"] * x1 * p0_p1) / p["m"]
    accy = (dp * math.pi * p["D"] ** 2 / 4 - p["h_s"] * vy - p["k"] * y
            - 2 * cd2 * math.pi * p["D"] * y * p0_p1) / p["m_s"]
    drop = p["p0"] - ps if y >= 0 else ps - p["p_tank"]
    q = (4 * p["c_d"] * math.tan(math.radians(p["phi"])) * math.sqrt(2 / p["rho"])
         * y * abs(y) * math.copysign(math.sqrt(abs(drop)), drop))
    dps = 2 * p["E"] / p["V"] * (q - a1 * vz - p["a_m"] * (ps - p["p_r"]))
    fp = a1 * ps - a2 * p["p_r"]
    accz = (fp - p["b_m"] * vz - p["c_fu"] * math.tanh(vz / p["v_eps"]) * abs(fp) - p["F"]) / p["M"]
    return np.array([v1, acc1, vy, accy, dps, vz, accz])


# Piecewise-constant inputs: list of (t_from, value); value holds until the next edge.
INPUTS = {
    "step": dict(spec=dict(kind="step", base=0.0, amplitude=0.06, t_start=0.0),
                 pieces=[(0.0, 0.06)]),
    "pulse": dict(spec=dict(kind="pulse", base=0.0, amplitude=0.08, t_start=0.02, width=0.1),
                  pieces=[(0.0, 0.0), (0.02, 0.08), (0.12, 0.0)]),
    "cycle": dict(spec=dict(kind="cycle", base=0.0, amplitude=0.05, t_start=0.01,
                            stroke_time=0.15, dwell=0.05, return_time=0.15),
                  pieces=[(0.0, 0.0), (0.01, 0.05), (0.16, 0.0), (0.21, -0.05), (0.36, 0.0)]),
}
T_END = 0.5
SAMPLE_TIMES = [0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5]
REST = [0.0, 0.0, 0.0, 0.0, P["p_r"], 0.0, 0.0]


def simulate(pieces, t_eval, method="DOP853", rtol=1e-10, atol=1e-13):
    """Integrate segment by segment (restarting at every input edge); returns states at t_eval."""
    x = np.array(REST, dtype=float)
    out = {}
    edges = [t for t, _ in pieces] + [T_END]
    nfev = 0
    for (t_a, u), t_b in zip(pieces, edges[1:]):
        if t_b <= t_a:
            continue
        inside = [t for t in t_eval if t_a < t < t_b]
        # t_b is always evaluated: the next segment starts from the state there.
        sol = solve_ivp(rhs, (t_a, t_b), x, method=method, rtol=rtol, atol=atol,
                        t_eval=inside + [t_b], args=(u,))
        assert sol.success, sol.message
        nfev += sol.nfev
        for k, t in enumerate(inside + [t_b]):
            out[t] = sol.y[:, k].tolist()
        x = sol.y[:, -1]
    return [out[t] for t in t_eval], nfev


def operating_point(i0):
    def g(u):
        x1, y, ps, vz = u
        return rhs(0, [x1, 0, y, 0, ps, 0, vz], i0)[[1, 3, 4, 6]]
    u, info, ier, msg = fsolve(g, [0.003, 0.01, 5.0, 1.0], xtol=1e-14, full_output=True)
    assert ier == 1, msg
    return np.array([u[0], 0, u[1], 0, u[2], 0, u[3]])


def jacobian(x, i0):
    """Central differences with step 1e-6 * max(1, |x_j|) (a different rule from the Rust one)."""
    n = len(x)
    jac = np.zeros((n, n))
    for j in range(n):
        h = 1e-6 * max(1.0, abs(x[j]))
        e = np.zeros(n)
        e[j] = h
        jac[:, j] = (rhs(0, x + e, i0) - rhs(0, x - e, i0)) / (2 * h)
    return jac


def timing(method, runs=5):
    pieces = INPUTS["step"]["pieces"]
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, T_END), REST, method=method, rtol=1e-6, atol=1e-9,
                        args=(pieces[0][1],))
        times.append(time.perf_counter() - t0)
        assert sol.success
    return dict(median_s=float(np.median(times)), runs=runs, nfev=int(sol.nfev),
                njev=int(sol.njev), steps=int(len(sol.t) - 1))


def main():
    trajectories = {}
    for name, inp in INPUTS.items():
        states, nfev = simulate(inp["pieces"], SAMPLE_TIMES)
        trajectories[name] = dict(input=inp["spec"], t=SAMPLE_TIMES, x=states, nfev=nfev)
    i0 = 0.06
    x_op = operating_point(i0)
    a = jacobian(x_op, i0)
    poles = sorted(np.linalg.eigvals(a), key=lambda z: (z.real, z.imag))
    fixture = dict(
        description="LHMPD reference: scipy solve_ivp DOP853 rtol 1e-10 atol 1e-13; "
                    "linearisation at the quasi-steady motion for i0 = 0.06 A",
        generator="tests/reference/gen_hydraulic_fixtures.py",
        scipy=scipy.__version__, numpy=np.__version__,
        params=P, t_end=T_END, rest_state=REST,
        trajectories=trajectories,
        linearisation=dict(i0=i0, x_op=x_op.tolist(), a=a.tolist(),
                           poles_re=[float(p.real) for p in poles],
                           poles_im=[float(p.imag) for p in poles]),
        timing=dict(machine=platform.processor() or platform.machine(),
                    python=platform.python_version(),
                    problem="step 0 -> 0.06 A at t = 0 from rest, 0.5 s, rtol 1e-6, atol 1e-9",
                    rk45=timing("RK45"), radau=timing("Radau")),
    )
    path = os.path.join(os.path.dirname(__file__), "..", "fixtures", "hydraulic.json")
    with open(path, "w") as f:
        json.dump(fixture, f, indent=1)
        f.write("\n")
    print("wrote", os.path.normpath(path))
    print("timing", fixture["timing"])


if __name__ == "__main__":
    main()
