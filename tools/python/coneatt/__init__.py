"""coneatt from Python: the cone-attitude library (lib/coneatt) through a cffi API-mode binding.

    import numpy as np, coneatt
    with coneatt.Coneatt("f32", sample_rate_hz=2000.0, initial_nutation=np.radians(5)) as ca:
        att = ca.update(rates)          # rates: (N, 3) float array, body rates in rad/s
        att.spin[-1]                    # total roll (rad), revolutions included

`Coneatt.update` runs the whole loop in C (one call for N samples) and returns one row per input
sample: the attitude after that sample (index, δ1 total, δ2, δ3 total), the library's status for
it and what the sample sequencer did. Samples go through the firmware's sequencer policy
(firmware/app.c): a gap of up to `max_gap_fill` missing sequence numbers is filled by linear
interpolation, a longer one is flagged and not filled, duplicates and older numbers are dropped,
a sample the library refuses counts as missing and is filled by the next gap fill.

Errors: every library status other than OK raises ConeattError naming the status (with
errors="raise", the default; the call stops after the offending row and the exception carries
the rows done in `.partial`), or is returned in the status array (errors="return"). Bad
arguments raise TypeError/ValueError; a closed object raises ClosedError.
"""
from dataclasses import dataclass, field

import numpy as np

from . import _coneatt

__version__ = "0.2.0"
__all__ = ["Coneatt", "Attitudes", "ConeattError", "ClosedError", "status_name", "status_text",
           "STATUS",
           "FLAGS", "settings_default", "body_rates_from_cone", "cone_rates_from_body",
           "PRECISIONS", "CORRECTIONS"]

ffi = _coneatt.ffi
lib = _coneatt.lib

PRECISIONS = ("f32", "f64", "q31")
FLOAT_PRECISIONS = ("f32", "f64")


def _enum_names(ctype, prefix):
    return {v: k[len(prefix):].lower() for v, k in ffi.typeof(ctype).elements.items()}


#: status code -> enum name (CONEATT_OK, CONEATT_ERR_...). The cdef names the codes the binding
#: raises itself; codes added to the library later get a name from ConeattStatusName.
STATUS = dict(sorted(ffi.typeof("ConeattStatus").elements.items()))
for _code in range(len(STATUS), 32):
    _text = ffi.string(lib.ConeattStatusName(_code)).decode()
    if _text.startswith("unknown") or not _text.replace("_", "").isalnum():
        break
    STATUS[_code] = "CONEATT_ERR_" + _text.upper()
#: correction name ("none", "paper", ...) -> enum value
CORRECTIONS = {name: v for v, name in _enum_names("ConeattCorrection",
                                                 "CONEATT_CORRECTION_").items()}
#: sequencer flag name -> bit (Attitudes.flags)
FLAGS = {"filled": lib.CPY_FLAG_FILLED, "large_gap": lib.CPY_FLAG_LARGE_GAP,
         "duplicate": lib.CPY_FLAG_DUPLICATE, "out_of_order": lib.CPY_FLAG_OUT_OF_ORDER,
         "resync": lib.CPY_FLAG_RESYNC, "rejected": lib.CPY_FLAG_REJECTED,
         "fill_failed": lib.CPY_FLAG_FILL_FAILED}
#: Attitudes.status of a row whose sample never reached the library (duplicate, out of order)
STATUS_DROPPED = lib.CPY_STATUS_DROPPED

FIRMWARE_MAX_GAP_FILL = 256     # firmware/app.c appSettingsDefault.maxGapFillSamples
FIRMWARE_RESYNC_AFTER = 16      # appSettingsDefault.resyncAfterOutOfOrder
UINT32_MAX = 0xFFFFFFFF


def _num(v):
    return float(v) if isinstance(v, float) else int(v)


def status_name(code):
    """The enum name of a status code (4 -> 'CONEATT_ERR_NON_FINITE_INPUT'); ValueError for a
    code the library does not have."""
    try:
        return STATUS[int(code)]
    except KeyError:
        raise ValueError("no coneatt status %r" % (code,))


