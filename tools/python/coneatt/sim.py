"""host_sim's sample stream from Python, and coneatt-sim's scoring.

`stream(args)` runs host_sim's truth + gyro error model (the same C code as `coneatt-sim`, flags
parsed by its own SimParseArgs) and returns every measured sample with the truth at its time;
`coneatt_for(s)` makes a Coneatt configured exactly as coneatt-sim configures the library;
`score(att, s)` computes coneatt-sim's error keys (max_abs_err_deg, max_signed_err_deg,
max_abs_err_time_s, final_err_deg, final_wrapped_err_deg with the same arithmetic in numpy;
max/final attitude and roll errors by host_sim's own C code) from the binding's attitudes, so a
run through the binding can be compared with `coneatt-sim --json` bit for bit.
"""
from dataclasses import dataclass

import numpy as np

from . import Coneatt, ffi, lib

TWO_PI = 6.28318530717958647692          # host_sim/scenario.c
RAD_TO_DEG = 180.0 / 3.14159265358979323846
AXES = ("precession", "nutation", "spin")


class SimArgsError(ValueError):
    """coneatt-sim's parser refused the flags."""


@dataclass
class Stream:
    rate_hz: float
    correction: int
    precision: str
    initial: tuple              # library initial (precession, nutation, spin), rad
    reference_nutation: float   # rad
    rates64: np.ndarray         # (N, 3) rad/s
    rates32: np.ndarray         # the same rounded to float32
    t: np.ndarray               # s
    precession_turns: np.ndarray
    precession_frac: np.ndarray
    nutation: np.ndarray        # rad
    spin_turns: np.ndarray
    spin_frac: np.ndarray

    def rates(self):
        """The samples the chosen precision's library sees (q31: the double ones, rounded to Q20
        in the C loop as coneatt-sim rounds them)."""
        return self.rates32 if self.precision == "f32" else self.rates64


def _argv(args):
    keep = [ffi.new("char[]", a.encode()) for a in ["coneatt-sim"] + [str(x) for x in args]]
    return keep, ffi.new("char *[]", keep)


def stream(args):
    """The run coneatt-sim would make with these flags (a list like ["--scenario", "S9"]):
    samples and truth, as a Stream. SimArgsError for flags coneatt-sim refuses."""
    keep, argv = _argv(args)
    info = ffi.new("CpySimInfo *")
    err = ffi.new("char[256]")
    if lib.CpySimInfoFromArgs(len(keep), argv, info, err, 256) != 0:
        raise SimArgsError(ffi.string(err).decode())
    n = int(info.count)
    a = {"rates64": np.empty((n, 3)), "rates32": np.empty((n, 3), np.float32),
         "t": np.empty(n), "precession_turns": np.empty(n, np.int64),
         "precession_frac": np.empty(n), "nutation": np.empty(n),
         "spin_turns": np.empty(n, np.int64), "spin_frac": np.empty(n)}

    def p(key, ctype):
        return ffi.cast(ctype, ffi.from_buffer(a[key]))
    if lib.CpySimSamples(len(keep), argv, n, p("rates64", "double *"), p("rates32", "float *"),
                         p("t", "double *"), p("precession_turns", "int64_t *"),
                         p("precession_frac", "double *"), p("nutation", "double *"),
                         p("spin_turns", "int64_t *"), p("spin_frac", "double *"),
                         err, 256) != 0:
        raise SimArgsError(ffi.string(err).decode())
    return Stream(rate_hz=float(info.rateHz), correction=int(info.correction),
                  precision={0: "f32", 1: "f64", 2: "q31"}[int(info.precision)],
                  initial=tuple(float(v) for v in info.initial),
                  reference_nutation=float(info.referenceNutation), **a)


def coneatt_for(s):
    """A Coneatt set up as coneatt-sim sets up the library for Stream s."""
    return Coneatt(s.precision, sample_rate_hz=s.rate_hz, initial_precession=s.initial[0],
                   initial_nutation=s.initial[1], initial_spin=s.initial[2],
                   correction=int(s.correction), reference_nutation_rad=s.reference_nutation)


def errors_deg(att, s):
    """att: Attitudes from update(..., raw=True). (rows scored, sample indices, errors (M, 3)
    deg) as coneatt-sim scores them: at every row where the
    attitude's sample index changes (the initial attitude excluded), estimate minus truth at
    that index, precession and spin as total-angle differences (whole turns apart)."""
    idx = att.index.astype(np.int64)
    prev = np.concatenate(([0], idx[:-1]))
    rows = np.nonzero(idx != prev)[0]
    k = idx[rows]
    e = np.empty((len(rows), 3))
    e[:, 0] = (TWO_PI * (att.precession_rev[rows].astype(np.float64) -
                         s.precession_turns[k].astype(np.float64)) +
               (att.precession_rad[rows] - TWO_PI * s.precession_frac[k])) * RAD_TO_DEG
    e[:, 1] = (att.nutation[rows] - s.nutation[k]) * RAD_TO_DEG
    e[:, 2] = (TWO_PI * (att.spin_rev[rows].astype(np.float64) -
                         s.spin_turns[k].astype(np.float64)) +
               (att.spin_rad[rows] - TWO_PI * s.spin_frac[k])) * RAD_TO_DEG
    return rows, k, e


