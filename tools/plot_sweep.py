"""The figures of a sweep folder (`scoutsim sweep ... --out DIR`): each summary figure
against the varied values, read from DIR/results.csv and DIR/sweep.json.

  one varied name     a line per figure against it (sweep_FIGURE.png)
  two varied names    a heat map per figure over the two (a scatter coloured by the
                      figure when the runs do not lie on a grid: --samples)
  more                a panel per varied name, the figure against it

Crashed runs are marked with a red cross, runs that ended on an error with a grey
square (their figures are not drawn: on the axis, or on a grey cell). Used by
tools/plot.py when DIR holds a sweep.json.
"""

import csv
import json
import math
import os

import numpy as np

DEFAULT_FIGURES = ["mean_speed_mps", "pitch_amplitude_deg", "pitch_period_s"]
CRASH = dict(marker="x", color="#c0392b", s=46, linewidths=1.6, zorder=5)
ERROR = dict(marker="s", color="#7f8c8d", s=30, zorder=5)


class SweepError(Exception):
    pass


def is_sweep(path):
    return os.path.isfile(os.path.join(path, "sweep.json"))


def number(text):
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


class Sweep:
    """The rows of results.csv, and what sweep.json says was varied."""

    def __init__(self, path):
        self.path = path
        try:
            with open(os.path.join(path, "sweep.json")) as f:
                self.asked = json.load(f)
            with open(os.path.join(path, "results.csv"), newline="") as f:
                self.rows = list(csv.DictReader(f))
        except OSError as e:
            raise SweepError(f"cannot read {e.filename}: {e.strerror} "
                             "(is the sweep finished? rerun it to write results.csv)")
        except (ValueError, csv.Error) as e:
            raise SweepError(f"{path}: a damaged sweep.json or results.csv ({e})")
        self.names = self.asked.get("names", [])
        self.columns = list(self.rows[0].keys()) if self.rows else []
        if not self.rows:
            raise SweepError(f"{path}/results.csv has no finished run yet")

    def values(self, name):
        """A name's values as numbers (or their positions among the words given)."""
        texts = [r[name] for r in self.rows]
        nums = [number(t) for t in texts]
        if all(v is not None for v in nums):
            return np.array(nums), None
        words = sorted(set(texts), key=texts.index)
        return np.array([words.index(t) for t in texts], dtype=float), words

    def figure(self, name):
        """A figure of every run; NaN where it has none, or where the run stopped on an
        error (its summary covers only the time before it)."""
        return np.array([number(r[name]) if number(r[name]) is not None
                         and r["status"] not in ("error", "interrupted") else np.nan
                         for r in self.rows])

    def status(self):
        return np.array([r["status"] for r in self.rows])


def figure_names(sweep, asked):
    for name in asked:
        if name not in sweep.columns or name in sweep.names:
            known = [c for c in sweep.columns if c not in sweep.names
                     and c not in ("status", "error", "dir")]
            raise SweepError(f"no figure '{name}' in {sweep.path}/results.csv "
                             f"(it has: {', '.join(known)})")
    if asked:
        return asked
    return [n for n in DEFAULT_FIGURES if n in sweep.columns]


def mark_failures(ax, x, y, status, y_floor):
    crashed = status == "crashed"
    failed = (status == "error") | (status == "interrupted")
    handles = []
    if crashed.any():
        handles.append(ax.scatter(x[crashed], y[crashed], label="crashed", **CRASH))
    if failed.any():
        handles.append(ax.scatter(x[failed], np.full(failed.sum(), y_floor),
                                  label="error", **ERROR))
    return handles


def axis_label(plot, name):
    return plot.label(name, plot.unit_of(name))


def line_figure(plot, figs, sweep, name, fig_name):
    x, words = sweep.values(name)
    y = sweep.figure(fig_name)
    order = np.argsort(x, kind="stable")
    fig, ax = plt.subplots(figsize=(8, 4.2))
    ok = np.isfinite(y[order])
    ax.plot(x[order][ok], y[order][ok], "-o", color="#1f5fa8", lw=1.4, ms=4, label="runs")
    finite = y[np.isfinite(y)]
    floor = finite.min() if finite.size else 0.0
    mark_failures(ax, x, y, sweep.status(), floor)
    if words:
        ax.set_xticks(range(len(words)), words)
    ax.set_xlabel(axis_label(plot, name))
    ax.set_ylabel(axis_label(plot, fig_name))
    ax.set_title(f"{fig_name} against {name}")
    ax.grid(True, alpha=0.3)
    legend(plot, ax)
    figs.save(fig, f"sweep_{safe(fig_name)}.png", f"Sweep: {fig_name}", [ax])


