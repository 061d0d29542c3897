"""What the sweep keeps of one result CSV of lwr-cosim (master/README.md, "CSV files"): final
values and statistics as text, signals thinned to an output interval, the whole file.

Standard library only: the workers get these functions by value with worker.py (see there).
"""

import math
import zlib


class ResultError(Exception):
    pass


def reduce_result(path, keep):
    """What the sweep keeps of one result CSV (master/README.md, "CSV files"):

    keep["final"]:   names whose value in the last row is kept (as text, exactly as written)
    keep["stats"]:   (function, name) pairs, function max, min or mean over the rows
    keep["signals"]: None, or (names, interval [s] or None): those columns at that interval
    keep["whole"]:   keep the whole file
    Returns {"values": {column: text}, "rows": n, "signals": zlib bytes or None, "result": ...}.
    """
    if not keep["stats"] and keep["signals"] is None and not keep["whole"]:
        # Only the last row is wanted: the header and the file's end are read, not its middle
        # (a result of the arm and the contact world is 25 MB a simulated second).
        data = None
        header, last = first_and_last_line(path)
        names = parse_header(header)
        rows = [last] if last is not None else []
    else:
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError as error:
            raise ResultError("cannot be read: %s" % error.strerror)
        lines = decode(data).split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        if not lines:
            raise ResultError("is empty")
        names = parse_header(lines[0])
        rows = lines[1:]
    column = {name: i for i, name in enumerate(names)}

    def index_of(name):
        if name not in column:
            raise ResultError("has no column '%s'" % name)
        return column[name]

    if not rows:
        raise ResultError("has no rows")
    try:
        return kept(data, names, rows, keep, index_of)
    except (IndexError, ValueError):
        raise ResultError("has a row that is short or not numbers") from None


def kept(data, names, rows, keep, index_of):
    last = rows[-1].split(",")
    values = {"final:time": last[0]}
    for name in keep["final"]:
        values["final:" + name] = last[index_of(name)]
    if keep["stats"]:
        wanted = [(function, name, index_of(name)) for function, name in keep["stats"]]
        indices = sorted({i for _, _, i in wanted})
        series = {i: [] for i in indices}
        for row in rows:
            fields = row.split(",")
            for i in indices:
                series[i].append(fields[i])
        for function, name, i in wanted:
            values["%s:%s" % (function, name)] = statistic(function, series[i])
    signals = None
    if keep["signals"] is not None:
        signal_names, interval = keep["signals"]
        indices = [0] + [index_of(name) for name in signal_names]
        out = [",".join(quote_name(names[i]) for i in indices)]
        for row in thin_rows(rows, interval):
            fields = row.split(",")
            out.append(",".join(fields[i] for i in indices))
        signals = zlib.compress(("\n".join(out) + "\n").encode("utf-8"), 1)
    result = zlib.compress(data, 1) if keep["whole"] else None
    return {"values": values, "rows": None if data is None else len(rows), "signals": signals, "result": result}


def decode(data):
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise ResultError("is not UTF-8 text") from None


def first_and_last_line(path, chunk=1 << 16):
    """The header line and the last row (None when there is none), without the newlines."""
    try:
        with open(path, "rb") as f:
            header = f.readline()
            if not header:
                raise ResultError("is empty")
            start = f.tell()
            end = f.seek(0, 2)
            if end == start:
                return decode(header).rstrip("\n"), None
            tail = b""
            position = end
            while position > start:
                position = max(start, position - chunk)
                f.seek(position)
                tail = f.read(min(chunk, end - position)) + tail
                if tail.rstrip(b"\n").find(b"\n") >= 0:
                    break
    except OSError as error:
        raise ResultError("cannot be read: %s" % error.strerror) from None
    body = tail.rstrip(b"\n")
    return decode(header).rstrip("\n"), decode(body[body.rfind(b"\n") + 1:])


def statistic(function, texts):
    """max and min give the field as written (so exact); mean the shortest text of the double."""
    numbers = [float(t) for t in texts]
    if function == "mean":
        return number_text(math.fsum(numbers) / len(numbers))
    pick = max if function == "max" else min
    i = pick(range(len(numbers)), key=numbers.__getitem__)
    return texts[i]


def thin_rows(rows, interval):
    """The rows at t0, t0 + T, t0 + 2T, ... (the first row at or after each), and the last row.
    Every row when interval is None."""
    if interval is None or not rows:
        return rows
    t0 = float(rows[0].split(",", 1)[0])
    # A row counts as on the grid when it is within a billionth of T short of a grid time, so
    # that t0 + n h rounded below n T does not slip to the next row.
    slack = 1e-9 * interval
    kept = [rows[0]]
    k = 1
    for row in rows[1:-1]:
        t = float(row.split(",", 1)[0])
        if t >= t0 + k * interval - slack:
            kept.append(row)
            k = math.floor((t - t0 + slack) / interval) + 1
    if len(rows) > 1:
        kept.append(rows[-1])
    return kept


def parse_header(line):
    """The names of a header line of quoted (or bare) names, quotes doubled inside."""
    names = []
    i, n = 0, len(line)
    while True:
        if i < n and line[i] == '"':
            i += 1
            chars = []
            while True:
                j = line.find('"', i)
                if j < 0:
                    raise ResultError("has an unterminated quote in its header")
                chars.append(line[i:j])
                if j + 1 < n and line[j + 1] == '"':
                    chars.append('"')
                    i = j + 2
                    continue
                i = j + 1
                break
            names.append("".join(chars))
        else:
            j = line.find(",", i)
            j = n if j < 0 else j
            names.append(line[i:j].strip())
            i = j
        if i >= n:
            break
        if line[i] != ",":
            raise ResultError("has a malformed header")
        i += 1
    if not names or names[0] != "time":
        raise ResultError("does not start with a 'time' column")
    return names


def quote_name(name):
    return '"' + name.replace('"', '""') + '"'


def number_text(x):
    """The shortest text that reads back as the same double, without a trailing .0 (1000, 0.1, 1e-07)."""
    text = repr(float(x))
    return text[:-2] if text.endswith(".0") else text
