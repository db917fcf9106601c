"""pytest plugin for `make check` (loaded with `-p pytest_sanitized`, PYTHONPATH=tests/reliability):
points the tests of tests/py at the sanitized host programs.

tests/py/conftest.py names the host build directory once, as the module global HOST_BUILD
(build/host); the test modules read it when they are imported (`from conftest import HOST_BUILD`)
and the fixtures when they run. This plugin imports that same conftest module before pytest
collects anything and sets HOST_BUILD to $CONEATT_HOST_BUILD (e.g. build/asan). pytest then finds
the module already imported from the same file and uses it unchanged, so every test runs on the
sanitized binaries; a missing binary is skipped by conftest.require_binary as usual, with its path
in the reason.

CONEATT_CHECK_PYTEST (space-separated file names of tests/py, e.g. "test_tools_cli.py
test_envelope.py") limits the run to those files: `make check` runs the files that start the host
programs, not every pytest file of `make test`. Unset or empty: every file.

Without CONEATT_HOST_BUILD the plugin does nothing.
"""

import os
import sys
from pathlib import Path

TESTS_PY = Path(__file__).resolve().parents[1] / "py"


def pytest_configure(config):
    build = os.environ.get("CONEATT_HOST_BUILD")
    if not build:
        return
    if str(TESTS_PY) not in sys.path:
        sys.path.insert(0, str(TESTS_PY))
    import conftest  # tests/py/conftest.py, the module pytest will load as well

    if Path(conftest.__file__).resolve() != TESTS_PY / "conftest.py":
        raise RuntimeError("pytest_sanitized: imported %s, not tests/py/conftest.py"
                           % conftest.__file__)
    conftest.HOST_BUILD = Path(build).resolve()


def pytest_ignore_collect(collection_path, config):
    """Skips the test files of tests/py that CONEATT_CHECK_PYTEST does not name."""
    if not os.environ.get("CONEATT_HOST_BUILD"):
        return None
    chosen = os.environ.get("CONEATT_CHECK_PYTEST", "").split()
    if not chosen:
        return None
    path = Path(str(collection_path))
    if path.suffix == ".py" and path.name.startswith("test_") and path.parent == TESTS_PY:
        return True if path.name not in chosen else None
    return None


def pytest_report_header(config):
    build = os.environ.get("CONEATT_HOST_BUILD")
    if build:
        chosen = os.environ.get("CONEATT_CHECK_PYTEST", "").split()
        return "host programs from %s (sanitized build); files: %s" % (
            Path(build).resolve(), " ".join(chosen) if chosen else "all")
    return None
