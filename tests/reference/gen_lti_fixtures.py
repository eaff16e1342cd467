#!/usr/bin/env python3
"""Regenerate tests/fixtures/lti_systems.json (schema: /work/notes/FIXTURES.md, copied in
tests/reference/README.md).

What each number is and how it is computed (python-control 0.10.2, scipy, numpy; no slycot):

  poles      control.poles(sys)   (tf: roots of den; ss: eigenvalues of A)
  zeros      control.zeros(sys)   (tf: roots of num; ss: transmission zeros, QZ on the Rosenbrock
             pencil [A B; C D] - s[I 0; 0 0] via scipy.linalg.eigvals, finite values only;
             |z| > 1e8 max|pole| dropped as numerically infinite)
  dcgain     control.dcgain(sys); inf -> null with dcgain_infinite = true.  A system with a pole
             at the origin (|p| <= 1e-9) has infinite DC gain by definition: for an ss model the
             integrator's eigenvalue comes out as +-1e-14 (sign set by the machine's BLAS kernel)
             and control.dcgain then returns a huge finite number, so it is not asked
  step       control.step_response(sys, T=t).outputs on the stated uniform grid t (exact ZOH
             discretisation, matrix exponential); dead time T applied by an exact shift of whole
             samples (every delay is an integer multiple of the grid step)
  impulse    control.impulse_response(sys, T=t).outputs, shifted like the step; null when D != 0
             (biproper: python-control drops the Dirac at t = 0)
  ramp,      only for the systems in FORCED (see forced_responses): unit ramp, and an arbitrary
  forced     sampled input read as first-order hold (python-control) and zero-order hold (scipy)
  bode       |G(jw)|, 20 log10|G|, phase: see refutil.bode_phase (python-control unwrap +
             bode_plot starting-phase rule, exact -w*T for dead time)
  nyquist    Re/Im of G(jw) exp(-jwT) at the bode frequencies (no indentation)
  margins    no dead time: control.stability_margins(sys) (method 'best' = polynomial method on the
             transfer function) through refutil.control_margins, which drops a phase crossover
             at w = 0 on a system with a pole at the origin (rounding artefact); cross-checked here against refutil.delay_margins (exact response,
             brentq).  With dead time: refutil.delay_margins only.  delay_margin = PM[rad]/w_gc.
             bandwidth: python-control's control.bandwidth algorithm with |dcgain| (see bandwidth();
             control.bandwidth itself returns inf for negative DC gain), null for infinite DC gain or
             when |G| never drops 3 dB; dead time does not change it.
  resonance  refutil.resonance on the rational part (dead time does not change |G|)
  step_info  control.step_info(y_step, T=t, yfinal=dcgain) (rise 10-90 %, settling 2 %; indices on
             the grid, no interpolation, so times are exact only to one grid step); null for
             unstable or integrating systems.

Run:  python3 tests/reference/gen_lti_fixtures.py   (writes tests/fixtures/lti_systems.json)
"""

import math
import os
import sys as _sys

import control
import numpy as np

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refutil  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "lti_systems.json")

s = control.tf("s")


def pt2(K, wn, zeta):
    return control.tf([K * wn ** 2], [1, 2 * zeta * wn, wn ** 2])


def lpm_tf(A, V, m, b_m, a_m, chi, p):
    """Linear pneumatic motor z/Q = A / (s [c m s^2 + (c b_m + m a_m) s + (A^2 + a_m b_m)]),
    c = V/(chi p); units daN-cm-s (z in cm, Q in cm^3/s)."""
    c = V / (chi * p)
    return control.tf([A], [c * m, c * b_m + m * a_m, A ** 2 + a_m * b_m, 0.0])


def pid_f(Kp, Ki, Kd, Tf):
    """Parallel PID with first-order derivative filter: Kp + Ki/s + Kd s/(Tf s + 1)."""
    return Kp + Ki / s + Kd * s / (Tf * s + 1)


def modal_block(sigma, omega):
    return np.array([[sigma, omega], [-omega, sigma]])


