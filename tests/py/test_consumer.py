"""coneatt as a dependency (issue 16): the consumer project tests/consumer built the ways a firmware
team takes the library — CMake add_subdirectory on the host, CMake with the ARM toolchain file for
Cortex-M4F (run under QEMU mps2-an386), pkg-config and find_package(coneatt) against `make install`
into a temporary prefix — each compared with the project's own host build of the same program
(build/host/consumer/consumer_ref, made by tests/consumer/module.mk). Also: the packaging
manifests (Zephyr module, PlatformIO library.json) name files that exist and the same sources as
the Makefile, every place that states the version agrees, and `make docs` has no warning.

What is NOT verified here (no Zephyr or PlatformIO installation): that west/Zephyr's CMake
functions accept lib/coneatt/zephyr/CMakeLists.txt, and that PlatformIO's builder accepts
library.json beyond its documented fields. The Kconfig file is parsed by kconfiglib (the parser
Zephyr itself uses), module.yml by PyYAML.
"""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import HOST_BUILD, REPO, require_binary

CONSUMER_SRC = REPO / "tests" / "consumer"
LIB = REPO / "lib" / "coneatt"
CAN = REPO / "lib" / "coneatt_can"
TOOLCHAIN = LIB / "cmake" / "arm-none-eabi.cmake"
QEMU_M4F = ["qemu-system-arm", "-M", "mps2-an386", "-nographic",
            "-semihosting-config", "enable=on,target=native"]


def run(cmd, cwd=None, env=None, timeout=300):
    """Runs cmd, fails the test with its output when it exits non-zero."""
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, timeout=timeout,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    assert p.returncode == 0, "%s exited %d:\n%s" % (" ".join(map(str, cmd)), p.returncode,
                                                    p.stdout[-4000:])
    return p.stdout


def parse_output(text):
    """consumer output -> (version, {quantity: value}); checks the framing."""
    lines = [l for l in text.splitlines() if l.strip()]
    assert lines and lines[0].startswith("consumer begin "), text
    assert lines[-1] == "consumer end", text
    values = {}
    for line in lines[1:-1]:
        m = re.fullmatch(r"consumer\.(\w+) (real|hex) (\S+)", line)
        assert m, "unexpected line %r" % line
        values[m.group(1)] = float(m.group(3)) if m.group(2) == "real" else m.group(3)
    assert set(values) == {"sample_index", "precession_rad", "nutation_rad", "spin_rad",
                           "attitude_frame"}, values
    # an Attitude frame: 32 bytes (lib/coneatt_can/coneatt.dbc)
    assert re.fullmatch(r"[0-9a-f]{64}", values["attitude_frame"]), values["attitude_frame"]
    return lines[0].split()[2], values


def parse_q31_output(text):
    """consumer_q31 output -> {quantity: int}; checks the framing."""
    lines = [l for l in text.splitlines() if l.strip()]
    assert lines and lines[0] == "consumer_q31 begin" and lines[-1] == "consumer_q31 end", text
    values = {}
    for line in lines[1:-1]:
        m = re.fullmatch(r"consumer_q31\.(\w+) int (-?\d+)", line)
        assert m, "unexpected line %r" % line
        values[m.group(1)] = int(m.group(2))
    assert len(values) == 6, values
    return values


@pytest.fixture(scope="module")
def reference_q31():
    ref = require_binary(HOST_BUILD / "consumer" / "consumer_q31_ref")
    values = parse_q31_output(run([ref]))
    # half a precession turn and four spin turns in 1 s (the binary angle just below a full turn)
    assert values["sample_index"] == 1000 and values["spin_revolutions"] == 3
    assert values["spin_angle"] > 0xFFFF0000
    return values


