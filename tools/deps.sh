#!/usr/bin/env bash
# tools/deps.sh — install what coneatt needs to build and test, and nothing that is already there.
#
#   tools/deps.sh           check every dependency, install the missing ones (what `make deps` runs)
#   tools/deps.sh --quick   exit at once when a stamp and a few cheap checks say all is in place,
#                           otherwise do the full run (what `make test`/`sim`/... run first)
#   tools/deps.sh --force   redo every step, including the private download of cmock
#
# What it installs:
#   * Debian packages (with --no-install-recommends): the list in APT_PACKAGES below.
#   * Unity + CMock: Debian trixie's package `cmock`, exactly version $CMOCK_VERSION, fetched through
#     a private apt sources list and private state/cache folders under build/deps/apt (same mirror as
#     the machine's own sources, suite trixie, component main). The system's apt sources are never
#     changed. It fails loudly if any other version arrives.
#   * Python: the project venv .venv, made with the machine's python3, packages pinned exactly in
#     tools/requirements.txt.
#   * Mbed TLS's Debian source package (exactly $MBEDTLS_VERSION, the version of the host's
#     libmbedtls-dev), fetched with `apt-get source` through a private deb-src list of the same
#     mirror (the signed Sources index checks it; the upstream tarball's SHA-256 is pinned too),
#     unpacked into $MBEDTLS_SRC for the Cortex-M4F build of AES + CMAC (mk/mbedtls.mk).
#   * tools/vcan-vm --setup (the cached QEMU kernel for SocketCAN tests), when that file exists and is
#     executable; skipped otherwise.
# Idempotent: a second run installs nothing. Any failure stops the script with a message naming the
# step; the exit status is then non-zero.
set -Eeuo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD

APT_PACKAGES=(ruby gcc-arm-none-eabi binutils-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
              valgrind qemu-system-x86 busybox-static clang cppcheck lcov libclang-rt-14-dev clang-tidy
              cmake pkg-config doxygen clang-format libmbedtls-dev
              python3-dev)   # python3-dev: Python.h for the cffi extension of `make python`
# Mbed TLS (AES-128 + CMAC of the authenticated commands): the host links Debian's libmbedcrypto,
# the target cross-builds the same version's source package (mk/mbedtls.mk): pinned.
MBEDTLS_VERSION=2.28.3-1
MBEDTLS_SUITE=bookworm
MBEDTLS_ORIG=mbedtls_2.28.3.orig.tar.gz
MBEDTLS_ORIG_SHA256=3b4953aa55a681e084d31892d9904cc5328d6b4958ea57b90ae4b4f94ae69a8d
MBEDTLS_SRC=build/deps/mbedtls/mbedtls-2.28.3    # what mk/mbedtls.mk cross-builds
# Doxygen's warnings differ between releases and `make docs` treats them as errors: pinned.
DOXYGEN_VERSION=1.9.4-4
CMOCK_VERSION=2.5.3+git40-g379a9a8-2
CMOCK_SUITE=trixie
CMOCK_FILES=(/usr/share/cmock/lib/cmock.rb /usr/share/cmock/src/cmock.c
             /usr/share/cmock/vendor/unity/src/unity.c
             /usr/share/cmock/vendor/unity/auto/generate_test_runner.rb)
REQUIREMENTS=tools/requirements.txt
VENV=.venv
VENV_STAMP=$VENV/.coneatt-requirements.sha256
STATE=build/deps
STAMP=$STATE/ok.stamp
VCAN_VM=tools/vcan-vm

MODE=full
case "${1:-}" in
    "") ;;
    --quick) MODE=quick ;;
    --force) MODE=force ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) echo "deps.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
esac

STEP="start"
log()  { printf 'deps: %s\n' "$*"; }
die()  { printf '\ndeps: FAILED (%s): %s\n' "$STEP" "$*" >&2; exit 1; }
trap 'rc=$?; printf "\ndeps: FAILED (%s): command \"%s\" exited %d (line %d)\n" \
        "$STEP" "$BASH_COMMAND" "$rc" "$LINENO" >&2; exit "$rc"' ERR

export DEBIAN_FRONTEND=noninteractive
SUDO=()
if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 && SUDO=(sudo -n)
fi