def chain_of_modes():
    """10 states: five lightly damped modes (wn = 1, 2, 3.5, 6, 10 rad/s; zeta = 0.03..0.1) in
    real modal form, B = ones, C = [1, 0, 1, 0, ...] weighted 1/wn."""
    wns = [1.0, 2.0, 3.5, 6.0, 10.0]
    zetas = [0.1, 0.05, 0.03, 0.06, 0.04]
    n = 2 * len(wns)
    a = np.zeros((n, n))
    c = np.zeros((1, n))
    for i, (wn, z) in enumerate(zip(wns, zetas)):
        a[2 * i:2 * i + 2, 2 * i:2 * i + 2] = modal_block(-z * wn, wn * math.sqrt(1 - z * z))
        c[0, 2 * i] = 1.0 / wn
    b = np.ones((n, 1))
    return a, b, c, np.zeros((1, 1))


def random_stable(n, seed):
    """Random stable n-state system: A = Q diag-blocks Q^T with eigenvalues real in [-20, -0.3]
    and complex pairs, Q orthogonal from a QR of a N(0,1) matrix (numpy default_rng(seed))."""
    rng = np.random.default_rng(seed)
    blocks = []
    k = 0
    while k < n:
        if k + 1 < n and rng.random() < 0.5:
            blocks.append(modal_block(-rng.uniform(0.3, 5.0), rng.uniform(0.5, 15.0)))
            k += 2
        else:
            blocks.append(np.array([[-rng.uniform(0.3, 20.0)]]))
            k += 1
    d = np.zeros((n, n))
    i = 0
    for blk in blocks:
        m = blk.shape[0]
        d[i:i + m, i:i + m] = blk
        i += m
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    a = q @ d @ q.T
    b = rng.standard_normal((n, 1))
    c = rng.standard_normal((1, n))
    return a, b, c, np.zeros((1, 1))


def hydraulic_7state():
    """7 states with eigenvalues -6237, -430, -500+-401j, -35.5+-593j, 0 (the spread of the
    linearised hydraulic motor): real modal form D, then A = S D S^-1 with a fixed, moderately
    scaled S (numpy default_rng(7): S = diag(10^u) (I + 0.3 N), u ~ U(-1, 1)) so A is dense;
    B = S b0, C = c0 S^-1 with b0, c0 chosen so every mode is controllable and observable."""
    rng = np.random.default_rng(7)
    d = np.zeros((7, 7))
    d[0, 0] = -6237.0
    d[1, 1] = -430.0
    d[2:4, 2:4] = modal_block(-500.0, 401.0)
    d[4:6, 4:6] = modal_block(-35.5, 593.0)
    d[6, 6] = 0.0
    scale = np.diag(10.0 ** rng.uniform(-1, 1, 7))
    smat = scale @ (np.eye(7) + 0.3 * rng.standard_normal((7, 7)))
    b0 = np.array([[6237.0], [430.0], [500.0], [300.0], [600.0], [200.0], [1.0]])
    c0 = np.array([[0.2, 0.5, 1.0, 0.3, 1.0, 0.5, 1.0]])
    a = smat @ d @ np.linalg.inv(smat)
    b = smat @ b0
    c = c0 @ np.linalg.inv(smat)
    return a, b, c, np.zeros((1, 1))