def legend(plot, ax):
    plot.legend(ax, len(ax.get_legend_handles_labels()[1]), loc="best", fontsize=8)


def grid_cells(xs, ys):
    """The distinct values of each axis, when every run sits on one cell of a full grid."""
    ux, uy = np.unique(xs), np.unique(ys)
    if ux.size * uy.size > 4 * len(xs) or ux.size < 2 or uy.size < 2:
        return None
    return ux, uy


def heat_figure(plot, figs, sweep, names, fig_name):
    (x, xw), (y, yw) = sweep.values(names[0]), sweep.values(names[1])
    z = sweep.figure(fig_name)
    status = sweep.status()
    fig, ax = plt.subplots(figsize=(8, 5.2))
    cells = grid_cells(x, y)
    if cells is not None:
        ux, uy = cells
        grid = np.full((uy.size, ux.size), np.nan)
        for xi, yi, zi in zip(x, y, z):
            grid[np.searchsorted(uy, yi), np.searchsorted(ux, xi)] = zi
        ax.set_facecolor("#bdc3c7")  # cells without a figure (errors) show grey
        mesh = ax.pcolormesh(np.arange(ux.size + 1) - 0.5, np.arange(uy.size + 1) - 0.5, grid,
                             cmap="viridis", shading="flat")
        px = np.searchsorted(ux, x).astype(float)
        py = np.searchsorted(uy, y).astype(float)
        ax.set_xticks(range(ux.size), xw if xw else [plot_number(v) for v in ux])
        ax.set_yticks(range(uy.size), yw if yw else [plot_number(v) for v in uy])
    else:
        mesh = ax.scatter(x, y, c=z, cmap="viridis", s=60, edgecolors="none")
        px, py = x, y
    fig.colorbar(mesh, ax=ax, label=axis_label(plot, fig_name))
    crashed, failed = status == "crashed", (status == "error") | (status == "interrupted")
    if crashed.any():
        ax.scatter(px[crashed], py[crashed], label="crashed", **CRASH)
    if failed.any():
        ax.scatter(px[failed], py[failed], label="error", **ERROR)
    ax.set_xlabel(axis_label(plot, names[0]))
    ax.set_ylabel(axis_label(plot, names[1]))
    ax.set_title(f"{fig_name} over {names[0]} and {names[1]}")
    if crashed.any() or failed.any():
        legend(plot, ax)
    figs.save(fig, f"sweep_{safe(fig_name)}.png", f"Sweep: {fig_name}", [ax])


def panels_figure(plot, figs, sweep, fig_name):
    names = sweep.names
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.6 * len(names)), squeeze=False)
    y = sweep.figure(fig_name)
    finite = y[np.isfinite(y)]
    floor = finite.min() if finite.size else 0.0
    for ax, name in zip(axes[:, 0], names):
        x, words = sweep.values(name)
        ax.scatter(x, y, color="#1f5fa8", s=16, label="runs")
        mark_failures(ax, x, y, sweep.status(), floor)
        if words:
            ax.set_xticks(range(len(words)), words)
        ax.set_xlabel(axis_label(plot, name))
        ax.set_ylabel(axis_label(plot, fig_name))
        ax.set_title(f"{fig_name} against {name}")
        ax.grid(True, alpha=0.3)
    legend(plot, axes[0, 0])
    figs.save(fig, f"sweep_{safe(fig_name)}.png", f"Sweep: {fig_name}", list(axes[:, 0]))


def plot_number(v):
    return f"{v:g}"


def safe(name):
    return "".join(c if c.isalnum() or c in "_-" else "_" for c in name)


def draw(plot, figs, sweep, asked_figures):
    """Every figure of the sweep; returns their names."""
    global plt
    plt = plot.plt
    names = figure_names(sweep, asked_figures)
    for fig_name in names:
        if len(sweep.names) == 1:
            line_figure(plot, figs, sweep, sweep.names[0], fig_name)
        elif len(sweep.names) == 2:
            heat_figure(plot, figs, sweep, sweep.names, fig_name)
        else:
            panels_figure(plot, figs, sweep, fig_name)
    return names


plt = None
