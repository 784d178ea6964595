"""A run folder's camera files as the Recording documents them (docs/reference/recording.md),
read with numpy alone, for the outside writers beside this file: camera/intrinsics.yaml as an
OpenCV camera matrix and distortion, a TUM file's poses as (R, t) world_from_camera."""
import numpy as np


def read_intrinsics(run):
    k = {}
    for line in open(run + '/camera/intrinsics.yaml'):
        key, _, value = line.partition(':')
        k[key.strip()] = value.split('#')[0].strip()
    K = np.array([[float(k['fx']), 0, float(k['cx'])], [0, float(k['fy']), float(k['cy'])], [0, 0, 1]])
    return K, np.array([float(v) for v in k['distortion'].strip('[]').split(',')])


def read_poses(path):
    poses = []
    for row in open(path):
        if row.startswith('#') or not row.strip():
            continue
        v = [float(x) for x in row.split()]
        qx, qy, qz, qw = v[4:8]
        R = np.array([[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
                      [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
                      [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])
        poses.append((R, np.array(v[1:4])))
    return poses
