"""tools/montecarlo on a REAL Dask cluster on loopback: the test starts `dask scheduler` and two
`dask worker` processes on 127.0.0.1, runs a small campaign through --scheduler, kills one
worker mid-campaign (SIGKILL of its process group), and checks that every run is in the table
exactly once and that the table equals a LocalCluster run of the same spec. Also: resuming an
interrupted campaign re-runs no finished run (the simulator is wrapped by a script that logs
every call), a failing run is tried twice and then recorded as failed, run i's parameters
depend on (master seed, i) only, and bad specs / options give one line and exit 2.
"""
import csv
import io
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import HOST_BUILD, REPO, require_binary

import coneatt.montecarlo as mc

PY = str(REPO / ".venv" / "bin" / "python")
DASK = str(REPO / ".venv" / "bin" / "dask")
TOOL = str(REPO / "tools" / "montecarlo")


def spec_text(runs=24, seed=11, extra="", rate=20000, duration=6):
    return """
[campaign]
name = "t"
runs = %d
seed = %d
modes = ["none", "paper"]
precisions = ["f32"]

[params]
rate_hz = %d
duration_s = %g
spin_dps = { dist = "uniform", low = 720, high = 2880 }
alpha_deg = { dist = "uniform", low = 3, high = 8 }
scale_x = { dist = "normal", mean = 0.0, sd = 1e-3, clip = [-0.01, 0.01] }
%s
""" % (runs, seed, rate, duration, extra)


@pytest.fixture
def sim(tmp_path):
    """A wrapper around coneatt-sim that logs each call (its --seed) before running it."""
    real = require_binary(HOST_BUILD / "coneatt-sim")
    log = tmp_path / "calls.log"
    w = tmp_path / "sim-wrapper"
    w.write_text('#!/bin/sh\nprintf "%%s\\n" "$*" >> "%s"\nexec "%s" "$@"\n' % (log, real))
    w.chmod(0o755)
    return w, log


def calls_by_seed(log):
    out = {}
    if not log.exists():
        return out
    for line in log.read_text().splitlines():
        w = line.split()
        if "--seed" in w:
            s = w[w.index("--seed") + 1]
            out[s] = out.get(s, 0) + 1
    return out


def run_tool(*args, timeout=600, **kw):
    return subprocess.run([PY, TOOL] + [str(a) for a in args], stdin=subprocess.DEVNULL,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=timeout, **kw)


def table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def journal_runs(path):
    try:
        lines = path.read_text().splitlines()
    except OSError:
        return 0
    return max(0, len([ln for ln in lines[1:] if ln.strip()]))


def check_table(rows, runs, modes=("none", "paper")):
    keys = [(int(r["run"]), r["precision"], r["mode"]) for r in rows]
    assert len(keys) == len(set(keys)), "a run counted twice"
    assert sorted(keys) == sorted((i, "f32", m) for i in range(runs) for m in modes), \
        "a run lost"


class Cluster:
    """dask scheduler + workers on 127.0.0.1, each in its own process group."""

    def __init__(self, tmp_path, nworkers=2):
        self.file = tmp_path / "scheduler.json"
        self.procs = []
        self.logs = tmp_path
        self.scheduler = self._start("scheduler", [DASK, "scheduler", "--host", "127.0.0.1",
                                                   "--port", "0", "--no-dashboard",
                                                   "--scheduler-file", str(self.file)])
        t0 = time.time()
        while not self.file.exists() or not self.file.read_text().strip():
            assert time.time() - t0 < 120, "dask scheduler did not start"
            assert self.scheduler.poll() is None, "dask scheduler exited"
            time.sleep(0.2)
        time.sleep(0.3)
        self.address = json.loads(self.file.read_text())["address"]
        assert self.address.startswith("tcp://127.0.0.1:")
        self.workers = [self._start("worker%d" % i, [
            DASK, "worker", "--scheduler-file", str(self.file), "--host", "127.0.0.1",
            "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", "w%d" % i])
            for i in range(nworkers)]
        self.wait_workers(nworkers)

    def _start(self, name, cmd):
        f = open(self.logs / ("%s.log" % name), "w")
        env = dict(os.environ, PATH=str(REPO / ".venv" / "bin") + os.pathsep +
                   os.environ.get("PATH", ""))
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             start_new_session=True, env=env)
        self.procs.append(p)
        return p

    def wait_workers(self, n):
        from distributed import Client
        with Client(self.address, timeout="60s") as c:
            c.wait_for_workers(n, timeout=120)

    def kill(self, p):
        os.killpg(p.pid, signal.SIGKILL)
        p.wait(timeout=30)

    def close(self):
        for p in self.procs:
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                    p.wait(timeout=20)
                except (ProcessLookupError, subprocess.TimeoutExpired):
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait(timeout=20)


