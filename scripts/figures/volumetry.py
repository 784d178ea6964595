"""A run's volumetry: the LADAR cloud by canopy over the true footprints, the GIS rasters."""
import csv
import math
import os
import struct

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from .common import above_and_side, cf, figure_name, ordinal, save, settings_text


PLY_TYPES = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I", "float": "f", "double": "d",
             "int8": "b", "uint8": "B", "int16": "h", "uint16": "H", "int32": "i", "uint32": "I", "float32": "f",
             "float64": "d"}


def read_ply_points(path):
    """x, y, z and the canopy label (−1 without one) of a PLY cloud as 'grove run' writes it
    (binary little-endian, or ASCII as earlier versions wrote it), as arrays."""
    with open(path, "rb") as f:
        names, types, fmt, count = [], [], "ascii", 0
        for raw in f:
            line = raw.decode("ascii").strip()
            if line.startswith("format"):
                fmt = line.split()[1]
            elif line.startswith("property"):
                types.append(line.split()[1])
                names.append(line.split()[-1])
            elif line == "end_header":
                break
            elif line.startswith("element vertex"):
                count = int(line.split()[-1])
        body = f.read()
    if fmt == "binary_little_endian":
        row = struct.Struct("<" + "".join(PLY_TYPES[t] for t in types))
        table = np.array(list(row.iter_unpack(body[:count * row.size])), dtype=float).reshape(-1, len(names))
    else:
        table = np.array([[float(x) for x in line.split()] for line in body.decode("ascii").splitlines() if line.strip()])
        table = table.reshape(-1, len(names))
    canopy = table[:, names.index("canopy")].astype(int) if "canopy" in names else np.full(len(table), -1)
    return table[:, names.index("x")], table[:, names.index("y")], table[:, names.index("z")], canopy


LADAR_SETTINGS = ("sensors.ladar.beams", "sensors.gps.preset", "platform.vehicle.speed_mps",
                  "platform.vehicle.vibration.amplitude_m")


def cloud_view(ax, h, v, canopy, ground):
    ax.scatter(h[ground], v[ground], s=1.2, c="0.75", lw=0)
    ax.scatter(h[~ground], v[~ground], s=1.2, c=canopy[~ground] % 10, cmap="tab10", vmin=0, vmax=9, lw=0)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)


def volumetry_cloud_figure(folder, out_dir, scenario):
    """The cloud from above, coloured by canopy, over the true footprints, and from the side."""
    xs, ys, zs, cs = read_ply_points(os.path.join(folder, "ladar", "points.ply"))
    step = max(1, len(xs) // 60000)
    xs, ys, zs, cs = xs[::step], ys[::step], zs[::step], cs[::step]
    ground = cs < 0
    fig, ax, side, along, _ = above_and_side(xs, ys, zs)
    cloud_view(ax, xs, ys, cs, ground)
    truth = os.path.join(folder, "truth", "canopies.csv")
    trees = 0
    if os.path.exists(truth):
        with open(truth, newline="") as f:
            for r in csv.DictReader(f):
                ax.add_patch(plt.Circle((float(r["x_m"]), float(r["y_m"])), float(r["footprint_radius_m"]),
                                        fill=False, color="k", lw=0.8))
                trees += 1
    ax.set_title("from above" + (": true footprints as circles" if trees else " (a real log: no truth)"), fontsize=8)
    cloud_view(side, along, zs, cs, ground)
    side.set_ylim(bottom=min(0.0, float(zs.min())) if len(zs) else 0.0)
    handles = [plt.Line2D([], [], marker="o", ls="none", color="0.75", label="ground / clutter"),
               plt.Line2D([], [], marker="o", ls="none", color="C0", label="canopy returns (a colour per canopy)")]
    if trees:
        handles.append(plt.Line2D([], [], color="k", lw=0.8, label="true footprint"))
    ax.legend(handles=handles, fontsize=7, loc="upper right")
    fig.suptitle("LADAR returns by canopy (cf. dissertation Fig 9-14)", fontsize=9)
    fig.tight_layout()
    canopies = len(set(cs[~ground].tolist()))
    save(fig, out_dir, "fig9-14_volumetry_cloud",
         f"The LADAR cloud ({len(xs) * step} returns" + (f", every {ordinal(step)} drawn)" if step > 1 else ")") + f" from above and from the side, each return "
         f"coloured by the canopy it was assigned to ({canopies} canopies; grey: ground and clutter)"
         + (f", over the {trees} true canopy footprints" if trees else "") + ". " + settings_text(scenario, LADAR_SETTINGS))


NODATA = -9999.0  # the GeoTIFFs' NoData (app/gis_layers.h)


def read_raster(path):
    """The Float32 GeoTIFF's cells (NaN for NoData) and its cell size in metres (None if untagged)."""
    from PIL import Image  # matplotlib's own dependency; reads the GeoTIFF's pixels and tags
    image = Image.open(path)
    scale = image.tag_v2.get(33550) if hasattr(image, "tag_v2") else None  # ModelPixelScaleTag
    values = np.array(image.convert("F"), dtype=float)
    values[values <= NODATA] = math.nan
    return values, (float(scale[0]) if scale else None)


RASTERS = (("volume_variability", "Fig 9-17", "canopy volume variability: inverse-distance interpolation of the "
            "convex-hull volumes", "m³ per canopy"),
           ("canopy_volume", None, "canopy volume per cell (the hulls' columns)", "m³ per cell"))


def raster_figure(folder, out_dir, name, reference, what, unit, scenario):
    values, cell = read_raster(os.path.join(folder, "volumetry", name + ".tif"))
    h, w = values.shape
    extent = (0, w * cell, 0, h * cell) if cell else None
    cmap = matplotlib.colormaps["viridis"].copy()
    cmap.set_bad("0.85")
    fig, ax = plt.subplots(figsize=(8, max(2.5, 8 * h / max(w, 1)) + 0.8))
    shown = ax.imshow(values, cmap=cmap, extent=extent, origin="upper", interpolation="nearest")
    fig.colorbar(shown, ax=ax, label=unit, fraction=0.035, pad=0.02)
    nodata = int(np.isnan(values).sum())
    ax.set_xlabel("east from the raster's west edge (m)" if cell else "cell (east)", fontsize=8)
    ax.set_ylabel("north from the raster's south edge (m)" if cell else "cell (north)", fontsize=8)
    ax.tick_params(labelsize=7)
    fig.suptitle(what + (" (light grey: no data)" if nodata else "") + (f"\n{cf(reference).strip(' ()')}" if reference else ""), fontsize=9)
    fig.tight_layout()
    valid = values[~np.isnan(values)]
    save(fig, out_dir, figure_name(reference, name),
         f"{what[0].upper() + what[1:]}, in {unit}, north up, {w}×{h} cells" + (f" of {cell:g} m" if cell else "")
         + (f", {nodata} without data (light grey)" if nodata else ", every cell with data")
         + (f"; range {valid.min():.3g}–{valid.max():.3g} {unit.split()[0]}" if len(valid) else "") + ". "
         + settings_text(scenario, LADAR_SETTINGS))


def volumetry_figures(folder, out_dir, scenario):
    if os.path.exists(os.path.join(folder, "ladar", "points.ply")):
        volumetry_cloud_figure(folder, out_dir, scenario)
    for name, reference, what, unit in RASTERS:
        if os.path.exists(os.path.join(folder, "volumetry", name + ".tif")):
            raster_figure(folder, out_dir, name, reference, what, unit, scenario)
