"""Static analysis as part of `make test` (project issue #7): cppcheck + its MISRA C:2012 addon
and clang-tidy over lib/coneatt, firmware/ and hal/ (tools/misra/static_analysis.py, the same run
as `make static-analysis`).

A finding that no line of tools/misra/suppressions.txt accepts fails here, and so does a
suppression that is over its count or names a deviation docs/MISRA.md does not document. A
missing tool (cppcheck, its MISRA addon, clang-tidy, clang) is a failure, never a skip.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "tools" / "misra" / "static_analysis.py"
WORK = (REPO / os.environ.get("TEST_WORKDIR", "build/test") / "static_analysis").resolve()


@pytest.fixture(scope="module")
def analysis():
    WORK.mkdir(parents=True, exist_ok=True)
    out = WORK / "findings.json"
    if out.exists():
        out.unlink()
    r = subprocess.run([sys.executable, str(SCRIPT), "--json", str(out)], cwd=str(REPO),
                       stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=900)
    (WORK / "report.txt").write_text(r.stdout + r.stderr)
    assert r.returncode != 2, "a tool is missing: " + r.stderr.strip()
    assert out.is_file(), "no result written (exit %d): %s" % (r.returncode, r.stderr[-2000:])
    data = json.loads(out.read_text())
    data["returncode"] = r.returncode
    data["report"] = r.stdout
    return data


def new_findings(data, tool):
    return ["%s:%d: [%s] %s" % (f["file"], f["line"], f["id"], f["message"])
            for f in data["findings"] if f["deviation"] is None and f["tool"] == tool]


def test_cppcheck_misra_no_new_finding(analysis):
    new = new_findings(analysis, "cppcheck")
    assert not new, "new cppcheck/MISRA findings (fix, or deviate in docs/MISRA.md and " \
                    "tools/misra/suppressions.txt):\n" + "\n".join(new)


def test_clang_tidy_no_new_finding(analysis):
    new = new_findings(analysis, "clang-tidy")
    assert not new, "new clang-tidy findings:\n" + "\n".join(new)


def test_every_source_file_analysed(analysis):
    missing = new_findings(analysis, "static_analysis")
    assert not missing, "source files outside every analysis unit:\n" + "\n".join(missing)


def test_suppressions_documented_and_within_counts(analysis):
    assert not analysis["problems"], "\n".join(analysis["problems"])
    assert analysis["returncode"] == 0, analysis["report"][-3000:]


def test_both_tools_ran(analysis):
    tools = {f["tool"] for f in analysis["findings"]}
    # the tree has accepted findings of both tools; none at all would mean a tool produced nothing
    assert {"cppcheck", "clang-tidy"} <= tools, analysis["report"][-2000:]
    assert not [f for f in analysis["findings"]
                if f["id"] in ("cppcheck-failed", "clang-tidy-failed", "cppcheck-output")]


def _load_script():
    import importlib.util
    spec = importlib.util.spec_from_file_location("static_analysis_under_test", str(SCRIPT))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_cppcheck_cache_is_keyed_on_the_file_list(tmp_path, monkeypatch):
    """A unit's cppcheck build dir follows its command line: the same files give the same dir
    (the cache is reused), another file list (a file moved) another dir, and the stale one is
    removed, so results of a moved file cannot come back from the cache."""
    sa = _load_script()
    monkeypatch.setattr(sa, "BUILD_DIR", tmp_path)
    unit = {"name": "lib"}
    before = ["cppcheck", "-Ilib/coneatt/include", "firmware/protocol.c", "firmware/app.c"]
    moved = ["cppcheck", "-Ilib/coneatt/include", "lib/coneatt_can/src/protocol.c",
             "firmware/app.c"]
    first = sa.cppcheck_build_dir(unit, before)
    (first / "protocol.a1").write_text("stale analysis")
    assert sa.cppcheck_build_dir(unit, before) == first
    assert (first / "protocol.a1").is_file(), "the cache of an unchanged unit was dropped"
    second = sa.cppcheck_build_dir(unit, moved)
    assert second != first
    assert second.is_dir() and not first.exists(), "the stale cache was kept"
    assert sorted(p.name for p in (tmp_path / "cppcheck" / "lib").iterdir()) == [second.name]
    # an old-layout cache (files directly in the unit's dir) is removed too
    (tmp_path / "cppcheck" / "lib" / "files.txt").write_text("old layout")
    assert sa.cppcheck_build_dir(unit, moved) == second
    assert not (tmp_path / "cppcheck" / "lib" / "files.txt").exists()
