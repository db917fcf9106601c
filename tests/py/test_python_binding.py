"""The coneatt Python package (tools/python, `make python`): every API function, bad input
(shape, dtype, NaN/Inf rows, out-of-range rates, bad settings, a closed object), the firmware's
gap policy in the binding's C loop (against gaps filled by hand in numpy), and bit-for-bit
equality with `coneatt-sim --json` on the same samples (host_sim's stream, f32 and f64, static
and dynamic cone, with and without the correction).
"""
import json
import math
import subprocess

import numpy as np
import pytest

from conftest import HOST_BUILD, require_binary

try:
    import coneatt
    import coneatt.sim as csim
except ImportError as e:  # make test builds it first; a missing package is a failure
    raise ImportError("the coneatt package is not installed in the venv (run `make python`): %s"
                      % e)

DEG = math.pi / 180.0


def spin_rates(n, spin=25.0, coning=3.0, alpha=5.0 * DEG, fs=1000.0, dtype=np.float64):
    """Body rates (rad/s) of a static cone: precession coning*t, nutation alpha, spin spin*t,
    through eq. (3) of the library."""
    r = np.empty((n, 3))
    for i in range(n):
        t = i / fs
        r[i] = coneatt.body_rates_from_cone([coning * t, alpha, spin * t], [coning, 0.0, spin])
    return r.astype(dtype)


def make(precision="f32", **kw):
    kw.setdefault("sample_rate_hz", 1000.0)
    kw.setdefault("initial_nutation", 5.0 * DEG)
    return coneatt.Coneatt(precision, **kw)


# ---- API ----------------------------------------------------------------------------------
def test_status_names_and_enums():
    assert coneatt.STATUS[0] == "CONEATT_OK"
    assert coneatt.status_name(4) == "CONEATT_ERR_NON_FINITE_INPUT"
    assert coneatt.status_name(6) == "CONEATT_ERR_INPUT_RANGE"
    assert coneatt.status_text(5) == "singular_nutation"
    with pytest.raises(ValueError):
        coneatt.status_name(99)
    assert coneatt.CORRECTIONS["none"] == 0 and coneatt.CORRECTIONS["paper"] == 1
    assert coneatt.CORRECTIONS["robust"] == 2


@pytest.mark.parametrize("precision", ["f32", "f64"])
def test_robust_mode_attaches_its_state_and_survives_reset(precision):
    # a static cone with k = 1e-3 on x at 36,000 deg/s: the robust mode feeds k back (the roll
    # error stays far below none's), and reset() re-attaches a fresh robust state
    fs, wx, w = 5000.0, 36000.0 * DEG, 180.0 * DEG
    alpha = 5.0 * DEG
    t = np.arange(int(fs * 2.0)) / fs
    spin_rate = wx - w * (np.cos(alpha) - 1.0)  # δ3' of eq. (3) with ωx = wx
    phi = (w - spin_rate) * t  # φ = δ1 − δ3, δ1 = w t: a static cone
    rates = np.stack([(1.0 + 1e-3) * wx * np.ones_like(t), -w * np.sin(alpha) * np.cos(phi),
                      -w * np.sin(alpha) * np.sin(phi)], axis=1)
    errs = {}
    for mode in ("none", "robust"):
        c = coneatt.Coneatt(precision, sample_rate_hz=fs, initial_nutation=alpha,
                            correction=mode)
        assert c.settings["correction"] == mode
        for _ in range(2):  # the second time after reset()
            att = c.update(rates)
            spin_true = spin_rate * t[att.index.astype(np.int64)]
            errs[mode] = float(np.max(np.abs(att.spin - spin_true))) / DEG
            c.reset()
        c.close()
    assert errs["none"] > 30.0           # k·ωx·2 s = 72°
    assert errs["robust"] < 0.2 * errs["none"]
    with pytest.raises(coneatt.ConeattError):
        coneatt.Coneatt("q31", correction="robust")   # no robust mode in the q31 twin


