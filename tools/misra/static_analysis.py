#!/usr/bin/env python3
"""Static analysis of coneatt's flight and port code: cppcheck with its MISRA C:2012 addon, and
clang-tidy (configuration tools/misra/clang-tidy.yaml). Used by `make static-analysis` and
tests/py/test_static_analysis.py (part of `make test`).

usage: tools/misra/static_analysis.py [--json FILE] [--tool cppcheck|clang-tidy|all]
                                      [--jobs N] [--verbose]

What is analysed: lib/coneatt, lib/coneatt_can, firmware/, hal/ and the host programs of
host_sim/programs (every .c there must belong to a unit below,
or it is reported as the finding `unanalysed-file`), one *unit* per program/configuration, with
that program's defines, include paths and platform:
  lib-host     lib/coneatt, float32 + float64 twins (CONEATT_ENABLE_F64), LP64 host
  lib-m4f      lib/coneatt, float32 only, 32-bit target (ILP32), the Cortex-M4F build
  fw-linux     firmware on hal/linux (build/host/coneatt-fw: host_sim/programs/main_linux.c)
  fw-blank     firmware on hal/blank (build/host/coneatt-fw-blank and its M4F image)
  frametool    host_sim/programs/frametool_main.c + lib/coneatt_can (build/host/coneatt-frametool)
  fw-stm32g4   firmware on hal/stm32g4, ILP32, ARM defines (build/m4f/coneatt-fw.elf)
  mps2-an386   the QEMU board support hal/mps2_an386, ILP32
cppcheck runs once per unit (its cross-file MISRA rules, e.g. 8.6/8.7, see the whole program);
clang-tidy once per file and unit (host: the host's headers; target: --target=arm-none-eabi with
newlib's headers). Findings are de-duplicated over units by (tool, rule, file, line).

Every finding is compared with tools/misra/suppressions.txt: a finding no line there covers is
NEW and makes the run fail (exit 1); so does a suppression line whose cap is exceeded, and one
naming a deviation that docs/MISRA.md does not document. A missing tool fails the run too (exit 2),
it is never skipped. Without rule texts the MISRA addon reports rule numbers only
("misra-c2012-<rule>"); docs/MISRA.md paraphrases each deviated rule.
"""

import argparse
import concurrent.futures
import fnmatch
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
SUPPRESSIONS = HERE / "suppressions.txt"
TIDY_CONFIG = HERE / "clang-tidy.yaml"
DEVIATIONS_DOC = REPO / "docs" / "MISRA.md"
BUILD_DIR = REPO / "build" / "static"
SCOPE = ("lib/coneatt", "lib/coneatt_can", "firmware", "hal", "host_sim/programs")

# the include sets of mk/layers.mk
LIB_INC = ["lib/coneatt/include"]
CAN_INC = ["lib/coneatt_can/include", "hal/include"]
PORT_INC = ["hal/include", "lib/coneatt/include", "lib/coneatt_can/include"]
COMMON_INC = PORT_INC + ["firmware"]
HOST_PROG_INC = COMMON_INC + ["host_sim", "host_sim/programs"]
ARM_DEFINES = ["__arm__", "__thumb__", "__thumb2__", "__ARM_ARCH_7EM__", "__ARM_ARCH=7",
               "__ARM_FP=4", "__ARMEL__", "__GNUC__=12"]
ARM_NEWLIB = "/usr/lib/arm-none-eabi/include"


def glob(pattern):
    return sorted(str(p.relative_to(REPO)) for p in REPO.glob(pattern))