def status_text(code):
    """The library's own short text for a status (ConeattStatusName: 4 -> 'non_finite_input')."""
    return ffi.string(lib.ConeattStatusName(int(code))).decode()


class ConeattError(Exception):
    """A library status other than CONEATT_OK. .status (int), .name (str), .row (input row, or
    None), .partial (Attitudes of the rows done before the error, or None)."""

    def __init__(self, status, what=None, row=None, partial=None):
        self.status = int(status)
        self.name = status_name(status)
        self.row = row
        self.partial = partial
        where = "" if row is None else " at row %d" % row
        super().__init__("%s (%s)%s%s" % (self.name, status_text(status), where,
                                          (": " + what) if what else ""))


class ClosedError(ValueError):
    """The Coneatt object was closed."""


def _precision(p):
    if p not in PRECISIONS:
        raise ValueError("precision must be one of %s, not %r" % (", ".join(PRECISIONS), p))
    return p


def _float_precision(p):
    if p not in FLOAT_PRECISIONS:
        raise ValueError("precision must be one of %s here, not %r" % (
            ", ".join(FLOAT_PRECISIONS), p))
    return p


def _check(status, what):
    if status != lib.CONEATT_OK:
        raise ConeattError(status, what)


# Python keyword -> settings field
_SETTINGS_FIELDS = {
    "sample_rate_hz": "sampleRateHz",
    "correction": "correction",
    "reference_nutation_rad": "referenceNutationRad",
    "nutation_limit_rad": "nutationLimitRad",
    "min_radial_rate_radps": "minRadialRateRadps",
    "max_rate_radps": "maxRateRadps",
}
_INITIAL_FIELDS = {"initial_precession": "precession", "initial_nutation": "nutation",
                   "initial_spin": "spin"}


def settings_default(precision="f32"):
    """The library's default settings (coneattSettingsDefault_fXX) as a dict of the keyword
    names Coneatt takes (angles in rad, rates in rad/s, Hz)."""
    p = _precision(precision)
    d = getattr(lib, "coneattSettingsDefault_" + ("f64" if p == "q31" else p))
    out = {k: (float(getattr(d, f)) if k != "correction" else
               _enum_names("ConeattCorrection", "CONEATT_CORRECTION_")[int(d.correction)])
           for k, f in _SETTINGS_FIELDS.items()}
    out.update({k: float(getattr(d.initial, f)) for k, f in _INITIAL_FIELDS.items()})
    return out


@dataclass
class Attitudes:
    """One row per input sample: the attitude after it (angles in rad; precession and spin are
    totals, revolutions included = 2π·rev + rad), the library status of the row's own sample
    (STATUS_DROPPED if it never reached the library), sequencer flags (FLAGS) and the count of
    samples the library had accepted after it (fills included, since construction/reset). The
    raw fields (whole revolutions, wrapped part) are None unless update(..., raw=True).
    counters: this call's sequencer and library counts."""
    index: np.ndarray
    precession: np.ndarray
    nutation: np.ndarray
    spin: np.ndarray
    status: np.ndarray
    flags: np.ndarray
    fed: np.ndarray
    precession_rev: np.ndarray
    precession_rad: np.ndarray
    spin_rev: np.ndarray
    spin_rad: np.ndarray
    counters: dict = field(default_factory=dict)

    def __len__(self):
        return len(self.index)


_COUNTER_FIELDS = ("rows", "fed", "filled", "lost", "rejected", "duplicates", "outOfOrder",
                   "largeGaps", "resyncs")
_COUNTER_KEYS = ("rows", "fed", "filled", "lost", "rejected", "duplicates", "out_of_order",
                 "large_gaps", "resyncs")


