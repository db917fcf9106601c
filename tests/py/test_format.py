"""Every tracked C source (.c, .h, .inc) is formatted as .clang-format says (issue 15).

Runs `clang-format --dry-run -Werror` (clang-format 14 from Debian, installed by tools/deps.sh)
on the files git tracks; a file that differs fails the test and is named in the message. A
control case checks that the command does report a misformatted file, so an empty or broken
invocation cannot pass.
"""
import subprocess

from conftest import REPO


def _tracked_sources():
    out = subprocess.run(["git", "ls-files", "*.c", "*.h", "*.inc"], cwd=REPO, check=True,
                         capture_output=True, text=True).stdout.split()
    return out


def _check(paths):
    return subprocess.run(["clang-format", "--dry-run", "-Werror", "--style=file", *paths],
                          cwd=REPO, capture_output=True, text=True)


def test_every_tracked_c_source_is_formatted():
    files = _tracked_sources()
    assert len(files) > 100, f"only {len(files)} C sources found: not a coneatt checkout?"
    res = _check(files)
    bad = sorted({line.split(":")[0] for line in res.stderr.splitlines() if ": error:" in line})
    assert res.returncode == 0, f"not formatted (run `make format`): {', '.join(bad)}"


def test_control_a_misformatted_file_is_reported(tmp_path):
    probe = tmp_path / "probe.c"
    probe.write_text("int  f( int a ){return a;}\n")
    (tmp_path / ".clang-format").write_text((REPO / ".clang-format").read_text())
    res = subprocess.run(["clang-format", "--dry-run", "-Werror", "--style=file", str(probe)],
                         capture_output=True, text=True)
    assert res.returncode != 0 and "probe.c" in res.stderr
