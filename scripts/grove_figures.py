#!/usr/bin/python3
"""Figures of a Virtual Grove run or sweep folder, drawn from its CSV and JSON files alone.

usage: grove_figures.py DIR

Writes DIR/figures/<name>.png and <name>.svg, and DIR/figures/captions.json: {"<name>": "<what is
shown, under which settings, n>"} for every figure drawn. A figure that answers a dissertation
figure or table is named after it (fig8-11_..., table9-1_...) and its title says "cf. dissertation
Fig 8-11".

A sweep folder (summary.csv): each metric against a swept parameter (each numeric one with three
or more values takes its turn on the x axis; with none, a categorical one, drawn as categories:
markers, no lines), a series for each value of a second parameter, and a panel for each method and
each combination of the rest, so that every point of the sweep is drawn. With a seed axis
(summary_by_seed.csv) a point is the mean with its 95 % Student-t interval over the seeds; without,
one run. A seeded fruit-detection sweep also gets fruit_detection_table.md; a sweep whose point
folders are at hand, its reconstruction at both ends of each parameter's range.

A run folder (metrics.json, scenario.yaml, camera/ or truth/): what the sensors saw, from the
frames and the truth alone (no metrics.json needed): the first, middle and last camera frame beside
its true depth and its ids by class (sensor_camera_frames), the LADAR's true returns from above and
from the side by what they hit (sensor_ladar_cloud); and where metrics.json scores them, the 3D
errors per method (the real front end and the truth control) and the reconstructed vertices
against the truth; the LADAR cloud by canopy and the GIS rasters with their colour bars; the
trackers' error by age and their lifetimes; the mosaics on the true panorama and as made, and
their camera paths.

Labels come from one vocabulary (PARAMETERS, CATEGORIES, METRICS); an unknown key is named by its
last dotted component. A missing value stays missing (a gap, never a zero).
"""
import os
import sys

# The modules, in figures/ beside this script (in the source tree, the build tree and the installation alike).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True  # no __pycache__ beside them
from figures.common import CAPTIONS  # noqa: E402
from figures.run import RUN_FILES, run_figures  # noqa: E402
from figures.sweep_figures import sweep_figures  # noqa: E402


def draw(folder):
    if os.path.exists(os.path.join(folder, "summary.csv")):
        sweep_figures(folder)
    elif any(os.path.exists(os.path.join(folder, f)) for f in RUN_FILES):
        run_figures(folder)
    else:
        sys.exit(f"{folder}: neither a sweep folder (summary.csv) nor a run folder (metrics.json, scenario.yaml, camera/ or truth/)")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: grove_figures.py DIR")
    folder = sys.argv[1]
    # 'grove figures' has read the folder's tables and frames through its own readers first; what
    # still fails here (a stage file damaged by hand) is said in one line, exit code 2, no traceback.
    try:
        draw(folder)
    except Exception as e:  # noqa: BLE001 (PIL says SyntaxError for a broken PNG; csv.Error, OSError, ValueError…)
        print(f"grove figures: {folder}: cannot draw from its files: {type(e).__name__}: {e}", file=sys.stderr)
        sys.exit(2)
    drawn = len(CAPTIONS)
    if drawn:
        print(f"grove figures: {drawn} figure{'s' if drawn != 1 else ''} in {os.path.join(folder, 'figures')}", file=sys.stderr)
    else:
        print(f"grove figures: {folder}: no figure to draw: its files hold nothing the figures show "
              "(a sweep needs a finished point and a swept parameter; a run, frames, a LADAR cloud or a scored stage)",
              file=sys.stderr)


if __name__ == "__main__":
    main()
