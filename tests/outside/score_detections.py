#!/usr/bin/env python3
"""Score a run's fruit detections, written from docs/concepts.md alone.

An independent re-implementation of the rule in docs/concepts.md, section
"Scoring fruit detections" (file formats from docs/reference/recording.md); no
C++ source was read to write it. It scores each built-in detector in
RUN/detection/detections.csv and prints, as one JSON object, the counts summed
over the scored frames ("all" lighting), to hold against RUN/metrics.json's
detection section.

usage: python3 score_detections.py RUN [--every N]

The scored frames are every N-th frame from 0: N from --every, else
RUN/scenario.yaml's pipeline.detection.every_nth_frame, else 1.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import cv2
import numpy as np

DETECTORS = ("leaf_points", "shape", "colour")


def lround(x):
    """Round half away from zero, as C's lround (exact for doubles)."""
    t = math.trunc(x)
    if abs(x - t) >= 0.5:
        t += 1 if x > 0 else -1
    return int(t)


def read_intrinsics(path):
    k = {}
    for line in open(path):
        line = line.split("#", 1)[0]
        if ":" not in line:
            continue
        key, val = (s.strip() for s in line.split(":", 1))
        if key == "distortion":
            k[key] = [float(s) for s in val.strip("[]").replace(",", " ").split()]
        elif key in ("width", "height", "fx", "fy", "cx", "cy", "skew"):
            k[key] = float(val)
    return k


def read_poses(path):
    """Rows of 't tx ty tz qx qy qz qw' -> list of (R, t), world_from_camera."""
    poses = []
    for line in open(path):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        tx, ty, tz, qx, qy, qz, qw = map(float, f[1:8])
        n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
        x, y, z, w = qx / n, qy / n, qz / n, qw / n
        R = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        poses.append((R, np.array([tx, ty, tz])))
    return poses


def every_nth_from_scenario(run):
    """pipeline.detection.every_nth_frame from scenario.yaml (1 if absent)."""
    path = os.path.join(run, "scenario.yaml")
    if not os.path.exists(path):
        return 1
    stack = []  # (indent, key) of the enclosing mappings
    for line in open(path):
        body = line.split("#", 1)[0].rstrip()
        m = re.match(r"^(\s*)([A-Za-z_0-9]+):\s*(.*)$", body)
        if not m:
            continue
        indent, key, val = len(m.group(1)), m.group(2), m.group(3)
        while stack and stack[-1][0] >= indent:
            stack.pop()
        keys = [k for _, k in stack]
        if keys == ["pipeline", "detection"] and key == "every_nth_frame" and val:
            return int(val)
        if keys == ["pipeline"] and key == "detection" and val.startswith("{"):
            m2 = re.search(r"every_nth_frame:\s*(\d+)", val)
            if m2:
                return int(m2.group(1))
        if not val:
            stack.append((indent, key))
    return 1


def fruits_in_frame(fruits, pose, K, ids):
    """Steps 1-2: [(centre_uv, rho, visible, ripe)] of each fruit in view, in id order."""
    R, t = pose
    k1, k2, p1, p2, k3 = K["distortion"]
    h, w = ids.shape
    out = []
    for fid, centre, radius, ripe in fruits:
        c = R.T @ (centre - t)
        if c[2] <= 0 or c[2] <= radius:
            continue
        x, y = c[0] / c[2], c[1] / c[2]
        r2 = x * x + y * y
        k = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2
        xd = k * x + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
        yd = k * y + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
        u = K["fx"] * xd + K["skew"] * yd + K["cx"]
        v = K["fy"] * yd + K["cy"]
        rho = K["fx"] * radius / c[2]
        n = math.ceil(rho)
        disk = showing = 0
        for dv in range(-n, n + 1):
            for du in range(-n, n + 1):
                if du * du + dv * dv > rho * rho:
                    continue
                disk += 1
                px, py = lround(u + du), lround(v + dv)
                if 0 <= px < w and 0 <= py < h and ids[py, px] == fid:
                    showing += 1
        if showing == 0:
            continue
        out.append(((u, v), rho, showing >= 0.3 * disk, ripe))
    return out


def score_frame(inview, dets, cnt):
    """Steps 3-5 for one frame and one detector, added into cnt."""
    pairs = []
    for fi, ((u, v), rho, _, _) in enumerate(inview):
        for di, (du, dv) in enumerate(dets):
            d = math.hypot(du - u, dv - v)
            if d <= rho:
                pairs.append((d, fi, di))
    pairs.sort()
    fruit_taken, det_taken, near_hidden = set(), set(), set()
    for _, fi, di in pairs:
        visible, ripe = inview[fi][2], inview[fi][3]
        if not visible:
            near_hidden.add(di)
            continue
        if fi not in fruit_taken and di not in det_taken:
            fruit_taken.add(fi)
            det_taken.add(di)
            cnt["matched"] += 1
            cnt["ripe_matched" if ripe else "unripe_matched"] += 1
    for _, _, visible, ripe in inview:
        if visible:
            cnt["ripe_visible" if ripe else "unripe_visible"] += 1
    cnt["detections"] += len(dets)
    for di in range(len(dets)):
        if di not in det_taken:
            cnt["ignored" if di in near_hidden else "false_positives"] += 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--every", type=int, default=None)
    a = ap.parse_args()
    run = a.run
    every = a.every if a.every is not None else every_nth_from_scenario(run)

    K = read_intrinsics(os.path.join(run, "camera", "intrinsics.yaml"))
    poses = read_poses(os.path.join(run, "truth", "camera_poses.tum"))
    fruits = []
    with open(os.path.join(run, "truth", "fruits.csv")) as f:
        for r in csv.DictReader(f):
            fruits.append((int(r["id"]),
                           np.array([float(r["x_m"]), float(r["y_m"]), float(r["z_m"])]),
                           float(r["radius_m"]), int(r["ripe"]) != 0))
    fruits.sort(key=lambda fr: fr[0])

    dets = {d: {} for d in DETECTORS}  # detector -> frame -> [(u, v)] in file order
    with open(os.path.join(run, "detection", "detections.csv")) as f:
        for r in csv.DictReader(f):
            dets.setdefault(r["detector"], {}).setdefault(int(r["frame"]), []).append(
                (float(r["u_px"]), float(r["v_px"])))

    keys = ("detections", "matched", "ignored", "false_positives", "ripe_visible",
            "unripe_visible", "ripe_matched", "unripe_matched")
    counts = {d: dict.fromkeys(keys, 0) for d in dets}
    for frame in range(0, len(poses), every):
        png = cv2.imread(os.path.join(run, "truth", "ids", "%06d.png" % frame),
                         cv2.IMREAD_UNCHANGED)  # B, G, R, A
        if png is None:
            sys.exit("no truth/ids/%06d.png" % frame)
        p = png.astype(np.uint32)
        ids = p[:, :, 2] | (p[:, :, 1] << 8) | (p[:, :, 0] << 16) | (p[:, :, 3] << 24)
        inview = fruits_in_frame(fruits, poses[frame], K, ids)
        for d in dets:
            score_frame(inview, dets[d].get(frame, []), counts[d])
    json.dump(counts, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