# name, tags, system (tf or (a,b,c,d)), delay, optional overrides {t_end, dt, w: (lo, hi)}
SYSTEMS = [
    ("pt1", ["low_order"], control.tf([2.0], [0.5, 1.0]), 0.0, {}),
    ("pt1_slow", ["low_order"], control.tf([5.0], [10.0, 1.0]), 0.0, {}),
    ("pt2_zeta_0p05", ["low_order", "lightly_damped"], pt2(1.0, 2.0, 0.05), 0.0, {}),
    ("pt2_zeta_0p2", ["low_order", "lightly_damped"], pt2(1.0, 2.0, 0.2), 0.0, {}),
    ("pt2_zeta_0p5", ["low_order"], pt2(3.0, 5.0, 0.5), 0.0, {}),
    ("pt2_zeta_0p7", ["low_order"], pt2(1.0, 2.0, 0.7), 0.0, {}),
    ("pt2_zeta_1", ["low_order"], pt2(1.0, 2.0, 1.0), 0.0, {}),
    ("pt2_zeta_2", ["low_order"], pt2(1.0, 2.0, 2.0), 0.0, {}),
    ("pt2_two_time_constants", ["low_order"], control.tf([1.5], [1.0, 2.5, 1.0]), 0.0, {}),
    ("pt2_with_zero", ["low_order"], control.tf([1.0, 0.5], [1.0, 1.0, 1.0]), 0.0, {}),
    ("third_order_real", ["low_order"],
     1 / ((s + 1) * (0.5 * s + 1) * (0.2 * s + 1)), 0.0, {}),
    ("third_order_complex", ["low_order"], 12 / ((s + 2) * (s ** 2 + 2 * s + 5)), 0.0, {}),
    ("fourth_order_repeated", ["low_order"], 1 / (s + 1) ** 4, 0.0, {}),
    ("fourth_order_two_modes", ["low_order", "lightly_damped"],
     100 * (s + 3) / ((s ** 2 + 0.4 * s + 4) * (s ** 2 + s + 25)), 0.0, {}),
    ("chain_of_modes_10", ["high_order", "lightly_damped", "ss"], chain_of_modes(), 0.0, {}),
    ("random_stable_12", ["high_order", "ss"], random_stable(12, 12345), 0.0, {}),
    ("integrator", ["integrator"], control.tf([1.0], [1.0, 0.0]), 0.0, {"t_end": 10.0}),
    ("integrator_gain", ["integrator"], control.tf([2.5], [1.0, 0.0]), 0.0, {"t_end": 4.0}),
    ("double_integrator", ["double_integrator"], control.tf([1.0], [1.0, 0.0, 0.0]), 0.0,
     {"t_end": 10.0}),
    ("it1", ["integrator", "low_order"], control.tf([2.0], [0.5, 1.0, 0.0]), 0.0, {}),
    ("it2", ["integrator", "low_order"], control.tf([25.0], [1.0, 3.0, 25.0, 0.0]), 0.0, {}),
    ("lpm_p1", ["integrator", "low_order"], lpm_tf(60, 500, 0.1, 1.3, 0.45, 1.4, 1.0), 0.0, {}),
    ("lpm_p6", ["integrator", "low_order", "lightly_damped"],
     lpm_tf(60, 500, 0.1, 1.3, 0.45, 1.4, 6.0), 0.0, {}),
    ("double_integrator_lead_loop", ["double_integrator"],
     (1 + s) / (s ** 2 * (1 + 0.1 * s)), 0.0, {"t_end": 10.0}),
    ("it3_loop_margins", ["integrator", "low_order"], 10 / (s * (s + 1) * (s + 5)), 0.0, {}),
    ("lightly_damped_pair_0p01", ["low_order", "lightly_damped"], pt2(1.0, 10.0, 0.01), 0.0,
     {"w": (-1, 2), "n_w": 500}),
    ("resonant_loop_multi_crossing", ["low_order", "lightly_damped"],
     control.tf([4.0], [1.0, 0.1, 1.0]) * control.tf([1.0], [0.2, 1.0]), 0.0, {}),
    ("unstable_pt1", ["unstable", "low_order"], control.tf([1.0], [1.0, -1.0]), 0.0, {"t_end": 5.0}),
    ("unstable_complex_pair", ["unstable", "low_order"], control.tf([4.0], [1.0, -1.0, 4.0]), 0.0,
     {"t_end": 8.0}),
    ("unstable_third_order", ["unstable", "low_order"],
     (s + 2) / ((s - 0.5) * (s + 1) * (s + 3)), 0.0, {"t_end": 8.0}),
    ("nmp_pt2", ["non_minimum_phase", "low_order"], (1 - s) / (s + 1) ** 2, 0.0, {}),
    ("nmp_allpass_pt1", ["non_minimum_phase", "low_order"], 3 * (2 - s) / ((2 + s) * (0.5 * s + 1)),
     0.0, {}),
    ("nmp_third_order", ["non_minimum_phase", "low_order"],
     (1 - 0.5 * s) / ((s + 1) * (0.2 * s + 1) * (0.1 * s + 1)), 0.0, {}),
    ("dead_time_pt1", ["dead_time", "low_order"], control.tf([1.0], [1.0, 1.0]), 0.2,
     {"t_end": 8.0, "dt": 0.005}),
    ("dead_time_pt1_loop", ["dead_time", "low_order"], control.tf([4.0], [2.0, 1.0]), 0.1,
     {"t_end": 15.0, "dt": 0.01}),
    ("dead_time_pt2", ["dead_time", "low_order"], pt2(1.0, 1.0, 0.7), 0.5,
     {"t_end": 15.0, "dt": 0.01}),
    ("dead_time_pt2_lightly", ["dead_time", "low_order", "lightly_damped"],
     control.tf([2.0], [0.25, 0.2, 1.0]), 0.3, {"t_end": 30.0, "dt": 0.01}),
    ("dead_time_it1", ["dead_time", "integrator"], control.tf([1.0], [1.0, 1.0, 0.0]), 0.4,
     {"t_end": 10.0, "dt": 0.01}),
    ("near_cancellation", ["near_cancellation", "low_order"],
     (s + 1.01) / ((s + 1) * (s + 2)), 0.0, {}),
    ("near_cancellation_slow", ["near_cancellation", "low_order"],
     (s + 0.101) / ((s + 0.1) * (s + 5)), 0.0, {}),
    ("near_cancellation_complex", ["near_cancellation", "low_order"],
     (s ** 2 + 0.6 * s + 9.2) / ((s ** 2 + 0.62 * s + 9.0) * (0.1 * s + 1)), 0.0, {}),
    ("lead", ["low_order"], (1 + 0.5 * s) / (1 + 0.05 * s), 0.0, {}),
    ("lag", ["low_order"], (1 + 5 * s) / (1 + 50 * s), 0.0, {}),
    ("pid_loop_pt2", ["low_order"],
     control.feedback(pid_f(2.0, 1.0, 0.5, 0.05) * pt2(1.0, 2.0, 0.3), 1), 0.0, {}),
    ("pid_loop_third_order", ["low_order"],
     control.feedback(pid_f(1.2, 0.8, 0.3, 0.03) * (1 / ((s + 1) * (0.5 * s + 1) * (0.2 * s + 1))),
                      1), 0.0, {}),
    ("pid_loop_open_third_order", ["integrator", "low_order"],
     pid_f(1.2, 0.8, 0.3, 0.03) * (1 / ((s + 1) * (0.5 * s + 1) * (0.2 * s + 1))), 0.0, {}),
    ("pd_loop_it1", ["low_order"],
     control.feedback((3.0 + 0.4 * s / (0.02 * s + 1)) * control.tf([2.0], [0.5, 1.0, 0.0]), 1),
     0.0, {}),
    ("hydraulic_7state", ["high_order", "integrator", "ss"], hydraulic_7state(), 0.0,
     {"t_end": 0.3}),
]