# ---- cheap checks ---------------------------------------------------------------------------------
# Prints the Debian packages of "$@" that are not installed (one dpkg-query call).
missing_debs() {
    local installed
    installed=$(dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' "$@" 2>/dev/null \
                | awk '$1 == "ii" { print $2 }' || true)
    local p
    for p in "$@"; do
        grep -qx -- "$p" <<<"$installed" || printf '%s\n' "$p"
    done
}

cmock_ok() {
    local v f
    v=$(dpkg-query -W -f='${db:Status-Abbrev} ${Version}' cmock 2>/dev/null || true)
    [[ $v == "ii  $CMOCK_VERSION" ]] || return 1
    for f in "${CMOCK_FILES[@]}"; do [[ -f $f ]] || return 1; done
}

doxygen_ok() { [[ $(dpkg-query -W -f='${Version}' doxygen 2>/dev/null || true) == "$DOXYGEN_VERSION" ]]; }
mbedtls_ok() { [[ $(dpkg-query -W -f='${Version}' libmbedtls-dev 2>/dev/null || true) == "$MBEDTLS_VERSION" ]]; }
mbedtls_src_ok() { [[ -f $MBEDTLS_SRC/.coneatt-$MBEDTLS_VERSION && -f $MBEDTLS_SRC/library/cmac.c ]]; }

requirements_hash() { sha256sum "$REQUIREMENTS" | cut -d' ' -f1; }

venv_ok() {
    [[ -x $VENV/bin/python && -f $VENV_STAMP ]] || return 1
    [[ $(cat "$VENV_STAMP") == "$(requirements_hash)" ]]
}

# What the stamp records: the scripts whose change must trigger a full run.
fingerprint() {
    local files=(tools/deps.sh "$REQUIREMENTS")
    [[ -f $VCAN_VM ]] && files+=("$VCAN_VM")
    sha256sum "${files[@]}"
}

if [[ $MODE == quick ]]; then
    if [[ -f $STAMP && "$(cat "$STAMP")" == "$(fingerprint)" ]] && cmock_ok && venv_ok && doxygen_ok && mbedtls_ok && mbedtls_src_ok \
       && [[ -z $(missing_debs "${APT_PACKAGES[@]}") ]]; then
        exit 0
    fi
    log "something is missing or changed: full dependency check"
fi

mkdir -p "$STATE"
START=$SECONDS

# ---- apt helpers ----------------------------------------------------------------------------------
as_root() {
    if [[ $(id -u) -eq 0 ]]; then "$@"
    elif [[ ${#SUDO[@]} -gt 0 ]]; then "${SUDO[@]}" "$@"
    else die "need root (or password-less sudo) to run: $*"
    fi
}

APT_UPDATED=0
apt_update_once() {
    [[ $APT_UPDATED -eq 1 ]] && return 0
    log "apt-get update"
    as_root apt-get update -q || die "apt-get update failed"
    APT_UPDATED=1
}

apt_install() {
    apt_update_once
    log "apt-get install $*"
    as_root apt-get install -y -q --no-install-recommends "$@" || die "apt-get install $* failed"
}

# ---- 1. Debian packages ---------------------------------------------------------------------------
STEP="debian packages"
mapfile -t MISSING < <(missing_debs "${APT_PACKAGES[@]}")
if [[ ${#MISSING[@]} -gt 0 ]]; then
    apt_install "${MISSING[@]}"
    mapfile -t MISSING < <(missing_debs "${APT_PACKAGES[@]}")
    [[ ${#MISSING[@]} -eq 0 ]] || die "still not installed after apt-get install: ${MISSING[*]}"
else
    log "debian packages: all ${#APT_PACKAGES[@]} present"
fi
doxygen_ok || die "doxygen $(dpkg-query -W -f='${Version}' doxygen 2>/dev/null) is installed; make docs is \
tested with $DOXYGEN_VERSION (its warnings are errors): apt-get install doxygen=$DOXYGEN_VERSION"
mbedtls_ok || die "libmbedtls-dev $(dpkg-query -W -f='${Version}' libmbedtls-dev 2>/dev/null) is installed; \
the authenticated commands are tested with $MBEDTLS_VERSION (the target builds that source): \
apt-get install libmbedtls-dev=$MBEDTLS_VERSION"

# ---- 2. Unity + CMock from Debian trixie (private apt config) -------------------------------------
STEP="cmock"

# Prints "URI KEYRING" of the machine's main Debian source (not -security/-updates/-backports),
# read from the deb822 files in /etc/apt/sources.list.d, else from the one-line /etc/apt/sources.list.
machine_debian_source() {
    local f
    for f in /etc/apt/sources.list.d/*.sources; do
        [[ -f $f ]] || continue
        awk '
            function flush() {
                if (types ~ /(^| )deb( |$)/ && enabled != "no" && uri != "") {
                    n = split(suites, s, " ")
                    for (i = 1; i <= n; i++)
                        if (s[i] !~ /-(security|updates|backports|proposed-updates)$/) {
                            if (key !~ /^\//) key = "-"
                            print uri, key; found = 1; exit
                        }
                }
                types = ""; uri = ""; suites = ""; key = ""; enabled = ""
            }
            /^[ \t]*#/ { next }
            /^[ \t]*$/ { flush(); next }
            /^[A-Za-z-]+:/ {
                field = tolower($1); sub(/:$/, "", field)
                value = $0; sub(/^[^:]*:[ \t]*/, "", value)
                if (field == "types") types = value
                else if (field == "uris") { split(value, u, " "); uri = u[1] }
                else if (field == "suites") suites = value
                else if (field == "signed-by") key = value
                else if (field == "enabled") enabled = tolower(value)
            }
            END { if (!found) flush() }
        ' "$f" | head -n1 | grep . && return 0
    done
    if [[ -f /etc/apt/sources.list ]]; then
        awk '$1 == "deb" {
                 i = 2; key = "-"
                 if ($2 ~ /^\[/) {
                     for (; i <= NF; i++) {
                         if ($i ~ /signed-by=/) { key = $i; sub(/.*signed-by=/, "", key); sub(/\]$/, "", key) }
                         if ($i ~ /\]$/) { i++; break }
                     }
                 }
                 if ($(i + 1) !~ /-(security|updates|backports)$/) { print $i, key; exit }
             }' /etc/apt/sources.list | grep . && return 0
    fi
    return 1
}

install_cmock() {
    local src uri key apt_dir list debs deb got
    src=$(machine_debian_source) || die "no Debian source found in /etc/apt/sources.list.d/*.sources or /etc/apt/sources.list"
    uri=${src%% *}
    key=${src#* }
    if [[ $key == "-" || ! -f $key ]]; then key=/usr/share/keyrings/debian-archive-keyring.gpg; fi
    [[ -f $key ]] || die "no Debian archive keyring ($key); install debian-archive-keyring"
    log "cmock $CMOCK_VERSION: private apt lists for $CMOCK_SUITE/main from the machine's mirror ($uri)"

    apt_dir=$ROOT/$STATE/apt
    debs=$apt_dir/debs
    list=$apt_dir/sources.list
    rm -rf "$debs"
    mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$debs"
    printf 'deb [signed-by=%s] %s %s main\n' "$key" "$uri" "$CMOCK_SUITE" >"$list"
    local opts=(-o "Dir::Etc::SourceList=$list" -o Dir::Etc::SourceParts=/dev/null
                -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
                -o Dir::Cache::pkgcache= -o Dir::Cache::srcpkgcache=
                -o Acquire::Languages=none -o APT::Sandbox::User=root)
    apt-get "${opts[@]}" update -q || die "apt-get update of the private $CMOCK_SUITE list failed"
    ( cd "$debs" && apt-get "${opts[@]}" download "cmock=$CMOCK_VERSION" ) \
        || die "could not download cmock=$CMOCK_VERSION from $CMOCK_SUITE (has the version moved on?)"
    deb=$(ls "$debs"/cmock_*.deb 2>/dev/null | head -n1)
    [[ -n $deb ]] || die "apt-get download left no cmock_*.deb in $debs"
    got=$(dpkg-deb -f "$deb" Version)
    [[ $got == "$CMOCK_VERSION" ]] || die "downloaded cmock is version '$got', expected exactly '$CMOCK_VERSION'"

    # Installed with the system's own apt configuration: it pulls ruby from the machine's suite.
    if ! as_root apt-get install -y -q --no-install-recommends "$deb"; then
        apt_update_once
        as_root apt-get install -y -q --no-install-recommends "$deb" || die "apt-get install $deb failed"
    fi
}

if [[ $MODE == force ]] || ! cmock_ok; then
    install_cmock
    got=$(dpkg-query -W -f='${Version}' cmock 2>/dev/null || true)
    [[ $got == "$CMOCK_VERSION" ]] || die "installed cmock is version '$got', expected exactly '$CMOCK_VERSION'"
    for f in "${CMOCK_FILES[@]}"; do [[ -f $f ]] || die "cmock $got is installed but $f is missing"; done
fi
log "cmock $CMOCK_VERSION present (Unity + CMock under /usr/share/cmock)"

# ---- 2b. Mbed TLS source (Debian source package) for the target build ------------------------------
STEP="mbedtls source"
fetch_mbedtls_source() {
    local src uri key apt_dir list dl got
    src=$(machine_debian_source) || die "no Debian source found in /etc/apt/sources.list.d/*.sources or /etc/apt/sources.list"
    uri=${src%% *}
    key=${src#* }
    if [[ $key == "-" || ! -f $key ]]; then key=/usr/share/keyrings/debian-archive-keyring.gpg; fi
    [[ -f $key ]] || die "no Debian archive keyring ($key); install debian-archive-keyring"
    log "mbedtls $MBEDTLS_VERSION source: private deb-src list for $MBEDTLS_SUITE/main ($uri)"
    apt_dir=$ROOT/$STATE/apt-src
    dl=$apt_dir/dl
    list=$apt_dir/sources.list
    rm -rf "$dl"
    mkdir -p "$apt_dir/lists/partial" "$dl"
    printf 'deb-src [signed-by=%s] %s %s main\n' "$key" "$uri" "$MBEDTLS_SUITE" >"$list"
    local opts=(-o "Dir::Etc::SourceList=$list" -o Dir::Etc::SourceParts=/dev/null
                -o "Dir::State::Lists=$apt_dir/lists" -o Dir::Cache::pkgcache=
                -o Dir::Cache::srcpkgcache= -o Acquire::Languages=none -o APT::Sandbox::User=root)
    apt-get "${opts[@]}" update -q || die "apt-get update of the private deb-src list failed"
    ( cd "$dl" && apt-get "${opts[@]}" source --download-only "mbedtls=$MBEDTLS_VERSION" ) \
        || die "could not download the source of mbedtls=$MBEDTLS_VERSION (has the version moved on?)"
    got=$(sha256sum "$dl/$MBEDTLS_ORIG" | cut -d' ' -f1)
    [[ $got == "$MBEDTLS_ORIG_SHA256" ]] || die "$MBEDTLS_ORIG has SHA-256 $got, expected $MBEDTLS_ORIG_SHA256"
    rm -rf "$MBEDTLS_SRC" "$MBEDTLS_SRC.tmp"
    mkdir -p "$MBEDTLS_SRC.tmp"
    # the Debian package carries no patch to the library's sources (debian/ only): the upstream
    # tarball is the package's source
    tar -xzf "$dl/$MBEDTLS_ORIG" -C "$MBEDTLS_SRC.tmp" --strip-components=1 \
        || die "cannot unpack $MBEDTLS_ORIG"
    touch "$MBEDTLS_SRC.tmp/.coneatt-$MBEDTLS_VERSION"
    mv "$MBEDTLS_SRC.tmp" "$MBEDTLS_SRC"
}
if [[ $MODE == force ]] || ! mbedtls_src_ok; then
    fetch_mbedtls_source
fi
mbedtls_src_ok || die "$MBEDTLS_SRC is incomplete"
log "mbedtls $MBEDTLS_VERSION source present ($MBEDTLS_SRC)"

# ---- 3. Python venv --------------------------------------------------------------------------------
STEP="python venv"
if ! command -v python3 >/dev/null 2>&1; then
    apt_install python3 python3-venv
fi
PY=$(command -v python3)
if ! "$PY" -c 'import venv, ensurepip' >/dev/null 2>&1; then
    # Debian's own python3 keeps ensurepip in python3-venv.
    [[ $(readlink -f "$PY") == /usr/bin/* ]] || die "$PY cannot make a venv (no ensurepip)"
    apt_install python3-venv
fi
if [[ $MODE == force ]] || ! "$VENV/bin/python" -c 'import sys' >/dev/null 2>&1; then
    log "creating $VENV with $PY ($("$PY" --version 2>&1))"
    rm -rf "$VENV"
    "$PY" -m venv "$VENV" || die "python3 -m venv $VENV failed"
fi
if [[ $MODE == force ]] || ! venv_ok; then
    log "pip install -r $REQUIREMENTS"
    rm -f "$VENV_STAMP"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$REQUIREMENTS" \
        || die "pip install -r $REQUIREMENTS failed"
    "$VENV/bin/python" -m pip check || die "pip check found inconsistent packages in $VENV"
    # Every pin must be installed at exactly its version.
    "$VENV/bin/python" - "$REQUIREMENTS" <<'EOF' || die "installed versions differ from $REQUIREMENTS"
import re, sys
from importlib import metadata
bad = []
for line in open(sys.argv[1], encoding="utf-8"):
    line = line.split("#", 1)[0].strip()
    m = re.fullmatch(r"([A-Za-z0-9_.-]+)==([^\s;]+)", line)
    if not m:
        continue
    name, want = m.groups()
    try:
        have = metadata.version(name)
    except metadata.PackageNotFoundError:
        have = None
    if have != want:
        bad.append(f"{name}: want {want}, have {have}")
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
EOF
    requirements_hash >"$VENV_STAMP"
else
    log "python venv: $VENV matches $REQUIREMENTS"
fi

# ---- 4. vcan VM (optional, written elsewhere) -----------------------------------------------------
STEP="vcan-vm"
if [[ -f $VCAN_VM && -x $VCAN_VM ]]; then
    log "$VCAN_VM --setup"
    "$VCAN_VM" --setup || die "$VCAN_VM --setup failed"
elif [[ -e $VCAN_VM ]]; then
    log "$VCAN_VM exists but is not executable: skipped"
else
    log "$VCAN_VM not present: skipped"
fi

STEP="stamp"
fingerprint >"$STAMP"
log "all dependencies in place ($((SECONDS - START)) s)"
