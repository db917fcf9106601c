"""The outputs of a Monte Carlo campaign (coneatt.montecarlo): the CSV table, the summary
statistics and the CDF/histogram plots; every file written atomically."""
import math
import os
import tempfile

import numpy as np

from .mc_spec import ROLL_FALLBACK, ROLL_KEY, STATS


# ---- the table -------------------------------------------------------------------------------
def columns_of(spec, rows):
    first = ["run", "precision", "mode", "ok", "error"]
    params = sorted({k for r in rows for k in r if k.startswith("param_")})
    keys = sorted({k for r in rows for k in r} - set(first) - set(params))
    return first + params + keys


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if v != v else ("inf" if v > 0 else
                                                                       "-inf"))
    s = str(v)
    if any(c in s for c in ',"\n'):
        s = '"' + s.replace('"', '""') + '"'
    return s


def sorted_rows(spec, done):
    order_p = {p: i for i, p in enumerate(spec["precisions"])}
    order_m = {m: i for i, m in enumerate(spec["modes"])}
    rows = [r for i in sorted(done) for r in done[i]]
    rows.sort(key=lambda r: (r["run"], order_p[r["precision"]], order_m[r["mode"]]))
    return rows


def atomic_write(path, text_or_fn, binary=False):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=d)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes 0600; a user's file gets the usual mode
    try:
        with os.fdopen(fd, "wb" if binary else "w") as f:
            if callable(text_or_fn):
                text_or_fn(f)
            else:
                f.write(text_or_fn)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def table_csv(spec, rows):
    cols = columns_of(spec, rows)
    lines = [",".join(cols)]
    for r in rows:
        lines.append(",".join(_cell(r.get(c)) for c in cols))
    return "\n".join(lines) + "\n"


def _column_type(values):
    """"int", "float" or "str" for the Parquet column of these cells (None = missing)."""
    seen = [v for v in values if v is not None]
    if seen and all(isinstance(v, (bool, int)) for v in seen):
        return "int"
    if seen and all(isinstance(v, (bool, int, float)) for v in seen):
        return "float"
    return "str"


