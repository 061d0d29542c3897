"""The summary plot of a sweep (matplotlib, Agg): one kept value of the table against the
parameters that vary. One parameter: the value over it; two on a full grid: a map of cells
labelled with their values; two otherwise: the runs as points coloured by the value; more
(a Monte-Carlo study): the value's histogram. Failed runs are drawn as red crosses."""

import math


def as_number(text):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def label(text):
    """A tick label: numbers to four digits (the table has them exactly)."""
    x = as_number(text)
    return text if x is None else "%.4g" % x


def default_column(columns):
    """The first statistic, else the first final value other than the end time."""
    for c in columns:
        if not c.startswith("final:"):
            return c
    return next((c for c in columns if c != "final:time"), columns[0] if columns else None)


def axis_values(texts):
    """Numbers when every text is one (log scale when positive over two decades), else categories."""
    numbers = [as_number(t) for t in texts]
    if all(n is not None for n in numbers):
        positive = all(n > 0 for n in numbers)
        log = positive and max(numbers) / min(numbers) >= 100
        return numbers, log
    return None, False


def with_unit(name, units):
    """'max:contact.max_penetration [m]': the unit of the variable after the statistic's prefix."""
    unit = units.get(name.split(":", 1)[1] if ":" in name else name)
    return "%s [%s]" % (name, unit) if unit else name


def summary_plot(study, records, column, path, title, units=None):
    """Writes the plot; returns None, or why there is none. units: variable name -> unit."""
    units = units or {}
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return "no plot: matplotlib is not installed (Debian package python3-matplotlib)"
    varying = study.varying()
    if not varying:
        return "no plot: no parameter varies"
    runs = []   # (parameter texts by name, value or None, failed)
    for index, values in enumerate(study.runs):
        record = records.get(index)
        if record is None or record["params"] != [[n, v] for n, v in zip(study.names, values)]:
            continue
        params = dict(zip(study.names, values))
        if record["status"] == "ok":
            runs.append((params, as_number(record["values"].get(column)), False))
        else:
            runs.append((params, None, True))
    if not any(v is not None for _, v, _ in runs):
        return "no plot: no run has a number for %s" % column
    fig, ax = plt.subplots(figsize=(7.0, 4.8), dpi=110)
    if len(varying) == 1:
        one_parameter(ax, runs, varying[0], column)
        ax.set_xlabel(with_unit(varying[0], units))
        ax.set_ylabel(with_unit(column, units))
    elif len(varying) == 2:
        two_parameters(fig, ax, runs, varying, column, with_unit(column, units))
        ax.set_xlabel(with_unit(varying[0], units))
        ax.set_ylabel(with_unit(varying[1], units))
    else:
        ok = [v for _, v, _ in runs if v is not None]
        ax.hist(ok, bins=max(5, min(40, int(math.sqrt(len(ok))) + 1)), color="#4878a8", edgecolor="white")
        ax.set_xlabel(with_unit(column, units))
        ax.set_ylabel("runs")
        # The values themselves on the axis (a spread of 1e-4 about -1.35 is read as such).
        ax.ticklabel_format(axis="x", useOffset=False)
        ax.tick_params(axis="x", labelrotation=30)
        failed = sum(1 for _, _, f in runs if f)
        ax.set_title("%d runs over %d parameters%s" % (len(ok), len(varying), ", %d failed" % failed if failed else ""),
                     fontsize=10)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return None


def one_parameter(ax, runs, name, column):
    texts = [p[name] for p, _, _ in runs]
    numbers, log = axis_values(texts)
    if numbers is None:
        categories = sorted(set(texts), key=texts.index)
        numbers = [categories.index(t) for t in texts]
        ax.set_xticks(range(len(categories)), categories)
    points = sorted((x, v) for x, (_, v, f) in zip(numbers, runs) if v is not None)
    ax.plot([x for x, _ in points], [v for _, v in points], "o-", color="#4878a8", markersize=4)
    failed = [x for x, (_, v, f) in zip(numbers, runs) if f]
    if failed:
        bottom = min(v for _, v in points)
        ax.plot(failed, [bottom] * len(failed), "x", color="red", markersize=8, label="failed")
        ax.legend()
    if log:
        ax.set_xscale("log")
    ax.grid(True, alpha=0.3)


def two_parameters(fig, ax, runs, names, column, value_label):
    a, b = names
    levels_a = sorted({p[a] for p, _, _ in runs}, key=lambda t: (as_number(t) is None, as_number(t) or 0, t))
    levels_b = sorted({p[b] for p, _, _ in runs}, key=lambda t: (as_number(t) is None, as_number(t) or 0, t))
    cells = {(p[a], p[b]): (v, f) for p, v, f in runs}
    if len(cells) == len(runs) == len(levels_a) * len(levels_b):
        # A full grid: one cell per run, labelled with its value.
        grid = [[cells[(x, y)][0] if cells[(x, y)][0] is not None else math.nan for x in levels_a] for y in levels_b]
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        fig.colorbar(image, ax=ax, label=value_label)
        ax.set_xticks(range(len(levels_a)), [label(t) for t in levels_a])
        ax.set_yticks(range(len(levels_b)), [label(t) for t in levels_b])
        finite = [v for row in grid for v in row if not math.isnan(v)]
        middle = (min(finite) + max(finite)) / 2
        for j, y in enumerate(levels_b):
            for i, x in enumerate(levels_a):
                v, failed = cells[(x, y)]
                if failed:
                    ax.text(i, j, "failed", ha="center", va="center", color="red", fontsize=8)
                elif v is not None:
                    ax.text(i, j, "%.3g" % v, ha="center", va="center", fontsize=8,
                            color="black" if v > middle else "white")
    else:
        xa, log_a = axis_values([p[a] for p, _, _ in runs])
        xb, log_b = axis_values([p[b] for p, _, _ in runs])
        if xa is None or xb is None:
            ax.text(0.5, 0.5, "values that are not numbers and not on a grid", ha="center", transform=ax.transAxes)
            return
        ok = [(x, y, v) for x, y, (_, v, f) in zip(xa, xb, runs) if v is not None]
        points = ax.scatter([x for x, _, _ in ok], [y for _, y, _ in ok], c=[v for _, _, v in ok], cmap="viridis", s=30)
        fig.colorbar(points, ax=ax, label=value_label)
        failed = [(x, y) for x, y, (_, _, f) in zip(xa, xb, runs) if f]
        if failed:
            ax.plot([x for x, _ in failed], [y for _, y in failed], "x", color="red", markersize=8, label="failed")
            ax.legend()
        if log_a:
            ax.set_xscale("log")
        if log_b:
            ax.set_yscale("log")
