"""The layers of README ("Layers") hold in the real build: no #include runs back up.

Reads build/compile_commands.json (written by `make all` / `make test` / `make firmware`, one entry
per compiled object, mk/layers.mk) and checks, for the objects of each lower layer:

  include sets   every -I folder of every compile command is one that layer may see (the sets
                 are written here from README's layer list, not read from the Makefile);
  back-up probe  the object's own compile command, with its source replaced by a probe file that
                 includes a header of a higher layer, FAILS, and fails on that header;
  control        the same command with a probe that includes only headers of the layer and below
                 compiles (so the failure above is the layering, not a broken command line).

A layer with no object in the database is a failure: the test cannot pass on an empty build.
"""
import json
import shlex
import subprocess

import pytest

from conftest import REPO

CCDB = REPO / "build" / "compile_commands.json"

LIB = {"lib/coneatt/include"}
CAN = {"lib/coneatt_can/include", "hal/include"}
PORTS = {"hal/include", "lib/coneatt/include", "lib/coneatt_can/include"}
FIRMWARE = PORTS | {"firmware"}

# layer: (folder prefix, allowed -I folders, a header it may include, headers above it)
LAYERS = {
    "lib/coneatt": ("lib/coneatt/", LIB, "coneatt.h",
                    ["protocol.h", "hal_can.h", "app.h", "scenario.h"]),
    "lib/coneatt_can": ("lib/coneatt_can/", CAN, "protocol.h",
                        ["coneatt.h", "app.h", "status_text.h", "scenario.h"]),
    "hal ports": ("hal/", PORTS | {"hal/stm32g4", "hal/mps2_an386", "hal/linux", "hal/blank"},
                  "hal_gyro.h", ["app.h", "status_text.h", "scenario.h"]),
    # the target's Mbed TLS (third party, below the firmware; the host's is a system header)
    "firmware": ("firmware/", FIRMWARE | {"hal/stm32g4", "build/deps/mbedtls/mbedtls-2.28.3/include",
                                          "firmware/mbedtls"}, "app.h",
                 ["status_text.h", "scenario.h", "truth.h"]),
}


def load_entries():
    if not CCDB.is_file():
        pytest.fail("%s missing: run `make all` (or make test) first" % CCDB)
    with open(CCDB) as f:
        return json.load(f)


def includes(argv):
    out = []
    for i, a in enumerate(argv):
        if a == "-I" and i + 1 < len(argv):
            out.append(argv[i + 1])
        elif a.startswith("-I"):
            out.append(a[2:])
    return out


def entries_of(entries, prefix):
    return [e for e in entries if e["file"].startswith(prefix)]


@pytest.mark.parametrize("layer", sorted(LAYERS))
def test_include_sets(layer):
    prefix, allowed, _, _ = LAYERS[layer]
    mine = entries_of(load_entries(), prefix)
    assert mine, "no object of %s in %s" % (layer, CCDB)
    for e in mine:
        bad = [i for i in includes(shlex.split(e["command"])) if i not in allowed]
        assert not bad, "%s compiled with -I%s, above its layer %s" % (e["file"], bad, layer)


def probe_command(entry, probe, out):
    argv = shlex.split(entry["command"])
    src = [i for i, a in enumerate(argv) if a == entry["file"]]
    dst = [i for i, a in enumerate(argv) if a == "-o"]
    assert len(src) == 1 and len(dst) == 1, entry["command"]
    argv[src[0]] = str(probe)
    argv[dst[0] + 1] = str(out)
    return [a for a in argv if a not in ("-MMD", "-MP")]


def compile_probe(entry, header, tmp_path):
    probe = tmp_path / ("probe_%s.c" % header.replace(".", "_"))
    probe.write_text('#include "%s"\nint layersProbe(void);\nint layersProbe(void) { return 0; }\n'
                     % header)
    return subprocess.run(probe_command(entry, probe, tmp_path / "probe.o"), cwd=REPO,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)


@pytest.mark.parametrize("layer", sorted(LAYERS))
def test_include_back_up_fails(layer, tmp_path):
    prefix, _, own, above = LAYERS[layer]
    mine = entries_of(load_entries(), prefix)
    assert mine, "no object of %s in %s" % (layer, CCDB)
    # one host and (where built) one Cortex-M4F object of the layer
    picks = {}
    for e in mine:
        picks.setdefault(shlex.split(e["command"])[0], e)
    for entry in picks.values():
        ok = compile_probe(entry, own, tmp_path)
        assert ok.returncode == 0, "control probe (%s) failed with %s's command:\n%s" % (
            own, entry["file"], ok.stdout)
        for header in above:
            r = compile_probe(entry, header, tmp_path)
            assert r.returncode != 0, "%s could include %s (a higher layer) with %s's command" % (
                layer, header, entry["file"])
            assert header in r.stdout and "No such file" in r.stdout, r.stdout
