"""The grove at a glance: its truth/grove.glb from above at an angle, each class in its colour,
with the paths the sensors took: the still that the report's 3-D view shows before it loads,
and in print."""
import json
import os

import matplotlib.pyplot as plt
import numpy as np

from .common import save
from .vocabulary import ID_CLASSES

POINT_LIMIT = 60000  # vertices drawn in all; a grove of millions is subsampled evenly
CLASS_OF_MESH = {"ground": 1, "trunk": 2, "leaves": 3, "fruit_ripe": 4, "fruit_unripe": 4, "occluder": 5}
RIPE_COLOUR, UNRIPE_COLOUR = "#f28e2b", "#9acd32"


def glb_meshes(path, limit):
    """Each mesh's name, its vertex count and every step-th of its vertex positions (the world's
    frame: the file's root node turns it Y-up for viewers, its meshes are as the world has them),
    with step such that at most about `limit` are kept in all. The file is mapped, not read: a
    block's glb may hold millions of vertices."""
    data = np.memmap(path, dtype=np.uint8, mode="r")
    if len(data) < 20 or bytes(data[:4]) != b"glTF":
        return [], 1
    json_length = int(np.frombuffer(data[12:16].tobytes(), "<u4")[0])
    gltf = json.loads(data[20:20 + json_length].tobytes())
    binary_start = 20 + json_length + 8
    positions = []
    for mesh in gltf.get("meshes", []):
        for primitive in mesh.get("primitives", []):
            positions.append((mesh.get("name", ""), gltf["accessors"][primitive["attributes"]["POSITION"]]))
    total = sum(a["count"] for _, a in positions)
    step = max(1, -(-total // limit))
    meshes = []
    for name, accessor in positions:
        view = gltf["bufferViews"][accessor["bufferView"]]
        start = binary_start + view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        stride = view.get("byteStride", 12)
        count = accessor["count"]
        rows = np.lib.stride_tricks.as_strided(data[start:start + stride * (count - 1) + 12], (count, 12), (stride, 1))
        meshes.append((name, count, rows[::step].copy().view("<f4").reshape(-1, 3).astype(float)))
    return meshes, step


def read_path(path):
    if not os.path.exists(path):
        return None
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    return np.array([[float(v) for v in r[1:4]] for r in rows]) if rows else None


def overview_figure(folder, out_dir, scenario):
    glb = os.path.join(folder, "truth", "grove.glb")
    if not os.path.exists(glb):
        return
    meshes, step = glb_meshes(glb, POINT_LIMIT)
    if not sum(count for _, count, _ in meshes):
        return
    fig = plt.figure(figsize=(8.0, 5.0))
    ax = fig.add_subplot(projection="3d")
    everything = []
    counts = {}
    order = {1: 0, 2: 1, 5: 2, 3: 3, 4: 4}  # the ground first, the fruit last: drawn over the leaves
    meshes.sort(key=lambda m: order.get(CLASS_OF_MESH.get(m[0].split("/")[-1], 0), 5))
    for name, count, shown in meshes:
        part = name.split("/")[-1]
        cls = CLASS_OF_MESH.get(part, 0)
        colour = RIPE_COLOUR if part == "fruit_ripe" else UNRIPE_COLOUR if part == "fruit_unripe" else \
            ID_CLASSES.get(cls, ("", "#888888"))[1]
        counts[part] = counts.get(part, 0) + count
        size = 6.0 if cls == 4 else 1.5 if cls == 1 else 0.8
        ax.scatter(shown[:, 0], shown[:, 1], shown[:, 2], s=size, c=colour, depthshade=False, linewidths=0,
                   alpha=0.35 if cls == 1 else 0.6 if cls == 3 else 1.0)
        everything.append(shown)
    paths = []
    for file, label, colour in (("camera_poses.tum", "camera (true)", "#e6194b"),
                                ("vehicle_path.tum", "vehicle (rear axle)", "#000000"),
                                ("ladar_poses.tum", "LADAR", "#4363d8"),
                                ("arm_camera_path.tum", "arm camera", "#e6194b")):
        p = read_path(os.path.join(folder, "truth", file))
        if p is not None and len(p) > 1:
            ax.plot(p[:, 0], p[:, 1], p[:, 2], color=colour, lw=1.2, label=label)
            everything.append(p)
            paths.append(label)
    xyz = np.vstack(everything)
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    ax.set_box_aspect(np.maximum(hi - lo, 1e-3))
    ax.view_init(elev=28, azim=-60)
    ax.set_xlabel("x east (m)", fontsize=7)
    ax.set_ylabel("y north (m)", fontsize=7)
    ax.set_zlabel("z up (m)", fontsize=7)
    ax.tick_params(labelsize=6)
    if paths:
        ax.legend(fontsize=7, loc="upper left", frameon=False)
    fig.suptitle("the grove (truth/grove.glb) and the sensors' paths", fontsize=9)
    fig.tight_layout()
    drawn = ", ".join(f"{part.replace('_', ' ')} {n}" for part, n in counts.items())
    save(fig, out_dir, "grove_overview",
         f"The grove as truth/grove.glb holds it, from the south-east and 28° above, at equal aspect: every "
         f"{'' if step == 1 else f'{step}th '}vertex of each mesh, coloured by class (vertices: {drawn}), with the "
         f"true paths of the sensors ({', '.join(paths) if paths else 'none in this folder'}); the still the report's "
         "3-D view shows before it loads and in print.")