def header_version():
    text = (LIB / "include" / "coneatt_version.h").read_text()
    parts = [re.search(r"^#define CONEATT_VERSION_%s (\d+)$" % p, text, re.M).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


@pytest.fixture(scope="module")
def reference():
    ref = require_binary(HOST_BUILD / "consumer" / "consumer_ref")
    version, values = parse_output(run([ref]))
    assert version == header_version()
    # the run moved: one second of a 1440 deg/s spin is 4 turns (25.13 rad) plus the k = 1e-3 share
    assert values["sample_index"] == 1000
    assert abs(values["spin_rad"] - 25.1327) < 0.05
    return values


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    """`make install PREFIX=<tmp>`; checks it wrote exactly the expected files and nothing in the
    source tree."""
    if shutil.which("cmake") is None:
        pytest.skip("cmake not installed (make deps)")
    before = run(["git", "status", "--porcelain", "--ignored", "--untracked-files=all", "--",
                  ".", ":!build", ":!.venv"], cwd=REPO)
    dest = tmp_path_factory.mktemp("prefix") / "usr"
    out = run(["make", "--no-print-directory", "install", "PREFIX=%s" % dest], cwd=REPO)
    after = run(["git", "status", "--porcelain", "--ignored", "--untracked-files=all", "--",
                 ".", ":!build", ":!.venv"], cwd=REPO)
    assert before == after, "make install wrote into the source tree"
    files = sorted(str(p.relative_to(dest)) for p in dest.rglob("*") if p.is_file())
    headers = sorted("include/coneatt/" + p.name
                     for d in (LIB / "include", CAN / "include") for p in d.iterdir()
                     if p.suffix in (".h", ".inc"))
    expected = sorted(headers + ["include/coneatt/hal_can.h",
                                 "lib/libconeatt.a", "lib/pkgconfig/coneatt.pc",
                                 "lib/libconeatt_can.a", "lib/pkgconfig/coneatt_can.pc",
                                 "lib/cmake/coneatt/coneattConfig.cmake",
                                 "lib/cmake/coneatt/coneattConfigVersion.cmake"])
    extra = sorted(set(files) - set(expected))
    missing = sorted(set(expected) - set(files))
    assert not missing and not extra, "missing %s, unexpected %s" % (missing, extra)
    for f in files:
        assert ("installed %s" % (dest / f)) in out, "install did not list %s" % f
    return dest


def assert_same(values, reference, tolerance=None):
    for key, ref in reference.items():
        got = values[key]
        if isinstance(ref, str):
            # the frame's integer angles round float results: equal only where the floats are
            if tolerance is None:
                assert got == ref, "%s: %s vs reference %s" % (key, got, ref)
        elif tolerance is None:
            assert got == ref, "%s: %r vs reference %r" % (key, got, ref)
        else:
            assert abs(got - ref) <= tolerance(ref), "%s: %r vs reference %r" % (key, got, ref)


def cmake_build(src, build, *args):
    run(["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release"] + list(args))
    run(["cmake", "--build", build, "-j", "2"])


def test_cmake_subdirectory_host(tmp_path, reference, reference_q31):
    if shutil.which("cmake") is None:
        pytest.skip("cmake not installed (make deps)")
    cmake_build(CONSUMER_SRC, tmp_path / "b", "-DCONEATT_ENABLE_Q31=ON", "-DCONEATT_ENABLE_F64=ON")
    version, values = parse_output(run([tmp_path / "b" / "consumer"]))
    assert version == header_version()
    assert_same(values, reference)
    assert parse_q31_output(run([tmp_path / "b" / "consumer_q31"])) == reference_q31


def test_cmake_toolchain_cortex_m0plus_q31_under_qemu(tmp_path, reference_q31):
    """An FPU-less part: the q31 twin built with the toolchain file for Cortex-M0+, run on QEMU
    microbit (a Cortex-M0: it executes the M0+'s ARMv6-M code), bit-identical to the host."""
    for tool in ("cmake", "arm-none-eabi-gcc", "qemu-system-arm"):
        if shutil.which(tool) is None:
            pytest.skip("%s not installed (make deps)" % tool)
    cmake_build(CONSUMER_SRC, tmp_path / "b", "-DCMAKE_TOOLCHAIN_FILE=%s" % TOOLCHAIN,
                "-DCONEATT_ARM_CPU=cortex-m0plus", "-DCONEATT_ENABLE_Q31=ON")
    elf = tmp_path / "b" / "consumer_q31.elf"
    attrs = run(["arm-none-eabi-readelf", "-A", elf])
    assert "Tag_CPU_arch: v6S-M" in attrs, attrs
    assert "VFP" not in attrs, attrs
    assert not (tmp_path / "b" / "consumer.elf").exists(), "no float consumer on the M0+"
    out = run(["qemu-system-arm", "-M", "microbit", "-nographic",
               "-semihosting-config", "enable=on,target=native", "-kernel", elf], timeout=120)
    assert parse_q31_output(out) == reference_q31


def test_cmake_toolchain_cortex_m4f_under_qemu(tmp_path, reference):
    for tool in ("cmake", "arm-none-eabi-gcc", "qemu-system-arm"):
        if shutil.which(tool) is None:
            pytest.skip("%s not installed (make deps)" % tool)
    cmake_build(CONSUMER_SRC, tmp_path / "b", "-DCMAKE_TOOLCHAIN_FILE=%s" % TOOLCHAIN,
                "-DCONEATT_ARM_CPU=cortex-m4f")
    elf = tmp_path / "b" / "consumer.elf"
    # it really is a hard-float Cortex-M image
    attrs = run(["arm-none-eabi-readelf", "-A", elf])
    assert "Tag_CPU_name: \"7E-M\"" in attrs or "Tag_CPU_arch: v7E-M" in attrs, attrs
    assert "Tag_ABI_VFP_args: VFP registers" in attrs, attrs
    version, values = parse_output(run(QEMU_M4F + ["-kernel", elf], timeout=120))
    assert version == header_version()
    # newlib's float trig on the target vs glibc's: the target test's tolerance
    assert_same(values, reference, tolerance=lambda ref: 1e-6 + 1e-7 * abs(ref))


def test_cmake_toolchain_rejects_unknown_cpu(tmp_path):
    if shutil.which("cmake") is None or shutil.which("arm-none-eabi-gcc") is None:
        pytest.skip("cmake or arm-none-eabi-gcc not installed (make deps)")
    p = subprocess.run(["cmake", "-S", str(CONSUMER_SRC), "-B", str(tmp_path / "b"),
                        "-DCMAKE_TOOLCHAIN_FILE=%s" % TOOLCHAIN, "-DCONEATT_ARM_CPU=cortex-a53"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    assert p.returncode != 0
    assert "CONEATT_ARM_CPU 'cortex-a53'" in p.stdout


def test_pkg_config_against_make_install(tmp_path, prefix, reference):
    env = dict(os.environ, PKG_CONFIG_PATH=str(prefix / "lib" / "pkgconfig"))
    for lib in ("coneatt", "coneatt_can"):
        assert run(["pkg-config", "--modversion", lib], env=env).strip() == header_version()
    flags = run(["pkg-config", "--cflags", "--libs", "coneatt", "coneatt_can"], env=env).split()
    assert "-I%s" % (prefix / "include" / "coneatt") in flags
    exe = tmp_path / "consumer"
    run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-o", exe,
         CONSUMER_SRC / "main.c"] + flags)
    version, values = parse_output(run([exe]))
    assert version == header_version()
    assert_same(values, reference)


def test_find_package_against_make_install(tmp_path, prefix, reference):
    cmake_build(CONSUMER_SRC, tmp_path / "b", "-DCONEATT_FROM=package",
                "-DCMAKE_PREFIX_PATH=%s" % prefix)
    _, values = parse_output(run([tmp_path / "b" / "consumer"]))
    assert_same(values, reference)


def test_find_package_refuses_an_incompatible_version(tmp_path, prefix):
    src = tmp_path / "src"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.13)\nproject(p C)\n"
        "find_package(coneatt 99.0 REQUIRED CONFIG)\n")
    p = subprocess.run(["cmake", "-S", str(src), "-B", str(tmp_path / "b"),
                        "-DCMAKE_PREFIX_PATH=%s" % prefix],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    assert p.returncode != 0
    assert "coneatt" in p.stdout and "99.0" in p.stdout


def test_install_errors_are_one_line(tmp_path):
    tool = REPO / "tools" / "install-coneatt"
    for args in ([], ["--prefix", str(tmp_path)], ["--prefix", str(tmp_path), "--lib", "x=/nonexistent"],
                 ["--bogus"]):
        p = subprocess.run([str(tool)] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
        assert p.returncode == 2, args
        assert p.stdout == "" and len(p.stderr.strip().splitlines()) == 1, (args, p.stderr)
        assert p.stderr.startswith("install-coneatt: ")
    assert list(tmp_path.iterdir()) == []


def make_sources(part=None):
    """The Makefile's source lists: (f32, f64) file names, or one part ("can")."""
    out = run(["make", "--no-print-directory", "-s", "coneatt-sources"], cwd=REPO)
    lists = dict(line.split(": ", 1) for line in out.strip().splitlines())
    if part is not None:
        return [Path(s).name for s in lists[part].split()]
    return ([Path(s).name for s in lists["f32"].split()],
            [Path(s).name for s in lists["f64"].split()])


def test_cmake_names_the_makefile_sources():
    f32, f64 = make_sources()
    text = (LIB / "CMakeLists.txt").read_text()
    base = re.search(r"set\(CONEATT_SOURCES ([^)]*)\)", text).group(1).split()
    assert sorted(Path(s).name for s in base) == sorted(f32)
    for name in f64 + make_sources(part="q31"):
        assert "src/%s" % name in text
    text = (CAN / "CMakeLists.txt").read_text()
    listed = re.search(r"set\(CONEATT_CAN_SOURCES ([^)]*)\)", text).group(1).split()
    assert sorted(Path(s).name for s in listed) == sorted(make_sources(part="can"))


def test_zephyr_module():
    yaml = pytest.importorskip("yaml")
    kconfiglib = pytest.importorskip("kconfiglib")
    module = yaml.safe_load((LIB / "zephyr" / "module.yml").read_text())
    assert module["name"] == "coneatt"
    assert (LIB / module["build"]["cmake"] / "CMakeLists.txt").is_file()
    assert (LIB / module["build"]["kconfig"]).is_file()
    f32, f64 = make_sources()
    cmake = (LIB / "zephyr" / "CMakeLists.txt").read_text()
    named = re.findall(r"\$\{CONEATT_DIR\}/src/(\w+\.c)", cmake)
    assert sorted(named) == sorted(f32 + f64)
    for path in re.findall(r"\$\{CONEATT_DIR\}/([\w/.]+)", cmake):
        assert (LIB / path).exists(), path
    kconf = kconfiglib.Kconfig(str(LIB / module["build"]["kconfig"]), warn_to_stderr=False)
    assert not kconf.warnings, kconf.warnings
    assert kconf.syms["CONEATT"].type == kconfiglib.BOOL
    f64sym = kconf.syms["CONEATT_F64"]
    assert kconfiglib.expr_str(f64sym.direct_dep) == "CONEATT"
    # every CONFIG_ the CMake file reads is a Kconfig symbol
    for sym in re.findall(r"CONFIG_(\w+)", cmake):
        assert sym in kconf.syms and kconf.syms[sym].nodes, sym


def test_platformio_manifest():
    manifest = json.loads((LIB / "library.json").read_text())
    assert manifest["name"] == "coneatt"
    assert manifest["version"] == header_version()
    build = manifest["build"]
    assert (LIB / build["includeDir"] / manifest["headers"]).is_file()
    assert (LIB / build["srcDir"]).is_dir()
    included = [re.fullmatch(r"\+<(.+)>", f).group(1) for f in build["srcFilter"]
                if f.startswith("+")]
    assert build["srcFilter"][0] == "-<*>", "the filter must start from nothing"
    f32, _ = make_sources()
    assert sorted(included) == sorted(f32)
    for name in included:
        assert (LIB / build["srcDir"] / name).is_file()
    assert "-ffp-contract=off" in build["flags"]


def test_every_version_statement_agrees(reference):
    version = header_version()
    text = (LIB / "include" / "coneatt_version.h").read_text()
    assert re.search(r'^#define CONEATT_VERSION_STRING "([^"]*)"$', text, re.M).group(1) == version
    changelog = (REPO / "CHANGELOG.md").read_text()
    first = re.search(r"^## (\d+\.\d+\.\d+)", changelog, re.M).group(1)
    assert first == version, "CHANGELOG's newest entry is %s, the header says %s" % (first, version)
    assert json.loads((LIB / "library.json").read_text())["version"] == version
    # the Python package of tools/python wraps this library: the same version
    pyproject = (REPO / "tools" / "python" / "pyproject.toml").read_text()
    assert re.search(r'^version = "([^"]*)"$', pyproject, re.M).group(1) == version
    init = (REPO / "tools" / "python" / "coneatt" / "__init__.py").read_text()
    assert re.search(r'^__version__ = "([^"]*)"$', init, re.M).group(1) == version


def test_make_docs_has_no_warning():
    if shutil.which("doxygen") is None:
        pytest.skip("doxygen not installed (make deps)")
    out = run(["make", "--no-print-directory", "docs"], cwd=REPO)
    assert (REPO / "build" / "docs" / "html" / "index.html").is_file()
    assert "warning" not in out.lower(), out
