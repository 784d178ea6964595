"""A sweep folder's figures: each metric against each x axis, a series per value of a second
parameter, a panel per method and facet, with its caption; the fruit table and the
reconstructions at the ends of each range beside them."""
import math
import os
import sys
import textwrap

import matplotlib.pyplot as plt
import numpy as np

from .common import cf, figure_name, save, write_captions
from .fruit_table import fruit_detection_table
from .reconstruction import reconstruction_ends
from .sweep import (BIAS, FAMILY_TITLES, PIXEL_NOISE, SWEEP_FAMILIES, Sweep, dissertation_reference, facet_combinations,
                    facet_text, layout, x_axes)
from .vocabulary import (FIG_8_11_M, FLOOR_M, SCENARIO_SECTIONS, metric, metric_label, method_label, number, parameter,
                         parameter_label, value_label)


class Panel:
    """One axes of a sweep figure: a metric row, a facet and a method (with chance beside it)."""

    def __init__(self, pattern, metric_key, facet, method, companion):
        self.pattern, self.metric, self.facet, self.method, self.companion = pattern, metric_key, facet, method, companion


def panels_of(sweep, rows, facets):
    methods = sweep.methods(rows[0][0])
    companions = {m: f"chance_{m}" for m in methods if m and f"chance_{m}" in methods}
    methods = [m for m in methods if not (m and m.startswith("chance_") and m[7:] in companions)]
    return [Panel(pattern, key, facet, m, companions.get(m)) for pattern, key in rows for facet in facets for m in methods], methods


def series_points(sweep, panel, method, x, line, v):
    """x positions (None for categories: their index), values and half-widths of one series,
    NaN where a point is missing."""
    _, _, factor, scale = metric(panel.metric)
    column = panel.pattern.format(method) if method else panel.pattern
    rows = [r for r in sweep.rows if all(r[p] == fv for p, fv in panel.facet.items()) and (line is None or r[line] == v)]
    by_x = {r[x]: sweep.get(r, column) for r in rows}
    ys, es, ns = [], [], []
    for xv in sweep.values[x]:
        y, e, n = by_x.get(xv, (None, None, 0))
        if y is not None and scale == "log":
            y = max(y, FLOOR_M)
        ys.append(math.nan if y is None else y * factor)
        es.append(math.nan if e is None or y is None else e * factor)
        ns.append(n)
    return np.array(ys), np.array(es), ns


def x_positions(sweep, x):
    if sweep.numeric(x):
        factor = parameter(x)[2]
        return np.array([number(v) * factor for v in sweep.values[x]]), True
    return np.arange(len(sweep.values[x]), dtype=float), False


def missing_note(sweep, panel, n_column, x, line, v, xv):
    """What a missing category says: "n/a", or, where the family counts its items against a
    total (n_column's third part), how many of how many were scorable ("0 of 6 trees scored")."""
    if n_column is None:
        return "n/a"
    pattern, what = n_column[:2]
    rows = [r for r in sweep.rows if r[x] == xv and all(r[p] == fv for p, fv in panel.facet.items())
            and (line is None or r[line] == v)]
    if not rows:
        return "n/a"
    counted = sweep.get(rows[0], pattern.format(panel.method) if panel.method else pattern)[0]
    total = sweep.get(rows[0], n_column[2])[0] if len(n_column) > 2 else None
    if total is not None:
        return f"{0 if counted is None else counted:.0f} of {total:.0f}\n{what}"
    # Without a total, at least what the point had: "0 features", "0 visible ripe fruit".
    return "n/a" if counted is None else f"n/a:\n{counted:.0f} {what}"