@pytest.mark.parametrize("precision", ["f32", "f64"])
def test_settings_default_are_the_librarys(precision):
    d = coneatt.settings_default(precision)
    assert d["sample_rate_hz"] == 1000.0
    assert d["correction"] == "paper"
    assert d["initial_nutation"] == pytest.approx(5.0 * DEG, rel=1e-7)
    assert d["max_rate_radps"] == 2000.0
    c = coneatt.Coneatt(precision)
    s = c.settings
    assert s["max_gap_fill"] == 256 and s["resync_after"] == 16
    assert {k: s[k] for k in d} == d


def test_q31_twin_settings_and_update_one():
    c = coneatt.Coneatt("q31", sample_rate_hz=1000.0, initial_nutation=5.0 * DEG)
    assert c.settings["sample_rate_hz"] == 1000.0
    r = spin_rates(21)
    att = c.update(r)
    d = coneatt.Coneatt("q31", sample_rate_hz=1000.0, initial_nutation=5.0 * DEG)
    for row in r:
        d.update_one(*row)
    assert d.attitude()["spin"] == c.attitude()["spin"] == pytest.approx(att.spin[-1], abs=1e-12)
    assert isinstance(d.attitude()["spin_raw"][1], int)          # binary angle
    with pytest.raises(coneatt.ConeattError) as e:
        d.update_one(float("nan"), 0.0, 0.0)
    assert e.value.name == "CONEATT_ERR_NON_FINITE_INPUT"
    with pytest.raises(coneatt.ConeattError) as e:
        coneatt.Coneatt("q31", sample_rate_hz=0.0)
    assert e.value.name == "CONEATT_ERR_INVALID_SETTINGS"


def test_reference_nutation_follows_initial_unless_given():
    assert make(initial_nutation=0.1).settings["reference_nutation_rad"] == \
        pytest.approx(0.1, rel=1e-7)
    c = make(initial_nutation=0.1, reference_nutation_rad=0.2, correction="none")
    assert c.settings["reference_nutation_rad"] == pytest.approx(0.2, rel=1e-7)
    assert c.settings["correction"] == "none"