@pytest.fixture
def cluster(tmp_path):
    c = Cluster(tmp_path)
    yield c
    c.close()


# ---- the campaign on a real cluster --------------------------------------------------------
def test_worker_killed_mid_campaign_loses_and_doubles_nothing(tmp_path, cluster, sim):
    wrapper, log = sim
    runs = 24
    spec = tmp_path / "c.toml"
    spec.write_text(spec_text(runs=runs))
    out = tmp_path / "dist.csv"
    p = subprocess.Popen([PY, TOOL, str(spec), "-o", str(out), "--sim", str(wrapper),
                          "--scheduler", cluster.address, "--no-progress"],
                         stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, universal_newlines=True)
    journal = tmp_path / "dist.csv.journal"
    t0 = time.time()
    while journal_runs(journal) < 3:
        assert p.poll() is None, p.communicate()
        assert time.time() - t0 < 300, "no progress"
        time.sleep(0.05)
    done_at_kill = journal_runs(journal)
    cluster.kill(cluster.workers[0])
    assert done_at_kill < runs, "the campaign ended before the worker was killed"
    stdout, stderr = p.communicate(timeout=600)
    assert p.returncode == 0, stderr
    assert "p50" in stdout and "paper" in stdout
    rows = table(out)
    check_table(rows, runs)
    assert all(r["ok"] == "1" for r in rows), [r["error"] for r in rows if r["ok"] != "1"]
    assert not journal.exists()
    # every run's simulator calls: at least once per mode (twice where the dead worker had it)
    calls = calls_by_seed(log)
    assert len(calls) == runs and all(n >= 2 for n in calls.values())

    # the same spec on a LocalCluster gives the same table, byte for byte
    local = tmp_path / "local.csv"
    r = run_tool(spec, "-o", local, "--sim", require_binary(HOST_BUILD / "coneatt-sim"),
                 "--workers", "2", "--no-progress", "--no-plots")
    assert r.returncode == 0, r.stderr
    assert local.read_text() == out.read_text()
    for suffix in ("_summary.txt", "_cdf.png", "_hist.png"):
        assert (tmp_path / ("dist" + suffix)).stat().st_size > 0