def wrap_deg180(d):
    """host_sim's wrap to (-180, 180]."""
    return d - 360.0 * np.ceil((d - 180.0) / 360.0)


def summarise(e, times):
    """coneatt-sim's error keys from errors e (M, 3) in deg at times (M,) s."""
    out = {"max_abs_err_deg": {}, "max_signed_err_deg": {}, "max_abs_err_time_s": {},
           "final_err_deg": {}, "final_wrapped_err_deg": {}}
    for i, ax in enumerate(AXES):
        col = e[:, i]
        if len(col) == 0 or not np.any(np.abs(col) > 0.0):
            mx, sg, tm = 0.0, 0.0, 0.0
        else:
            j = int(np.argmax(np.abs(col)))   # the first of equal maxima, as the C loop
            mx, sg, tm = float(abs(col[j])), float(col[j]), float(times[j])
        fin = float(col[-1]) if len(col) else 0.0
        out["max_abs_err_deg"][ax] = mx
        out["max_signed_err_deg"][ax] = sg
        out["max_abs_err_time_s"][ax] = tm
        out["final_err_deg"][ax] = fin
        out["final_wrapped_err_deg"][ax] = fin if ax == "nutation" else float(wrap_deg180(fin))
    return out


def attitude_errors(est_precession_rad, est_nutation_rad, est_spin_rad, precession_turns,
                    precession_frac, nutation_rad, spin_turns, spin_frac):
    """coneatt-sim's frame-independent errors (host_sim/attitude.h, computed by its C code) of M
    attitudes: estimate as wrapped parts (rad), truth as turns + fraction; the roll continued from
    row 0 (give the initial attitude first). Returns (attitude error deg (M,), roll error deg
    (M,))."""
    arrs = [np.ascontiguousarray(a, dtype=d) for a, d in (
        (est_precession_rad, np.float64), (est_nutation_rad, np.float64),
        (est_spin_rad, np.float64), (precession_turns, np.int64), (precession_frac, np.float64),
        (nutation_rad, np.float64), (spin_turns, np.int64), (spin_frac, np.float64))]
    m = len(arrs[0])
    if any(a.shape != (m,) for a in arrs):
        raise ValueError("attitude_errors: every array must have shape (%d,)" % m)
    ang = np.empty(m)
    roll = np.empty(m)
    types = ["double *"] * 3 + ["int64_t *", "double *", "double *", "int64_t *", "double *"]
    ptrs = [ffi.cast(t, ffi.from_buffer(a)) for t, a in zip(types, arrs)]
    if lib.CpyAttitudeErrors(m, *ptrs, ffi.cast("double *", ffi.from_buffer(ang)),
                             ffi.cast("double *", ffi.from_buffer(roll))) != 0:
        raise ValueError("attitude_errors: refused")
    return ang, roll


def summarise_attitude(ang, roll):
    """coneatt-sim's max/final attitude and roll error keys from the errors of the updates."""
    out = {"max_attitude_err_deg": 0.0, "max_roll_err_deg": 0.0,
           "final_attitude_err_deg": 0.0, "final_roll_err_deg": 0.0}
    if len(ang):
        out["max_attitude_err_deg"] = max(0.0, float(np.max(ang)))
        out["max_roll_err_deg"] = max(0.0, float(np.max(np.abs(roll))))
        out["final_attitude_err_deg"] = float(ang[-1])
        out["final_roll_err_deg"] = float(roll[-1])
    return out


def score(att, s):
    """coneatt-sim's error keys for Attitudes att (from update(..., raw=True)) of Stream s."""
    rows, k, e = errors_deg(att, s)
    res = summarise(e, s.t[k])
    res["updates"] = int(len(k))
    # the frame-independent errors: the initial attitude (row 0) first, as coneatt-sim scores it
    r = np.concatenate(([0], rows))
    kk = np.concatenate(([int(att.index[0])], k))
    ang, roll = attitude_errors(att.precession_rad[r], att.nutation[r], att.spin_rad[r],
                                s.precession_turns[kk], s.precession_frac[kk], s.nutation[kk],
                                s.spin_turns[kk], s.spin_frac[kk])
    res.update(summarise_attitude(ang[1:], roll[1:]))
    return res
