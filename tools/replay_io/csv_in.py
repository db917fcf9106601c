"""tools/replay's CSV inputs: the rate log (time, wx, wy, wz[, seq]) and the truth."""
import re

import numpy as np

from replay_io.common import (ANGLE_UNITS, RATE_UNITS, TIME_UNITS, ToolError, parse_number,
                              read_text_lines, split_header)


def read_rates_csv(path):
    """(t in s (N,), rates rad/s (N, 3), seq or None, first data line number)."""
    lines = read_text_lines(path, "CSV")
    if not lines or not lines[0].strip():
        raise ToolError("%s: empty file (expected a header like t_s,wx_dps,wy_dps,wz_dps)" % path)
    head = [c.strip() for c in lines[0].split(",")]
    if len(head) not in (4, 5):
        raise ToolError("%s line 1: header needs 4 or 5 columns (time, wx, wy, wz[, seq]), has "
                        "%d" % (path, len(head)))
    tname, tunit = split_header(head[0])
    if tunit not in TIME_UNITS:
        raise ToolError("%s line 1: first column %r needs a time unit: t_s, t_ms or t_us" % (
            path, head[0]))
    scales = []
    for c in head[1:4]:
        n, u = split_header(c)
        if u not in RATE_UNITS:
            raise ToolError("%s line 1: column %r needs a rate unit: _dps, _radps, [deg/s] or "
                            "[rad/s]" % (path, c))
        scales.append(RATE_UNITS[u])
    has_seq = len(head) == 5
    if has_seq and split_header(head[4])[0] not in ("seq", "sequence"):
        raise ToolError("%s line 1: a fifth column must be seq (the sample sequence number)"
                        % path)
    if lines[-1] != "":
        raise ToolError("%s line %d: incomplete last line (no newline at the end: truncated "
                        "file?)" % (path, len(lines)))
    t, r, q = [], [], []
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            if i == len(lines):
                continue          # the newline at the end of the file
            raise ToolError("%s line %d: empty line" % (path, i))
        cells = line.split(",")
        if len(cells) != len(head):
            raise ToolError("%s line %d: %d columns, the header has %d%s" % (
                path, i, len(cells), len(head),
                " (truncated file?)" if i == len(lines) else ""))
        t.append(parse_number(cells[0], path, i, head[0]) * TIME_UNITS[tunit])
        r.append([parse_number(cells[k + 1], path, i, head[k + 1]) * scales[k]
                  for k in range(3)])
        if has_seq:
            s = cells[4].strip()
            if not re.fullmatch(r"[0-9]+", s) or int(s) > 0xFFFFFFFF:
                raise ToolError("%s line %d: seq must be an integer in [0, 2**32), not %r" % (
                    path, i, s[:40]))
            q.append(int(s))
    if not t:
        raise ToolError("%s: no samples after the header" % path)
    return np.array(t), np.array(r), (np.array(q, dtype=np.int64) if has_seq else None)


def sequence_from_time(t, fs, path):
    """Sample numbers round((t - t0) fs); a time more than a quarter sample off the grid is an
    error naming its line."""
    k = (t - t[0]) * fs
    q = np.rint(k)
    off = np.abs(k - q)
    bad = np.nonzero(off > 0.25)[0]
    if len(bad):
        i = int(bad[0])
        raise ToolError("%s line %d: t = %.9g s is %.2f samples off the %g Hz grid (give "
                        "--rate-hz, or a seq column)" % (path, i + 2, t[i], off[i], fs))
    if q.min() < 0:
        i = int(np.argmin(q))
        raise ToolError("%s line %d: t = %.9g s is before the first sample" % (path, i + 2, t[i]))
    return q.astype(np.int64) % (1 << 32)


def estimate_rate(t, path):
    dt = np.diff(t)
    dt = dt[dt > 0]
    if len(dt) == 0:
        raise ToolError("%s: cannot tell the sample rate from the times: give --rate-hz" % path)
    return float("%.6g" % (1.0 / np.median(dt)))      # 6 digits: the times' own rounding off


# ---- truth CSV ---------------------------------------------------------------------------------
def read_truth_csv(path, fs, t0):
    """{sequence number: (precession, nutation, spin) rad}."""
    lines = read_text_lines(path, "CSV")
    if not lines or not lines[0].strip():
        raise ToolError("%s: empty truth file" % path)
    head = [split_header(c) for c in lines[0].split(",")]
    names = [n for n, _ in head]
    if len(head) != 4:
        raise ToolError("%s line 1: truth needs 4 columns (sample_index or t_s, precession_deg, "
                        "nutation_deg, spin_deg), has %d" % (path, len(head)))
    key_name, key_unit = head[0]
    if not ((key_name == "sample" and key_unit == "index") or
            (key_name == "sample_index") or (key_name == "t" and key_unit in TIME_UNITS)):
        raise ToolError("%s line 1: first column must be sample_index or t_s/t_ms/t_us" % path)
    by_index = not (key_name == "t")
    scales = []
    for (n, u), want in zip(head[1:], ("precession", "nutation", "spin")):
        if n != want or u not in ANGLE_UNITS:
            raise ToolError("%s line 1: expected column %s_deg or %s_rad, got %s" % (
                path, want, want, n + ("_" + u if u else "")))
        scales.append(ANGLE_UNITS[u])
    out = {}
    for i, line in enumerate(lines[1:], start=2):
        if not line.strip():
            if i == len(lines):
                continue
            raise ToolError("%s line %d: empty line" % (path, i))
        cells = line.split(",")
        if len(cells) != 4:
            raise ToolError("%s line %d: %d columns, expected 4%s" % (
                path, i, len(cells), " (truncated file?)" if i == len(lines) else ""))
        v = [parse_number(c, path, i, names[k]) for k, c in enumerate(cells)]
        if by_index:
            if v[0] < 0 or v[0] != int(v[0]):
                raise ToolError("%s line %d: sample_index must be a whole number" % (path, i))
            k = int(v[0])
        else:
            x = (v[0] * TIME_UNITS[key_unit] - t0) * fs
            k = int(round(x))
            if abs(x - k) > 0.25 or k < 0:
                raise ToolError("%s line %d: truth time %.9g s is not on the log's sample grid"
                                % (path, i, v[0]))
        out[k] = (v[1] * scales[0], v[2] * scales[1], v[3] * scales[2])
    if not out:
        raise ToolError("%s: no truth rows" % path)
    return out