class Coneatt:
    """One library state (caller-allocated in C, owned by this object).

    Coneatt(precision="f32"|"f64"|"q31", *, sample_rate_hz, initial_precession, initial_nutation,
            initial_spin, correction ("none"|"paper"|"robust"), reference_nutation_rad,
            nutation_limit_rad, min_radial_rate_radps, max_rate_radps, max_gap_fill=256,
            resync_after=16)

    Unset settings take the library defaults (settings_default); reference_nutation_rad
    defaults to initial_nutation when that is given (the README's advice). Invalid settings
    raise ConeattError(CONEATT_ERR_INVALID_SETTINGS). "q31" is the fixed-point twin: settings in
    SI as for the others (converted by ConeattQ31SettingsFromF64), rates in rad/s (rounded to
    Q20 by ConeattQ31RateFromRadps in the C loop), results in rad."""

    def __init__(self, precision="f32", **settings):
        self.precision = _precision(precision)
        self._sfx = "_" + self.precision
        self._real = np.float32 if self.precision == "f32" else np.float64
        # q31: the settings are given in SI (the f64 struct) and converted by the library's own
        # ConeattQ31SettingsFromF64, as coneatt-sim does; rates in rad/s become Q20 in the C loop
        self._si = "_f64" if self.precision == "q31" else self._sfx
        self._closed = False
        max_gap_fill = settings.pop("max_gap_fill", FIRMWARE_MAX_GAP_FILL)
        resync_after = settings.pop("resync_after", FIRMWARE_RESYNC_AFTER)
        for name, v in (("max_gap_fill", max_gap_fill), ("resync_after", resync_after)):
            if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or \
                    not (0 if name == "max_gap_fill" else 1) <= v <= UINT32_MAX:
                raise ValueError("%s must be an integer in [%d, %d], not %r" % (
                    name, 0 if name == "max_gap_fill" else 1, UINT32_MAX, v))
        unknown = set(settings) - set(_SETTINGS_FIELDS) - set(_INITIAL_FIELDS)
        if unknown:
            raise TypeError("unknown setting(s): %s (known: %s)" % (
                ", ".join(sorted(unknown)),
                ", ".join(sorted(set(_SETTINGS_FIELDS) | set(_INITIAL_FIELDS)))))
        if "initial_nutation" in settings and "reference_nutation_rad" not in settings:
            settings["reference_nutation_rad"] = settings["initial_nutation"]
        cs = ffi.new("ConeattSettings%s *" % self._si)
        cs[0] = getattr(lib, "coneattSettingsDefault" + self._si)
        for k, v in settings.items():
            if k == "correction":
                if isinstance(v, str):
                    if v not in CORRECTIONS:
                        raise ValueError("correction must be one of %s, not %r" % (
                            ", ".join(CORRECTIONS), v))
                    v = CORRECTIONS[v]
                elif not isinstance(v, (int, np.integer)) or isinstance(v, bool):
                    raise TypeError("correction must be a name (%s)" % ", ".join(CORRECTIONS))
                cs.correction = int(v)
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise TypeError("%s must be a number, not %s" % (k, type(v).__name__))
            if k in _INITIAL_FIELDS:
                setattr(cs.initial, _INITIAL_FIELDS[k], float(v))
            else:
                setattr(cs, _SETTINGS_FIELDS[k], float(v))
        self._settings = cs
        self._lib_settings = cs
        if self.precision == "q31":
            self._lib_settings = ffi.new("ConeattSettings_q31 *")
            _check(lib.ConeattQ31SettingsFromF64(cs, self._lib_settings),
                   "settings not representable in the q31 formats")
        self._state = ffi.new("ConeattState%s *" % self._sfx)
        # the robust estimator's state (f32/f64), attached by ConeattInitialiseRobust; it lives
        # as long as the state (the state holds a pointer to it)
        self._robust = None
        if cs.correction == lib.CONEATT_CORRECTION_ROBUST and self.precision != "q31":
            self._robust = ffi.new("ConeattRobustState%s *" % self._sfx)
        self._seq = ffi.new("CpySequencer *")
        self._max_gap_fill = int(max_gap_fill)
        self._resync_after = int(resync_after)
        self._fn = {n: getattr(lib, n + self._sfx) for n in (
            "ConeattInitialise", "ConeattUpdate", "ConeattGetAttitude",
            "ConeattGetRollCorrection", "CpyRun")}
        self.reset()

    # -- life cycle
    def reset(self):
        """Back to the initial attitude with the same settings; the sequencer and the counters
        start again."""
        self._alive()
        if self._robust is not None:
            _check(getattr(lib, "ConeattInitialiseRobust" + self._sfx)(
                self._state, self._robust, self._lib_settings), "settings refused")
        else:
            _check(self._fn["ConeattInitialise"](self._state, self._lib_settings),
                   "settings refused")
        lib.CpySequencerInitialise(self._seq, self._max_gap_fill, self._resync_after)
        self._next_implicit = 0
        self._totals = dict.fromkeys(_COUNTER_KEYS, 0)

    def close(self):
        """Releases the state; every later call raises ClosedError. Closing twice is allowed."""
        self._closed = True
        self._state = None
        self._robust = None

    @property
    def closed(self):
        return self._closed

    def __enter__(self):
        self._alive()
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _alive(self):
        if self._closed:
            raise ClosedError("this Coneatt object is closed")

    # -- settings and readings
    @property
    def settings(self):
        """The settings in use, as a dict of Coneatt's keyword names."""
        s = self._settings
        out = {k: float(getattr(s, f)) for k, f in _SETTINGS_FIELDS.items() if k != "correction"}
        out["correction"] = _enum_names("ConeattCorrection",
                                        "CONEATT_CORRECTION_")[int(s.correction)]
        out.update({k: float(getattr(s.initial, f)) for k, f in _INITIAL_FIELDS.items()})
        out.update(max_gap_fill=self._max_gap_fill, resync_after=self._resync_after)
        return out

    @property
    def counters(self):
        """Sequencer and library counts since construction/reset (rows, fed, filled, lost,
        rejected, duplicates, out_of_order, large_gaps, resyncs)."""
        return dict(self._totals)

    def attitude(self):
        """The current attitude: dict with sample_index, precession/spin totals (rad),
        nutation (rad), and the raw (revolutions, angle, angle_low) of precession and spin."""
        self._alive()
        a = ffi.new("ConeattAttitude%s *" % self._sfx)
        _check(self._fn["ConeattGetAttitude"](self._state, a), "ConeattGetAttitude")
        if self.precision == "q31":
            dbl = lib.ConeattQ31AngleTotalRad
            nutation = float(lib.ConeattQ31AngleToRad(a.nutation))
        else:
            dbl = getattr(lib, "ConeattAngleToDouble" + self._sfx)
            nutation = float(a.nutation)
        return {"sample_index": int(a.sampleIndex),
                "precession": float(dbl(ffi.addressof(a, "precession"))),
                "nutation": nutation,
                "spin": float(dbl(ffi.addressof(a, "spin"))),
                "precession_raw": (int(a.precession.revolutions), _num(a.precession.angle),
                                   _num(a.precession.angleLow)),
                "spin_raw": (int(a.spin.revolutions), _num(a.spin.angle),
                             _num(a.spin.angleLow))}

    def roll_correction(self):
        """(total roll correction Σ Δε applied so far in rad (eq. 25), skipped correction
        steps)."""
        self._alive()
        c = ffi.new("ConeattAngle%s *" % self._sfx)
        skips = ffi.new("uint32_t *")
        _check(self._fn["ConeattGetRollCorrection"](self._state, c, skips),
               "ConeattGetRollCorrection")
        dbl = lib.ConeattQ31AngleTotalRad if self.precision == "q31" else \
            getattr(lib, "ConeattAngleToDouble" + self._sfx)
        return float(dbl(c)), int(skips[0])

    def update_one(self, wx, wy, wz):
        """Feeds one sample straight to ConeattUpdate (no sequencer); raises ConeattError on a
        non-OK status. For single samples; use update() for arrays."""
        self._alive()
        w = (float(wx), float(wy), float(wz))
        if self.precision == "q31":
            if not all(np.isfinite(w)):
                raise ConeattError(lib.CONEATT_ERR_NON_FINITE_INPUT, "ConeattUpdate_q31")
            w = tuple(int(lib.ConeattQ31RateFromRadps(x)) for x in w)
        v = ffi.new("ConeattVector3%s *" % self._sfx, w)
        _check(self._fn["ConeattUpdate"](self._state, v), "ConeattUpdate")
        self._seq.accepted += 1        # the C loop reads the attitude by this count

    # -- the loop
    def _rates(self, rates):
        if isinstance(rates, np.ndarray):
            a = rates
        else:
            try:
                a = np.asarray(rates)
            except (TypeError, ValueError) as e:
                raise TypeError("rates must be an (N, 3) float array: %s" % e)
        if a.dtype not in (np.float32, np.float64):
            raise TypeError("rates must be float32 or float64, not %s" % a.dtype)
        if a.ndim != 2 or a.shape[1] != 3:
            raise ValueError("rates must have shape (N, 3), not %s" % (a.shape,))
        return np.ascontiguousarray(a, dtype=self._real)

    @staticmethod
    def _sequence(sequence, n):
        if sequence is None:
            return None
        s = np.asarray(sequence)
        if s.ndim != 1 or s.shape[0] != n:
            raise ValueError("sequence must have shape (%d,), not %s" % (n, s.shape))
        if n and not np.issubdtype(s.dtype, np.integer):
            raise TypeError("sequence must hold integers, not %s" % s.dtype)
        if n and (s.min() < 0 or s.max() > UINT32_MAX):
            raise ValueError("sequence numbers must be in [0, 2**32 - 1]")
        return np.ascontiguousarray(s, dtype=np.uint32)

    _OUTPUTS = (("index", "index", np.uint32, "uint32_t *"),
                ("precession", "precession", np.float64, "double *"),
                ("nutation", "nutation", np.float64, "double *"),
                ("spin", "spin", np.float64, "double *"),
                ("status", "status", np.int8, "int8_t *"),
                ("flags", "flags", np.uint8, "uint8_t *"),
                ("fed", "fedAfter", np.uint64, "uint64_t *"))
    _RAW_OUTPUTS = (("precession_rev", "precessionRev", np.int32, "int32_t *"),
                    ("precession_rad", "precessionRad", np.float64, "double *"),
                    ("spin_rev", "spinRev", np.int32, "int32_t *"),
                    ("spin_rad", "spinRad", np.float64, "double *"))

    def update(self, rates, sequence=None, errors="raise", raw=False, out=None):
        """Feeds N samples (rates: (N, 3) float32/float64, rad/s, x longitudinal) in one C call
        and returns Attitudes (one row per input sample). sequence: N sample numbers (uint32
        range, wrapping) for gap handling; default: consecutive, continuing the last call.
        errors="raise": a non-OK library status raises ConeattError after that row (the
        sequencer has handled the row as the firmware would); errors="return": statuses only
        in Attitudes.status. raw=True also fills precession_rev/_rad and spin_rev/_rad (the
        library's whole revolutions and wrapped part; None otherwise). out: an Attitudes of
        at least N rows (from an earlier call, with the same raw) whose arrays are written
        instead of new ones (the result's arrays are views of them)."""
        self._alive()
        if errors not in ("raise", "return"):
            raise ValueError("errors must be 'raise' or 'return', not %r" % (errors,))
        a = self._rates(rates)
        n = a.shape[0]
        seq = self._sequence(sequence, n)
        if out is not None and not isinstance(out, Attitudes):
            raise TypeError("out must be an Attitudes from an earlier update()")
        cout = ffi.new("CpyOutputs *")
        arr = {}
        for key, fname, dtype, ctype in self._OUTPUTS + (self._RAW_OUTPUTS if raw else ()):
            if out is None:
                arr[key] = np.empty(n, dtype)
            else:
                given = getattr(out, key)
                if not (isinstance(given, np.ndarray) and given.dtype == dtype and
                        given.ndim == 1 and given.shape[0] >= n and
                        given.flags.c_contiguous and given.flags.writeable):
                    raise ValueError("out.%s must be a writable %s array of at least %d rows%s"
                                     % (key, np.dtype(dtype).name, n,
                                        " (out from update(..., raw=True))" if given is None
                                        else ""))
                arr[key] = given[:n]
            setattr(cout, fname, ffi.cast(ctype, ffi.from_buffer(arr[key])))
        cnt = ffi.new("CpyCounters *")
        status = self._fn["CpyRun"](
            self._state, self._seq,
            ffi.cast("float *" if self.precision == "f32" else "double *", ffi.from_buffer(a)),
            ffi.NULL if seq is None else ffi.cast("uint32_t *", ffi.from_buffer(seq)),
            self._next_implicit & UINT32_MAX, n, 1 if errors == "raise" else 0, cout, cnt)
        counters = {k: int(getattr(cnt, f)) for k, f in zip(_COUNTER_KEYS, _COUNTER_FIELDS)}
        for k, v in counters.items():
            self._totals[k] += v
        done = counters["rows"]
        self._next_implicit += done
        if done < n:
            arr = {k: v[:done] for k, v in arr.items()}
        for key, _, _, _ in self._RAW_OUTPUTS:
            arr.setdefault(key, None)
        res = Attitudes(**arr, counters=counters)
        if status == lib.CONEATT_ERR_NULL_POINTER:
            raise ConeattError(status, "internal: CpyRun refused its arguments")
        if status != lib.CONEATT_OK:
            raise ConeattError(status, "sample refused by the library", row=done - 1,
                               partial=res)
        return res


