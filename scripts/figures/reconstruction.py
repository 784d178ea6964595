"""Reconstructions: the vertices against the truth (a run's, and a sweep's at both ends of each
parameter's range), and a run's 3D errors per method."""
import csv
import math
import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm

from .common import cf, figure_name, save, settings_text
from .sweep import PIXEL_NOISE
from .vocabulary import FLOOR_M, METHOD_ORDER, method_label, number, parameter, parameter_label, value_label


def read_vertices(path):
    """method → arrays of the estimates (n×3), the truth (n×3) and the errors (n), NaN where missing."""
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["method"], []).append(r)
    out = {}
    for m, rs in rows.items():
        def col(*keys):
            return np.array([[number(r[k]) if number(r[k]) is not None else math.nan for k in keys] for r in rs])
        out[m] = (col("x_m", "y_m", "z_m"), col("true_x_m", "true_y_m", "true_z_m"), col("error_m")[:, 0])
    return out


def view_axes(truth):
    """(horizontal, vertical) axes of the side view and of the view from above: the side view along
    the direction the truth spreads most in, against z; from above, x and y."""
    spread = np.nanpercentile(truth, 99, axis=0) - np.nanpercentile(truth, 1, axis=0)
    along = 0 if spread[0] >= spread[1] else 1
    return ((along, 2), (0, 1))


def robust_limits(truth, a, b):
    lo = np.nanpercentile(truth[:, [a, b]], 0.5, axis=0)
    hi = np.nanpercentile(truth[:, [a, b]], 99.5, axis=0)
    margin = 0.08 * (hi - lo).max() + 0.02
    return (lo[0] - margin, hi[0] + margin), (lo[1] - margin, hi[1] + margin)


def scatter_view(ax, est, truth, err, a, b, norm, limits):
    step = max(1, len(truth) // 6000)
    names = "xyz"
    ax.scatter(truth[::step, a], truth[::step, b], s=1.5, c="0.7", lw=0, label="truth")
    shown = ax.scatter(est[::step, a], est[::step, b], s=2.5, c=np.maximum(err[::step], FLOOR_M) * 1000, cmap="plasma",
                       norm=norm, lw=0, label="estimate (colour: its 3D error)")
    (x0, x1), (y0, y1) = limits
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[a]} (m)", fontsize=7)
    ax.set_ylabel(f"{names[b]} (m)", fontsize=7)
    ax.tick_params(labelsize=6.5)
    return shown


def outside_count(est, truth, a, b):
    (x0, x1), (y0, y1) = robust_limits(truth, a, b)
    inside = (est[:, a] >= x0) & (est[:, a] <= x1) & (est[:, b] >= y0) & (est[:, b] <= y1)
    return int((~inside & ~np.isnan(est[:, a])).sum())


def reconstruction_columns(vertices_csv, methods, label=""):
    """(column title, estimates, truth, errors) for each of the methods that has vertices."""
    data = read_vertices(vertices_csv)
    return [((label + ": " if label else "") + method_label(m), *data[m]) for m in methods if m in data and len(data[m][1])]


def reconstruction_figure(columns, title):
    """A column per (title, estimates, truth, errors), the side view above the view from above; the
    truth grey, the estimates coloured by their 3D error. (None, "") without vertices."""
    if not columns:
        return None, ""
    truth = np.vstack([c[2] for c in columns])
    views = view_axes(truth)
    spans = [np.diff(robust_limits(truth, a, b), axis=1).ravel() for a, b in views]
    col_w = 5.2 if len(columns) <= 2 else 4.0
    heights = [max(1.2, col_w * s[1] / s[0]) for s in spans]
    errors = np.concatenate([c[3] for c in columns])
    errors = errors[~np.isnan(errors)]
    norm = LogNorm(vmin=max(FLOOR_M, np.percentile(errors, 2)) * 1000, vmax=max(np.percentile(errors, 98), 2 * FLOOR_M) * 1000)
    fig, axes = plt.subplots(2, len(columns), figsize=(col_w * len(columns) + 1.2, sum(heights) + 1.4), squeeze=False,
                             gridspec_kw={"height_ratios": heights}, layout="constrained")
    notes = []
    for j, (label, est, tru, err) in enumerate(columns):
        for i, (a, b) in enumerate(views):
            shown = scatter_view(axes[i][j], est, tru, err, a, b, norm, robust_limits(truth, a, b))
            axes[i][j].set_title(f"{label}, {'from the side' if i == 0 else 'from above'} (n = {len(est)})", fontsize=8)
        notes.append(f"{label}: {len(est)} vertices, median error {np.nanmedian(err) * 1000:.3g} mm, "
                     f"{outside_count(est, truth, *views[0])} outside the side view")
    fig.colorbar(shown, ax=axes.ravel().tolist(), label="3D error of the estimate (mm, log)", shrink=0.8)
    axes[0][0].legend(markerscale=4, fontsize=6, loc="upper right")
    fig.suptitle(title, fontsize=9)
    return fig, "; ".join(notes)