def time_grid(poles, delay, ov):
    """Uniform grid t_k = k dt from 0: horizon 9/sigma_min (slowest non-zero stable pole; 6/max Re
    for unstable systems) + delay, rounded up to 1/2/5 x 10^k, unless overridden (and doubled by
    build() until a stable response has settled); dt = horizon / steps, steps = 1000 or 25 per
    period of the fastest oscillation rounded up to 1/2/5 x 10^k, at most 3000; with dead time the
    given dt divides the delay."""
    nz = [p for p in poles if abs(p) > 1e-9]
    if "t_end" in ov:
        t_end = ov["t_end"]
    elif any(p.real > 1e-12 for p in nz):
        t_end = refutil.nice_ceil(6.0 / max(p.real for p in nz))
    else:
        t_end = refutil.nice_ceil(9.0 / min(abs(p.real) for p in nz) + delay)
    if "dt" in ov:
        dt = ov["dt"]
    else:
        steps = 1000
        for p in nz:
            if abs(p.imag) > 1e-9:
                steps = max(steps, 25 * t_end * abs(p.imag) / (2 * math.pi))
        steps = min(refutil.nice_ceil(steps), 3000)
        dt = t_end / steps
    n = int(round(t_end / dt)) + 1
    return np.arange(n) * dt


def freq_grid(poles, zeros, delay, ov):
    """Log-spaced: from 10^floor(log10(min feature/30)) to 10^ceil(log10(max feature*30)), features =
    |poles|, |zeros| (non-zero) and 1/delay (1e-2..1e2 when there is none); 80 points per decade,
    clamped to [200, 500]."""
    feats = [abs(p) for p in list(poles) + list(zeros) if abs(p) > 1e-9]
    if delay > 0:
        feats.append(1.0 / delay)
    if "w" in ov:
        lo, hi = ov["w"]
    elif not feats:
        lo, hi = -2, 2
    else:
        lo = math.floor(math.log10(min(feats) / 30))
        hi = math.ceil(math.log10(max(feats) * 30))
    n = ov.get("n_w", int(min(500, max(200, 80 * (hi - lo)))))
    return np.logspace(lo, hi, n)


