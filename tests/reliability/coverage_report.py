#!/usr/bin/env python3
"""`make coverage` report: statement (line) and branch coverage of lib/coneatt, lib/coneatt_can and
firmware/ from the unit tests, out of the gcov data of build/coverage (HOST_CFLAGS=-O0 -g --coverage).

usage: coverage_report.py --build DIR --out DIR --annotations FILE [--min-lib-branch PCT]

lcov's geninfo turns each object's .gcda into a tracefile on its own, so the two precision twins
of lib/coneatt (coneatt_impl.inc compiled as coneatt_f32.o and coneatt_f64.o) are counted
separately: a branch is covered only where that twin's tests take it. Prints per object and per
part (lib/coneatt = f32 + f64 + common; lib/coneatt_can; firmware/), then every branch not
taken, with its source line and the reason from the annotations file (tests/reliability/coverage_annotations.txt).
Writes an HTML report (genhtml) to OUT/html.

Fails (exit 1) when lib/coneatt's branch coverage is below --min-lib-branch (95), when a branch of
lib/coneatt is not taken and has no annotation, or when an annotation matches nothing (stale).
firmware/'s uncovered branches are listed too, with their annotation where one exists.
"""

import argparse
import fnmatch
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

PARTS = [
    # (part, object path relative to <build>/obj, label)
    ("lib/coneatt", "lib/coneatt/src/coneatt_f32.gcda", "coneatt_impl.inc as float32"),
    ("lib/coneatt", "lib/coneatt/src/coneatt_f64.gcda", "coneatt_impl.inc as float64"),
    ("lib/coneatt", "lib/coneatt/src/coneatt_common.gcda", "coneatt_common.c"),
    # the q31 twin: its own part (sources under lib/coneatt/src/, the private header included),
    # reported beside lib/coneatt but outside its branch gate and annotation rule
    ("lib/coneatt/src", "lib/coneatt/src/coneatt_q31.gcda", "q31 update & checks"),
    ("lib/coneatt/src", "lib/coneatt/src/coneatt_q31_eq.gcda", "q31 equations"),
    ("lib/coneatt/src", "lib/coneatt/src/coneatt_q31_prim.gcda", "q31 primitives"),
    ("firmware", "firmware/app.gcda", "app.c"),
    ("firmware", "firmware/app_publish.gcda", "app_publish.c"),
    ("firmware", "firmware/app_commands.gcda", "app_commands.c"),
    ("firmware", "firmware/sample_sequencer.gcda", "sample_sequencer.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol.gcda", "protocol.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol_telemetry.gcda", "protocol_telemetry.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol_command.gcda", "protocol_command.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol_classic.gcda", "protocol_classic.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol_units.gcda", "protocol_units.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/protocol_robust.gcda", "protocol_robust.c"),
    ("lib/coneatt_can", "lib/coneatt_can/src/e2e_p05.gcda", "e2e_p05.c"),
]
TWIN = {"coneatt_f32": "f32", "coneatt_f64": "f64"}