def write_parquet(path, spec, rows):
    """The table of table_csv as Parquet (pyarrow, pinned in tools/requirements.txt), with the
    same columns in the same order: whole numbers int64, other numbers float64, text string,
    a missing cell null. Written atomically (temp + rename)."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    cols = columns_of(spec, rows)
    arrays = {}
    for c in cols:
        values = [r.get(c) for r in rows]
        kind = _column_type(values)
        if kind == "int":
            arrays[c] = pa.array([None if v is None else int(v) for v in values], pa.int64())
        elif kind == "float":
            arrays[c] = pa.array([None if v is None else float(v) for v in values], pa.float64())
        else:
            arrays[c] = pa.array([None if v is None else str(v) for v in values], pa.string())
    table = pa.table(arrays)
    atomic_write(path, lambda f: pq.write_table(table, f), binary=True)


# ---- summary and plots -----------------------------------------------------------------------
def summary_keys(spec, rows):
    have = {k for r in rows for k in r}
    if spec["summary_keys"]:
        missing = [k for k in spec["summary_keys"] if k not in have]
        keys = [k for k in spec["summary_keys"] if k in have]
        return keys, missing
    first = ROLL_KEY if ROLL_KEY in have else ROLL_FALLBACK
    keys = [first] + [k for k in ("max_attitude_err_deg", "max_abs_err_deg_spin",
                                  "max_abs_err_deg_precession", "max_abs_err_deg_nutation")
                      if k in have and k != first]
    return keys, []


def summarise(spec, rows):
    """{key: {(precision, mode): {"n", "failed", p50, p95, p99, max, ratio_*}}}"""
    keys, missing = summary_keys(spec, rows)
    out = {}
    for key in keys:
        per = {}
        for p in spec["precisions"]:
            for m in spec["modes"]:
                sel = [r for r in rows if r["precision"] == p and r["mode"] == m]
                vals = np.array([abs(r[key]) for r in sel if r["ok"] and r.get(key) is not None
                                 and isinstance(r.get(key), (int, float))], dtype=float)
                vals = vals[np.isfinite(vals)]
                st = {"n": int(len(vals)), "failed": sum(1 for r in sel if not r["ok"])}
                if len(vals):
                    q = np.percentile(vals, [50, 95, 99])
                    st.update(p50=float(q[0]), p95=float(q[1]), p99=float(q[2]),
                              max=float(vals.max()))
                per[(p, m)] = st
        for (p, m), st in per.items():
            base = per.get((p, "none"))
            for s in STATS:
                if base and s in st and base.get(s):
                    st["ratio_" + s] = st[s] / base[s]
        out[key] = per
    return out, missing


def format_summary(spec, summ, nruns, nfailed):
    lines = ["campaign %s: %d runs x %d mode(s) x %d precision(s), master seed %d, %d run(s) "
             "failed" % (spec["name"], nruns, len(spec["modes"]), len(spec["precisions"]),
                         spec["seed"], nfailed)]
    for key, per in summ.items():
        alias = " -- the roll error (this coneatt-sim writes no %s)" % ROLL_KEY \
            if key == ROLL_FALLBACK and ROLL_KEY not in summ else ""
        lines.append("")
        lines.append("|%s| (deg)%s" % (key, alias))
        lines.append("%-6s %-9s %5s %12s %12s %12s %12s   %s" % (
            "prec", "mode", "n", "p50", "p95", "p99", "max", "ratio to none p50/p95/p99/max"))
        for (p, m), st in per.items():
            if "p50" not in st:
                lines.append("%-6s %-9s %5d %12s" % (p, m, st["n"], "no data"))
                continue
            ratio = "/".join("%.3g" % st["ratio_" + s] if ("ratio_" + s) in st else "-"
                             for s in STATS)
            lines.append("%-6s %-9s %5d %12.6g %12.6g %12.6g %12.6g   %s" % (
                p, m, st["n"], st["p50"], st["p95"], st["p99"], st["max"],
                ratio if m != "none" else "1"))
    return "\n".join(lines)


def plot(spec, rows, key, cdf_path, hist_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    groups = []
    for p in spec["precisions"]:
        for m in spec["modes"]:
            v = np.array([abs(r[key]) for r in rows if r["precision"] == p and r["mode"] == m
                          and r["ok"] and isinstance(r.get(key), (int, float))], dtype=float)
            v = v[np.isfinite(v)]
            if len(v):
                groups.append(("%s %s" % (m, p), np.sort(v)))
    pos = np.concatenate([g[1][g[1] > 0] for g in groups]) if groups else np.array([])
    logx = len(pos) > 0 and pos.max() / max(pos.min(), 1e-300) > 100

    def save(fig, path):
        atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=110), binary=True)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, v in groups:
        ax.step(v, np.arange(1, len(v) + 1) / len(v), where="post", label=label)
    if logx:
        ax.set_xscale("log")
    ax.set_xlabel("|%s| (deg)" % key)
    ax.set_ylabel("fraction of runs")
    ax.set_title("%s: CDF over %d runs" % (spec["name"], len({r["run"] for r in rows})))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save(fig, cdf_path)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    if groups:
        if logx:
            lo = max(pos.min(), 1e-12)
            bins = np.logspace(np.log10(lo), np.log10(pos.max()), 40)
            ax.set_xscale("log")
        else:
            allv = np.concatenate([g[1] for g in groups])
            bins = np.linspace(allv.min(), allv.max() if allv.max() > allv.min()
                               else allv.min() + 1.0, 40)
        for label, v in groups:
            ax.hist(v, bins=bins, histtype="step", label=label)
    ax.set_xlabel("|%s| (deg)" % key)
    ax.set_ylabel("runs")
    ax.set_title("%s: histogram" % spec["name"])
    ax.legend()
    save(fig, hist_path)