@pytest.mark.parametrize("precision", ["f32", "f64", "q31"])
def test_update_rows_attitude_and_roll_correction(precision):
    n = 101
    with make(precision) as c:
        att = c.update(spin_rates(n), raw=True)
        assert len(att) == n
        # the attitude moves every second sample: after sample i it belongs to sample 2*(i//2)
        assert np.array_equal(att.index, 2 * (np.arange(n) // 2))
        assert np.all(att.status == 0) and np.all(att.flags == 0)
        assert np.array_equal(att.fed, np.arange(1, n + 1))
        assert att.fed.dtype == np.uint64
        plain = make(precision).update(spin_rates(n))
        assert plain.spin_rev is None and np.array_equal(plain.spin, att.spin)
        assert att.counters["rows"] == n and att.counters["fed"] == n
        # totals = 2 pi rev + wrapped part
        assert np.array_equal(att.spin, 2 * math.pi * att.spin_rev + att.spin_rad)
        a = c.attitude()
        assert a["sample_index"] == 100
        assert a["spin"] == pytest.approx(att.spin[-1], abs=1e-12)
        assert a["precession"] == pytest.approx(att.precession[-1], abs=1e-12)
        assert a["nutation"] == att.nutation[-1]
        rev, ang, low = a["spin_raw"]
        assert rev == att.spin_rev[-1]
        if precision != "q31":                      # q31: binary angle + 2^-48-turn low part
            assert ang + low == att.spin_rad[-1]
        else:
            assert (ang + low / 65536.0) / 2**32 * 2 * math.pi == \
                pytest.approx(att.spin_rad[-1], abs=1e-12)
        # the static cone's truth at 0.1 s: spin 2.5 rad, precession 0.3 rad, nutation 5 deg
        tol = {"f32": 2e-6, "f64": 1e-9, "q31": 1e-6}[precision]
        assert att.spin[-1] == pytest.approx(2.5, abs=tol)
        assert att.precession[-1] == pytest.approx(0.3, abs=tol)
        assert att.nutation[-1] == pytest.approx(5.0 * DEG, abs=tol)
        corr, skips = c.roll_correction()
        assert math.isfinite(corr) and skips == 0
        assert corr != 0.0                      # the default correction (paper) is active
        # a second call continues where the first stopped
        more = c.update(spin_rates(4))
        assert more.index[0] == 100 and more.index[-1] == 104
        assert c.counters["rows"] == n + 4


def test_update_one_equals_update():
    r = spin_rates(20)
    a = make()
    b = make()
    att = a.update(r, raw=True)
    for row in r:
        b.update_one(*row)
    assert b.attitude()["spin_raw"] == (int(att.spin_rev[-1]), *b.attitude()["spin_raw"][1:])
    assert b.attitude()["spin"] == a.attitude()["spin"]
    assert b.attitude()["precession"] == a.attitude()["precession"]
    with pytest.raises(coneatt.ConeattError) as e:
        b.update_one(float("nan"), 0.0, 0.0)
    assert e.value.name == "CONEATT_ERR_NON_FINITE_INPUT"


def test_out_reuses_the_arrays():
    r = spin_rates(50)
    ref = make().update(r)
    c = make()
    buf = c.update(spin_rates(60))
    c.reset()
    got = c.update(r, out=buf)
    assert np.array_equal(got.spin, ref.spin) and np.array_equal(got.index, ref.index)
    assert np.shares_memory(got.spin, buf.spin)
    with pytest.raises(ValueError, match="at least"):
        c.update(spin_rates(61), out=buf)
    with pytest.raises(ValueError, match="raw=True"):
        c.update(r, out=buf, raw=True)
    with pytest.raises(TypeError):
        c.update(r, out={"spin": np.empty(50)})


def test_reset_returns_to_the_initial_attitude():
    c = make(initial_precession=0.3)
    first = c.update(spin_rates(30))
    c.reset()
    a = c.attitude()
    assert a["sample_index"] == 0 and a["precession"] == pytest.approx(0.3, rel=1e-7)
    assert c.counters["rows"] == 0
    again = c.update(spin_rates(30))
    assert np.array_equal(first.spin, again.spin)


def test_f32_rounds_float64_input_like_the_c_cast():
    r = spin_rates(50) + 1e-9          # values that are not float32
    a = make("f32").update(r)
    b = make("f32").update(r.astype(np.float32))
    assert np.array_equal(a.spin, b.spin) and np.array_equal(a.precession, b.precession)


@pytest.mark.parametrize("precision", ["f32", "f64"])
def test_eq3_and_eq4_are_inverse(precision):
    angles = [0.4, 5.0 * DEG, 1.1]
    cone_rates = [3.0, 0.01, 20.0]
    body = coneatt.body_rates_from_cone(angles, cone_rates, precision=precision)
    assert body.shape == (3,)
    back = coneatt.cone_rates_from_body(angles, body, precision=precision)
    tol = 1e-4 if precision == "f32" else 1e-10
    assert np.allclose(back, cone_rates, rtol=tol, atol=tol)
    # eq. (3) written out (phase = d1 - d3)
    d1, d2, d3 = angles
    r1, r2, r3 = cone_rates
    ph = d1 - d3
    ref = [r1 * (math.cos(d2) - 1.0) + r3,
           -r1 * math.cos(ph) * math.sin(d2) - r2 * math.sin(ph),
           -r1 * math.sin(ph) * math.sin(d2) + r2 * math.cos(ph)]
    assert np.allclose(body, ref, rtol=1e-6, atol=1e-6)
    with pytest.raises(coneatt.ConeattError) as e:
        coneatt.cone_rates_from_body([0.0, 1e-9, 0.0], body, precision=precision)
    assert e.value.name == "CONEATT_ERR_SINGULAR_NUTATION"
    with pytest.raises(ValueError):
        coneatt.body_rates_from_cone([0.0, 0.1], cone_rates)
    with pytest.raises(ValueError):
        coneatt.body_rates_from_cone([0.0, 0.1, float("nan")], cone_rates)


# ---- bad input ----------------------------------------------------------------------------
@pytest.mark.parametrize("bad", [np.zeros((5, 2)), np.zeros(3), np.zeros((2, 3, 1)),
                                 np.zeros((3, 4))])
def test_wrong_shape(bad):
    with pytest.raises(ValueError, match="shape"):
        make().update(bad)


@pytest.mark.parametrize("bad", [np.zeros((5, 3), np.int64), np.zeros((5, 3), np.complex128),
                                 np.zeros((5, 3), np.float16), [["a", "b", "c"]],
                                 np.zeros((5, 3), bool)])
def test_wrong_dtype(bad):
    with pytest.raises(TypeError, match="float32 or float64"):
        make().update(bad)


@pytest.mark.parametrize("precision", ["f32", "f64", "q31"])
@pytest.mark.parametrize("value,name", [(float("nan"), "CONEATT_ERR_NON_FINITE_INPUT"),
                                        (float("inf"), "CONEATT_ERR_NON_FINITE_INPUT"),
                                        (5000.0, "CONEATT_ERR_INPUT_RANGE")])
def test_bad_rows_raise_naming_the_status(precision, value, name):
    r = spin_rates(20)
    r[7, 1] = value
    c = make(precision)
    with pytest.raises(coneatt.ConeattError) as e:
        c.update(r)
    assert e.value.name == name and name in str(e.value)
    assert e.value.row == 7 and len(e.value.partial) == 8
    assert e.value.partial.status[7] == e.value.status
    assert c.attitude()["sample_index"] == 6       # the bad sample moved nothing
    # returned instead of raised: the row is missing and filled by the next sample's gap fill
    c2 = make(precision)
    att = c2.update(r, errors="return")
    assert len(att) == 20 and att.status[7] == e.value.status
    assert np.count_nonzero(att.status) == 1
    assert att.flags[7] & coneatt.FLAGS["rejected"]
    assert att.flags[8] & coneatt.FLAGS["filled"]
    assert att.counters["rejected"] == 1 and att.counters["filled"] == 1
    assert att.counters["fed"] == 20               # 19 good samples + 1 fill


def test_closed_object():
    c = make()
    c.update(spin_rates(4))
    c.close()
    assert c.closed
    for call in (lambda: c.update(spin_rates(4)), c.attitude, c.roll_correction, c.reset,
                 lambda: c.update_one(1.0, 0.0, 0.0)):
        with pytest.raises(coneatt.ClosedError):
            call()
    c.close()                                       # twice is fine
    with make() as d:
        pass
    assert d.closed


@pytest.mark.parametrize("kw", [{"sample_rate_hz": 0.0}, {"sample_rate_hz": -5.0},
                                {"sample_rate_hz": float("nan")},
                                {"nutation_limit_rad": 2.0}, {"max_rate_radps": 0.0}])
def test_invalid_settings(kw):
    with pytest.raises(coneatt.ConeattError) as e:
        make(**kw)
    assert e.value.name == "CONEATT_ERR_INVALID_SETTINGS"


def test_bad_arguments():
    with pytest.raises(ValueError, match="precision"):
        coneatt.Coneatt("f16")
    with pytest.raises(ValueError, match="precision"):
        coneatt.body_rates_from_cone([0, 0.1, 0], [1, 0, 1], precision="q31")
    with pytest.raises(TypeError, match="unknown setting"):
        coneatt.Coneatt("f32", sample_rate=100.0)
    with pytest.raises(ValueError, match="correction"):
        coneatt.Coneatt("f32", correction="magic")
    with pytest.raises(TypeError):
        coneatt.Coneatt("f32", sample_rate_hz="fast")
    with pytest.raises(ValueError, match="max_gap_fill"):
        coneatt.Coneatt("f32", max_gap_fill=-1)
    c = make()
    with pytest.raises(ValueError, match="errors"):
        c.update(spin_rates(3), errors="ignore")
    with pytest.raises(ValueError, match="sequence"):
        c.update(spin_rates(3), sequence=[0, 1])
    with pytest.raises(TypeError, match="integers"):
        c.update(spin_rates(3), sequence=[0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="2\\*\\*32"):
        c.update(spin_rates(3), sequence=[-1, 0, 1])
    assert len(c.update(np.zeros((0, 3)))) == 0


# ---- the firmware's gap policy ------------------------------------------------------------
def filled_by_hand(r32, seq, dtype=np.float32):
    """The samples the firmware feeds for rows r32 numbered seq (gaps <= 256 filled by linear
    interpolation in float32, t = j/(gap+1)), built here in numpy; dtype=np.float64: the same
    interpolation in double (what the f64 twin feeds)."""
    out = [r32[0]]
    for i in range(1, len(seq)):
        gap = int(seq[i] - seq[i - 1] - 1)
        frm = out[-1]
        for j in range(1, gap + 1):
            t = dtype(j) / dtype(gap + 1)
            out.append((frm + (r32[i] - frm) * t).astype(dtype))
        out.append(r32[i])
    return np.array(out, dtype=dtype)


def test_gaps_are_filled_by_interpolation_as_the_firmware_does():
    r = spin_rates(400, dtype=np.float32)
    seq = np.arange(400)
    keep = np.ones(400, bool)
    keep[[10, 11, 12, 50, 51, 200]] = False         # gaps of 3, 2 and 1
    rows, nums = r[keep], seq[keep]
    att = make("f32").update(rows, sequence=nums)
    ref = make("f32").update(filled_by_hand(rows, nums))
    assert att.counters["filled"] == 6 and att.counters["lost"] == 6
    assert np.array_equal(att.spin[-1:], ref.spin[-1:])
    assert np.array_equal(att.precession[-1:], ref.precession[-1:])
    assert att.index[-1] == ref.index[-1]
    filled_rows = np.nonzero(att.flags & coneatt.FLAGS["filled"])[0]
    assert list(filled_rows) == [10, 47, 195]


def test_f64_gaps_are_filled_in_double_with_the_firmware_policy():
    """The f64 twin takes the firmware sequencer's decisions but interpolates in double, from
    the last accepted sample in double."""
    r = spin_rates(400, dtype=np.float64)
    seq = np.arange(400)
    keep = np.ones(400, bool)
    keep[[10, 11, 12, 50, 51, 200]] = False
    rows, nums = r[keep], seq[keep]
    att = make("f64").update(rows, sequence=nums)
    ref = make("f64").update(filled_by_hand(rows, nums, np.float64))
    assert att.counters["filled"] == 6 and att.counters["lost"] == 6
    assert np.array_equal(att.spin[-1:], ref.spin[-1:])
    assert np.array_equal(att.precession[-1:], ref.precession[-1:])


def test_large_gap_is_flagged_not_filled():
    # 300 missing > 256: the jump is believed only when 16 consecutive samples continue it
    # (issue 11 item 4): samples 10..24 are held (dropped), sample 25 confirms it and is fed
    r = spin_rates(30, dtype=np.float32)
    seq = np.concatenate([np.arange(10), np.arange(20) + 10 + 300])
    att = make("f32").update(r, sequence=seq)
    assert att.counters["large_gaps"] == 1 and att.counters["filled"] == 0
    assert att.counters["fed"] == 10 + 5
    assert all(att.status[i] == coneatt.STATUS_DROPPED for i in range(10, 25))
    assert att.flags[25] & coneatt.FLAGS["large_gap"]
    small = make("f32", max_gap_fill=1000).update(r, sequence=seq)
    assert small.counters["filled"] == 300 and small.counters["large_gaps"] == 0


def test_duplicates_and_out_of_order_are_dropped_then_resync():
    r = spin_rates(40, dtype=np.float32)
    seq = np.array([0, 1, 2, 2, 3, 1, 4] + list(range(5, 38)), dtype=np.int64)
    att = make("f32").update(r, sequence=seq)
    assert att.status[3] == coneatt.STATUS_DROPPED and att.flags[3] & coneatt.FLAGS["duplicate"]
    assert att.status[5] == coneatt.STATUS_DROPPED and \
        att.flags[5] & coneatt.FLAGS["out_of_order"]
    assert att.counters["duplicates"] == 1 and att.counters["out_of_order"] == 1
    assert att.counters["fed"] == 38
    assert np.array_equal(att.spin[3], att.spin[2])
    # 16 consecutive older numbers: reported once as a resync but never adopted (a replay looks
    # exactly like a restarted source; issue 11 item 4): all 20 are dropped
    seq2 = np.concatenate([np.arange(100, 120), np.arange(20)])
    att2 = make("f32").update(spin_rates(40, dtype=np.float32), sequence=seq2)
    assert att2.counters["resyncs"] == 1 and att2.counters["out_of_order"] == 20
    assert att2.flags[35] & coneatt.FLAGS["resync"]
    assert att2.counters["fed"] == 20


def test_sequence_numbers_wrap():
    r = spin_rates(10, dtype=np.float32)
    seq = (np.arange(10) + 2**32 - 5) % 2**32
    att = make("f32").update(r, sequence=seq)
    assert att.counters["lost"] == 0 and att.counters["fed"] == 10


# ---- equal to the C programs --------------------------------------------------------------
CASES = [
    ["--scenario", "S20", "--duration-s", "4"],
    ["--scenario", "S9", "--duration-s", "4"],
    ["--spin-dps", "36000", "--rate-hz", "5000", "--duration-s", "2", "--scale-x", "1e-3",
     "--correction", "paper", "--alpha-rate-dps", "0.2", "--spin-accel-dps2", "-500",
     "--seed", "7"],
    # the robust mode (its estimator state attached by ConeattInitialiseRobust), without the
    # prefilter coneatt-sim would run in front of it by default
    ["--scenario", "F2", "--duration-s", "3", "--correction", "robust", "--prefilter", "off"],
]


@pytest.mark.parametrize("precision", ["f32", "f64", "q31"])
@pytest.mark.parametrize("case", range(len(CASES)))
def test_bit_equal_to_coneatt_sim(tmp_path, precision, case):
    sim = require_binary(HOST_BUILD / "coneatt-sim")
    if precision == "q31" and "robust" in CASES[case]:
        pytest.skip("the q31 twin has no robust mode")
    args = CASES[case] + ["--precision", precision]
    s = csim.stream(args)
    assert s.precision == precision
    c = csim.coneatt_for(s)
    att = c.update(s.rates(), raw=True)
    got = csim.score(att, s)
    out = tmp_path / "sim.json"
    subprocess.run([str(sim)] + args + ["--json", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    ref = json.loads(out.read_text())
    assert got["updates"] == ref["updates"]
    assert att.counters["fed"] == ref["samples"]
    for key in ("max_abs_err_deg", "max_signed_err_deg", "max_abs_err_time_s", "final_err_deg",
                "final_wrapped_err_deg"):
        for ax in csim.AXES:
            assert got[key][ax] == ref[key][ax], (key, ax, got[key][ax], ref[key][ax])
    for key in ("max_attitude_err_deg", "max_roll_err_deg", "final_attitude_err_deg",
                "final_roll_err_deg"):
        # the simulator's frame-independent errors (host_sim/attitude.h)
        assert got[key] == ref[key], (key, got[key], ref[key])
    corr, skips = c.roll_correction()
    assert corr * csim.RAD_TO_DEG == ref["roll_correction_deg"]
    assert skips == ref["correction_skips"]
    assert max(ref["max_abs_err_deg"].values()) > 0.0          # a run that scores something


def test_sim_stream_refuses_bad_flags():
    with pytest.raises(csim.SimArgsError, match="spin"):
        csim.stream(["--spin-dps", "1e9"])
    with pytest.raises(csim.SimArgsError):
        csim.stream(["--no-such-flag", "1"])


def test_rows_equal_one_row_calls_with_errors_and_gaps():
    """Each row's attitude equals the attitude read after feeding the rows one call at a time
    (each call reads the attitude afresh), with rejected rows, fills, a duplicate and a large
    gap in the stream."""
    r = spin_rates(600)
    r[[7, 8, 300]] = np.nan
    seq = np.arange(600)
    seq[100:] += 4                 # a gap of 4 (filled)
    seq[400:] += 300               # a gap of 300 (not filled)
    seq[500] = seq[499]            # a duplicate
    whole = make().update(r, sequence=seq, errors="return")
    one = make()
    parts = [one.update(r[i:i + 1], sequence=seq[i:i + 1], errors="return") for i in range(600)]
    for key in ("index", "precession", "nutation", "spin", "status", "flags", "fed"):
        joined = np.concatenate([getattr(p, key) for p in parts])
        assert np.array_equal(getattr(whole, key), joined), key
    # fills: the gap of 4, the two NaN rows, the NaN row 300, the number the duplicate took
    assert whole.counters["filled"] == 4 + 2 + 1 + 1 and whole.counters["large_gaps"] == 1