def draw_panel(ax, sweep, panel, x, line, n_column=None):
    """Each series of the panel: lines over a numeric x, offset markers over categories."""
    xs, numeric = x_positions(sweep, x)
    line_values = sweep.values[line] if line else [None]
    width = 0.7 / max(1, len(line_values))
    drawn = []
    for k, v in enumerate(line_values):
        label = value_label(line, v) if line else None
        shift = 0.0 if numeric else (k - (len(line_values) - 1) / 2) * width
        for method, style in ((panel.method, {}), (panel.companion, {"mfc": "none", "alpha": 0.6})):
            if method is None and style:
                continue
            ys, es, _ = series_points(sweep, panel, method, x, line, v)
            if not numeric and not style:
                for position, xv in zip(xs + shift, sweep.values[x]):  # a missing category says why
                    if not np.isnan(ys[list(sweep.values[x]).index(xv)]):
                        continue
                    ax.annotate(missing_note(sweep, panel, n_column, x, line, v, xv), (position, 0.02),
                                xycoords=("data", "axes fraction"), ha="center", fontsize=5.5, color=f"C{k}")
            if np.all(np.isnan(ys)):
                continue
            if style and not numeric:
                shift += 0.3 * width  # chance beside its detector
            kw = dict(marker="o", ms=3.5, capsize=2, lw=1, color=f"C{k}", **style)
            if style:
                kw.update(ls=":" if numeric else "none", marker="s")
            elif not numeric:
                kw.update(ls="none")
            ax.errorbar(xs + shift, ys, yerr=None if np.all(np.isnan(es)) else es,
                        label=(label if not style else None), **kw)
            drawn.extend(ys[~np.isnan(ys)])
    if not numeric:
        ax.set_xticks(xs, [value_label(x, v) for v in sweep.values[x]], fontsize=7)
        ax.set_xlim(xs[0] - 0.6, xs[-1] + 0.6)
    elif min(xs) > 0 and max(xs) >= 20 * min(xs):
        ax.set_xscale("log")
    return drawn


def finish_row_axes(axes_of_metric, metric_key, drawn):
    """The same y range across a metric's panels: full for shares, log for errors spanning decades."""
    _, _, _, scale = metric(metric_key)
    if scale == "share":
        for ax in axes_of_metric:
            ax.set_ylim(-2, 102)
        return
    if scale == "unit":
        for ax in axes_of_metric:
            ax.set_ylim(-0.02, 1.02)
        return
    if scale == "log":
        for ax in axes_of_metric:
            ax.set_yscale("log")
        if drawn and max(drawn) < 1.5 * min(drawn):  # flat: a decade each side
            for ax in axes_of_metric:
                ax.set_ylim(min(drawn) / 10, max(drawn) * 10)
            return
    lo = min(ax.get_ylim()[0] for ax in axes_of_metric)
    hi = max(ax.get_ylim()[1] for ax in axes_of_metric)
    if scale == "linear" and drawn and min(drawn) >= 0:
        lo = 0.0  # errors and counts from zero
    for ax in axes_of_metric:
        ax.set_ylim(lo, hi)


def reference_marks(ax, panel, x, sweep):
    """The dissertation's own numbers where a panel measures the same: Fig 8-11's 8-point error,
    and the bias line of Fig 8-23 (an error equal to the bias)."""
    if panel.metric != "median_error_m":
        return
    if x == PIXEL_NOISE and panel.method and panel.method.startswith("eight_point"):
        y = FIG_8_11_M * metric(panel.metric)[2]
        ax.axhline(y, color="0.3", ls="--", lw=0.8)
        ax.annotate("Fig 8-11: 6.33 in at ±4 px", (0.02, y), xycoords=("axes fraction", "data"), fontsize=6, va="bottom")
    if x == BIAS:
        xs, _ = x_positions(sweep, x)
        xs = xs[xs > 0]
        if len(xs):
            ax.plot(xs, xs, color="0.3", ls="--", lw=0.8)
            ax.annotate("error = the bias", (xs[-1], xs[-1] * 0.8), fontsize=6, ha="right", va="top")


