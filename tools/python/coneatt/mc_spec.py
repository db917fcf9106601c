"""The Monte Carlo campaign spec (coneatt.montecarlo): loading and checking a TOML spec against
the simulator's flags, its hash, and the parameters of run i drawn from (master seed, i)."""
import hashlib
import json
import math
import os
import re
import subprocess

import numpy as np

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None


RESERVED = {"correction", "precision", "json", "csv", "help"}
DISTS = {"fixed", "uniform", "normal", "choice"}
CAMPAIGN_KEYS = {"runs", "seed", "modes", "precisions", "summary_keys", "timeout_s", "name"}
JOURNAL_SUFFIX = ".journal"
ROLL_KEY = "max_roll_err_deg"
ROLL_FALLBACK = "max_abs_err_deg_spin"
STATS = ("p50", "p95", "p99", "max")


class SpecError(Exception):
    """A bad spec or command line: one line, exit status 2."""


class RunFailed(Exception):
    """One simulator run failed (its one-line reason)."""



# ---- the spec -------------------------------------------------------------------------------
def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def sim_flags(sim):
    """The --flags coneatt-sim lists in its --help."""
    try:
        r = subprocess.run([sim, "--help"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=60)
    except OSError as e:
        raise SpecError("cannot run the simulator %s: %s" % (sim, e.strerror or e))
    if r.returncode != 0:
        raise SpecError("%s --help failed (exit %d)" % (sim, r.returncode))
    return set(re.findall(r"^\s+--([a-z0-9][a-z0-9-]*)", r.stdout, re.M))


def _check_param(name, p):
    where = "params.%s" % name
    if not isinstance(p, dict):
        if _num(p) or isinstance(p, str):
            return {"dist": "fixed", "value": p}
        raise SpecError("%s: a number, a string or a table with dist = ..." % where)
    d = p.get("dist")
    if d not in DISTS:
        raise SpecError("%s: dist must be one of %s, not %r" % (where, ", ".join(sorted(DISTS)),
                                                                 d))
    allowed = {"fixed": {"value"}, "uniform": {"low", "high"}, "normal": {"mean", "sd", "clip"},
               "choice": {"values"}}[d] | {"dist"}
    extra = set(p) - allowed
    if extra:
        raise SpecError("%s: unknown key(s) %s for dist %s" % (where, ", ".join(sorted(extra)), d))
    if d == "fixed":
        if "value" not in p or not (_num(p["value"]) or isinstance(p["value"], str)):
            raise SpecError("%s: fixed needs value = a number or a string" % where)
    elif d == "uniform":
        if not (_num(p.get("low")) and _num(p.get("high")) and p["low"] <= p["high"]):
            raise SpecError("%s: uniform needs numbers low <= high" % where)
    elif d == "normal":
        if not (_num(p.get("mean")) and _num(p.get("sd")) and p["sd"] >= 0):
            raise SpecError("%s: normal needs numbers mean and sd >= 0" % where)
        c = p.get("clip")
        if c is not None and not (isinstance(c, list) and len(c) == 2 and all(map(_num, c))
                                  and c[0] <= c[1]):
            raise SpecError("%s: clip must be [low, high]" % where)
    elif d == "choice":
        v = p.get("values")
        if not (isinstance(v, list) and v and all(_num(x) or isinstance(x, str) for x in v)):
            raise SpecError("%s: choice needs values = a non-empty list" % where)
    return dict(p)


def load_spec(path, sim, runs=None):
    """The checked spec as a dict (what the workers get). SpecError on any problem."""
    if tomllib is None:
        raise SpecError("this Python has no tomllib (needs 3.11)")
    try:
        with open(path, "rb") as f:
            raw = tomllib.load(f)
    except OSError as e:
        raise SpecError("cannot read %s: %s" % (path, e.strerror or e))
    except tomllib.TOMLDecodeError as e:
        raise SpecError("%s: not valid TOML: %s" % (path, e))
    extra = set(raw) - {"campaign", "params"}
    if extra:
        raise SpecError("%s: unknown table(s) %s (only [campaign] and [params])" % (
            path, ", ".join(sorted(extra))))
    c = raw.get("campaign")
    if not isinstance(c, dict):
        raise SpecError("%s: no [campaign] table" % path)
    extra = set(c) - CAMPAIGN_KEYS
    if extra:
        raise SpecError("campaign: unknown key(s) %s" % ", ".join(sorted(extra)))
    n = c.get("runs") if runs is None else runs
    if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= 10_000_000:
        raise SpecError("campaign.runs (or --runs) must be an integer in [1, 10000000], not %r"
                        % (n,))
    seed = c.get("seed")
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise SpecError("campaign.seed must be an integer in [0, 2**63)")
    modes = c.get("modes", ["none", "paper"])
    precisions = c.get("precisions", ["f32"])
    for key, v in (("modes", modes), ("precisions", precisions)):
        if not (isinstance(v, list) and v and all(isinstance(x, str) and
                                                  re.fullmatch(r"[a-z0-9_]+", x) for x in v)
                and len(set(v)) == len(v)):
            raise SpecError("campaign.%s must be a list of distinct names" % key)
    timeout = c.get("timeout_s", 600)
    if not _num(timeout) or timeout <= 0:
        raise SpecError("campaign.timeout_s must be a positive number")
    params = raw.get("params", {})
    if not isinstance(params, dict):
        raise SpecError("[params] must be a table")
    known = sim_flags(sim)
    checked = {}
    for name in sorted(params):
        flag = name.replace("_", "-")
        if flag in RESERVED:
            raise SpecError("params.%s: set by the campaign (modes, precisions), not a parameter"
                            % name)
        if flag not in known:
            raise SpecError("params.%s: %s has no flag --%s" % (name, os.path.basename(sim),
                                                              flag))
        checked[name] = _check_param(name, params[name])
    keys = c.get("summary_keys")
    if keys is not None and not (isinstance(keys, list) and keys and
                                 all(isinstance(k, str) for k in keys)):
        raise SpecError("campaign.summary_keys must be a list of key names")
    spec = {"name": str(c.get("name", os.path.splitext(os.path.basename(path))[0])),
            "runs": n, "seed": seed, "modes": modes, "precisions": precisions,
            "summary_keys": keys, "timeout_s": float(timeout), "params": checked,
            "sim": os.path.abspath(sim)}
    # for the modes and precisions, ask the simulator now rather than in every worker
    for key, flag in (("modes", "correction"), ("precisions", "precision")):
        for v in spec[key]:
            r = subprocess.run([sim, "--%s" % flag, v, "--duration-s", "0.01", "--rate-hz",
                                "1000"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=60)
            if r.returncode == 2:
                raise SpecError("campaign.%s: %s" % (key, (r.stderr.strip().splitlines() or
                                                           ["refused by the simulator"])[-1]))
    return spec


def spec_hash(spec):
    """What a journal must match to be resumed: everything but the number of runs (a larger N
    extends a campaign) and where the simulator lives."""
    d = {k: v for k, v in spec.items() if k not in ("runs", "sim")}
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


def draw(spec, run_index):
    """The parameters of run run_index: {name: value}, plus 'seed' (the simulator's noise seed)
    unless the spec fixes it. Depends only on (master seed, run index) and the spec."""
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([spec["seed"],
                                                                      run_index])))
    out = {}
    for name in sorted(spec["params"]):
        p = spec["params"][name]
        d = p["dist"]
        if d == "fixed":
            v = p["value"]
        elif d == "uniform":
            v = float(rng.uniform(p["low"], p["high"]))
        elif d == "normal":
            v = float(rng.normal(p["mean"], p["sd"]))
            if "clip" in p:
                v = min(max(v, p["clip"][0]), p["clip"][1])
        else:
            v = p["values"][int(rng.integers(len(p["values"])))]
        out[name] = v
    noise_seed = int(rng.integers(0, 2**63))
    out.setdefault("seed", noise_seed)
    return out
