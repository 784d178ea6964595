#!/usr/bin/python3
"""Figures of a Virtual Grove run or sweep folder, made from its CSV and JSON files alone.

usage: grove_figures.py DIR

A sweep folder (summary.csv): for every swept parameter, each method's median 3D error against
it (the other parameters at their first value), and the reconstruction views (true vs
reconstructed vertices) at the parameter's smallest and largest value. A run folder
(metrics.json): each method's errors, and its reconstruction view. Writes DIR/figures/*.png, *.svg.
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib
except ImportError:
    sys.exit("grove figures: matplotlib is missing for /usr/bin/python3; run scripts/install-deps.sh "
             "(Debian's python3-matplotlib)")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "virtual-grove"  # byte-identical SVGs from the same data
FLOOR_M = 1e-6  # errors below 1 µm (exact up to rounding) are drawn at 1 µm on the log scale
SCENARIO_SECTIONS = ("name", "seed", "grove", "platform", "sensors", "scan", "pipeline")
METHOD_ORDER = ("plucker", "dlt", "bundle_adjusted", "eight_point", "eight_point_ransac", "opencv_5pt")
LABELS = {"plucker": "Plücker lines", "dlt": "DLT (OpenCV)", "eight_point": "8-point",
          "eight_point_ransac": "8-point + RANSAC", "opencv_5pt": "5-point (OpenCV)",
          "bundle_adjusted": "bundle adjusted"}


def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=120, metadata={"Date": None} if ext == "svg" else {})
    plt.close(fig)
    print(os.path.join(out_dir, name + ".{png,svg}"))


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def methods_of(columns):
    found = {c.split(".")[1] for c in columns if c.startswith("recon.") and c.endswith(".median_error_m")}
    return [m for m in METHOD_ORDER if m in found] + sorted(found - set(METHOD_ORDER))


def as_axis_value(text):
    value = number(text)
    if value is not None:
        return value
    return {"false": 0.0, "true": 1.0}.get(text)


def reconstruction_view(ax, vertices_csv, methods, title):
    """True vertices (grey) and each method's estimates, on the plane the truth spreads most in."""
    rows = {}
    with open(vertices_csv, newline="") as f:
        for r in csv.DictReader(f):
            rows.setdefault(r["method"], []).append(r)
    truth = [(float(r["true_x_m"]), float(r["true_y_m"]), float(r["true_z_m"])) for r in rows.get(methods[0], [])]
    if not truth:
        ax.set_title(title + " (no vertices)")
        return
    # Seen from the side: the axis the vertices spread most along, and the one they spread least
    # along (the depth of a canopy patch), where triangulation errors show.
    spread = [max(p[i] for p in truth) - min(p[i] for p in truth) for i in range(3)]
    order = sorted(range(3), key=lambda i: -spread[i])
    a, b = order[0], order[2]
    names = "xyz"
    step = max(1, len(truth) // 4000)
    ax.scatter([p[a] for p in truth][::step], [p[b] for p in truth][::step], s=2, c="0.6", label="truth")
    for m in methods:
        est = [(float(r["x_m"]), float(r["y_m"]), float(r["z_m"])) for r in rows.get(m, [])][::step]
        ax.scatter([p[a] for p in est], [p[b] for p in est], s=2, label=LABELS.get(m, m))
    lo = [min(p[i] for p in truth) for i in (a, b)]
    hi = [max(p[i] for p in truth) for i in (a, b)]
    margin = [0.25 * (h - l) + 0.01 for l, h in zip(lo, hi)]
    ax.set_xlim(lo[0] - margin[0], hi[0] + margin[0])
    ax.set_ylim(lo[1] - margin[1], hi[1] + margin[1])
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[a]} (m)")
    ax.set_ylabel(f"{names[b]} (m)")
    ax.set_title(title)
    ax.legend(markerscale=4, fontsize=7, loc="upper right")


