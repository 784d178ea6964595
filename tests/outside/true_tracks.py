"""Tracks that follow still world points exactly, written outside Virtual Grove (numpy and OpenCV,
from the Recording's documented files alone): frame 0's true depth back-projected through
cv2.undistortPoints and the true pose, each point projected into every frame by cv2.projectPoints.
A track starts on the grid of every 4th pixel, at the depth of the front-most surface within a
pixel (eval/tracking_score.h's definition of a feature's truth).

usage: python3 true_tracks.py RUN OUT_CSV [SHIFT_PX]

SHIFT_PX (default 0) is added to u in every frame after the first."""
import os
import sys

import cv2
import numpy as np

sys.dont_write_bytecode = True  # nothing left in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_files import read_intrinsics, read_poses  # noqa: E402

run = sys.argv[1]
K, dist = read_intrinsics(run)
poses = read_poses(run + '/truth/camera_poses.tum')
depth = cv2.imread(run + '/truth/depth/000000.png', cv2.IMREAD_UNCHANGED).astype(float) / 1000
b, g, r, a = (c.astype(np.uint32) for c in cv2.split(cv2.imread(run + '/truth/ids/000000.png', cv2.IMREAD_UNCHANGED)))
cls = ((r | (g << 8) | (b << 16) | (a << 24)) >> 28) & 0xF
# a grid of pixels, each at the depth of the surface nearest the camera among its 3 x 3 neighbours
# (the scorer's definition of a track's start: the front-most surface within a pixel, the first
# found of equals in row-major order), kept where that surface is still (ground, trunk, leaf, fruit,
# branch: not the swaying occluders)
h, w = depth.shape
grid = np.stack(np.meshgrid(np.arange(w), np.arange(h)), -1).reshape(-1, 1, 2).astype(np.float64)
rays = cv2.undistortPoints(grid, K, dist).reshape(h, w, 2)
distance = depth * np.sqrt(rays[..., 0] ** 2 + rays[..., 1] ** 2 + 1)
distance[depth == 0] = np.inf
ys, xs = np.mgrid[8:h - 8:4, 8:w - 8:4]
ys, xs = ys.ravel(), xs.ravel()
best_y, best_x, best_d = ys.copy(), xs.copy(), np.full(len(ys), np.inf)
for dv in (-1, 0, 1):
    for du in (-1, 0, 1):
        d = distance[ys + dv, xs + du]
        better = d < best_d
        best_y, best_x, best_d = np.where(better, ys + dv, best_y), np.where(better, xs + du, best_x), np.minimum(d, best_d)
front_cls = cls[best_y, best_x]
keep = np.isfinite(best_d) & (((front_cls >= 1) & (front_cls <= 4)) | (front_cls == 6))
xs, ys = xs[keep], ys[keep]
ray = cv2.undistortPoints(np.stack([xs, ys], 1).astype(np.float64).reshape(-1, 1, 2), K, dist).reshape(-1, 2)
z = depth[best_y[keep], best_x[keep]]
R0, t0 = poses[0]
world = np.stack([ray[:, 0] * z, ray[:, 1] * z, z], 1) @ R0.T + t0
shift = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
with open(sys.argv[2], 'w') as f:
    f.write('track,frame,u,v\n')
    for frame, (R, t) in enumerate(poses):
        rvec, _ = cv2.Rodrigues(R.T)
        uv, _ = cv2.projectPoints(world, rvec, -R.T @ t, K, dist)
        for n, (u, v) in enumerate(uv.reshape(-1, 2)):
            f.write(f'{n},{frame},{u + (shift if frame else 0):.4f},{v:.4f}\n')
print(f'true_tracks: {len(world)} still points through {len(poses)} frames')