FORCED = {"pt1", "pt2_zeta_0p2", "it1", "lpm_p6", "dead_time_pt2", "hydraulic_7state",
          "chain_of_modes_10"}


def forced_responses(sys, t, delay):
    """For the systems in FORCED only:
    ramp    u(t) = t: control.forced_response(sys, T=t, U=t) (python-control integrates with the
            input linearly interpolated between samples, which is exact for a ramp)
    forced  u_k = sin(6 pi t_k / t_end) + 0.5 [t_k >= t_end/2] on the same grid, two readings of a
            sampled input: y_foh = control.forced_response (first-order hold: u linear between
            samples), y_zoh = scipy.signal.cont2discrete(method='zoh') + scipy.signal.dlsim (u held
            constant over each step).  Dead time shifts each output by whole samples."""
    import scipy.signal
    ramp = refutil.shift(np.asarray(control.forced_response(sys, T=t, U=t).outputs), t, delay)
    u = np.sin(6 * math.pi * t / t[-1]) + 0.5 * (t >= t[-1] / 2)
    y_foh = refutil.shift(np.asarray(control.forced_response(sys, T=t, U=u).outputs), t, delay)
    ss = control.ss(sys)
    dt = t[1] - t[0]
    ad, bd, cd, dd, _ = scipy.signal.cont2discrete((ss.A, ss.B, ss.C, ss.D), dt, method="zoh")
    _, y_zoh, _ = scipy.signal.dlsim((ad, bd, cd, dd, dt), u, t=t)
    y_zoh = np.asarray(y_zoh).reshape(-1)
    # independent ZOH path: control.sample_system(method='zoh') + discrete forced_response, 1e-9
    y_ctl = np.asarray(control.forced_response(control.sample_system(ss, dt, method="zoh"),
                                               T=t, U=u).outputs)
    assert np.max(np.abs(y_ctl - y_zoh)) < 1e-9 * max(1.0, np.max(np.abs(y_zoh)))
    y_zoh = refutil.shift(y_zoh, t, delay)
    # FOH and ZOH readings differ by O(dt) (the hold lags the input by about dt/2) except right
    # after the input jump, where FOH ramps over one step: 10 % of the range
    assert np.max(np.abs(y_foh - y_zoh)) < 1e-1 * max(1.0, np.max(np.abs(y_foh)))
    return {"ramp": {"t": t, "y": ramp}, "forced": {"t": t, "u": u, "y_foh": y_foh, "y_zoh": y_zoh}}


def is_biproper(sys):
    d = np.asarray(control.ss(sys).D) if isinstance(sys, control.TransferFunction) else sys.D
    return abs(float(np.asarray(d).reshape(-1)[0])) > 0


