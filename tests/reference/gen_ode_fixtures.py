#!/usr/bin/env python3
"""Reference fixture for servodyn's stiff integrators (crate/src/ode): the Van der Pol
oscillator with mu = 1000, y1' = y2, y2' = mu (1 - y1^2) y2 - y1, y(0) = (2, 0), on [0, 3000] s
(about 1.9 periods of (3 - 2 ln 2) mu = 1614 s),
solved by scipy solve_ivp Radau at rtol 1e-10, atol 1e-12 with the analytic Jacobian.

Writes tests/fixtures/ode_vdp.json. Run: python3 tests/reference/gen_ode_fixtures.py
"""
import json
import os

import numpy as np
import scipy
from scipy.integrate import solve_ivp

MU = 1000.0
T_END = 3000.0
T = np.linspace(0.0, T_END, 31).tolist()  # every 100 s


def f(_t, y):
    return [y[1], MU * (1 - y[0] ** 2) * y[1] - y[0]]


def jac(_t, y):
    return [[0.0, 1.0], [-2 * MU * y[0] * y[1] - 1, MU * (1 - y[0] ** 2)]]


def main():
    sol = solve_ivp(f, (0.0, T_END), [2.0, 0.0], method="Radau", rtol=1e-10, atol=1e-12,
                    jac=jac, t_eval=T, dense_output=True)
    assert sol.success, sol.message
    # Times of the fast transitions (y1 crossing 0), so the test can stay away from them.
    fine = np.linspace(0.0, T_END, 3000001)
    y1 = sol.sol(fine)[0]
    crossings = fine[1:][np.sign(y1[1:]) != np.sign(y1[:-1])].tolist()
    fixture = dict(
        description="Van der Pol mu = 1000, y(0) = (2, 0): scipy Radau rtol 1e-10 atol 1e-12",
        generator="tests/reference/gen_ode_fixtures.py", scipy=scipy.__version__,
        mu=MU, y0=[2.0, 0.0], t=T, y1=sol.y[0].tolist(), y2=sol.y[1].tolist(),
        zero_crossings=crossings)
    path = os.path.join(os.path.dirname(__file__), "..", "fixtures", "ode_vdp.json")
    with open(path, "w") as fh:
        json.dump(fixture, fh, indent=1)
        fh.write("\n")
    print("wrote", os.path.normpath(path), "crossings", crossings)


if __name__ == "__main__":
    main()
