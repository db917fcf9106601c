"""Monte Carlo dispersion campaigns of coneatt-sim on Dask distributed (tools/montecarlo).

A campaign spec (TOML) gives the master seed, the number of runs, the correction modes and
precisions to run, and a distribution for every simulator parameter:

    [campaign]
    runs = 300                 # N runs; every run is done once per (precision, mode)
    seed = 20261217            # master seed
    modes = ["none", "paper"]  # values of coneatt-sim --correction
    precisions = ["f32"]       # values of coneatt-sim --precision
    summary_keys = ["max_roll_err_deg"]   # optional; keys of coneatt-sim --json, flattened
    timeout_s = 600            # optional, per simulator run

    [params]                   # name -> coneatt-sim flag: spin_dps -> --spin-dps
    rate_hz = 10000                                      # a bare value: fixed
    spin_dps = { dist = "uniform", low = 3600, high = 36000 }
    scale_x = { dist = "normal", mean = 0.0, sd = 1e-3, clip = [-0.01, 0.01] }
    alpha_deg = { dist = "fixed", value = 5 }
    scenario = { dist = "choice", values = ["S9", "S17"] }

Reproducibility: run i's parameters are drawn from numpy's PCG64 seeded with
SeedSequence([master seed, i]), parameters in sorted name order; the simulator's noise seed is
drawn the same way unless `seed` is a parameter. So a run depends on (master seed, run index)
and the spec alone, wherever and whenever it runs; every (precision, mode) of a run sees the
same parameters and noise.

Parameter names are checked against the flags the simulator binary lists in its --help, so
flags added to coneatt-sim are usable without changing this file. The error keys are read from
its --json output: every number outside "settings", nested names joined by "_"
(max_abs_err_deg.spin -> max_abs_err_deg_spin).

This module is the command line; the work is in mc_spec.py (the spec, the draw of run i),
mc_run.py (one run, the journal, the campaign on Dask) and mc_table.py (table, summary, plots).
"""
import os
import sys
import time

from .mc_spec import JOURNAL_SUFFIX, RunFailed, SpecError, draw, load_spec, sim_flags, spec_hash
from .mc_run import (Journal, connect, failed_rows, own_session, read_journal, run_campaign,
                     run_sim, run_task, sim_keys)
from .mc_table import (atomic_write, columns_of, format_summary, plot, sorted_rows, summarise,
                       summary_keys, table_csv, write_parquet)

# the API of the package: the CLI and what the parts below define
__all__ = ["cli", "main", "parse_args", "outputs_of", "JOURNAL_SUFFIX", "Journal", "RunFailed",
           "SpecError", "atomic_write", "columns_of", "connect", "draw", "failed_rows",
           "format_summary", "load_spec", "plot", "read_journal", "run_campaign", "run_sim",
           "run_task", "sim_flags", "sim_keys", "sorted_rows", "spec_hash", "summarise",
           "summary_keys", "table_csv", "write_parquet", "own_session", "default_sim"]


# ---- command line ----------------------------------------------------------------------------
DEFAULT_SIM = os.path.join("build", "host", "coneatt-sim")


def default_sim():
    """build/host/coneatt-sim of $CONEATT_REPO (else the current directory), or coneatt-sim in
    $CONEATT_HOST_BUILD when that is set (`make check`: the sanitized build/asan)."""
    build = os.environ.get("CONEATT_HOST_BUILD")
    if build:
        return os.path.join(build, "coneatt-sim")
    return os.path.join(os.environ.get("CONEATT_REPO") or os.getcwd(), DEFAULT_SIM)

HELP_EPILOG = """
Outputs (each written atomically, temp + rename; an existing one is refused unless --force):
  OUTPUT                     the table, CSV: one row per (run, precision, mode) with every
                             parameter (param_*) and every error key of coneatt-sim --json
  OUTPUT stem + _summary.txt the printed summary
  OUTPUT stem + _cdf.png, _hist.png   CDF and histogram of the first summary key per mode
  OUTPUT stem + .parquet     with --parquet: the same table as Parquet (typed columns)
While it runs, OUTPUT + '.journal' holds every finished run; a campaign interrupted (Ctrl-C, a
lost client, a reboot) and started again with the same spec and OUTPUT skips the runs in it
(--runs may grow). It is removed when the table is written. A run that fails, or whose worker
dies, is tried once more, then recorded as failed (ok = 0, error = the reason).

Cluster: --scheduler tcp://HOST:PORT or --scheduler-file FILE (e.g. from `dask scheduler
--scheduler-file`, dask-jobqueue, Kubernetes); without them a LocalCluster with --workers
single-threaded worker processes (default: every core). Every worker needs the coneatt Python
package (`make python` into its venv) and runs the simulator at the same absolute path (the
tree on shared storage, or the same install path on every node).

Exit status: 0 table written (failed runs are in it), 1 runtime failure, 2 bad spec or
command line, unreachable scheduler, existing output without --force.
"""