def build(entry):
    name, tags, model, delay, ov = entry
    print(name, flush=True)
    rec = {"name": name, "tags": tags}
    if isinstance(model, tuple):
        a, b, c, d = model
        sys = control.ss(a, b, c, d)
        rec["ss"] = {"a": a, "b": b, "c": c, "d": d, "delay": delay}
    else:
        sys = model
        rec["tf"] = {"num": np.asarray(sys.num[0][0], float), "den": np.asarray(sys.den[0][0], float),
                     "delay": delay}
    poles = np.asarray(control.poles(sys), complex)
    zeros = np.asarray(control.zeros(sys), complex)
    # QZ returns numerically infinite zeros as huge finite numbers (|z| ~ 1e18 for the 7-state
    # model): drop |z| > 1e8 * max|pole| (documented as "numerically infinite")
    zeros = zeros[np.isfinite(zeros)]
    zeros = zeros[np.abs(zeros) <= 1e8 * max(1.0, np.max(np.abs(poles)))]
    rec["poles"] = refutil.complex_pairs(poles)
    rec["zeros"] = refutil.complex_pairs(zeros)
    unstable = bool(np.any(poles.real > 1e-9))
    integrating = bool(np.any(np.abs(poles) <= 1e-9))
    dc = complex(math.inf) if integrating else complex(control.dcgain(sys))
    infinite = not np.isfinite(dc)
    rec["dcgain"] = None if infinite else float(dc.real)
    rec["dcgain_infinite"] = bool(infinite)

    t = time_grid(poles, delay, ov)
    ystep = refutil.shift(np.asarray(control.step_response(sys, T=t).outputs), t, delay)
    # stable systems: lengthen the automatic horizon until the last sample is within 5e-4 of dcgain
    while (not (unstable or integrating or "t_end" in ov)
           and abs(ystep[-1] - dc.real) > 5e-4 * abs(dc.real)):
        ov = dict(ov, t_end=2 * t[-1])
        t = time_grid(poles, delay, ov)
        ystep = refutil.shift(np.asarray(control.step_response(sys, T=t).outputs), t, delay)
    rec["step"] = {"t": t, "y": ystep}
    if is_biproper(sys):
        rec["impulse"] = None
    else:
        yimp = refutil.shift(np.asarray(control.impulse_response(sys, T=t).outputs), t, delay)
        rec["impulse"] = {"t": t, "y": yimp}

    if name in FORCED:
        rec.update(forced_responses(sys, t, delay))

    w = freq_grid(poles, zeros, delay, ov)
    rec["bode"] = refutil.bode(sys, w, delay)
    rec["nyquist"] = refutil.nyquist(sys, w, delay)

    wlo, whi = w[0] / 100, w[-1] * (1 if delay > 0 else 100)
    exact, wc_all, w180_all = refutil.delay_margins(sys, delay, wlo, whi)
    if delay > 0:
        margins = exact
        rec["margins_method"] = "exact root finding (refutil.delay_margins, brentq)"
    else:
        margins = refutil.control_margins(sys)
        rec["margins_method"] = "control.stability_margins"
        check_margins(name, margins, exact)
    margins["bandwidth"] = bandwidth(name, sys, dc)
    rec["margins"] = margins
    rec["all_gain_crossovers"] = wc_all
    rec["all_phase_crossovers"] = w180_all
    rec["resonance"] = refutil.resonance(sys, w[0], w[-1])
    if unstable or integrating or infinite:
        rec["step_info"] = None
    else:
        rec["step_info"] = refutil.step_info(ystep, t, dc.real)
    validate(name, rec, dc, unstable, integrating, delay)
    return rec


def bandwidth(name, sys, dc=None):
    """-3 dB bandwidth: python-control's algorithm (control.bandwidth, lti.py) -- first frequency of
    freqplot._default_frequency_range(sys) where |G| < |dcgain| 10^(-3/20), refined by
    scipy.optimize.root_scalar(method='bisect') -- but with |dcgain| in the grid search too:
    control.bandwidth 0.10.2 compares |G| with the SIGNED dcgain there and returns inf for every
    system with negative DC gain.  Equal to control.bandwidth when dcgain > 0 (asserted).  None
    for infinite DC gain (python-control: nan) and when |G| never drops (python-control: inf).
    dc: the DC gain build() settled on (infinite for a pole at the origin); control.dcgain(sys)
    when not given (gen_loop_fixtures' closed loops)."""
    import scipy.optimize
    from control.freqplot import _default_frequency_range
    if dc is None:
        dc = complex(control.dcgain(sys))
    if not np.isfinite(dc):
        return None
    level = abs(dc) * 10 ** (-3 / 20)
    omega = _default_frequency_range(sys)
    mag = np.abs(refutil.freq_resp(sys, omega))
    idx = np.nonzero(mag - level < 0)[0]
    if idx.shape[0] == 0:
        bw = None
    else:
        res = scipy.optimize.root_scalar(lambda w: abs(sys(w * 1j)) - level,
                                         bracket=[omega[idx[0] - 1], omega[idx[0]]],
                                         method="bisect")
        bw = float(abs(res.root))
    if dc.real > 0:
        ref = control.bandwidth(sys)
        assert (bw is None and not np.isfinite(ref)) or abs(bw - ref) <= 1e-12 * ref, (name, bw, ref)
    return bw


def check_margins(name, pc, ex):
    """python-control's polynomial margins vs exact root finding: relative 1e-6 (PM absolute 1e-6
    deg)."""
    for k in ("gain_margin", "phase_margin", "phase_crossover", "gain_crossover"):
        a, b = pc[k], ex[k]
        if (a is None) != (b is None):
            raise AssertionError(f"{name}: {k} control={a} exact={b}")
        if a is not None:
            tol = 1e-6 if k == "phase_margin" else 1e-6 * max(abs(a), 1e-12)
            if abs(a - b) > tol and not (k == "phase_margin" and abs(abs(a - b) - 360) < tol):
                raise AssertionError(f"{name}: {k} control={a} exact={b}")