def reconstruction_methods(available):
    return [m for m in ("plucker", "eight_point") if m in available] or list(available)[:2]


def reconstruction_ends(folder, sweep, out_dir):
    """The reconstruction at both ends of each parameter's range, where the point folders are at hand
    (the other parameters at their first value)."""
    recon = sweep.methods("recon.{}.median_error_m")
    if not recon:
        return
    first = {p: sweep.values[p][0] for p in sweep.params}
    for p in sweep.params:
        line = [r for r in sweep.summary if all(r[q] == first[q] for q in sweep.params if q != p)]
        line.sort(key=lambda r: sweep.values[p].index(r[p]))
        ends = [r for r in (line[0], line[-1]) if os.path.exists(os.path.join(folder, r["point"], "recon", "vertices.csv"))]
        if len(ends) < 2:
            continue
        columns = []
        for r in ends:
            columns += reconstruction_columns(os.path.join(folder, r["point"], "recon", "vertices.csv"),
                                              reconstruction_methods(recon), value_label(p, r[p]))
        reference = "Fig 8-11" if p == PIXEL_NOISE else None
        fig, notes = reconstruction_figure(columns, f"reconstruction at both ends of {parameter(p)[0]}{cf(reference)}")
        if fig is None:
            continue
        others = ", ".join(f"{parameter(q)[0]} = {value_label(q, first[q])}" for q in sweep.params if q != p)
        save(fig, out_dir, figure_name(reference, f"reconstruction_{p.split('.')[-1]}"),
             f"Reconstructed vertices against the truth (grey) at the smallest and the largest {parameter_label(p)} "
             f"({value_label(p, ends[0][p])}, {value_label(p, ends[1][p])}; points {ends[0]['point']}, {ends[1]['point']}"
             + (f"; {others}" if others else "") + "), the side view above the view from above, coloured by each "
             f"estimate's 3D error. {notes}.")


RECON_SETTINGS = ("platform.type", "pipeline.reconstruct.pixel_noise_px", "pipeline.reconstruct.max_matches_per_pair",
                  "platform.arm.reported_pose_error.position_m", "platform.arm.reported_pose_error.bias_position_m")
RECON_BARS = (("median_error_m", "median"), ("rms_error_m", "RMS"), ("aligned_median_error_m", "median after alignment"))


def recon_bars(ax, section, title):
    methods = [m for m in METHOD_ORDER if m in section] + sorted(set(section) - set(METHOD_ORDER))
    width = 0.8 / len(RECON_BARS)
    for i, (key, label) in enumerate(RECON_BARS):
        # null (nothing measured) draws no bar, rather than the floor an exact result gets
        ys = [max(section[m][key], FLOOR_M) * 1000 if number(section[m].get(key)) is not None else math.nan for m in methods]
        ax.plot([j + (i - 1) * width for j in range(len(methods))], ys, ls="none", marker="os^"[i], ms=6, label=label,
                color=f"C{i}")
    ticks = [f"{method_label(m)}\nn = {int(section[m]['points'])}" if number(section[m].get("points")) is not None
             else f"{method_label(m)}\nn/a" for m in methods]
    ax.set_xticks(range(len(methods)), ticks, rotation=25, fontsize=7, ha="right")
    ax.set_xlim(-0.6, len(methods) - 0.4)
    ax.set_yscale("log")
    ax.set_ylabel("3D error (mm, log)", fontsize=8)
    ax.set_title(title, fontsize=8)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    return methods


def recon_errors_figure(metrics, out_dir, scenario):
    sections = [(s, t) for s, t in (("recon", "the run's front end"), ("recon_control", "truth-correspondence control"))
                if metrics.get(s)]
    fig, axes = plt.subplots(1, len(sections), figsize=(6.5 * len(sections), 4.6), squeeze=False, sharey=True)
    for ax, (s, t) in zip(axes[0], sections):
        recon_bars(ax, metrics[s], t)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("3D reconstruction error per method (no marker: not measured; under 1 µm drawn at 1 µm)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "recon_errors",
         "Median, RMS and per-pair-aligned median 3D error (mm, log) of each method's reconstructed points, "
         + " and ".join(t for _, t in sections) + "; n: points scored per method; a missing marker: not measured; "
         "under 1 µm (exact up to rounding) drawn at 1 µm. "
         + settings_text(scenario, RECON_SETTINGS))