def parse_args(argv):
    import argparse

    class Parser(argparse.ArgumentParser):
        def error(self, message):          # one line, exit 2 (not argparse's usage block)
            raise SpecError("%s (try --help)" % message)
    p = Parser(
        prog="tools/montecarlo",
        description="Monte Carlo dispersion campaign of coneatt-sim on Dask distributed: draws "
                    "every parameter of run i from (master seed, i), runs each correction mode "
                    "and precision, writes a table and prints p50/p95/p99/max of the roll error "
                    "(and the other keys) per mode with the ratio to 'none'. The spec format is "
                    "in the docstring of coneatt/montecarlo.py and in README.md.",
        epilog=HELP_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="campaign spec (TOML)")
    p.add_argument("-o", "--output", required=True, metavar="FILE.csv", help="the table (CSV)")
    p.add_argument("--runs", type=int, metavar="N", help="number of runs (overrides the spec)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler")
    g.add_argument("--scheduler-file", metavar="FILE", help="its scheduler file")
    p.add_argument("--connect-timeout", type=float, default=30.0, metavar="S",
                   help="give up reaching the scheduler after S seconds (default 30)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="LocalCluster worker processes (default: the number of cores)")
    p.add_argument("--sim", metavar="PATH", default=None,
                   help="the simulator (default: %s in the repository of tools/montecarlo, "
                        "else in the current directory)" % DEFAULT_SIM)
    p.add_argument("--force", action="store_true",
                   help="replace existing outputs; discard a journal of another spec")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-plots", action="store_true", help="write no PNG")
    p.add_argument("--parquet", action="store_true",
                   help="also write the table as Parquet: OUTPUT stem + .parquet (pyarrow)")
    return p.parse_args(argv)


def outputs_of(output):
    stem = output[:-4] if output.lower().endswith(".csv") else output
    return {"table": output, "summary": stem + "_summary.txt", "cdf": stem + "_cdf.png",
            "hist": stem + "_hist.png", "parquet": stem + ".parquet",
            "journal": output + JOURNAL_SUFFIX}


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    sim = a.sim or default_sim()
    if not (os.path.isfile(sim) and os.access(sim, os.X_OK)):
        raise SpecError("no simulator at %s (build it with `make all`, or give --sim)" % sim)
    if a.workers is not None and a.workers < 1:
        raise SpecError("--workers must be at least 1")
    if not a.output.lower().endswith(".csv"):
        raise SpecError("--output must be a .csv file (the table is CSV)")
    outdir = os.path.dirname(os.path.abspath(a.output))
    if not os.path.isdir(outdir):
        raise SpecError("cannot write %s: directory %s does not exist" % (a.output, outdir))
    if a.parquet:
        try:
            import pyarrow.parquet  # noqa: F401 -- before the campaign, not after it
        except ImportError:
            raise SpecError("--parquet needs pyarrow (tools/deps.sh installs it into .venv)")
    spec = load_spec(a.spec, sim, a.runs)
    outs = outputs_of(a.output)
    h = spec_hash(spec)
    kinds = ("table", "summary", "cdf", "hist") + (("parquet",) if a.parquet else ())
    existing = [outs[k] for k in kinds if os.path.exists(outs[k])]
    try:
        done = read_journal(outs["journal"], h)
    except SpecError:
        if not a.force:
            raise
        done = None
    if existing and not a.force and done is None:
        raise SpecError("%s exists (use --force to replace it)" % existing[0])
    fresh = done is None
    done = {} if done is None else {i: r for i, r in done.items() if i < spec["runs"]}
    if not fresh:
        sys.stderr.write("montecarlo: resuming %s: %d of %d runs already done\n" % (
            outs["journal"], len(done), spec["runs"]))
    n_todo = spec["runs"] - len(done)
    t0 = time.time()
    client = cluster = journal = None
    try:
        client, cluster = connect(a.scheduler, a.scheduler_file, a.workers,
                                  timeout_s=a.connect_timeout)
        journal = Journal(outs["journal"], h, fresh)
        nworkers = len(client.scheduler_info().get("workers", {}))
        sys.stderr.write("montecarlo: %d runs to do on %s (%d workers)\n" % (
            spec["runs"] - len(done), "scheduler " + (a.scheduler or a.scheduler_file)
            if (a.scheduler or a.scheduler_file) else "a LocalCluster", nworkers))
        run_campaign(spec, done, journal, client, progress=not a.no_progress)
    finally:
        if journal is not None:
            journal.close()
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    elapsed = time.time() - t0
    rows = sorted_rows(spec, done)
    atomic_write(outs["table"], table_csv(spec, rows))
    if a.parquet:
        write_parquet(outs["parquet"], spec, rows)
    summ, missing = summarise(spec, rows)
    nfailed = len({r["run"] for r in rows if not r["ok"]})
    text = format_summary(spec, summ, spec["runs"], nfailed)
    if missing:
        text += "\n(summary keys not in the table: %s)" % ", ".join(missing)
    text += "\n\nwall time %.1f s for the %d run(s) done in this session\n" % (elapsed, n_todo)
    atomic_write(outs["summary"], text)
    if not a.no_plots and summ:
        plot(spec, rows, next(iter(summ)), outs["cdf"], outs["hist"])
    os.unlink(outs["journal"])
    sys.stdout.write(text)
    sys.stdout.write("table %s%s, summary %s%s\n" % (
        outs["table"], " and %s" % outs["parquet"] if a.parquet else "", outs["summary"],
        "" if a.no_plots or not summ else
        ", plots %s, %s" % (outs["cdf"], outs["hist"])))
    return 0


def cli(argv=None):
    """tools/montecarlo: main() with one-line errors (exit 2 usage, 1 runtime, 130 Ctrl-C)."""
    try:
        status = main(argv)
    except SpecError as e:
        sys.stderr.write("montecarlo: %s\n" % e)
        status = 2
    except KeyboardInterrupt:
        sys.stderr.write("\nmontecarlo: interrupted; finished runs are kept in the journal, "
                         "start the same command again to resume\n")
        status = 130
    except OSError as e:
        sys.stderr.write("montecarlo: %s\n" % (e.strerror and "%s: %s" % (
            e.filename or "", e.strerror) or e))
        status = 1
    except Exception as e:  # noqa: BLE001 -- one line, never a traceback
        sys.stderr.write("montecarlo: %s: %s\n" % (type(e).__name__,
                                                  str(e).splitlines()[0] if str(e) else ""))
        status = 1
    return status