def validate(name, rec, dc, unstable, integrating, delay):
    t, y = np.asarray(rec["step"]["t"]), np.asarray(rec["step"]["y"])
    assert np.all(np.isfinite(y)), name
    if not unstable and not integrating:
        # the horizon must show the settled value: final step sample vs dcgain, 1e-3 relative
        assert abs(y[-1] - dc.real) <= 1e-3 * abs(dc.real), (name, y[-1], dc)
        # Bode magnitude at the lowest frequency vs |dcgain|, 1 % (the grid starts >= 1.5 decades
        # below the slowest feature, so the deviation is O((w/p)^2))
        assert abs(rec["bode"]["mag"][0] - abs(dc)) <= 1e-2 * abs(dc), (name, rec["bode"]["mag"][0], dc)
    if rec["impulse"] is not None:
        # the running integral of the impulse response is the step response (trapezoid, error
        # O((|p|max dt)^2 / 12) relative)
        yi = np.asarray(rec["impulse"]["y"])
        integ = np.concatenate([[0.0], np.cumsum(0.5 * (yi[1:] + yi[:-1]) * np.diff(t))])
        err = np.max(np.abs(integ - y)) / max(1.0, np.max(np.abs(y)))
        pmax = max(abs(complex(p[0], p[1])) for p in rec["poles"])
        assert err < 5e-3 + (pmax * (t[1] - t[0])) ** 2 / 6, (name, err)
    if delay > 0:
        k = int(round(delay / (t[1] - t[0])))
        assert np.all(y[:k] == 0.0), name
    ph = np.asarray(rec["bode"]["phase_deg"])
    assert -360.0 - 1e-9 <= ph[0] <= 1e-9, (name, ph[0])
    cross_check_scipy(name, rec, delay)
    if name.startswith("pt2_zeta_"):
        # analytic PT2 resonance: w_r = wn sqrt(1 - 2 zeta^2), peak K/(2 zeta sqrt(1 - zeta^2))
        den = rec["tf"]["den"]
        wn = math.sqrt(den[2] / den[0])
        zeta = den[1] / (2 * den[0] * wn)
        k = rec["tf"]["num"][-1] / den[2]
        res = rec["resonance"]
        if zeta < 1 / math.sqrt(2):
            assert abs(res["frequency"] - wn * math.sqrt(1 - 2 * zeta ** 2)) < 1e-6 * wn, name
            assert abs(res["peak"] - k / (2 * zeta * math.sqrt(1 - zeta ** 2))) < 1e-9 * k, name
        else:
            assert res["peak"] is None, name


def cross_check_scipy(name, rec, delay):
    """Independent code path: scipy.signal.step / scipy.signal.impulse (scipy's own tf2ss and lsim)
    on the same grid agree with python-control to 1e-7 of max|y| (delay shifted the same way)."""
    import scipy.signal
    if "tf" in rec:
        lti = scipy.signal.lti(rec["tf"]["num"], rec["tf"]["den"])
    else:
        ss = rec["ss"]
        lti = scipy.signal.lti(np.asarray(ss["a"]), np.asarray(ss["b"]), np.asarray(ss["c"]),
                               np.asarray(ss["d"]))
    t = np.asarray(rec["step"]["t"])
    _, ys = scipy.signal.step(lti, T=t)
    ys = refutil.shift(ys, t, delay)
    y = np.asarray(rec["step"]["y"])
    assert np.max(np.abs(ys - y)) <= 1e-7 * max(1.0, np.max(np.abs(y))), (name, np.max(np.abs(ys - y)))
    if rec["impulse"] is not None:
        _, yi = scipy.signal.impulse(lti, T=t)
        yi = refutil.shift(yi, t, delay)
        y = np.asarray(rec["impulse"]["y"])
        assert np.max(np.abs(yi - y)) <= 1e-7 * max(1.0, np.max(np.abs(y))), \
            (name, np.max(np.abs(yi - y)))


def main():
    names = [e[0] for e in SYSTEMS]
    assert len(names) == len(set(names))
    systems = [build(e) for e in SYSTEMS]
    data = {"generator": "tests/reference/gen_lti_fixtures.py", "versions": refutil.versions(),
            "systems": systems}
    size = refutil.write_json(OUT, data)
    print(f"wrote {len(systems)} systems, {size / 1e6:.2f} MB to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
