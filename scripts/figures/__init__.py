"""The figures of grove_figures.py, a module each for what they draw; importing any of them first
sets matplotlib up (no display, byte-identical SVGs from the same data)."""
import sys

try:
    import matplotlib
    import numpy  # noqa: F401 (the figures need it too)
except ImportError:
    sys.exit("grove figures: matplotlib is missing for /usr/bin/python3; run scripts/install-deps.sh "
             "(Debian's python3-matplotlib)")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "virtual-grove"  # byte-identical SVGs from the same data
