"""Smoke run of tools/mutate (the mutation tester; the campaign is `make mutation`).

Three mutants of the E2E CRC in lib/coneatt_can/src/e2e_p05.c that the Unity test
test_protocol_e2e must kill (a CRC table entry, the nibble split, the length of the covered
bytes), and one equivalent mutant (a parenthesised operand) that no test can kill and that the
tool must therefore report as SURVIVED: so the tool cannot pass by calling everything killed, and
a test binary that stopped checking would show up here. The expected verdicts are written here,
not read from the tool. The real source must be byte-identical afterwards (mutants live in a copy).
"""
import hashlib
import json
import subprocess

import pytest

from conftest import REPO, require_binary

SRC = "lib/coneatt_can/src/e2e_p05.c"
KILL = [
    "0x1021u, 0x2042u=>0x1020u, 0x2042u",                       # CRC nibble table entry 1
    "(uint8_t)(data[i] >> 4)=>(uint8_t)(data[i] >> 3)",         # high nibble taken wrong
    "(uint32_t)length - 2u=>(uint32_t)length - 1u",             # CRC covers the CRC's own byte
]
EQUIVALENT = "uint16_t crc = startValue;=>uint16_t crc = (startValue);"
STILLBORN = "uint32_t i;=>uint32_t i"                               # does not compile
OUT = REPO / "build" / "mutation" / "smoke"


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def smoke():
    require_binary(REPO / "build" / "host" / "tests" / "test_protocol_e2e")
    before = digest(REPO / SRC)
    args = [str(REPO / "tools" / "mutate"), "--out", str(OUT), "--tests", "test_protocol_e2e",
            "--quiet"]
    for spec in KILL + [EQUIVALENT, STILLBORN]:
        args += ["--mutant", "%s:%s" % (SRC, spec)]
    p = subprocess.run(args, cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert digest(REPO / SRC) == before, "tools/mutate changed the real source"
    report = json.loads((OUT / "report.json").read_text())
    return p, report


def verdict(report, spec):
    orig, repl = spec.split("=>")
    hits = [r for r in report["results"] if r["orig"] == orig and r["repl"] == repl]
    assert len(hits) == 1, spec
    return hits[0]


@pytest.mark.parametrize("spec", KILL)
def test_known_mutant_is_killed(smoke, spec):
    r = verdict(smoke[1], spec)
    assert r["status"] == "killed", r
    assert r["by"].startswith("test_protocol_e2e")


def test_equivalent_mutant_survives(smoke):
    r = verdict(smoke[1], EQUIVALENT)
    assert r["status"] == "survived", r
    assert [s["line"] for s in smoke[1]["survivors"]] == [r["line"]]
    survivors = (OUT / "survivors.txt").read_text()
    assert "%s:%d:" % (SRC, r["line"]) in survivors


def test_stillborn_is_not_a_kill(smoke):
    assert verdict(smoke[1], STILLBORN)["status"] == "stillborn"


def test_score_is_three_of_four(smoke):
    overall = smoke[1]["overall"]
    assert (overall["killed"], overall["survived"], overall["stillborn"]) == (3, 1, 1)
    assert overall["score_pct"] == 75.0
    assert "mutation score: 75.0 %" in smoke[0].stdout


def test_usage_errors():
    """Bad arguments: one line on stderr, exit 2; a mutant text not in the file: exit 1."""
    p = subprocess.run([str(REPO / "tools" / "mutate"), "--max", "-1"], cwd=str(REPO),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1
    p = subprocess.run([str(REPO / "tools" / "mutate"), "--mutant", SRC + ":no such text=>x"],
                       cwd=str(REPO), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    assert p.returncode == 1 and "occurs 0 times" in p.stderr
