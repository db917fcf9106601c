"""The runs of a Monte Carlo campaign (coneatt.montecarlo): one coneatt-sim run, the task of one
run index (every precision and mode), the resume journal, and the campaign on a Dask cluster."""
import json
import os
import subprocess
import sys
import tempfile
import time

from .mc_spec import RunFailed, SpecError, draw, spec_hash


# ---- one run ---------------------------------------------------------------------------------
def _flag_value(v):
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _flatten(d, prefix, out):
    for k, v in d.items():
        key = prefix + k
        if isinstance(v, dict):
            _flatten(v, key + "_", out)
        elif isinstance(v, bool):
            out[key] = int(v)
        elif isinstance(v, (int, float)):
            out[key] = v
        elif v is None:
            out[key] = None
        elif k in ("name", "run") and prefix == "status_":
            out[key] = v


def sim_keys(result):
    """The error keys of one coneatt-sim --json document, flattened."""
    out = {}
    _flatten({k: v for k, v in result.items()
              if k not in ("settings", "program", "scenario", "paper_table", "error_convention")},
             "", out)
    return out


def run_sim(spec, params, precision, mode):
    """One coneatt-sim run: its flattened keys, or RunFailed."""
    args = [spec["sim"]]
    for name in sorted(params):
        args += ["--" + name.replace("_", "-"), _flag_value(params[name])]
    tmpdir = tempfile.mkdtemp(prefix="coneatt-mc-")
    path = os.path.join(tmpdir, "run.json")     # not created here: coneatt-sim refuses to replace
    try:
        # the temporary file exists (mkstemp): coneatt-sim replaces it only with --force
        args += ["--correction", mode, "--precision", precision, "--json", path, "--force", "yes"]
        try:
            r = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               universal_newlines=True, timeout=spec["timeout_s"])
        except subprocess.TimeoutExpired:
            raise RunFailed("coneatt-sim took longer than %g s" % spec["timeout_s"])
        except OSError as e:
            raise RunFailed("cannot run %s: %s" % (spec["sim"], e.strerror or e))
        if r.returncode != 0:
            lines = r.stderr.strip().splitlines()
            raise RunFailed("coneatt-sim exit %d: %s" % (r.returncode,
                                                         lines[-1] if lines else "no message"))
        try:
            with open(path) as f:
                return sim_keys(json.load(f))
        except (OSError, ValueError) as e:
            raise RunFailed("unreadable coneatt-sim JSON: %s" % e)
    finally:
        for f in (path, tmpdir):
            try:
                (os.rmdir if f == tmpdir else os.unlink)(f)
            except OSError:
                pass


def run_task(spec, run_index, attempt):
    """A Dask task: run run_index for every precision and mode. Returns a list of rows. Raises
    RunFailed (the client retries once, then records the run as failed)."""
    params = draw(spec, run_index)
    rows = []
    for precision in spec["precisions"]:
        for mode in spec["modes"]:
            keys = run_sim(spec, params, precision, mode)
            row = {"run": run_index, "precision": precision, "mode": mode, "ok": 1,
                   "error": ""}
            row.update({"param_" + k: v for k, v in params.items()})
            row.update(keys)
            rows.append(row)
    return rows


def failed_rows(spec, run_index, reason):
    params = draw(spec, run_index)
    rows = []
    for precision in spec["precisions"]:
        for mode in spec["modes"]:
            row = {"run": run_index, "precision": precision, "mode": mode, "ok": 0,
                   "error": reason}
            row.update({"param_" + k: v for k, v in params.items()})
            rows.append(row)
    return rows


# ---- journal (resume) ------------------------------------------------------------------------
def read_journal(path, want_hash):
    """{run index: rows} of a journal written for the same spec; None if there is none;
    SpecError if it belongs to another spec. A torn last line (crash while writing) is
    ignored."""
    if not os.path.exists(path):
        return None
    done = {}
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    try:
        head = json.loads(lines[0])
    except ValueError:
        raise SpecError("%s is not a campaign journal" % path)
    if head.get("spec_hash") != want_hash:
        raise SpecError("%s belongs to another spec (hash %s, this spec %s): --force starts "
                        "afresh" % (path, head.get("spec_hash"), want_hash))
    for line in lines[1:]:
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except ValueError:
            continue          # torn write
        done[int(rec["run"])] = rec["rows"]
    return done