def units():
    can = ["lib/coneatt_can/src/protocol.c", "lib/coneatt_can/src/protocol_telemetry.c",
           "lib/coneatt_can/src/protocol_command.c", "lib/coneatt_can/src/protocol_classic.c",
           "lib/coneatt_can/src/protocol_units.c", "lib/coneatt_can/src/protocol_robust.c",
           "lib/coneatt_can/src/e2e_p05.c"]
    fw_core = ["firmware/app.c", "firmware/app_publish.c", "firmware/app_commands.c",
               "firmware/app_auth.c", "firmware/sample_sequencer.c"] + can
    return [
        {"name": "lib-host", "target": "host",
         "files": ["lib/coneatt/src/coneatt_f32.c", "lib/coneatt/src/coneatt_f64.c",
                   "lib/coneatt/src/coneatt_common.c", "lib/coneatt/src/coneatt_q31.c",
                   "lib/coneatt/src/coneatt_q31_eq.c", "lib/coneatt/src/coneatt_q31_prim.c",
                   "lib/coneatt/src/coneatt_q31_si.c"],
         "inc": ["lib/coneatt/include"], "defs": ["CONEATT_ENABLE_F64"]},
        {"name": "lib-m4f", "target": "m4f",
         "files": ["lib/coneatt/src/coneatt_f32.c", "lib/coneatt/src/coneatt_common.c",
                   "lib/coneatt/src/coneatt_q31.c", "lib/coneatt/src/coneatt_q31_eq.c",
                   "lib/coneatt/src/coneatt_q31_prim.c"],
         "inc": ["lib/coneatt/include"], "defs": []},
        {"name": "fw-linux", "target": "host",
         "files": ["host_sim/programs/main_linux.c", "host_sim/programs/status_text.c"] +
                  fw_core + glob("hal/linux/*.c") + glob("hal/common/*.c"),
         "inc": HOST_PROG_INC + ["hal/linux"], "defs": ["CONEATT_ENABLE_F64"]},
        {"name": "fw-blank", "target": "host",
         "files": ["firmware/main_blank.c"] + fw_core + glob("hal/blank/*.c") +
                  glob("hal/common/*.c"),
         "inc": COMMON_INC, "defs": ["CONEATT_ENABLE_F64"]},
        {"name": "frametool", "target": "host",
         "files": ["host_sim/programs/frametool_main.c"] + can,
         "inc": HOST_PROG_INC, "defs": ["CONEATT_ENABLE_F64"]},
        {"name": "fw-stm32g4", "target": "m4f",
         "files": glob("hal/stm32g4/*.c") + glob("hal/common/*.c") + ["firmware/main_stm32g4.c"] +
                  fw_core,
         # Mbed TLS's headers (the source package tools/deps.sh unpacks; out of scope, so only
         # firmware/app_auth.c's own findings count)
         "inc": COMMON_INC + ["hal/stm32g4", "build/deps/mbedtls/mbedtls-2.28.3/include"],
         "defs": []},
        # the Cortex-M0+ image (q31): analysed with the Arm settings of the other images
        {"name": "fw-stm32g0", "target": "m4f",
         "files": glob("hal/stm32g0/*.c") + ["firmware/main_stm32g0.c"],
         "inc": ["lib/coneatt/include", "hal/stm32g0"], "defs": []},
        {"name": "mps2-an386", "target": "m4f",
         "files": glob("hal/mps2_an386/*.c"),
         "inc": COMMON_INC + ["hal/mps2_an386"], "defs": []},
    ]


# ---- running the tools ------------------------------------------------------------------------
class ToolMissing(Exception):
    pass


def need(tool, package):
    path = shutil.which(tool)
    if path is None:
        raise ToolMissing("%s not found (Debian package %s)" % (tool, package))
    return path


def misra_addon():
    """cppcheck finds its MISRA addon by name; check the file is there (Debian: cppcheck)."""
    for d in ("/usr/lib/x86_64-linux-gnu/cppcheck/addons", "/usr/share/cppcheck/addons",
              "/usr/lib/cppcheck/addons", "/usr/local/share/cppcheck/addons"):
        if Path(d, "misra.py").is_file():
            return str(Path(d, "misra.py"))
    found = subprocess.run(["sh", "-c", "ls /usr/lib/*/cppcheck/addons/misra.py 2>/dev/null"],
                           stdout=subprocess.PIPE, universal_newlines=True).stdout.split()
    if found:
        return found[0]
    raise ToolMissing("cppcheck's MISRA addon misra.py not found (Debian package cppcheck)")


def rel(path):
    p = Path(path)
    if not p.is_absolute():
        p = (REPO / p)
    try:
        return str(p.resolve().relative_to(REPO))
    except ValueError:
        return str(p)


def in_scope(path):
    return any(path == s or path.startswith(s + "/") for s in SCOPE)


CPPCHECK_TEMPLATE = "{file}\t{line}\t{id}\t{severity}\t{message}"