def test_interrupted_campaign_resumes_without_rerunning(tmp_path, cluster, sim):
    wrapper, log = sim
    runs = 16
    spec = tmp_path / "c.toml"
    spec.write_text(spec_text(runs=runs, seed=5))
    out = tmp_path / "r.csv"
    journal = tmp_path / "r.csv.journal"
    args = [PY, TOOL, str(spec), "-o", str(out), "--sim", str(wrapper), "--scheduler",
            cluster.address, "--no-progress", "--no-plots"]
    p = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, universal_newlines=True)
    t0 = time.time()
    while journal_runs(journal) < 3:
        assert p.poll() is None, p.communicate()
        assert time.time() - t0 < 300
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, stderr = p.communicate(timeout=120)
    assert p.returncode == 130, stderr
    assert "resume" in stderr and "Traceback" not in stderr
    assert not out.exists()
    recorded = {}
    for line in journal.read_text().splitlines()[1:]:
        rec = json.loads(line)
        recorded[rec["run"]] = rec["rows"][0]["param_seed"]
    assert 3 <= len(recorded) < runs
    before = calls_by_seed(log)
    # again, same command: the recorded runs are skipped
    r = subprocess.run(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "resuming" in r.stderr and ("%d of %d runs already done" % (len(recorded), runs)) \
        in r.stderr
    after = calls_by_seed(log)
    for run, seed in recorded.items():
        assert after[str(seed)] == before[str(seed)] == 2, (run, before, after)
    check_table(table(out), runs)
    # equal to an uninterrupted run
    ref = tmp_path / "ref.csv"
    r = run_tool(spec, "-o", ref, "--sim", require_binary(HOST_BUILD / "coneatt-sim"),
                 "--scheduler", cluster.address, "--no-progress", "--no-plots")
    assert r.returncode == 0, r.stderr
    assert ref.read_text() == out.read_text()


def test_failing_run_is_retried_once_then_recorded_failed(tmp_path, cluster, sim):
    wrapper, log = sim
    spec = tmp_path / "f.toml"
    # spin 500000 deg/s is outside coneatt-sim's range: that run fails every time
    spec.write_text(spec_text(runs=6, seed=3, rate=1000, duration=1).replace(
        'spin_dps = { dist = "uniform", low = 720, high = 2880 }',
        'spin_dps = { dist = "choice", values = [1440, 500000] }'))
    out = tmp_path / "f.csv"
    r = run_tool(spec, "-o", out, "--sim", wrapper, "--scheduler-file", cluster.file,
                 "--no-progress", "--no-plots")
    assert r.returncode == 0, r.stderr
    rows = table(out)
    check_table(rows, 6)
    bad = [x for x in rows if x["param_spin_dps"] == "500000"]
    good = [x for x in rows if x["param_spin_dps"] == "1440"]
    assert bad and good
    assert all(x["ok"] == "0" and "RunFailed" in x["error"] and "spin" in x["error"]
               for x in bad)
    assert all(x["ok"] == "1" and x["error"] == "" for x in good)
    calls = calls_by_seed(log)
    for x in bad:
        assert calls[x["param_seed"]] == 2          # the first mode fails, twice
    for x in good:
        assert calls[x["param_seed"]] == 2          # two modes, once each
    assert "%d run(s) failed" % len({x["run"] for x in bad}) in r.stdout


# ---- the spec ------------------------------------------------------------------------------
def test_runs_depend_on_master_seed_and_index_only(tmp_path):
    s = tmp_path / "s.toml"
    s.write_text(spec_text(runs=50))
    sim_path = str(require_binary(HOST_BUILD / "coneatt-sim"))
    spec = mc.load_spec(str(s), sim_path)
    a = [mc.draw(spec, i) for i in range(50)]
    b = [mc.draw(spec, i) for i in reversed(range(50))][::-1]
    assert a == b
    assert len({d["seed"] for d in a}) == 50
    assert all(720 <= d["spin_dps"] <= 2880 and -0.01 <= d["scale_x"] <= 0.01 for d in a)
    assert mc.draw(mc.load_spec(str(s), sim_path, runs=7), 3) == a[3]
    s.write_text(spec_text(runs=50, seed=12))
    assert mc.draw(mc.load_spec(str(s), sim_path), 3) != a[3]


def one_line(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("montecarlo: ")
    for n in needles:
        assert n in lines[0], lines[0]


@pytest.mark.parametrize("body,needle", [
    (spec_text(extra='no_such_flag = 1'), "no flag --no-such-flag"),
    (spec_text(extra='ripple_deg = { dist = "gauss" }'), "dist must be one of"),
    (spec_text(extra='ripple_deg = { dist = "uniform", low = 2, high = 1 }'), "low <= high"),
    (spec_text(extra='correction = "paper"'), "set by the campaign"),
    (spec_text().replace('modes = ["none", "paper"]', 'modes = ["none", "magic"]'),
     "campaign.modes"),
    (spec_text().replace("runs = 24", "runs = 0"), "campaign.runs"),
    ("[params]\nrate_hz = 1\n", "no [campaign]"),
    ("[campaign\nruns = 3", "not valid TOML"),
])
def test_bad_spec_one_line_exit_2(tmp_path, body, needle):
    s = tmp_path / "bad.toml"
    s.write_text(body)
    one_line(run_tool(s, "-o", tmp_path / "o.csv", "--no-progress", cwd=str(REPO)), needle)
    assert not (tmp_path / "o.csv").exists() and not (tmp_path / "o.csv.journal").exists()


def test_bad_command_lines_one_line_exit_2(tmp_path):
    spec = REPO / "tools" / "campaigns" / "smoke.toml"
    one_line(run_tool(tmp_path / "missing.toml", "-o", tmp_path / "o.csv", cwd=str(REPO)),
             "cannot read")
    one_line(run_tool(spec, "-o", tmp_path / "o.parquet", cwd=str(REPO)), ".csv")
    one_line(run_tool(spec, "-o", tmp_path / "nodir" / "o.csv", cwd=str(REPO)),
             "does not exist")
    one_line(run_tool(spec, "-o", tmp_path / "o.csv", "--sim", tmp_path / "nosim",
                      cwd=str(REPO)), "no simulator")
    one_line(run_tool(spec, "-o", tmp_path / "o.csv", "--scheduler", "tcp://127.0.0.1:1",
                      "--connect-timeout", "1", cwd=str(REPO)), "cannot reach")
    assert not (tmp_path / "o.csv.journal").exists()
    existing = tmp_path / "have.csv"
    existing.write_text("mine\n")
    one_line(run_tool(spec, "-o", existing, cwd=str(REPO)), "exists", "--force")
    assert existing.read_text() == "mine\n"
    r = run_tool("--help", cwd=str(REPO))
    assert r.returncode == 0 and "--scheduler-file" in r.stdout and "journal" in r.stdout
    one_line(run_tool(cwd=str(REPO)), "required")
    one_line(run_tool(spec, "-o", tmp_path / "o.csv", "--scheduler", "a", "--scheduler-file",
                      "b", cwd=str(REPO)), "not allowed")


# ---- Parquet ----------------------------------------------------------------------------------
def test_parquet_table_equals_the_csv(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    spec = tmp_path / "p.toml"
    spec.write_text(spec_text(runs=4, duration=1))
    out = tmp_path / "p.csv"
    r = run_tool(spec, "-o", out, "--sim", require_binary(HOST_BUILD / "coneatt-sim"),
                 "--workers", "1", "--no-progress", "--no-plots", "--parquet")
    assert r.returncode == 0, r.stderr
    assert "p.parquet" in r.stdout
    rows = table(out)
    t = pq.read_table(str(tmp_path / "p.parquet"))
    assert t.column_names == list(rows[0].keys())
    assert t.num_rows == len(rows) == 8
    assert str(t.schema.field("run").type) == "int64"
    assert str(t.schema.field("mode").type) == "string"
    assert str(t.schema.field("param_spin_dps").type) == "double"
    cols = t.to_pydict()
    for i, row in enumerate(rows):
        for k, v in row.items():
            got = cols[k][i]
            if got is None:                      # a missing cell: null here, empty in the CSV
                assert v == "", (k, i)
            elif isinstance(got, float):
                assert got == float(v), (k, i)
            else:
                assert str(got) == v, (k, i)
    # an existing Parquet output is refused like the other outputs
    (tmp_path / "q.parquet").write_text("mine")
    r = run_tool(spec, "-o", tmp_path / "q.csv", "--sim",
                 require_binary(HOST_BUILD / "coneatt-sim"), "--workers", "1", "--no-progress",
                 "--no-plots", "--parquet")
    assert r.returncode == 2 and "q.parquet exists" in r.stderr
    assert (tmp_path / "q.parquet").read_text() == "mine"
