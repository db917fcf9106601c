"""tools/replay's shared part: the one error type, the units, the text-file and number readers
and the atomic output writer."""
import math
import os
import re
import tempfile

DEG = math.pi / 180.0
RATE_UNITS = {"dps": DEG, "deg/s": DEG, "radps": 1.0, "rad/s": 1.0}
TIME_UNITS = {"s": 1.0, "ms": 1e-3, "us": 1e-6}
ANGLE_UNITS = {"deg": DEG, "rad": 1.0}


class ToolError(Exception):
    """One line on stderr, exit status 2."""


# ---- helpers -----------------------------------------------------------------------------------
def split_header(name):
    """'wx_dps' / 'wx [deg/s]' / 'wx (rad/s)' -> ('wx', 'dps'|'deg/s'|...); no unit -> (name, '')."""
    n = name.strip().lower()
    m = re.fullmatch(r"([a-z0-9_]+?)\s*[\[(]\s*([a-z/]+)\s*[\])]", n)
    if m:
        return m.group(1), m.group(2)
    m = re.fullmatch(r"([a-z0-9]+)_([a-z]+)", n)
    if m:
        return m.group(1), m.group(2)
    return n, ""


def read_text_lines(path, what):
    if not os.path.isfile(path):
        raise ToolError("cannot read %s: no such file" % path)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ToolError("cannot read %s: %s" % (path, e.strerror or e))
    if b"\0" in data:
        raise ToolError("%s: not a text %s (binary data)" % (path, what))
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ToolError("%s: not a text %s (not UTF-8 at byte %d)" % (path, what, e.start))
    return text.split("\n")


def parse_number(cell, path, lineno, col):
    try:
        v = float(cell)
    except ValueError:
        raise ToolError("%s line %d: column %s is not a number: %r" % (path, lineno, col,
                                                                       cell.strip()[:40]))
    if not math.isfinite(v):
        raise ToolError("%s line %d: column %s is not finite (%s)" % (path, lineno, col,
                                                                     cell.strip()))
    return v


# ---- output ------------------------------------------------------------------------------------
def refuse_existing(paths, force):
    for p in paths:
        if p and os.path.exists(p) and not force:
            raise ToolError("%s exists (use --force to replace it)" % p)
        if p:
            d = os.path.dirname(os.path.abspath(p))
            if not os.path.isdir(d):
                raise ToolError("cannot write %s: directory %s does not exist" % (p, d))


def atomic_write(path, writer, binary=False):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-replay-", dir=d)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes 0600; a user's file gets the usual mode
    try:
        with os.fdopen(fd, "wb" if binary else "w") as f:
            writer(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