def cppcheck_build_dir(unit, cmd):
    """cppcheck's build dir for one unit, keyed on its command line (file list, include paths,
    defines, options): build/static/cppcheck/<unit>/<key>. A unit's dir of another key (files
    moved, added or removed; cppcheck would keep the moved files' results and whole-program data)
    is removed; it is this script's own cache."""
    key = hashlib.sha256("\0".join(cmd).encode()).hexdigest()[:16]
    base = BUILD_DIR / "cppcheck" / unit["name"]
    if base.is_dir():
        for entry in base.iterdir():
            if entry.name == key:
                continue
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(str(entry))
            else:
                entry.unlink()
    build = base / key
    build.mkdir(parents=True, exist_ok=True)
    return build


def run_cppcheck(unit, cppcheck):
    cmd = [cppcheck, "--addon=misra", "--std=c99", "--language=c", "--max-configs=1",
           "--enable=warning,style,performance,portability", "--inline-suppr", "-q",
           "--error-exitcode=0", "--template=" + CPPCHECK_TEMPLATE,
           "--platform=" + ("unix64" if unit["target"] == "host" else "unix32")]
    cmd += ["-I" + i for i in unit["inc"]]
    cmd += ["-D" + d for d in unit["defs"]]
    if unit["target"] == "m4f":
        cmd += ["-D" + d for d in ARM_DEFINES]
    cmd += unit["files"]
    cmd.insert(1, "--cppcheck-build-dir=" + str(cppcheck_build_dir(unit, cmd)))
    r = subprocess.run(cmd, cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    findings = []
    for line in r.stderr.splitlines():
        parts = line.split("\t")
        if len(parts) != 5:
            if line.strip() and not line.startswith(("Checking", "nofile")):
                findings.append({"tool": "cppcheck", "id": "cppcheck-output", "file": "-",
                                 "line": 0, "message": line.strip(), "unit": unit["name"]})
            continue
        path, lineno, fid, severity, message = parts
        path = rel(path) if path else "-"
        if fid in ("missingIncludeSystem", "checkersReport", "unmatchedSuppression"):
            continue
        findings.append({"tool": "cppcheck", "id": fid, "file": path,
                         "line": int(lineno) if lineno.isdigit() else 0,
                         "severity": severity, "message": message, "unit": unit["name"]})
    if r.returncode != 0:
        findings.append({"tool": "cppcheck", "id": "cppcheck-failed", "file": "-", "line": 0,
                         "message": "exit %d: %s" % (r.returncode, r.stdout[-500:]),
                         "unit": unit["name"]})
    return findings


TIDY_LINE = re.compile(r"^(?P<file>[^:\n]+):(?P<line>\d+):(?P<col>\d+): "
                       r"(?P<kind>warning|error): (?P<msg>.*?) \[(?P<ids>[^\]]+)\]$")


def tidy_flags(unit, clang):
    flags = ["-std=c99"]
    flags += ["-I" + str(REPO / i) for i in unit["inc"]]
    flags += ["-D" + d for d in unit["defs"]]
    if unit["target"] == "m4f":
        resource = subprocess.run([clang, "-print-resource-dir"], stdout=subprocess.PIPE,
                                  universal_newlines=True).stdout.strip()
        flags += ["--target=arm-none-eabi", "-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard",
                  "-mfpu=fpv4-sp-d16", "-nostdinc", "-isystem", resource + "/include",
                  "-isystem", ARM_NEWLIB]
    return flags


def tidy_cache_key(unit, path, cmd):
    """Hash of everything a clang-tidy result depends on: the command line (flags, configuration
    path), the configuration, the file, and every header the unit's include paths and the file's
    own directory hold (a conservative stand-in for the file's real includes)."""
    h = hashlib.sha256()
    h.update("\0".join(cmd).encode())
    h.update(TIDY_CONFIG.read_bytes())
    h.update((REPO / path).read_bytes())
    dirs = sorted({str(REPO / i) for i in unit["inc"]} | {str((REPO / path).parent)})
    for d in dirs:
        for hdr in sorted(Path(d).glob("*")):
            if hdr.suffix in (".h", ".inc") and hdr.is_file():
                h.update(str(hdr).encode())
                h.update(hdr.read_bytes())
    return h.hexdigest()


def run_tidy(unit, path, tidy, clang):
    cmd = [tidy, "--quiet", "--config-file=" + str(TIDY_CONFIG),
           "--header-filter=^" + re.escape(str(REPO)) + "/(lib|firmware|hal)/",
           str(REPO / path), "--"] + tidy_flags(unit, clang)
    cache = BUILD_DIR / "clang-tidy" / (tidy_cache_key(unit, path, cmd) + ".json")
    if cache.is_file():
        findings = json.loads(cache.read_text())
        for f in findings:
            f["unit"] = unit["name"]
        return findings
    r = subprocess.run(cmd, cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    findings = []
    for line in r.stdout.splitlines():
        m = TIDY_LINE.match(line)
        if not m:
            continue
        ids = m.group("ids").split(",")
        findings.append({"tool": "clang-tidy", "id": ids[0], "aliases": ids[1:],
                         "file": rel(m.group("file")), "line": int(m.group("line")),
                         "severity": m.group("kind"), "message": m.group("msg"),
                         "unit": unit["name"]})
    if r.returncode != 0 and not findings:
        findings.append({"tool": "clang-tidy", "id": "clang-tidy-failed", "file": path, "line": 0,
                         "message": (r.stderr or r.stdout)[-500:], "unit": unit["name"]})
    else:
        cache.parent.mkdir(parents=True, exist_ok=True)
        cache.write_text(json.dumps(findings))
    return findings


def unanalysed(all_units):
    covered = {f for u in all_units for f in u["files"]}
    missing = []
    for scope in SCOPE:
        for p in sorted((REPO / scope).rglob("*.c")):
            f = str(p.relative_to(REPO))
            if f not in covered:
                missing.append({"tool": "static_analysis", "id": "unanalysed-file", "file": f,
                                "line": 0, "message": "belongs to no analysis unit",
                                "unit": "-"})
    return missing


def analyse(tools, jobs):
    all_units = units()
    results = []
    futures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        if "cppcheck" in tools:
            cppcheck = need("cppcheck", "cppcheck")
            misra_addon()
            for u in all_units:
                futures.append(pool.submit(run_cppcheck, u, cppcheck))
        if "clang-tidy" in tools:
            tidy = need("clang-tidy", "clang-tidy")
            clang = need("clang", "clang")
            done = set()   # host units share their flags: each file once per target
            for u in all_units:
                for f in u["files"]:
                    key = (f, u["target"], tuple(u["inc"]), tuple(u["defs"]))
                    if key in done:
                        continue
                    done.add(key)
                    futures.append(pool.submit(run_tidy, u, f, tidy, clang))
        for fut in futures:
            results.extend(fut.result())
    results.extend(unanalysed(all_units))
    # de-duplicate over units; keep findings of the analysed directories only
    seen = {}
    for f in results:
        if f["file"] != "-" and not in_scope(f["file"]) and f["id"] not in ("cppcheck-failed",):
            continue
        key = (f["tool"], f["id"], f["file"], f["line"])
        if key in seen:
            if f["unit"] not in seen[key]["units"]:
                seen[key]["units"].append(f["unit"])
            continue
        f = dict(f)
        f["units"] = [f.pop("unit")]
        seen[key] = f
    return sorted(seen.values(), key=lambda f: (f["tool"], f["file"], f["line"], f["id"]))


# ---- suppressions ----------------------------------------------------------------------------
def load_suppressions():
    rules = []
    for n, raw in enumerate(SUPPRESSIONS.read_text().splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 5:
            raise SystemExit("%s:%d: want 5 fields (tool id path max deviation), got %r"
                             % (SUPPRESSIONS, n, raw))
        tool, fid, path, cap, dev = parts
        rules.append({"line": n, "tool": tool, "id": fid, "path": path,
                      "max": None if cap == "*" else int(cap), "deviation": dev, "matched": 0})
    return rules


def documented_deviations():
    if not DEVIATIONS_DOC.is_file():
        return set()
    ids = set()
    for line in DEVIATIONS_DOC.read_text().splitlines():
        if line.startswith("#"):
            ids.update(re.findall(r"\b(?:MD|CD|TD)-[0-9A-Za-z.-]*[0-9A-Za-z]", line))
    return ids


def classify(findings, rules):
    for f in findings:
        f["deviation"] = None
        for r in rules:
            if r["tool"] == f["tool"] and fnmatch.fnmatchcase(f["id"], r["id"]) and \
                    fnmatch.fnmatchcase(f["file"], r["path"]):
                r["matched"] += 1
                if r["max"] is not None and r["matched"] > r["max"]:
                    f["deviation"] = None
                    f["over_cap"] = r["line"]
                else:
                    f["deviation"] = r["deviation"]
                break
    return findings


def rule_of(f):
    m = re.match(r"misra-c2012-(.*)$", f["id"])
    return ("MISRA " + m.group(1)) if m else f["id"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", help="write every finding and the summary to this file")
    ap.add_argument("--tool", choices=("cppcheck", "clang-tidy", "all"), default="all")
    ap.add_argument("--jobs", type=int, default=max(1, os.cpu_count() or 1))
    ap.add_argument("--verbose", action="store_true", help="list deviated findings too")
    args = ap.parse_args()
    tools = ("cppcheck", "clang-tidy") if args.tool == "all" else (args.tool,)
    try:
        findings = analyse(tools, args.jobs)
    except ToolMissing as e:
        print("static_analysis: %s — install it (tools/deps.sh does not yet)" % e, file=sys.stderr)
        return 2
    rules = load_suppressions()
    classify(findings, rules)
    documented = documented_deviations()
    problems = []
    for r in rules:
        if r["deviation"] not in documented:
            problems.append("%s:%d: deviation %s is not documented in docs/MISRA.md"
                            % (SUPPRESSIONS.name, r["line"], r["deviation"]))
        if r["max"] is not None and r["matched"] > r["max"]:
            problems.append("%s:%d: %s %s %s: %d findings, more than the %d allowed"
                            % (SUPPRESSIONS.name, r["line"], r["tool"], r["id"], r["path"],
                               r["matched"], r["max"]))
    new = [f for f in findings if f["deviation"] is None]

    # summary per tool and rule
    summary = {}
    for f in findings:
        k = (f["tool"], rule_of(f))
        s = summary.setdefault(k, {"total": 0, "deviated": 0, "new": 0, "deviations": set()})
        s["total"] += 1
        if f["deviation"] is None:
            s["new"] += 1
        else:
            s["deviated"] += 1
            s["deviations"].add(f["deviation"])
    print("== static analysis: %s on %s (%d units)" % (" + ".join(tools), ", ".join(SCOPE),
                                                         len(units())))
    print("  %-10s %-42s %6s %8s %5s  %s" % ("tool", "rule/check", "found", "deviated", "new",
                                             "deviation"))
    for (tool, rule), s in sorted(summary.items()):
        print("  %-10s %-42s %6d %8d %5d  %s" % (tool, rule, s["total"], s["deviated"], s["new"],
                                                 ",".join(sorted(s["deviations"]))))
    if args.verbose:
        for f in findings:
            if f["deviation"] is not None:
                print("  deviated %s  %s:%d  %s %s" % (f["deviation"], f["file"], f["line"],
                                                      f["id"], f["message"]))
    unused = [r for r in rules if r["matched"] == 0]
    for r in unused:
        print("  note: suppression line %d (%s %s %s) matched nothing: remove it?"
              % (r["line"], r["tool"], r["id"], r["path"]))
    for f in new:
        print("  NEW  %s:%d: [%s] %s (%s)" % (f["file"], f["line"], f["id"], f["message"],
                                              ",".join(f["units"])))
    for p in problems:
        print("  FAIL %s" % p)
    print("== %d findings: %d deviated (documented in docs/MISRA.md), %d new"
          % (len(findings), len(findings) - len(new), len(new)))
    if args.json:
        out = {"findings": findings, "new": len(new), "problems": problems,
               "summary": [{"tool": t, "rule": r, "total": s["total"], "deviated": s["deviated"],
                            "new": s["new"], "deviations": sorted(s["deviations"])}
                           for (t, r), s in sorted(summary.items())],
               "unused_suppressions": [r["line"] for r in unused]}
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(out, indent=1, sort_keys=True))
    return 1 if (new or problems) else 0


if __name__ == "__main__":
    sys.exit(main())