class Journal:
    def __init__(self, path, spec_h, fresh):
        self.path = path
        if fresh:
            tmp = path + ".tmp"
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(json.dumps({"spec_hash": spec_h, "started": time.time()}) + "\n")
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        self.f = open(path, "a", encoding="utf-8")

    def add(self, run_index, rows, attempts):
        self.f.write(json.dumps({"run": run_index, "attempts": attempts, "rows": rows},
                                allow_nan=True) + "\n")
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self):
        self.f.close()


# ---- the campaign on Dask --------------------------------------------------------------------
def _quiet_dask():
    import logging
    for name in ("distributed", "distributed.client", "distributed.scheduler",
                 "distributed.worker", "distributed.nanny", "distributed.core",
                 "distributed.comm", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def connect(scheduler=None, scheduler_file=None, workers=None, threads_per_worker=1,
            timeout_s=30.0):
    """(Client, LocalCluster or None). An existing cluster by address or scheduler file, else a
    LocalCluster on this machine's cores (one single-threaded worker process per core)."""
    _quiet_dask()
    from distributed import Client, LocalCluster
    if scheduler or scheduler_file:
        what = scheduler or scheduler_file
        if scheduler_file and not os.path.isfile(scheduler_file):
            raise SpecError("scheduler file %s does not exist" % scheduler_file)
        try:
            if scheduler:
                client = Client(scheduler, timeout="%gs" % timeout_s)
            else:
                client = Client(scheduler_file=scheduler_file, timeout="%gs" % timeout_s)
        except (OSError, TimeoutError, ValueError) as e:
            raise SpecError("cannot reach the Dask scheduler %s: %s" % (
                what, str(e).splitlines()[0] if str(e) else type(e).__name__))
        return client, None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=threads_per_worker, processes=True,
                           dashboard_address=None, silence_logs=50)
    client = Client(cluster)
    client.run(own_session)
    return client, cluster


def own_session():
    """Moves this (worker) process into a session of its own. With the kernel's autogroup
    scheduling (kernel.sched_autogroup_enabled = 1, the default of many distributions) a busy
    machine's CPU is shared between sessions first: the workers of a LocalCluster, all in the
    session of the command that started them, then share ONE slice however many there are
    (measured: 2 workers 0.99x one worker at load 14 on 2 cores; each in its own session 1.73x,
    `make bench-python`). In its own session each worker gets its slice, as a worker on its own
    core or node. Returns True if it moved (False: already a session/group leader)."""
    try:
        os.setsid()
    except OSError:
        return False
    return True


def run_campaign(spec, done, journal, client, progress=True, out=sys.stderr):
    """Runs every run index of spec not in done (dict, updated in place) on the Dask client.
    Each run is one task (every precision and mode); a task that raises, or whose worker dies
    (Dask then reports it failed), is submitted once more, then recorded as failed. Results go
    to the journal as they come, so an interrupted campaign resumes from it."""
    from distributed import as_completed
    todo = [i for i in range(spec["runs"]) if i not in done]
    if not todo:
        return
    h = spec_hash(spec)
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=spec["runs"], initial=spec["runs"] - len(todo), unit="run",
                   file=out, dynamic_ncols=True, desc="montecarlo")
    meta = {}
    spec_f = spec

    def submit(i, attempt):
        f = client.submit(run_task, spec_f, i, attempt, pure=False, retries=0,
                          key="coneatt-mc-%s-%d-%d" % (h, i, attempt))
        meta[f.key] = (i, attempt)
        return f

    ac = as_completed([submit(i, 0) for i in todo])
    for fut in ac:
        i, attempt = meta.pop(fut.key)
        if i in done:               # already recorded: never count a run twice
            fut.release()
            continue
        if fut.status == "finished":
            try:
                rows = fut.result()
            except Exception as e:  # a result that cannot be fetched counts as a failure
                rows, err = None, e
        else:
            rows, err = None, fut.exception()
        fut.release()
        if rows is None:
            if attempt == 0:
                ac.add(submit(i, 1))
                continue
            reason = str(err).splitlines()[0] if str(err) else type(err).__name__
            rows = failed_rows(spec, i, "%s: %s" % (type(err).__name__, reason))
        done[i] = rows
        journal.add(i, rows, attempt + 1)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