def grid_shape(panels, methods, combos, rows):
    """Columns: the methods (four to a row beyond six), or with one method its facets, four to a row."""
    ncols = len(methods) if len(methods) > 1 else min(4, len(combos) * len(rows))
    ncols = min(ncols, 4) if len(methods) > 6 else ncols
    return math.ceil(len(panels) / ncols), ncols


def draw_panels(axes, sweep, panels, methods, rows, x, line, n_column=None):
    ncols = axes.shape[1]
    by_metric, drawn = {}, {}
    for index, panel in enumerate(panels):
        ax = axes.flat[index]
        drawn.setdefault(panel.metric, []).extend(draw_panel(ax, sweep, panel, x, line, n_column))
        by_metric.setdefault(panel.metric, []).append(ax)
        reference_marks(ax, panel, x, sweep)
        title = method_label(panel.method) if panel.method or len(methods) > 1 else ""
        ax.set_title("\n".join(t for t in (title, facet_text(panel.facet)) if t), fontsize=7)
        if index % ncols == 0 or len(rows) > 1 and len(methods) == 1:
            # Wrapped to the panel's height: a long label would run into the next row's.
            ax.set_ylabel("\n".join(textwrap.wrap(metric_label(panel.metric), 34)), fontsize=7)
        ax.set_xlabel(parameter_label(x) if sweep.numeric(x) else parameter(x)[0], fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.grid(True, which="both", alpha=0.3)
    for key, group in by_metric.items():
        finish_row_axes(group, key, drawn[key])


def series_legend(fig, axes, sweep, panels, line, top):
    """One legend for the figure, under its title: the series parameter's values (and chance)."""
    handles, labels = [], []
    for ax in axes.flat[:len(panels)]:
        h, lab = ax.get_legend_handles_labels()
        if len(lab) > len(labels):
            handles, labels = h, lab
    if any(p.companion for p in panels):
        handles = handles + [plt.Line2D([], [], color="0.4", marker="s", mfc="none", ls="none")]
        labels = labels + ["chance (hollow markers)"]
    if handles:
        fig.legend(handles, labels, title=parameter_label(line), loc="upper center", bbox_to_anchor=(0.5, top),
                   ncol=min(len(labels), 7), fontsize=7, title_fontsize=7, frameon=False)


def sweep_title(sweep, family, rows, x):
    reference = dissertation_reference(family, x)
    title = (FAMILY_TITLES.get(family) or ", ".join(metric(k)[0] for _, k in rows)) + f" vs {parameter(x)[0]}"
    seeds = (f"mean ± 95 % interval over n = {'–'.join(str(k) for k in sorted(set(sweep.seeds)))} seeds per point"
             if sweep.seeded and sweep.seeds else "one run per point, no interval")
    return f"{title}{cf(reference)}\n{seeds}; {len(sweep.summary)} runs"


def sweep_figure(sweep, family, rows, n_column, x, out_dir):
    line, facets = layout(sweep, x)
    combos = facet_combinations(sweep, facets)
    panels, methods = panels_of(sweep, rows, combos)
    if not panels:
        return
    nrows, ncols = grid_shape(panels, methods, combos, rows)
    band = 0.5 + (0.5 if line else 0.0)  # inches for the title and the legend above the panels
    height = 2.5 * nrows + band
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(3.0 * ncols, 6.0), height), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    draw_panels(axes, sweep, panels, methods, rows, x, line, n_column)
    fig.tight_layout(rect=(0, 0, 1, 1 - band / height))
    fig.suptitle(sweep_title(sweep, family, rows, x), fontsize=9, y=1 - 0.04 / height, va="top")
    if line:
        series_legend(fig, axes, sweep, panels, line, 1 - 0.46 / height)
    name = figure_name(dissertation_reference(family, x), f"{family}_vs_{x.split('.')[-1]}")
    save(fig, out_dir, name, sweep_caption(sweep, rows, methods, x, line, facets, n_column, panels))


