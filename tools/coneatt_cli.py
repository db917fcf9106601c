"""coneatt_cli.py -- the command-line rules every coneatt tool follows (standard library only, so
tools/sim_over_can can use it without python-can):

  * every usage error is ONE line "<tool>: <message>" on stderr and exit status 2 (ArgParser
    raises ToolError instead of printing argparse's usage block);
  * one rule for repeated flags, everywhere (as coneatt-sim): a flag given twice is refused;
    only flags documented as repeatable (action="append") may repeat;
  * numbers are decimal: nan, inf, hex floats (0x1p3), digit separators (1_000) are refused, and
    every numeric option states its range (number(...));
  * every file a tool writes for the user is written to a temporary file in the same directory
    and renamed over the target only when complete (AtomicOutput): a failure (bad value, full
    disk, Ctrl-C) leaves an existing file as it was. An existing target is refused unless the
    tool's --force was given; a target that is not a regular file is always refused.
"""

import argparse
import errno
import os
import re


class ToolError(Exception):
    """A usage/input problem: one line on stderr, exit status 2."""


class RunError(Exception):
    """A runtime failure: one line on stderr, exit status 1."""


# ---- flags ------------------------------------------------------------------------------------
def _once(base):
    class Once(base):
        """argparse action that refuses a second occurrence of its flag."""

        def __call__(self, parser, namespace, values, option_string=None):
            seen = namespace.__dict__.setdefault("_flags_given", set())
            if option_string is not None:
                if self.dest in seen:
                    raise ToolError("%s given twice (each flag at most once)" % option_string)
                seen.add(self.dest)
            base.__call__(self, parser, namespace, values, option_string)
    Once.__name__ = "Once" + base.__name__
    return Once


_ONCE = {None: _once(argparse._StoreAction), "store": _once(argparse._StoreAction),
         "store_true": _once(argparse._StoreTrueAction),
         "store_false": _once(argparse._StoreFalseAction),
         "store_const": _once(argparse._StoreConstAction)}


class ArgParser(argparse.ArgumentParser):
    """argparse with the rules above: one-line errors (ToolError), no abbreviated flags (an
    abbreviation could swallow a flag meant for a program a tool starts), repeats refused."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        argparse.ArgumentParser.__init__(self, *args, **kwargs)
        for name, cls in _ONCE.items():
            self.register("action", name, cls)

    def error(self, message):
        raise ToolError(message)

    def parse_args(self, args=None, namespace=None):
        a = argparse.ArgumentParser.parse_args(self, args, namespace)
        a.__dict__.pop("_flags_given", None)
        return a

    def parse_known_args(self, args=None, namespace=None):
        a, rest = argparse.ArgumentParser.parse_known_args(self, args, namespace)
        a.__dict__.pop("_flags_given", None)
        return a, rest


_DECIMAL = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?")
_INTEGER = re.compile(r"[+-]?[0-9]+")


def parse_number(text, integer=False, lo=None, hi=None, lo_open=False, whole=False):
    """The value of a decimal number string, checked: ValueError with the reason otherwise.
    integer: digits only; whole: a decimal number that must be a whole number (1000 or 1000.0)."""
    s = text.strip() if isinstance(text, str) else str(text)
    if integer:
        if not _INTEGER.fullmatch(s):
            raise ValueError("'%s' is not a whole decimal number" % text)
        v = int(s)
    else:
        if not _DECIMAL.fullmatch(s):
            if s.lower().lstrip("+-") in ("nan", "inf", "infinity"):
                raise ValueError("'%s' is not finite" % text)
            raise ValueError("'%s' is not a decimal number" % text)
        v = float(s)
        if v != v or v in (float("inf"), float("-inf")):
            raise ValueError("'%s' is not finite (out of the double range)" % text)
        if whole and v != int(v):
            raise ValueError("'%s' is not a whole number" % text)
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise ValueError("%s must be %s %g" % (text, ">" if lo_open else ">=", lo))
    if hi is not None and v > hi:
        raise ValueError("%s must be <= %g" % (text, hi))
    return v


def number(integer=False, lo=None, hi=None, lo_open=False, whole=False):
    """argparse type for parse_number (the message names the flag through argparse)."""
    def parse(text):
        try:
            return parse_number(text, integer, lo, hi, lo_open, whole)
        except ValueError as e:
            raise argparse.ArgumentTypeError(str(e))
    parse.__name__ = "number"
    return parse


def writable_parent(path, what="file"):
    """ToolError unless the directory that would hold path exists and is writable."""
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise ToolError("cannot write %s %s: directory %s does not exist" % (what, path, parent))
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ToolError("cannot write %s %s: directory %s is not writable" % (what, path, parent))
    return parent


def write_marker(path, text="ready\n"):
    """An orchestration file (--ready-file): written atomically; ToolError on failure."""
    out = AtomicOutput(path, force=True, what="--ready-file")
    try:
        with open(out.tmp, "w") as f:
            f.write(text)
        out.commit()
    except OSError as e:
        out.abort()
        raise ToolError("cannot write --ready-file %s: %s" % (path, e.strerror or e))


# ---- outputs ----------------------------------------------------------------------------------
class AtomicOutput:
    """A user-visible output file written atomically. Construction checks the target (exists
    without force, not a regular file, directory missing or not writable: ToolError) before any
    work starts; write to .tmp (same directory, same suffix, so writers that choose their format
    by suffix still do); commit() renames it over the target; abort() (or an exception inside a
    `with` block) removes it and leaves the target untouched."""

    def __init__(self, path, force=False, what="output"):
        self.path = path
        self.force = force
        self.what = what
        if os.path.isdir(path):
            raise ToolError("cannot write %s %s: it is a directory" % (what, path))
        if os.path.lexists(path):
            if not os.path.isfile(path):
                raise ToolError("cannot write %s %s: not a regular file" % (what, path))
            if not force:
                raise ToolError("%s %s exists (give --force to replace it)" % (what, path))
        parent = writable_parent(path, what)
        stem, suffix = os.path.splitext(os.path.basename(path))
        self.tmp = os.path.join(parent, ".%s.%d.tmp%s" % (stem, os.getpid(), suffix))
        self.done = False

    def commit(self):
        """The temporary file becomes the target (fsync first); ToolError if that fails."""
        try:
            fd = os.open(self.tmp, os.O_RDONLY)
            try:
                os.fsync(fd)
            finally:
                os.close(fd)
            if self.force:
                os.replace(self.tmp, self.path)
            else:
                try:                      # no-replace rename: refuse a file that appeared since
                    os.link(self.tmp, self.path)
                except OSError as e:
                    if e.errno == errno.EEXIST:
                        raise ToolError("%s %s appeared while this tool ran; not replaced "
                                        "(give --force)" % (self.what, self.path))
                    if e.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP,
                                       errno.EXDEV, errno.EMLINK):
                        raise
                    if os.path.lexists(self.path):
                        raise ToolError("%s %s appeared while this tool ran; not replaced "
                                        "(give --force)" % (self.what, self.path))
                    os.replace(self.tmp, self.path)
                else:
                    os.unlink(self.tmp)
        except OSError as e:
            self.abort()
            raise RunError("cannot write %s %s: %s" % (self.what, self.path, e.strerror or e))
        self.done = True

    def abort(self):
        try:
            os.unlink(self.tmp)
        except OSError:
            pass

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is not None or not self.done:
            self.abort()
        return False
