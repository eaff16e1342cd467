"""Shared helpers for the servodyn reference-fixture generators.

Every number written by the generators comes from python-control 0.10.2, scipy or numpy; this module
only wraps those calls so that all fixture files use the same conventions:

* complex numbers are written as ``[re, im]`` pairs, sorted by (re, im);
* ``inf``/``nan`` never appear in a file: they become ``null`` (see :func:`clean`);
* frequency responses are evaluated exactly (``sys(1j*w)`` = python-control ``LTI.__call__``),
  a dead time T multiplies them by ``exp(-j*w*T)`` exactly;
* Bode phase: the rational part is unwrapped with ``control.unwrap`` (python-control's own helper),
  the exact delay phase ``-w*T`` is added afterwards, and the whole curve is shifted by a multiple of
  360 deg with python-control's ``bode_plot`` rule (``initial_phase=None``): if the phase at the lowest
  frequency is more than 180 deg away from -180 deg it is shifted by 360*round((phi0+180)/360), so
  the phase at the lowest frequency lies in [-360, 0] deg.  k integrators therefore start near -90k
  (k = 1..3); a system whose low-frequency phase is slightly positive (lead, PD) starts near -360.
* margins of systems WITH dead time come from :func:`delay_margins` (exact frequency response,
  dense grid + ``scipy.optimize.brentq``, python-control's selection rules); systems without dead
  time use ``control.stability_margins`` and are cross-checked against :func:`delay_margins`.
"""

import json
import math

import control
import numpy as np
import scipy
import scipy.optimize


def nice_ceil(x):
    """Round x up to 1, 2 or 5 times a power of ten (a plot's horizon or step count)."""
    e = 10 ** math.floor(math.log10(x))
    for m in (1, 2, 5, 10):
        if m * e >= x * (1 - 1e-12):
            return m * e
    return 10 * e


def versions():
    """Versions of the reference libraries, written into every fixture file."""
    return {"control": control.__version__, "scipy": scipy.__version__, "numpy": np.__version__}