def geninfo(gcda, out):
    cmd = ["geninfo", "--quiet", "--rc", "lcov_branch_coverage=1", "--no-external",
           "--base-directory", str(REPO), "--output-filename", str(out), str(gcda)]
    r = subprocess.run(cmd, cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if r.returncode != 0 or not out.is_file():
        raise SystemExit("coverage: geninfo failed for %s:\n%s" % (gcda, r.stderr[-2000:]))


def parse_info(path):
    """-> {source: {"lines": {line: hits}, "branches": {(line, block, branch): taken}}}"""
    files = {}
    cur = None
    for raw in path.read_text().splitlines():
        if raw.startswith("SF:"):
            src = str(Path(raw[3:]).resolve().relative_to(REPO))
            cur = files.setdefault(src, {"lines": {}, "branches": {}})
        elif raw.startswith("DA:") and cur is not None:
            line, hits = raw[3:].split(",")[:2]
            cur["lines"][int(line)] = cur["lines"].get(int(line), 0) + int(hits)
        elif raw.startswith("BRDA:") and cur is not None:
            line, block, branch, taken = raw[5:].split(",")
            t = 0 if taken == "-" else int(taken)
            key = (int(line), int(block), int(branch))
            cur["branches"][key] = cur["branches"].get(key, 0) + t
    return files


def load_annotations(path):
    notes = []
    for n, raw in enumerate(Path(path).read_text().splitlines(), 1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        parts = [p.strip() for p in raw.split(" | ", 3)]
        if len(parts) != 4:
            raise SystemExit("%s:%d: want 'file | twin | source text | reason'" % (path, n))
        notes.append({"line": n, "file": parts[0], "twin": parts[1], "text": parts[2],
                      "reason": parts[3], "used": 0})
    return notes


def annotation_for(notes, src, twin, text):
    for a in notes:
        if fnmatch.fnmatchcase(src, a["file"]) and a["twin"] in ("*", twin) and a["text"] in text:
            a["used"] += 1
            return a
    return None


def pct(a, b):
    return 100.0 * a / b if b else 100.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--annotations", required=True)
    ap.add_argument("--min-lib-branch", type=float, default=95.0)
    args = ap.parse_args()
    build = Path(args.build)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    notes = load_annotations(args.annotations)

    rows = []
    infos = []
    totals = {}
    uncovered = []
    for part, rel_gcda, label in PARTS:
        gcda = build / "obj" / rel_gcda
        if not gcda.is_file():
            raise SystemExit("coverage: %s missing (did the unit tests run?)" % gcda)
        info = out / (Path(rel_gcda).stem + ".info")
        geninfo(gcda, info)
        infos.append(info)
        obj = Path(rel_gcda).stem
        twin = TWIN.get(obj, "*")
        lt = lh = bt = bh = 0
        for src, d in sorted(parse_info(info).items()):
            if not src.startswith(part + "/"):
                continue
            lt += len(d["lines"])
            lh += sum(1 for h in d["lines"].values() if h > 0)
            bt += len(d["branches"])
            bh += sum(1 for t in d["branches"].values() if t > 0)
            text = Path(REPO / src).read_text().splitlines()
            missing = {}
            for (line, block, branch), taken in sorted(d["branches"].items()):
                if taken == 0:
                    missing.setdefault(line, []).append("%d.%d" % (block, branch))
            for line, which in sorted(missing.items()):
                code = text[line - 1].strip() if line <= len(text) else ""
                uncovered.append({"part": part, "src": src, "twin": twin, "line": line,
                                  "branches": which, "code": code,
                                  "note": annotation_for(notes, src, twin, code)})
        rows.append((part, label, lh, lt, bh, bt))
        t = totals.setdefault(part, [0, 0, 0, 0])
        t[0] += lh
        t[1] += lt
        t[2] += bh
        t[3] += bt

    print("== coverage from the unit tests (gcov -O0; each precision twin counted on its own)")
    print("  %-16s %-30s %22s %22s" % ("part", "object", "statements (lines)", "branches"))
    for part, label, lh, lt, bh, bt in rows:
        print("  %-16s %-30s %7.1f%% %6d/%-6d %7.1f%% %6d/%-6d"
              % (part, label, pct(lh, lt), lh, lt, pct(bh, bt), bh, bt))
    for part, (lh, lt, bh, bt) in totals.items():
        print("  %-16s %-30s %7.1f%% %6d/%-6d %7.1f%% %6d/%-6d"
              % (part, "TOTAL", pct(lh, lt), lh, lt, pct(bh, bt), bh, bt))

    failed = False
    print("== branches not taken (file:line [twin] block.branch: reason)")
    for u in uncovered:
        reason = u["note"]["reason"] if u["note"] else None
        if reason is None and u["part"] == "lib/coneatt":
            failed = True
            reason = "NOT ANNOTATED: add a test, or a reason to %s" % args.annotations
        elif reason is None:
            reason = "(no annotation)"
        print("  %s:%d [%s] %s: %s\n      %s" % (u["src"], u["line"], u["twin"],
                                              ",".join(u["branches"]), reason, u["code"][:96]))
    for a in notes:
        if a["used"] == 0:
            failed = True
            print("  FAIL annotation line %d (%s | %s | %s) matches no uncovered branch: remove it"
                  % (a["line"], a["file"], a["twin"], a["text"]))
    lib = totals.get("lib/coneatt", [0, 0, 0, 0])
    lib_branch = pct(lib[2], lib[3])
    if lib_branch < args.min_lib_branch:
        failed = True
        print("  FAIL lib/coneatt branch coverage %.1f%% < %.1f%%" % (lib_branch, args.min_lib_branch))

    html = out / "html"
    r = subprocess.run(["genhtml", "--quiet", "--branch-coverage", "--rc", "lcov_branch_coverage=1",
                        "--output-directory", str(html)] + [str(i) for i in infos],
                       cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    print("== HTML report: %s%s" % (html / "index.html",
                                    "" if r.returncode == 0 else " (genhtml failed: %s)"
                                    % r.stderr.strip()[-300:]))
    print("== lib/coneatt branch coverage %.1f%% (minimum %.0f%%): %s"
          % (lib_branch, args.min_lib_branch, "FAIL" if failed else "ok"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