def _vec(x, n, what):
    a = np.asarray(x, dtype=np.float64)
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ValueError("%s must be %d finite numbers" % (what, n))
    return [float(v) for v in a]


def body_rates_from_cone(angles, cone_rates, precision="f64"):
    """Eq. (3): body rates (wx, wy, wz) in rad/s from the cone attitude (δ1, δ2, δ3) in rad and
    its rates (rad/s), through ConeattBodyRatesFromCone_fXX. Returns a numpy array (3,)."""
    sfx = "_" + _float_precision(precision)
    ang = ffi.new("ConeattCone%s *" % sfx, _vec(angles, 3, "angles"))
    rat = ffi.new("ConeattCone%s *" % sfx, _vec(cone_rates, 3, "cone_rates"))
    out = ffi.new("ConeattVector3%s *" % sfx)
    _check(getattr(lib, "ConeattBodyRatesFromCone" + sfx)(ang, rat, out),
           "ConeattBodyRatesFromCone")
    return np.array([out.x, out.y, out.z], dtype=np.float32 if precision == "f32" else np.float64)


def cone_rates_from_body(angles, body_rates, sin_nutation_limit=None, precision="f64"):
    """Eq. (4): cone-attitude rates (δ1', δ2', δ3') in rad/s from the cone attitude (rad) and the
    body rates (rad/s), through ConeattConeRatesFromBody_fXX. sin_nutation_limit: default sin of
    the library's default nutation limit; raises ConeattError(CONEATT_ERR_SINGULAR_NUTATION)
    when |sin δ2| is below it."""
    sfx = "_" + _float_precision(precision)
    if sin_nutation_limit is None:
        sin_nutation_limit = float(np.sin(settings_default(precision)["nutation_limit_rad"]))
    lim = _vec([sin_nutation_limit], 1, "sin_nutation_limit")[0]
    ang = ffi.new("ConeattCone%s *" % sfx, _vec(angles, 3, "angles"))
    rat = ffi.new("ConeattVector3%s *" % sfx, _vec(body_rates, 3, "body_rates"))
    out = ffi.new("ConeattCone%s *" % sfx)
    _check(getattr(lib, "ConeattConeRatesFromBody" + sfx)(ang, rat, lim, out),
           "ConeattConeRatesFromBody")
    return np.array([out.precession, out.nutation, out.spin],
                    dtype=np.float32 if precision == "f32" else np.float64)
