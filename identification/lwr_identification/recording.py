"""Recordings of joint motion in the LWR 4+ CSV format.

A recording is a CSV file with a header row and one row per sample:
    t_s, q1..qN [rad], qd1..qN [rad/s], qdd1..qdd7 [rad/s^2], tau1..tauN [N m]
Header names may carry a unit suffix (``q1_rad``, ``tau3_Nm``): a column is found by the
part before the first underscore. Joint order and sign convention are the URDF's.
"""

import csv
import math
import os
from dataclasses import dataclass

import numpy as np


class RecordingError(Exception):
    """A recording that cannot be used, with the file and the reason."""


@dataclass
class Recording:
    """Samples of one recording; every array has one row per sample."""
    path: str
    t: np.ndarray     # [s], strictly increasing, shape (n,)
    q: np.ndarray     # [rad], shape (n, joints)
    qd: np.ndarray    # [rad/s]
    qdd: np.ndarray   # [rad/s^2]
    tau: np.ndarray   # measured joint torques [N m]

    @property
    def joints(self):
        return self.q.shape[1]

    @property
    def samples(self):
        return self.t.shape[0]

    def name(self):
        return os.path.basename(self.path)


def read_recording(path, joints=7):
    """Reads a recording; raises RecordingError naming the file, row and column on bad input."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise RecordingError(f"{path}: cannot read: {e.strerror}") from e
    except (UnicodeDecodeError, csv.Error) as e:
        raise RecordingError(f"{path}: not a CSV text file: {e}") from e
    if not rows:
        raise RecordingError(f"{path}: empty file")
    header = [h.strip() for h in rows[0]]
    key = [h.split("_", 1)[0] if h != "t_s" else "t" for h in header]
    wanted = ["t"] + [f"{s}{j}" for s in ("q", "qd", "qdd", "tau") for j in range(1, joints + 1)]
    column = {}
    for name in wanted:
        hits = [i for i, k in enumerate(key) if k == name]
        if not hits:
            raise RecordingError(f"{path}: no column '{name}' in the header (need t_s, q1..q{joints}, "
                                 f"qd1..qd{joints}, qdd1..qdd{joints}, tau1..tau{joints})")
        if len(hits) > 1:
            raise RecordingError(f"{path}: column '{name}' appears {len(hits)} times")
        column[name] = hits[0]
    data = np.empty((len(rows) - 1, len(wanted)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise RecordingError(f"{path}: row {r} has {len(row)} fields, the header {len(header)}")
        for c, name in enumerate(wanted):
            text = row[column[name]]
            try:
                value = float(text)
            except ValueError:
                raise RecordingError(f"{path}: row {r}, column '{header[column[name]]}': "
                                     f"'{text}' is not a number") from None
            if not math.isfinite(value):
                raise RecordingError(f"{path}: row {r}, column '{header[column[name]]}': {text} is not finite")
            data[r - 2, c] = value
    if data.shape[0] < 2:
        raise RecordingError(f"{path}: {data.shape[0]} samples; a recording needs at least 2")
    t = data[:, 0]
    steps = np.diff(t)
    if np.any(steps <= 0.0):
        r = int(np.argmax(steps <= 0.0)) + 3
        raise RecordingError(f"{path}: time does not increase at row {r} ({t[r - 3]} then {t[r - 2]} s)")
    n = joints
    return Recording(path=path, t=t, q=data[:, 1:1 + n], qd=data[:, 1 + n:1 + 2 * n],
                     qdd=data[:, 1 + 2 * n:1 + 3 * n], tau=data[:, 1 + 3 * n:1 + 4 * n])


def write_recording(path, t, q, qd, qdd, tau):
    """Writes arrays in the recording format (used for synthetic recordings in the tests)."""
    n = q.shape[1]
    header = ["t_s"] + [f"q{j}_rad" for j in range(1, n + 1)] + [f"qd{j}_rad_s" for j in range(1, n + 1)] \
        + [f"qdd{j}_rad_s2" for j in range(1, n + 1)] + [f"tau{j}_Nm" for j in range(1, n + 1)]
    table = np.column_stack([t, q, qd, qdd, tau])
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for row in table:
            w.writerow([repr(float(x)) for x in row])


def rms(x, axis=0):
    """Root mean square along an axis."""
    return np.sqrt(np.mean(np.square(x), axis=axis))