def clean(x):
    """Recursively convert numpy types to JSON types; inf and nan become None (JSON null)."""
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    if isinstance(x, np.ndarray):
        return [clean(v) for v in x.tolist()]
    if isinstance(x, (np.bool_, bool)):
        return bool(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return None if (math.isnan(x) or math.isinf(x)) else x
    return x


def complex_pairs(values):
    """Complex values as [[re, im], ...] sorted by (re, im); tiny |im| < 1e-12*|z| snapped to 0."""
    out = []
    for z in np.atleast_1d(np.asarray(values, dtype=complex)):
        re, im = float(z.real), float(z.imag)
        if abs(im) <= 1e-12 * max(1.0, abs(z)):
            im = 0.0
        out.append([re, im])
    return sorted(out)


def write_json(path, data):
    """Write ``data`` as JSON with indent=1 but with flat numeric lists on one line (file size)."""
    data = clean(data)

    def is_flat(v):
        return isinstance(v, list) and all(
            (isinstance(e, (int, float)) and not isinstance(e, bool)) or e is None for e in v)

    def is_pairs(v):
        return isinstance(v, list) and len(v) > 0 and all(is_flat(e) for e in v)

    def enc(v, level):
        pad = " " * level
        if isinstance(v, dict):
            if not v:
                return "{}"
            items = [f'{pad} {json.dumps(k)}: {enc(val, level + 1)}' for k, val in v.items()]
            return "{\n" + ",\n".join(items) + "\n" + pad + "}"
        if is_flat(v) or is_pairs(v):
            return json.dumps(v, allow_nan=False)
        if isinstance(v, list):
            if not v:
                return "[]"
            items = [pad + " " + enc(e, level + 1) for e in v]
            return "[\n" + ",\n".join(items) + "\n" + pad + "]"
        return json.dumps(v, allow_nan=False)

    text = enc(data, 0) + "\n"
    json.loads(text)  # round-trip check
    with open(path, "w") as f:
        f.write(text)
    return len(text)


def freq_resp(sys, w, delay=0.0):
    """Exact complex frequency response G(jw)*exp(-jwT) (python-control ``sys(1j*w)``)."""
    w = np.asarray(w, dtype=float)
    g = np.asarray(sys(1j * w, warn_infinite=False), dtype=complex).reshape(-1)
    return g * np.exp(-1j * w * delay)


def bode_phase(sys, w, delay=0.0):
    """Unwrapped phase in degrees with python-control's bode_plot starting-phase rule (see module doc).

    Raises if two neighbouring frequencies of the rational part differ by more than 90 deg, i.e. if
    the grid is too coarse for the unwrapping to be unambiguous."""
    w = np.asarray(w, dtype=float)
    g = freq_resp(sys, w)
    ph = control.unwrap(np.angle(g))
    if len(ph) > 1 and np.max(np.abs(np.diff(ph))) > math.pi / 2:
        raise ValueError("frequency grid too coarse for unambiguous phase unwrapping: max step "
                         f"{np.degrees(np.max(np.abs(np.diff(ph)))):.1f} deg")
    ph = ph - w * delay
    ref = -math.pi
    if abs(ph[0] - ref) > math.pi:
        ph = ph - 2 * math.pi * round((ph[0] - ref) / (2 * math.pi))
    return np.degrees(ph)


def bode(sys, w, delay=0.0):
    g = freq_resp(sys, w, delay)
    mag = np.abs(g)
    return {"w": w, "mag": mag, "mag_db": 20 * np.log10(mag), "phase_deg": bode_phase(sys, w, delay)}


def nyquist(sys, w, delay=0.0):
    g = freq_resp(sys, w, delay)
    return {"w": w, "re": g.real, "im": g.imag}


def _dense_grid(sys, wmin, wmax, n=40000):
    return np.logspace(math.log10(wmin), math.log10(wmax), n)


def all_crossings(sys, delay, wmin, wmax, n=40000):
    """All gain crossovers (|G|=1) and phase crossovers (Im G = 0 with Re G <= 0) of the exact
    frequency response G(jw)exp(-jwT) on [wmin, wmax]: sign changes on a dense log grid of n points,
    each refined by scipy.optimize.brentq (xtol=1e-14, rtol=1e-14).  w = 0 counts as a phase
    crossover when G(0) is finite, real and negative (as in python-control's polynomial method)."""
    w = _dense_grid(sys, wmin, wmax, n)
    g = freq_resp(sys, w, delay)

    def mag1(x):
        return abs(freq_resp(sys, [x], delay)[0]) - 1.0

    def imag(x):
        return freq_resp(sys, [x], delay)[0].imag

    wc = []
    m = np.abs(g) - 1.0
    for i in np.nonzero(np.diff(np.sign(m)))[0]:
        wc.append(scipy.optimize.brentq(mag1, w[i], w[i + 1], xtol=1e-14, rtol=1e-14))
    w180 = []
    g0 = complex(control.dcgain(sys))
    if np.isfinite(g0) and g0.real < 0:
        w180.append(0.0)
    im = g.imag
    for i in np.nonzero(np.diff(np.sign(im)))[0]:
        r = scipy.optimize.brentq(imag, w[i], w[i + 1], xtol=1e-14, rtol=1e-14)
        gr = freq_resp(sys, [r], delay)[0]
        # reject sign changes through a pole (|G| huge) and the crossings at 0 deg
        if gr.real <= 0 and abs(gr) < 1e8:
            w180.append(r)
    return np.array(sorted(wc)), np.array(sorted(w180))


def select_margins(sys, delay, wc, w180):
    """python-control's stability_margins selection: GM = 1/|G(jw180)| closest to 1 in |log GM|,
    PM = mod(angle(G(jwc)) deg, 360) - 180 with the smallest |PM|.  Returns the dict of the schema."""
    gm = pm = wpc = wgc = None
    if len(w180):
        gms = 1.0 / np.abs(freq_resp(sys, w180, delay))
        k = int(np.argmin(np.abs(np.log(gms))))
        gm, wpc = float(gms[k]), float(w180[k])
    if len(wc):
        pms = np.remainder(np.degrees(np.angle(freq_resp(sys, wc, delay))), 360.0) - 180.0
        k = int(np.argmin(np.abs(pms)))
        pm, wgc = float(pms[k]), float(wc[k])
    dm = math.radians(pm) / wgc if (pm is not None and wgc and wgc > 0) else None
    return {"gain_margin": gm, "phase_margin": pm, "phase_crossover": wpc,
            "gain_crossover": wgc, "delay_margin": dm}


def delay_margins(sys, delay, wmin, wmax):
    """Margins of G(s)exp(-sT) by exact root finding (see all_crossings, select_margins)."""
    wc, w180 = all_crossings(sys, delay, wmin, wmax)
    return select_margins(sys, delay, wc, w180), wc, w180


def control_margins(sys):
    """control.stability_margins(sys) (method='best') mapped to the schema; inf/nan -> None.
    delay_margin = phase_margin[rad] / gain_crossover (not a python-control quantity).

    One correction, see :func:`_drop_origin_phase_crossing`: a phase crossover python-control
    reports at w = 0 on a system with a pole at the origin is a rounding artefact and is dropped;
    the margins are then selected from the remaining crossings by python-control's own rule
    (gain margin closest to 1 on a log scale, phase margin smallest in magnitude)."""
    gms, pms, _sms, wpcs, wgcs, _wmss = control.stability_margins(sys, returnall=True)
    gms, wpcs = _drop_origin_phase_crossing(sys, np.asarray(gms), np.asarray(wpcs))
    gm, wpc = _closest_to_one(gms, wpcs)
    if len(pms):
        k = int(np.argmin(np.abs(pms)))
        pm, wgc = pms[k], wgcs[k]
    else:
        pm, wgc = math.inf, math.nan
    out = {"gain_margin": gm, "phase_margin": pm, "phase_crossover": wpc, "gain_crossover": wgc}
    out = {k: (None if (v is None or not np.isfinite(v)) else float(v)) for k, v in out.items()}
    if out["gain_margin"] is None:
        out["phase_crossover"] = None
    if out["phase_margin"] is None:
        out["gain_crossover"] = None
    pm, wgc = out["phase_margin"], out["gain_crossover"]
    out["delay_margin"] = math.radians(pm) / wgc if (pm is not None and wgc) else None
    return out


def _drop_origin_phase_crossing(sys, gms, wpcs):
    """Remove a phase crossover at w = 0 when sys has a pole at the origin (|p| <= 1e-9 rad/s).

    For an ss model the integrator's eigenvalue comes out of LAPACK as +-1e-14 or so, its sign
    depending on the BLAS kernel the machine picks (hydraulic_7state: +4.07e-14 on an AMD EPYC
    with OpenBLAS 0.3.31 Haswell kernels, negative where the committed fixture was made).  With the
    positive sign the transfer function's constant denominator coefficient is negative, L(0) is a
    huge negative real number and stability_margins reports a phase crossover at w = 0 with gain
    margin 1/|L(0)| ~ 1e-14.  The true system has |L(jw)| -> inf as w -> 0 and phase -90k deg
    there: no crossover exists at w = 0 (refutil.delay_margins, which scans w > 0, agrees)."""
    poles = np.asarray(control.poles(sys), complex)
    if not np.any(np.abs(poles) <= 1e-9):
        return gms, wpcs
    keep = wpcs != 0.0
    return gms[keep], wpcs[keep]


def _closest_to_one(gms, wpcs):
    """python-control's gain-margin selection (stability_margins, returnall=False): the gain margin
    with the smallest |log GM| and its phase crossover; (inf, nan) when none is finite."""
    if len(gms) == 0 or np.isinf(gms).all():
        return math.inf, math.nan
    with np.errstate(divide="ignore"):
        k = int(np.argmin(np.abs(np.log(gms))))
    return gms[k], wpcs[k]


def resonance(sys, wmin, wmax, n=20000):
    """Resonance peak max|G(jw)| on a dense log grid over [wmin, wmax] (n points), refined by
    scipy.optimize.minimize_scalar(method='bounded', xatol=1e-12) of -|G| in log10(w) between the
    neighbours of the best grid point.  None (null) when the grid maximum is at either end of the
    grid (monotone / no interior peak) or does not exceed |G(j wmin)| by at least 1e-9 relative."""
    w = _dense_grid(sys, wmin, wmax, n)
    mag = np.abs(freq_resp(sys, w))
    k = int(np.argmax(mag))
    if k == 0 or k == len(w) - 1 or mag[k] <= mag[0] * (1 + 1e-9):
        return {"peak": None, "frequency": None}
    lo, hi = math.log10(w[k - 1]), math.log10(w[k + 1])
    res = scipy.optimize.minimize_scalar(
        lambda lw: -abs(freq_resp(sys, [10 ** lw])[0]), bounds=(lo, hi), method="bounded",
        options={"xatol": 1e-12})
    wr = 10 ** res.x
    return {"peak": float(abs(freq_resp(sys, [wr])[0])), "frequency": float(wr)}


def shift(y, t, delay):
    """Exact dead-time shift of a response sampled on the uniform grid t: y_T(t) = y(t - T), 0 for
    t < T.  Requires T to be an integer multiple of the grid step (asserted)."""
    if delay == 0:
        return np.asarray(y)
    dt = t[1] - t[0]
    k = int(round(delay / dt))
    assert abs(k * dt - delay) < 1e-9 * max(1.0, delay), "delay must be a multiple of dt"
    out = np.zeros_like(y)
    out[k:] = y[: len(y) - k]
    return out


def step_info(y, t, yfinal):
    """control.step_info on the sampled response (y, t) with the given final value (= dcgain),
    defaults: SettlingTimeThreshold=0.02, RiseTimeLimits=(0.1, 0.9); key SteadyStateValue is
    renamed SteadyState (schema)."""
    info = control.step_info(np.asarray(y), T=np.asarray(t), yfinal=yfinal)
    info = dict(info)
    info["SteadyState"] = info.pop("SteadyStateValue")
    return {k: float(v) for k, v in info.items()}
