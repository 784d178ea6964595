"""A run's tracking: each tracker's error by a feature's age, and the features' lifetimes."""
import csv
import math
import os

import matplotlib.pyplot as plt
import numpy as np

from .common import save, settings_text
from .vocabulary import METHOD_ORDER, method_label, number


TRACKING_SETTINGS = ("pipeline.tracking.noise_px", "pipeline.tracking.dropout", "grove.occluders.spacing_m",
                     "platform.vehicle.speed_mps")


def read_by_tracker(path, *columns):
    series = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            series.setdefault(r["tracker"], []).append(tuple(number(r.get(c)) for c in columns))
    return series


def tracker_order(names):
    return [t for t in METHOD_ORDER if t in names] + sorted(set(names) - set(METHOD_ORDER))


FEW = 10  # features: a mean over fewer is drawn dotted


def tracking_error_by_age_figure(folder, out_dir, scenario):
    """Mean endpoint error against the frames since detection, and how many features it averages."""
    series = read_by_tracker(os.path.join(folder, "tracking", "error_by_age.csv"),
                             "frames_since_start", "mean_endpoint_error_px", "samples")
    fig, (ax, counts) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1.6]})
    top = int(max(a for pts in series.values() for a, _, _ in pts if a is not None))
    ages = np.arange(1, top + 1)
    for k, tracker in enumerate(tracker_order(series)):
        error = {int(a): e for a, e, n in series[tracker] if a is not None and e is not None and n}
        samples = {int(a): n for a, _, n in series[tracker] if a is not None and n}
        ys = np.array([error.get(a, math.nan) for a in ages])  # an age nobody reached is missing
        ns = np.array([samples.get(a, math.nan) for a in ages])
        style = dict(color=f"C{k % 10}", ls="-" if k < 10 else "--", lw=1.2)
        ax.plot(ages, np.where(ns >= FEW, ys, math.nan), label=method_label(tracker), **style)
        ax.plot(ages, ys, **dict(style, ls=":", lw=0.8))  # means over fewer than FEW features, dotted
        counts.plot(ages, ns, **style)
    ax.set_ylabel("mean endpoint error (px)", fontsize=8)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    counts.axhline(FEW, color="0.4", lw=0.6, ls="--")
    counts.set_yscale("log")
    counts.set_ylabel("features averaged\n(log)", fontsize=8)
    counts.set_xlabel("frames since the feature was detected", fontsize=8)
    counts.grid(True, which="both", alpha=0.3)
    fig.suptitle("tracking error against a feature's age", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "tracking_error_by_age",
         "Each tracker's mean endpoint error (px, against each feature's true motion) by the frames since the feature was "
         f"detected (top; dotted where it averages fewer than {FEW} features), and how many features each mean averages "
         "(bottom, log); an age no feature reached is left blank, not drawn as 0. " + settings_text(scenario, TRACKING_SETTINGS))


def tracking_lifetimes_figure(folder, out_dir, scenario):
    """A histogram of the features' lifetimes per tracker, each on its own scale."""
    values = {t: [v for (v,) in pts if v is not None]
              for t, pts in read_by_tracker(os.path.join(folder, "tracking", "lifetimes.csv"), "lifetime_frames").items()}
    trackers = [t for t in tracker_order(values) if values[t]]
    if not trackers:
        return
    ncols = min(4, len(trackers))
    nrows = math.ceil(len(trackers) / ncols)
    top = int(max(max(v) for v in values.values() if v))
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 2.4 * nrows + 0.8), squeeze=False, sharex=True)
    for ax in axes.flat[len(trackers):]:
        ax.set_visible(False)
    for k, (ax, t) in enumerate(zip(axes.flat, trackers)):
        v = np.array(values[t])
        ax.hist(v, bins=np.arange(0.5, top + 1.5), color=f"C{k % 10}")
        ax.set_title(f"{method_label(t)}\nn = {len(v)}, median {np.median(v):g} frames", fontsize=7)
        ax.tick_params(labelsize=6.5)
        ax.grid(True, alpha=0.3)
        if k % ncols == 0:
            ax.set_ylabel("features", fontsize=7)
        if k + ncols >= len(trackers):
            ax.set_xlabel("lifetime (frames)", fontsize=7)
            ax.xaxis.set_tick_params(labelbottom=True)
    fig.suptitle("feature lifetimes per tracker, each panel on its own count scale (cf. dissertation Fig 6-1)", fontsize=9)
    fig.tight_layout()
    save(fig, out_dir, "fig6-1_tracking_lifetimes",
         "How many frames each feature lived, a histogram per tracker (n features and the median in each title; the "
         "count axes differ: Lucas–Kanade re-detects many short-lived features). "
         + settings_text(scenario, TRACKING_SETTINGS))


def tracking_figures(folder, out_dir, scenario):
    if os.path.exists(os.path.join(folder, "tracking", "error_by_age.csv")):
        tracking_error_by_age_figure(folder, out_dir, scenario)
    if os.path.exists(os.path.join(folder, "tracking", "lifetimes.csv")):
        tracking_lifetimes_figure(folder, out_dir, scenario)
