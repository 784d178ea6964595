#!/usr/bin/env python3
"""Check a run's whole-tree views against metrics.json, written from the docs alone.

An independent re-implementation of metrics.json's realism.tree_views, as the
project's docs describe it (the "realism.tree_views" entry) and the brief
spelled out (file formats: truth/tree_views.csv, truth/tree_views/NNNNNN.png,
truth/fruits.csv); no C++ source was read to write it.  Per view, each fruit
whose centre lies more than its radius in front of the camera is projected to
a disk of integer offsets (du, dv), du^2 + dv^2 <= r^2, around its projected
centre; a disk point shows when the ids image's pixel nearest it (0 off the
image) holds the fruit's id, and the fruit is seen when at least 10 % of its
disk's points show (and at least one does).

usage: /usr/bin/python3 tree_views.py RUN

Prints one line per key with both values, then "tree_views: ok" (exit 0) or
"tree_views: FAIL ..." lines (exit 1).  Measures with no samples are null.
"""
import csv
import json
import math
import os
import sys

import cv2
import numpy as np

SEEN_SHARE = 0.1      # share of its disk a fruit must show to count as seen


def lround(x):
    """Round half away from zero, as C's lround (exact for doubles)."""
    t = math.trunc(x)
    if abs(x - t) >= 0.5:
        t += 1 if x > 0 else -1
    return int(t)


def nearest(a):
    """lround, element-wise, on an array of doubles."""
    t = np.trunc(a)
    return (t + np.where(np.abs(a - t) >= 0.5, np.sign(a), 0.0)).astype(np.int64)


def median(values):
    """The sorted values' element at rank round((n - 1) / 2), halves up; None if none."""
    v = sorted(values)
    return v[lround((len(v) - 1) / 2)] if v else None


def rotation(qx, qy, qz, qw):
    """The rotation matrix of the unit quaternion (x, y, z, w): world_from_camera."""
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def read_ids(path, width, height):
    """The view's 32-bit ids, id = R | G<<8 | B<<16 | A<<24 (cv2 gives B,G,R,A)."""
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None or img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] != 4:
        sys.exit("tree_views: FAIL %s is not an RGBA8 PNG" % path)
    if img.shape[:2] != (height, width):
        sys.exit("tree_views: FAIL %s is %dx%d, tree_views.csv says %dx%d"
                 % (path, img.shape[1], img.shape[0], width, height))
    b, g, r, a = (img[:, :, k].astype(np.uint32) for k in range(4))
    return r | (g << 8) | (b << 16) | (a << 24)


def disk_counts(ids, u0, v0, r, fid):
    """(points in the disk, points showing the fruit's id fid)."""
    h, w = ids.shape
    r2 = math.floor(r * r)               # du^2 + dv^2 <= r^2  <=>  <= floor(r^2)
    big = math.isqrt(r2)
    # Only points whose nearest pixel may be on the image can show (off it: id 0),
    # so look at the disk's box clipped (with a pixel of margin) to the image.
    du = np.arange(max(-big, math.floor(-1.0 - u0)), min(big, math.ceil(w - u0)) + 1)
    dv = np.arange(max(-big, math.floor(-1.0 - v0)), min(big, math.ceil(h - v0)) + 1)
    if fid != 0 and (du.size == 0 or dv.size == 0):
        return None, 0                     # nothing on the image: nothing shows
    half = np.array([math.isqrt(r2 - d * d) for d in range(-big, big + 1)], dtype=np.int64)
    total = int(np.sum(2 * half + 1))     # every point, on the image or off it
    DU, DV = np.meshgrid(du, dv, indexing="ij")
    inside = DU * DU + DV * DV <= r2
    col, row = nearest(u0 + DU), nearest(v0 + DV)
    on = inside & (col >= 0) & (col < w) & (row >= 0) & (row < h)
    shown = int(np.count_nonzero(ids[row[on], col[on]] == fid))
    if fid == 0:                           # literal rule: off-image points read 0 too
        shown += total - int(np.count_nonzero(on))
    return total, shown


