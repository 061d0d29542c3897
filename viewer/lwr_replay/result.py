"""The master's result CSV: a header of (quoted) names with `time` first, one row per
communication point, numbers in %.17g (master/README.md, "CSV files")."""

import csv
import math

from .errors import ReplayError


class Result:
    """Columns by name; `time` [s] is increasing (rows at a repeated time keep the last)."""

    def __init__(self, source, names, columns):
        self.source = source
        self.names = names
        self.columns = columns
        self.index = {name: i for i, name in enumerate(names)}
        self.time = columns[0]

    def column(self, name):
        return self.columns[self.index[name]]

    def has(self, name):
        return name in self.index


def read_result(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as error:
        raise ReplayError("%s: cannot read the result: %s" % (path, error.strerror)) from None
    except (csv.Error, UnicodeDecodeError) as error:
        raise ReplayError("%s: not a CSV file: %s" % (path, error)) from None
    if not rows:
        raise ReplayError("%s: empty file (expected a header with 'time' first)" % path)
    names = [n.strip() for n in rows[0]]
    if not names or names[0] != "time":
        raise ReplayError("%s:1: the first column must be 'time', not '%s'" % (path, names[0] if names else ""))
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ReplayError("%s:1: column names given twice: %s" % (path, ", ".join(duplicates)))
    columns = [[] for _ in names]
    last_time = -math.inf
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(names):
            raise ReplayError("%s:%d: %d values for %d columns" % (path, line, len(row), len(names)))
        try:
            values = [float(v) for v in row]
        except ValueError:
            bad = next(v for v in row if not _is_number(v))
            raise ReplayError("%s:%d: not a number: '%s'" % (path, line, bad)) from None
        t = values[0]
        if not math.isfinite(t) or t < last_time:
            raise ReplayError("%s:%d: time %s is not finite or goes backwards" % (path, line, row[0]))
        if t == last_time:
            for c in columns:
                c.pop()
        for c, v in zip(columns, values):
            c.append(v)
        last_time = t
    if not columns[0]:
        raise ReplayError("%s: no rows after the header" % path)
    return Result(path, names, columns)


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False
