"""A cloud on the true surface, written outside Virtual Grove (numpy and OpenCV, from the
Recording's documented files alone): frame 0's true depth back-projected through
cv2.undistortPoints and its true pose, as binary little-endian PLY.

usage: python3 true_cloud.py RUN OUT_PLY"""
import os
import sys

import cv2
import numpy as np

sys.dont_write_bytecode = True  # nothing left in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_files import read_intrinsics, read_poses  # noqa: E402

run, out = sys.argv[1], sys.argv[2]
K, dist = read_intrinsics(run)
depth = cv2.imread(run + '/truth/depth/000000.png', cv2.IMREAD_UNCHANGED).astype(float) / 1000
ys, xs = np.nonzero(depth)
ray = cv2.undistortPoints(np.stack([xs, ys], axis=1).astype(np.float64).reshape(-1, 1, 2), K, dist).reshape(-1, 2)
z = depth[ys, xs]
R, t = read_poses(run + '/truth/camera_poses.tum')[0]
world = np.stack([ray[:, 0] * z, ray[:, 1] * z, z], axis=1) @ R.T + t
with open(out, 'wb') as f:
    f.write(b'ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\nproperty double y\n'
            b'property double z\nend_header\n' % len(world))
    f.write(world.astype('<f8').tobytes())