def sweep_figures(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames or []
        rows = [r for r in reader if r["status"] == "done"]
    if not rows:
        sys.exit(f"{folder}/summary.csv: no finished point to draw")
    params = [c for c in columns if c.split(".")[0] in SCENARIO_SECTIONS]
    methods = methods_of(columns)
    out_dir = os.path.join(folder, "figures")
    first = {p: rows[0][p] for p in params}
    for p in params:
        values = sorted({r[p] for r in rows}, key=lambda v: (as_axis_value(v) is None, as_axis_value(v) or 0.0, v))
        if len(values) < 2 or any(as_axis_value(v) is None for v in values):
            continue
        others = [q for q in params if q != p]
        line = [r for r in rows if all(r[q] == first[q] for q in others)]
        line.sort(key=lambda r: as_axis_value(r[p]))
        fig, ax = plt.subplots(figsize=(6, 4))
        for m in methods:
            xs = [as_axis_value(r[p]) for r in line]
            ys = [number(r.get(f"recon.{m}.median_error_m", "")) for r in line]
            pts = [(x, max(y, FLOOR_M)) for x, y in zip(xs, ys) if y is not None]
            ax.plot([x for x, _ in pts], [y for _, y in pts], marker="o", label=LABELS.get(m, m))
        ax.set_yscale("log")
        ax.set_xlabel(p)
        ax.set_ylabel("median 3D error (m; < 1 µm drawn at 1 µm)")
        fixed = ", ".join(f"{q.split('.')[-1]}={first[q]}" for q in others)
        ax.set_title(f"3D error vs {p.split('.')[-1]}" + (f"\n({fixed})" if fixed else ""), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        save(fig, out_dir, "error_vs_" + p.split(".")[-1])
        # The reconstruction at both ends of this parameter's range.
        ends = [line[0], line[-1]]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
        shown = [m for m in ("plucker", "eight_point") if m in methods] or methods[:2]
        for ax, r in zip(axes, ends):
            vertices = os.path.join(folder, r["point"], "recon", "vertices.csv")
            if os.path.exists(vertices):
                reconstruction_view(ax, vertices, shown, f"{p.split('.')[-1]} = {r[p]}")
        fig.tight_layout()
        save(fig, out_dir, "reconstruction_" + p.split(".")[-1])


def run_figures(folder):
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    recon = metrics.get("recon", {})
    methods = [m for m in METHOD_ORDER if m in recon] + sorted(set(recon) - set(METHOD_ORDER))
    out_dir = os.path.join(folder, "figures")
    if not methods:
        sys.exit(f"{folder}/metrics.json: no recon metrics to draw")
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.27
    for i, key in enumerate(("median_error_m", "rms_error_m", "aligned_median_error_m")):
        ys = [max(recon[m].get(key, 0.0), FLOOR_M) for m in methods]
        ax.bar([j + (i - 1) * width for j in range(len(methods))], ys, width, label=key)
    ax.set_xticks(range(len(methods)), [LABELS.get(m, m) for m in methods], rotation=20, fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("3D error (m)")
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, "recon_errors")
    vertices = os.path.join(folder, "recon", "vertices.csv")
    if os.path.exists(vertices):
        fig, ax = plt.subplots(figsize=(6, 5))
        reconstruction_view(ax, vertices, [m for m in ("plucker", "eight_point") if m in methods] or methods[:2],
                            "reconstruction")
        fig.tight_layout()
        save(fig, out_dir, "reconstruction")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: grove_figures.py DIR")
    folder = sys.argv[1]
    if os.path.exists(os.path.join(folder, "summary.csv")):
        sweep_figures(folder)
    elif os.path.exists(os.path.join(folder, "metrics.json")):
        run_figures(folder)
    else:
        sys.exit(f"{folder}: neither a sweep folder (summary.csv) nor a run folder (metrics.json)")


if __name__ == "__main__":
    main()