def count_range(sweep, n_column, methods):
    """The range of what one point measured (n), over the points and methods."""
    pattern, what = n_column[:2]
    values = []
    for m in methods:
        column = pattern.format(m) if m else pattern
        values += [v for v in (sweep.get(r, column)[0] for r in sweep.rows) if v is not None]
    if not values:
        return ""
    lo, hi = min(values), max(values)
    per = "per combination and seed (mean)" if sweep.seeded else "per run"
    return f" {what[0].upper() + what[1:]} {per}: {lo:.0f}" + (f"–{hi:.0f}." if hi > lo else ".")


def drawn_counts(sweep, panels, x, line):
    """How many values are missing of how many, and the range of the runs each drawn one averages."""
    missing = total = 0
    ns = []
    for panel in panels:
        for v in (sweep.values[line] if line else [None]):
            ys, _, n = series_points(sweep, panel, panel.method, x, line, v)
            missing += int(np.isnan(ys).sum())
            total += len(ys)
            ns += [k for k, y in zip(n, ys) if not math.isnan(y)]
    return missing, total, (min(ns), max(ns)) if ns else (0, 0)


def sweep_caption(sweep, rows, methods, x, line, facets, n_column, panels):
    what = ", ".join(metric_label(k) for _, k in rows[:-1]) + (" and " if len(rows) > 1 else "") + metric_label(rows[-1][1])
    shown = [method_label(m) for m in methods]
    text = f"{what[0].upper() + what[1:]} of {', '.join(shown)} against {parameter_label(x)} " \
           f"({', '.join(value_label(x, v) for v in sweep.values[x])})"
    if line:
        text += f", a series per {parameter(line)[0]} ({', '.join(value_label(line, v) for v in sweep.values[line])})"
    if facets:
        text += "; a panel per " + " × ".join(f"{parameter(p)[0]} ({', '.join(value_label(p, v) for v in sweep.values[p])})"
                                              for p in facets)
    if any(p.companion for p in panels):
        text += "; hollow markers: chance (as many detections, uniform over the image)"
    text += "."
    if sweep.fixed:
        text += f" Fixed: {sweep.fixed_text()}."
    missing, total, (n_lo, n_hi) = drawn_counts(sweep, panels, x, line)
    text += " " + sweep.n_text()
    if sweep.seeded and n_lo < n_hi:
        text += f" A value averages the seeds that measured it: n = {n_lo}–{n_hi} per point."
    text += count_range(sweep, n_column, methods)
    if any(metric(k)[3] == "log" and k.endswith("_m") for _, k in rows):
        text += " Log scale: errors under 1 µm (exact up to rounding) drawn at 1 µm."
    elif any(metric(k)[3] == "log" for _, k in rows):
        text += " Log scale: values under 10⁻⁶ (exact up to rounding) drawn at 10⁻⁶."
    if missing:
        counted = len(n_column) > 2 and not sweep.numeric(x)
        text += f" {missing} of {total} values are missing (not measured) and left as gaps" + \
                (f", each marked with how many of its {n_column[1].split()[0]} were scored (k of n): the rest were "
                 f"merged, split or not seen from enough sides." if counted else
                 " (n/a)." if not sweep.numeric(x) else ".")
    return text


def sweep_figures(folder):
    sweep = Sweep(folder)
    if not sweep.summary:
        sys.exit(f"{folder}/summary.csv: no finished point to draw")
    out_dir = os.path.join(folder, "figures")
    fruit_detection_table(folder, sweep.summary, [c for c in sweep.summary_columns if c.split(".")[0] in SCENARIO_SECTIONS],
                          out_dir)
    for x in x_axes(sweep):
        for family, rows, n_column in SWEEP_FAMILIES:
            if sweep.methods(rows[0][0]):
                sweep_figure(sweep, family, rows, n_column, x, out_dir)
    reconstruction_ends(folder, sweep, out_dir)
    write_captions(out_dir)