def measure(run):
    with open(os.path.join(run, "truth", "tree_views.csv"), newline="") as f:
        views = list(csv.DictReader(f))
    with open(os.path.join(run, "truth", "fruits.csv"), newline="") as f:
        fruits = list(csv.DictReader(f))
    fid = [int(x["id"]) for x in fruits]
    ftree = [int(x["tree"]) for x in fruits]
    fpos = np.array([[float(x["x_m"]), float(x["y_m"]), float(x["z_m"])] for x in fruits]).reshape(-1, 3)
    frad = [float(x["radius_m"]) for x in fruits]

    # The views are the run's camera (camera/intrinsics.yaml): its lens, distortion included
    # (k1 k2 p1 p2 k3, OpenCV's order), through cv2.projectPoints.
    cam_yaml = {}
    for line in open(os.path.join(run, "camera", "intrinsics.yaml")):
        key, _, value = line.partition(":")
        cam_yaml[key.strip()] = value.split("#")[0].strip()
    w, h = int(cam_yaml["width"]), int(cam_yaml["height"])
    fx = float(cam_yaml["fx"])
    K = np.array([[fx, 0, float(cam_yaml["cx"])], [0, float(cam_yaml["fy"]), float(cam_yaml["cy"])], [0, 0, 1]])
    dist = np.array([float(x) for x in cam_yaml["distortion"].strip("[]").split(",")])

    seen_per_view = []        # (tree, set of fruit rows seen in the view)
    borderline = 0            # fruit where count >= 0.1*n and 10*count >= n disagree
    for v in views:
        t = np.array([float(v["tx"]), float(v["ty"]), float(v["tz"])])
        rot = rotation(*(float(v[k]) for k in ("qx", "qy", "qz", "qw")))
        ids = read_ids(os.path.join(run, "truth", "tree_views", "%06d.png" % int(v["view"])), w, h)
        cam = (fpos - t) @ rot               # rows of R^T (p - t): camera_from_world
        uv = cv2.projectPoints(cam.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), K, dist)[0].reshape(-1, 2) \
            if len(cam) else np.zeros((0, 2))
        seen = set()
        for i in range(len(fruits)):
            x, y, z = cam[i].tolist()
            if not z > frad[i]:
                continue
            r = fx * frad[i] / z
            total, shown = disk_counts(ids, uv[i, 0], uv[i, 1], r, fid[i])
            if shown > 0 and shown >= SEEN_SHARE * total:
                seen.add(i)
            if shown > 0 and (shown >= SEEN_SHARE * total) != (10 * shown >= total):
                borderline += 1
        seen_per_view.append((int(v["tree"]), seen))

    own = {}
    for i, tr in enumerate(ftree):
        own.setdefault(tr, set()).add(i)
    one_view, both_views = [], []
    for tr in sorted({tr for tr, _ in seen_per_view}):
        mine = own.get(tr)
        if not mine:                          # a viewed tree with no fruit: left out
            continue
        sets = [s & mine for vt, s in seen_per_view if vt == tr]
        one_view.append(median([len(s) / len(mine) for s in sets]))
        both_views.append(len(set().union(*sets)) / len(mine))
    counts = [len(s) for _, s in seen_per_view]
    out = {
        "views": len(views),
        "trees": len(one_view),
        "fruit_seen_median": median(counts),
        "fruit_seen_max": max(counts) if counts else None,
        "share_seen_one_view_median": median(one_view),
        "share_seen_both_views_median": median(both_views),
    }
    return out, borderline


def agree(mine, theirs):
    """Counts exactly (an integral real such as 272.0 equals 272); reals to 1e-9 rel / 1e-12 abs."""
    if mine is None or theirs is None:
        return mine is None and theirs is None
    if isinstance(theirs, bool) or not isinstance(theirs, (int, float)):
        return False
    if isinstance(mine, int):
        return float(theirs).is_integer() and int(theirs) == mine
    return abs(mine - theirs) <= max(1e-12, 1e-9 * abs(theirs))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: /usr/bin/python3 tree_views.py RUN")
    run = sys.argv[1]
    with open(os.path.join(run, "metrics.json")) as f:
        realism = json.load(f).get("realism") or {}
    if not os.path.exists(os.path.join(run, "truth", "tree_views.csv")):
        print("tree_views: no tree views")
        if "tree_views" in realism:
            print("tree_views: FAIL metrics.json has realism.tree_views but the run has no views")
            sys.exit(1)
        return
    theirs = realism.get("tree_views")
    if not isinstance(theirs, dict):
        print("tree_views: FAIL metrics.json has no realism.tree_views object")
        sys.exit(1)
    mine, borderline = measure(run)
    fails = []
    for key in list(mine) + [k for k in theirs if k not in mine]:
        a, b = mine.get(key, "(absent)"), theirs.get(key, "(absent)")
        print("%-30s mine %-22s metrics.json %s" % (key, json.dumps(a), json.dumps(b)))
        if key not in mine or key not in theirs or not agree(a, b):
            fails.append(key)
        elif isinstance(a, int) and isinstance(b, float):
            print("note: metrics.json writes the count %s as a real (%r)" % (key, b))
    if borderline:
        print("note: %d fruit sit exactly on the 10 %% line (0.1*n vs n/10 rounding)" % borderline)
    for key in fails:
        print("tree_views: FAIL %s: mine %s, metrics.json %s"
              % (key, json.dumps(mine.get(key)), json.dumps(theirs.get(key))))
    if fails:
        sys.exit(1)
    print("tree_views: ok")


if __name__ == "__main__":
    main()
