#!/usr/bin/env python3
"""Independent checker for the folders `grove export` writes.

    python3 tests/outside/check_export.py FORMAT RUN_DIR EXPORT_DIR [--poses reported|true] [--leaves]

FORMAT is one of coco, yolo, yolo-seg, colmap, nerfstudio, kitti.  Every check
compares the export against the run folder's own files (camera/, truth/,
ladar/), read here.  This file was written from the formats' public
documentation and reference code only, not from the exporter's source:

  COCO RLE      pycocotools common/maskApi.c (rleEncode/rleDecode, rleToString /
                rleFrString) and PythonAPI/pycocotools/mask.py: the mask is
                flattened in column-major (Fortran) order, counts alternate
                0-run, 1-run, ... starting with zeros; the string stores each
                count (minus the count two places before, from the 4th on) in
                5-bit groups, low group first, +48, bit 0x20 = more groups
                follow, bit 0x10 of the last group = sign.
  COCO bbox     maskApi.c rleToBbox and mask.py ("bbox=[0 0 1 1] encloses first
                pixel"): [x_min, y_min, x_max - x_min + 1, y_max - y_min + 1],
                x, y being the top-left corner of the top-left pixel.
  COLMAP        doc/format.rst: images.txt holds the world-to-camera
                projection (QW QX QY QZ Hamilton, T), centre = -R^T T;
                doc/database.rst: the upper-left image corner is (0, 0), the
                centre of the upper-left pixel (0.5, 0.5), so cx = cx_opencv+0.5;
                camera models OPENCV (fx fy cx cy k1 k2 p1 p2) and FULL_OPENCV
                (... k3 k4 k5 k6, rational radial term).
  nerfstudio    docs "Data conventions": camera +X right, +Y up, +Z back
                (OpenGL), transform_matrix is camera-to-world; cameras.py
                get_image_coords(pixel_offset=0.5) and (x - cx) / fx: pixel
                (i, j) is sampled at (j + 0.5, i + 0.5), so cx = cx_opencv+0.5;
                depth_unit_scale_factor defaults to 1e-3 (16-bit PNG in mm).
  SemanticKITTI semantic-kitti-api: .bin = float32 x y z remission, .label =
                uint32 (label & 0xFFFF semantic, label >> 16 instance),
                poses.txt 12 numbers per line (3x4 row-major) that loaders turn
                into Tr^-1 * P * Tr with Tr from calib.txt.
  Ultralytics   YOLO txt: `class cx cy w h` / `class x1 y1 ...` normalised to
                [0, 1]; an image without objects needs no label file; its
                polygon2mask de-normalises the vertices, makes them int32 and
                calls cv2.fillPoly (here they are rounded to the nearest pixel
                rather than truncated, so 6-digit printing cannot shift them).

On success one line `check_export FORMAT: ok (...)` goes to stdout (exit 0);
on the first mismatch `check_export FORMAT: FAIL: ...` goes to stderr (exit 1).
"""

import argparse
import collections
import json
import math
import os
import re
import sys

try:
    import numpy as np
    import cv2
except ImportError:  # a pyenv python without the distribution's packages
    sys.path.append("/usr/lib/python3/dist-packages")
    import numpy as np
    import cv2

FORMATS = ("coco", "yolo", "yolo-seg", "colmap", "nerfstudio", "kitti")

# id scheme: class * 2^28 + tree * 2^16 + instance
CLS_NOTHING, CLS_GROUND, CLS_TRUNK, CLS_LEAF, CLS_FRUIT, CLS_OCCLUDER, CLS_BRANCH = range(7)
COCO_CATS = {1: "ripe_fruit", 2: "unripe_fruit", 3: "trunk", 4: "leaf", 5: "occluder"}
YOLO_NAMES = ["ripe_fruit", "unripe_fruit", "trunk", "leaf", "occluder"]

# OpenCV camera (x right, y down, z forward) <-> nerfstudio/OpenGL camera
# (x right, y up, z back): flip the y and z axes.
FLIP_YZ = np.diag([1.0, -1.0, -1.0, 1.0])


class Fail(Exception):
    pass


def fail(msg):
    raise Fail(msg)


def id_class(i):
    return (int(i) >> 28) & 0xF


def id_tree(i):
    return (int(i) >> 16) & 0xFFF


# --------------------------------------------------------------------------
# small readers
# --------------------------------------------------------------------------

def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def read_png(path, what):
    if not os.path.isfile(path):
        fail(f"missing {what} {path}")
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None:
        fail(f"cannot decode {what} {path}")
    return img


def quat_to_R(qx, qy, qz, qw):
    """Hamilton quaternion -> rotation matrix (normalised first)."""
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    if n == 0.0:
        fail("zero quaternion")
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def read_tum(path):
    """Rows `t tx ty tz qx qy qz qw` -> list of (t, 4x4 world_from_x)."""
    if not os.path.isfile(path):
        fail(f"missing {path}")
    out = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            v = s.split()
            if len(v) < 8:
                fail(f"{path}:{n}: expected 8 numbers")
            t, tx, ty, tz, qx, qy, qz, qw = (float(x) for x in v[:8])
            T = np.eye(4)
            T[:3, :3] = quat_to_R(qx, qy, qz, qw)
            T[:3, 3] = (tx, ty, tz)
            out.append((t, T))
    return out


def strip_comment(s):
    return s.split("#", 1)[0].strip()


def read_intrinsics(path):
    if not os.path.isfile(path):
        fail(f"missing {path}")
    vals = {}
    with open(path) as f:
        for line in f:
            s = strip_comment(line)
            m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:\s*(.*)$", s)
            if not m:
                continue
            vals[m.group(1)] = m.group(2).strip()
    try:
        K = {k: float(vals[k]) for k in ("fx", "fy", "cx", "cy")}
        K["width"] = int(float(vals["width"]))
        K["height"] = int(float(vals["height"]))
        K["skew"] = float(vals.get("skew", "0"))
        d = vals.get("distortion", "[]").strip().strip("[]")
        dist = [float(x) for x in d.replace(",", " ").split()] if d else []
    except (KeyError, ValueError) as e:
        fail(f"{path}: cannot read intrinsics ({e})")
    dist = (dist + [0.0] * 5)[:5]
    K["k1"], K["k2"], K["p1"], K["p2"], K["k3"] = dist
    return K


def load_yaml_loose(path):
    """yaml.safe_load when python3-yaml is there, else None."""
    try:
        import yaml
    except ImportError:
        return None
    with open(path) as f:
        return yaml.safe_load(f)


def ladar_max_range(run_dir):
    path = os.path.join(run_dir, "scenario.yaml")
    if not os.path.isfile(path):
        fail(f"missing {path}")
    doc = None
    try:
        doc = load_yaml_loose(path)
    except Exception:
        doc = None
    if isinstance(doc, dict):
        try:
            return float(doc["sensors"]["ladar"]["max_range_m"])
        except (KeyError, TypeError, ValueError):
            pass
    # tolerant line scan: sensors: -> ladar: -> max_range_m:
    stack = []
    with open(path) as f:
        for line in f:
            s = strip_comment(line)
            if not s:
                continue
            ind = len(line) - len(line.lstrip(" "))
            while stack and stack[-1][0] >= ind:
                stack.pop()
            m = re.match(r"^([A-Za-z_0-9]+)\s*:\s*(.*)$", s)
            if not m:
                continue
            key, val = m.group(1), m.group(2)
            names = [k for _, k in stack]
            if key == "max_range_m" and names[-2:] == ["sensors", "ladar"]:
                return float(val)
            if val == "":
                stack.append((ind, key))
    fail(f"{path}: no sensors: ladar: max_range_m:")


def read_csv_table(path):
    if not os.path.isfile(path):
        fail(f"missing {path}")
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, dtype=np.float64, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    if data.shape[1] != len(header):
        fail(f"{path}: {data.shape[1]} columns but header has {len(header)}")
    return header, data


def col(header, data, name, path):
    if name not in header:
        fail(f"{path}: no column {name}")
    return data[:, header.index(name)]


# --------------------------------------------------------------------------
# the run folder
# --------------------------------------------------------------------------

class Run:
    def __init__(self, d):
        self.dir = d
        cam = os.path.join(d, "camera")
        if not os.path.isdir(cam):
            fail(f"missing {cam}")
        frames = sorted(int(n[:6]) for n in os.listdir(cam) if re.fullmatch(r"\d{6}\.png", n))
        if not frames:
            fail(f"no frames in {cam}")
        if frames != list(range(len(frames))):
            fail(f"{cam}: frames are not 000000..{len(frames) - 1:06d}")
        self.frames = frames
        self.K = read_intrinsics(os.path.join(cam, "intrinsics.yaml"))
        self._fruits = None
        self._poses = {}

    def path(self, *p):
        return os.path.join(self.dir, *p)

    def frame_png(self, k):
        return self.path("camera", f"{k:06d}.png")

    def poses(self, which):
        if which not in self._poses:
            p = self.path("camera", "poses.tum") if which == "reported" else self.path("truth", "camera_poses.tum")
            rows = read_tum(p)
            if len(rows) < len(self.frames):
                fail(f"{p}: {len(rows)} poses for {len(self.frames)} frames")
            self._poses[which] = rows
        return self._poses[which]

    def ids(self, k):
        img = read_png(self.path("truth", "ids", f"{k:06d}.png"), "truth ids")
        if img.ndim != 3 or img.shape[2] != 4 or img.dtype != np.uint8:
            fail(f"truth/ids/{k:06d}.png is not RGBA8")
        # cv2 gives B G R A; the id is little-endian R G B A
        b, g, r, a = (img[..., i].astype(np.uint32) for i in range(4))
        return r | (g << 8) | (b << 16) | (a << 24)

    def depth(self, k):
        d = read_png(self.path("truth", "depth", f"{k:06d}.png"), "truth depth")
        if d.dtype != np.uint16 or d.ndim != 2:
            fail(f"truth/depth/{k:06d}.png is not 16-bit single channel")
        return d

    def fruits(self):
        if self._fruits is None:
            p = self.path("truth", "fruits.csv")
            h, data = read_csv_table(p)
            ids = col(h, data, "id", p).astype(np.int64)
            tree = col(h, data, "tree", p)
            xyz = np.stack([col(h, data, c, p) for c in ("x_m", "y_m", "z_m")], 1)
            ripe = col(h, data, "ripe", p)
            self._fruits = {int(i): (int(t), xyz[n], int(r)) for n, (i, t, r) in enumerate(zip(ids, tree, ripe))}
        return self._fruits

    def category(self, gid):
        """COCO category id of an instance id."""
        c = id_class(gid)
        if c == CLS_FRUIT:
            f = self.fruits().get(int(gid))
            if f is None:
                fail(f"fruit id {gid} is not in truth/fruits.csv")
            return 1 if f[2] else 2
        return {CLS_TRUNK: 3, CLS_LEAF: 4, CLS_OCCLUDER: 5}[c]


class Instances:
    """The instances of one frame's truth ids, pixels in column-major order; an occluder's
    stem and leaves are one object, its id the stem's (instance bits 0).

    For instance n: ids[n] its 32-bit id, pix(n) its pixels as column-major
    indices (col * H + row) in increasing order, area[n], rmin/rmax/cmin/cmax.
    """

    def __init__(self, ids_img, leaves, frame):
        H, W = ids_img.shape
        self.H, self.W = H, W
        flat = ids_img.T.reshape(-1)  # column-major
        # One object per occluder: its stem and leaves (instances 0, 1, ...) under the stem's id;
        # one per tree's wood: its branches under its trunk's id (class 2, instance 1).
        flat = np.where((flat >> 28) == CLS_OCCLUDER, flat & np.uint32(0xFFFF0000), flat)
        wood = (flat & np.uint32(0x0FFF0000)) | np.uint32((CLS_TRUNK << 28) | 1)
        flat = np.where((flat >> 28) == CLS_BRANCH, wood, flat)
        order = np.argsort(flat, kind="stable")
        sv = flat[order]
        uniq, start, cnt = np.unique(sv, return_index=True, return_counts=True)
        cls = uniq >> 28
        if np.any(cls > CLS_OCCLUDER):
            bad = int(uniq[cls > CLS_OCCLUDER][0])
            fail(f"truth/ids/{frame:06d}.png: id {bad} has unknown class {bad >> 28}")
        keep = (cls == CLS_TRUNK) | (cls == CLS_FRUIT) | (cls == CLS_OCCLUDER)
        if leaves:
            keep |= cls == CLS_LEAF
        rows = (order % H).astype(np.int64)
        cols = (order // H).astype(np.int64)
        if len(start):
            rmin = np.minimum.reduceat(rows, start)
            rmax = np.maximum.reduceat(rows, start)
            cmin = np.minimum.reduceat(cols, start)
            cmax = np.maximum.reduceat(cols, start)
        else:
            rmin = rmax = cmin = cmax = np.zeros(0, np.int64)
        self._order = order
        self._all_start = start
        self._all_cnt = cnt
        sel = np.nonzero(keep)[0]
        self.sel = sel
        self.ids = uniq[sel].astype(np.int64)
        self.start = start[sel]
        self.area = cnt[sel].astype(np.int64)
        self.rmin, self.rmax = rmin[sel], rmax[sel]
        self.cmin, self.cmax = cmin[sel], cmax[sel]
        self.index = {int(g): n for n, g in enumerate(self.ids)}

    def __len__(self):
        return len(self.ids)

    def pix(self, n):
        s = self.start[n]
        return self._order[s:s + self.area[n]]

    def depth_medians(self, depth_img):
        """Per kept instance: (lower middle, upper middle) of its nonzero depths, or None."""
        dflat = depth_img.T.reshape(-1)
        n_all = len(self._all_cnt)
        grp = np.repeat(np.arange(n_all), self._all_cnt)
        dv = dflat[self._order]
        nz = dv > 0
        g, d = grp[nz], dv[nz]
        o = np.lexsort((d, g))
        d_sorted = d[o]
        cnt = np.bincount(g, minlength=n_all)
        first = np.cumsum(cnt) - cnt
        out = []
        for a in self.sel:
            c = cnt[a]
            if c == 0:
                out.append(None)
            else:
                out.append((int(d_sorted[first[a] + (c - 1) // 2]), int(d_sorted[first[a] + c // 2])))
        return out

    def mask_window(self, n, pad=0):
        """(mask, r0, c0) of instance n within its box grown by pad."""
        r0 = max(int(self.rmin[n]) - pad, 0)
        c0 = max(int(self.cmin[n]) - pad, 0)
        r1 = min(int(self.rmax[n]) + pad, self.H - 1)
        c1 = min(int(self.cmax[n]) + pad, self.W - 1)
        m = np.zeros((r1 - r0 + 1, c1 - c0 + 1), np.uint8)
        p = self.pix(n)
        m[(p % self.H) - r0, (p // self.H) - c0] = 1
        return m, r0, c0


# --------------------------------------------------------------------------
# COCO compressed RLE (decoder written from maskApi.c's rleFrString)
# --------------------------------------------------------------------------

def coco_rle_counts(s):
    """Compressed COCO RLE string -> counts (int64 array)."""
    if isinstance(s, str):
        b = s.encode("ascii")
    else:
        b = bytes(s)
    if not b:
        return np.zeros(0, np.int64)
    c = np.frombuffer(b, np.uint8).astype(np.int64) - 48
    if np.any(c < 0) or np.any(c > 63):
        fail("RLE string has characters outside '0'..'o'")
    more = (c & 0x20) != 0
    if more[-1]:
        fail("RLE string ends inside a number")
    ends = np.nonzero(~more)[0]           # last char of each number
    starts = np.concatenate([[0], ends[:-1] + 1])
    num = np.repeat(np.arange(len(ends)), ends - starts + 1)
    k = np.arange(len(c)) - starts[num]   # 5-bit group index within the number
    if np.any(k > 12):
        fail("RLE number longer than 13 characters")
    x = np.zeros(len(ends), np.int64)
    np.add.at(x, num, (c & 0x1F) << (5 * k))
    neg = (c[ends] & 0x10) != 0           # sign bit of the last group
    x[neg] -= np.left_shift(np.int64(1), 5 * (ends[neg] - starts[neg] + 1))
    # counts[i] = x[i] + counts[i-2] for i > 2
    cnts = x.copy()
    if len(x) > 3:
        cnts[3::2] = np.cumsum(x[1::2])[1:]        # odd chain from counts[1]
    if len(x) > 4:
        cnts[4::2] = np.cumsum(x[2::2])[1:]        # even chain from counts[2]
    return cnts


def rle_foreground(cnts, total):
    """Counts -> sorted flat (column-major) indices of the ones."""
    if np.any(cnts < 0):
        fail("RLE has a negative count")
    if int(cnts.sum()) != total:
        fail(f"RLE counts sum to {int(cnts.sum())}, not h*w = {total}")
    ends = np.cumsum(cnts)
    lens = cnts[1::2]
    st = (ends - cnts)[1::2]
    keep = lens > 0
    lens, st = lens[keep], st[keep]
    tot = int(lens.sum())
    if tot == 0:
        return np.zeros(0, np.int64)
    off = np.cumsum(lens) - lens
    return np.arange(tot, dtype=np.int64) - np.repeat(off, lens) + np.repeat(st, lens)


# --------------------------------------------------------------------------
# shared export checks
# --------------------------------------------------------------------------

def check_images_copy(run, exp, byte_identical):
    d = os.path.join(exp, "images")
    if not os.path.isdir(d):
        fail(f"missing {d}")
    names = sorted(n for n in os.listdir(d) if n.lower().endswith(".png"))
    want = [f"{k:06d}.png" for k in run.frames]
    if names != want:
        extra = sorted(set(names) - set(want))
        missing = sorted(set(want) - set(names))
        fail(f"{d}: missing {missing[:3]} extra {extra[:3]}")
    for k in run.frames:
        a = os.path.join(d, f"{k:06d}.png")
        if byte_identical:
            if read_bytes(a) != read_bytes(run.frame_png(k)):
                fail(f"images/{k:06d}.png is not a byte-identical copy of camera/{k:06d}.png")
        else:
            x = read_png(a, "exported image")
            y = read_png(run.frame_png(k), "camera frame")
            if x.shape != y.shape or x.dtype != y.dtype or not np.array_equal(x, y):
                fail(f"images/{k:06d}.png differs from camera/{k:06d}.png")
    return len(want)


def near(a, b, tol):
    return a is not None and b is not None and abs(float(a) - float(b)) <= tol


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


# --------------------------------------------------------------------------
# coco
# --------------------------------------------------------------------------

def check_coco(run, exp, args):
    p = os.path.join(exp, "annotations.json")
    if not os.path.isfile(p):
        fail(f"missing {p}")
    with open(p) as f:
        doc = json.load(f)
    for key in ("images", "categories", "annotations"):
        if not isinstance(doc.get(key), list):
            fail(f"annotations.json: no `{key}` list")
    readme = os.path.join(exp, "README.txt")
    if not os.path.isfile(readme) or os.path.getsize(readme) == 0:
        fail(f"missing or empty {readme}")

    cats = {}
    for c in doc["categories"]:
        cats[c.get("id")] = c.get("name")
    if cats != COCO_CATS:
        fail(f"annotations.json: categories {cats} != {COCO_CATS}")

    n_img = check_images_copy(run, exp, byte_identical=True)
    H, W = run.K["height"], run.K["width"]
    rep = run.poses("reported")
    true = run.poses("true")

    images = {}
    for im in doc["images"]:
        iid = im.get("id")
        if iid in images:
            fail(f"annotations.json: image id {iid} twice")
        images[iid] = im
    if len(images) != len(run.frames):
        fail(f"annotations.json: {len(images)} images for {len(run.frames)} frames")
    for k in run.frames:
        im = images.get(k + 1)
        if im is None:
            fail(f"annotations.json: no image with id {k + 1} (frame {k})")
        if im.get("file_name") != f"{k:06d}.png":
            fail(f"image {k + 1}: file_name {im.get('file_name')!r}, want {k:06d}.png")
        if im.get("frame") != k:
            fail(f"image {k + 1}: frame {im.get('frame')!r}, want {k}")
        if im.get("width") != W or im.get("height") != H:
            fail(f"image {k + 1}: size {im.get('width')}x{im.get('height')}, want {W}x{H}")
        t = im.get("t_s")
        if not is_number(t) or not (near(t, rep[k][0], 1e-6) or near(t, true[k][0], 1e-6)):
            fail(f"image {k + 1}: t_s {t!r}, want {rep[k][0]}")

    by_img = collections.defaultdict(list)
    ann_ids = set()
    for a in doc["annotations"]:
        aid = a.get("id")
        if aid in ann_ids:
            fail(f"annotation id {aid} twice")
        ann_ids.add(aid)
        if a.get("image_id") not in images:
            fail(f"annotation {aid}: image_id {a.get('image_id')!r} is no image")
        by_img[a["image_id"]].append(a)

    n_ann = 0
    for k in run.frames:
        ids_img = run.ids(k)
        if ids_img.shape != (H, W):
            fail(f"truth/ids/{k:06d}.png is {ids_img.shape[1]}x{ids_img.shape[0]}, want {W}x{H}")
        inst = Instances(ids_img, args.leaves, k)
        med = inst.depth_medians(run.depth(k))
        cam_c = true[k][1][:3, 3]
        anns = by_img.get(k + 1, [])
        seen = set()
        for a in anns:
            aid = a.get("id")
            gid = a.get("grove_id")
            where = f"frame {k}, annotation {aid}, grove_id {gid}"
            if not isinstance(gid, int) or gid not in inst.index:
                cls = id_class(gid) if isinstance(gid, int) else None
                fail(f"{where}: no such instance in truth/ids/{k:06d}.png (class {cls}; extra annotation)")
            if gid in seen:
                fail(f"{where}: instance annotated twice")
            seen.add(gid)
            n = inst.index[gid]
            cls = id_class(gid)
            seg = a.get("segmentation")
            if not isinstance(seg, dict) or not isinstance(seg.get("counts"), str):
                fail(f"{where}: segmentation is not compressed RLE {{size, counts: str}}")
            if list(seg.get("size", [])) != [H, W]:
                fail(f"{where}: segmentation size {seg.get('size')}, want [{H}, {W}]")
            fg = rle_foreground(coco_rle_counts(seg["counts"]), H * W)
            truth_pix = inst.pix(n)
            if not np.array_equal(fg, truth_pix):
                a_set, b_set = set(fg.tolist()), set(truth_pix.tolist())
                diff = sorted(a_set ^ b_set)[0]
                fail(f"{where}: decoded mask differs from truth/ids == id at pixel (x={diff // H}, y={diff % H}); "
                     f"{len(a_set - b_set)} extra, {len(b_set - a_set)} missing pixels")
            if a.get("area") != int(inst.area[n]):
                fail(f"{where}: area {a.get('area')!r}, want {int(inst.area[n])}")
            want_box = [int(inst.cmin[n]), int(inst.rmin[n]),
                        int(inst.cmax[n] - inst.cmin[n] + 1), int(inst.rmax[n] - inst.rmin[n] + 1)]
            box = a.get("bbox")
            if (not isinstance(box, list) or len(box) != 4 or not all(is_number(v) for v in box)
                    or any(abs(float(u) - v) > 1e-9 for u, v in zip(box, want_box))):
                fail(f"{where}: bbox {box}, want {want_box}")
            if a.get("iscrowd") != 0:
                fail(f"{where}: iscrowd {a.get('iscrowd')!r}")
            cat = run.category(gid)
            if a.get("category_id") != cat:
                fail(f"{where}: category_id {a.get('category_id')!r}, want {cat}")
            tr = id_tree(gid)
            if a.get("tree") != tr and not (cls == CLS_OCCLUDER and a.get("tree") is None):
                fail(f"{where}: tree {a.get('tree')!r}, want {tr}")
            dm = a.get("depth_m")
            if med[n] is None:
                if dm is not None:
                    fail(f"{where}: depth_m {dm!r}, want null (no depth under the mask)")
            else:
                lo, hi = med[n][0] / 1000.0, med[n][1] / 1000.0
                if not is_number(dm) or not (lo - 1e-3 - 1e-9 <= dm <= hi + 1e-3 + 1e-9):
                    fail(f"{where}: depth_m {dm!r}, want median {(lo + hi) / 2:.4f} m (+-1 mm)")
            vf = a.get("visible_fraction")
            cd = a.get("center_distance_m")
            if cls == CLS_FRUIT:
                if not is_number(vf) or not (0.0 < vf <= 1.0):
                    fail(f"{where}: visible_fraction {vf!r}, want a number in (0, 1]")
                want = float(np.linalg.norm(run.fruits()[gid][1] - cam_c))
                if not is_number(cd) or abs(cd - want) > 1e-6:
                    fail(f"{where}: center_distance_m {cd!r}, want {want:.9f}")
            else:
                if vf is not None:
                    fail(f"{where}: visible_fraction {vf!r}, want null for a non-fruit")
                if cd is not None:
                    fail(f"{where}: center_distance_m {cd!r}, want null for a non-fruit")
            n_ann += 1
        if len(seen) != len(inst):
            missing = [int(g) for g in inst.ids if int(g) not in seen]
            g = missing[0]
            fail(f"frame {k}: instance {g} (class {id_class(g)}, tree {id_tree(g)}, "
                 f"{int(inst.area[inst.index[g]])} px) has no annotation ({len(missing)} missing)")
    return f"{n_img} images, {n_ann} annotations"


# --------------------------------------------------------------------------
# yolo / yolo-seg
# --------------------------------------------------------------------------

def parse_names(v):
    if isinstance(v, dict):
        try:
            return [v[i] for i in sorted(v, key=int)] if all(str(i).isdigit() for i in v) else None
        except Exception:
            return None
    if isinstance(v, list):
        return v
    return None


def read_data_yaml(path):
    """-> dict with path, train, val, names (list); tolerant without PyYAML."""
    doc = None
    try:
        doc = load_yaml_loose(path)
    except Exception as e:
        fail(f"{path}: not YAML ({e})")
    if isinstance(doc, dict):
        doc = dict(doc)
        doc["names"] = parse_names(doc.get("names"))
        return doc
    # fallback line scan
    doc, names, in_names = {}, None, False
    with open(path) as f:
        for line in f:
            s = strip_comment(line)
            if not s:
                continue
            indented = line[:1] in (" ", "\t")
            if in_names and indented:
                m = re.match(r"^(\d+)\s*:\s*(.+)$", s)
                if m:
                    names[int(m.group(1))] = m.group(2).strip("'\" ")
                elif s.startswith("-"):
                    names[len(names)] = s[1:].strip().strip("'\"")
                continue
            in_names = False
            m = re.match(r"^([A-Za-z_]+)\s*:\s*(.*)$", s)
            if not m:
                continue
            key, val = m.group(1), m.group(2).strip()
            if key == "names":
                if val.startswith("["):
                    names = {i: x.strip().strip("'\"") for i, x in enumerate(val.strip("[]").split(","))}
                else:
                    names, in_names = {}, True
            else:
                doc[key] = val.strip("'\"")
    doc["names"] = [names[i] for i in sorted(names)] if names else None
    return doc


def check_data_yaml(exp):
    p = os.path.join(exp, "data.yaml")
    if not os.path.isfile(p):
        fail(f"missing {p}")
    doc = read_data_yaml(p)
    for key in ("path", "train", "val"):
        if key not in doc or doc[key] in (None, ""):
            fail(f"data.yaml: no `{key}`")
    if doc["names"] != YOLO_NAMES:
        fail(f"data.yaml: names {doc['names']}, want {YOLO_NAMES}")
    root = str(doc["path"])
    for key in ("train", "val"):
        v = str(doc[key])
        cands = [os.path.join(root, v)] if os.path.isabs(root) else []
        cands += [os.path.join(exp, root, v), os.path.join(exp, v)]
        if not any(os.path.exists(c) for c in cands):
            fail(f"data.yaml: {key} {v!r} (path {root!r}) points at nothing")


def read_label_file(path, frame, seg):
    rows = []
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            v = s.split()
            where = f"labels/{frame:06d}.txt:{n}"
            try:
                c = int(v[0])
                vals = [float(x) for x in v[1:]]
            except ValueError:
                fail(f"{where}: not numbers")
            if not 0 <= c < len(YOLO_NAMES):
                fail(f"{where}: class {c} out of range")
            if seg:
                if len(vals) % 2 or len(vals) < 6:
                    fail(f"{where}: polygon needs an even count of >= 6 coordinates, got {len(vals)}")
            elif len(vals) != 4:
                fail(f"{where}: want `class cx cy w h`, got {len(v)} fields")
            if any(not math.isfinite(x) or x < 0.0 or x > 1.0 for x in vals):
                fail(f"{where}: values outside [0, 1]")
            rows.append((n, c, vals))
    return rows


def check_yolo(run, exp, args, seg):
    check_data_yaml(exp)
    n_img = check_images_copy(run, exp, byte_identical=False)
    ldir = os.path.join(exp, "labels")
    if not os.path.isdir(ldir):
        fail(f"missing {ldir}")
    extra = sorted(set(n for n in os.listdir(ldir) if n.endswith(".txt")) - {f"{k:06d}.txt" for k in run.frames})
    if extra:
        fail(f"labels/: files for no frame: {extra[:3]}")
    H, W = run.K["height"], run.K["width"]
    n_lab = 0
    for k in run.frames:
        ids_img = run.ids(k)
        inst = Instances(ids_img, args.leaves, k)
        ycls = np.array([run.category(g) - 1 for g in inst.ids], np.int64)
        rows = read_label_file(os.path.join(ldir, f"{k:06d}.txt"), k, seg)
        if rows is None:
            if len(inst):
                fail(f"labels/{k:06d}.txt missing but frame {k} has {len(inst)} instances")
            continue
        if len(rows) != len(inst):
            have = collections.Counter(c for _, c, _ in rows)
            want = collections.Counter(ycls.tolist())
            fail(f"labels/{k:06d}.txt: {len(rows)} labels for {len(inst)} instances "
                 f"(per class have {dict(have)}, want {dict(want)})")
        if seg:
            check_seg_frame(inst, ycls, rows, ids_img, k, W, H)
        else:
            check_box_frame(inst, ycls, rows, k, W, H)
        n_lab += len(rows)
    return f"{n_img} images, {n_lab} labels"


def check_box_frame(inst, ycls, rows, k, W, H):
    # tight box with edges at pixel edges: x from cmin to cmax + 1
    want = collections.Counter()
    who = {}
    for n in range(len(inst)):
        key = (int(ycls[n]), int(inst.cmin[n] + inst.cmax[n] + 1), int(inst.rmin[n] + inst.rmax[n] + 1),
               int(inst.cmax[n] - inst.cmin[n] + 1), int(inst.rmax[n] - inst.rmin[n] + 1))
        want[key] += 1
        who.setdefault(key, int(inst.ids[n]))
    have = collections.Counter()
    line_of = {}
    for n, c, (cx, cy, w, h) in rows:
        q = (round(cx * 2 * W), round(cy * 2 * H), round(w * W), round(h * H))
        if (abs(cx - q[0] / (2 * W)) > 1e-5 or abs(cy - q[1] / (2 * H)) > 1e-5
                or abs(w - q[2] / W) > 1e-5 or abs(h - q[3] / H) > 1e-5):
            fail(f"labels/{k:06d}.txt:{n}: box {cx} {cy} {w} {h} is not a pixel-edge box (tolerance 1e-5)")
        key = (c,) + q
        have[key] += 1
        line_of.setdefault(key, n)
    if have != want:
        miss = want - have
        if miss:
            key = next(iter(miss))
            g = who[key]
            fail(f"labels/{k:06d}.txt: no label `{key[0]} {key[1] / (2 * W):.6f} {key[2] / (2 * H):.6f} "
                 f"{key[3] / W:.6f} {key[4] / H:.6f}` for instance {g} (class {id_class(g)}, tree {id_tree(g)})")
        key = next(iter(have - want))
        fail(f"labels/{k:06d}.txt:{line_of[key]}: label matches no instance's tight box")


def check_seg_frame(inst, ycls, rows, ids_img, k, W, H):
    """Pair polygons with instances (same class, every vertex inside the
    instance's box grown by 1 px, preferring the highest IoU), then demand
    IoU >= 0.5 for instances of >= 100 px that are one 4-connected piece."""
    n_inst = len(inst)
    # box grown by 1 px, in pixel-edge coordinates: x in [cmin - 1, cmax + 2]
    gx0, gx1 = inst.cmin - 1.0 - 1e-6, inst.cmax + 2.0 + 1e-6
    gy0, gy1 = inst.rmin - 1.0 - 1e-6, inst.rmax + 2.0 + 1e-6
    polys, vbox = [], []
    for n, c, vals in rows:
        v = np.asarray(vals, np.float64).reshape(-1, 2) * (W, H)
        polys.append((n, c, v))
        vbox.append((v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max()))

    def fits(li, ni):
        x0, x1, y0, y1 = vbox[li]
        return (ycls[ni] == polys[li][1] and gx0[ni] <= x0 and x1 <= gx1[ni]
                and gy0[ni] <= y0 and y1 <= gy1[ni])

    adj_cache = {}

    def adjacency(li):
        if li not in adj_cache:
            x0, x1, y0, y1 = vbox[li]
            ok = ((ycls == polys[li][1]) & (gx0 <= x0) & (gx1 >= x1) & (gy0 <= y0) & (gy1 >= y1))
            adj_cache[li] = np.nonzero(ok)[0].tolist()
        return adj_cache[li]

    # rasterise each polygon with cv2.fillPoly at pixel resolution (vertices
    # rounded to the nearest pixel, so printed precision cannot move them)
    iou = {}   # (label, instance) -> IoU, for pairs that overlap
    cand = []
    for li, (n, c, v) in enumerate(polys):
        iv = np.rint(v).astype(np.int32)
        x0, y0 = max(int(iv[:, 0].min()), 0), max(int(iv[:, 1].min()), 0)
        x1, y1 = min(int(iv[:, 0].max()), W - 1), min(int(iv[:, 1].max()), H - 1)
        if x1 < x0 or y1 < y0:
            continue
        m = np.zeros((y1 - y0 + 1, x1 - x0 + 1), np.uint8)
        cv2.fillPoly(m, [(iv - (x0, y0)).reshape(-1, 1, 2)], 1)
        parea = int(m.sum())
        if parea == 0:
            continue
        u, cnt = np.unique(ids_img[y0:y1 + 1, x0:x1 + 1][m.astype(bool)], return_counts=True)
        for g, inter in zip(u.tolist(), cnt.tolist()):
            ni = inst.index.get(int(g))
            if ni is None or not fits(li, ni):
                continue
            q = inter / (parea + int(inst.area[ni]) - inter)
            iou[(li, ni)] = q
            cand.append((q, li, ni))
    cand.sort(key=lambda t: -t[0])
    lab_to, inst_to = {}, {}
    for q, li, ni in cand:           # greedy: best overlaps first
        if li not in lab_to and ni not in inst_to:
            lab_to[li], inst_to[ni] = ni, li

    # complete to a full pairing by augmenting paths over box-feasible pairs
    def augment(li, seen):
        stack = [(li, iter(adjacency(li)))]
        path = []
        while stack:
            l, it = stack[-1]
            for ni in it:
                if ni in seen:
                    continue
                seen.add(ni)
                if ni not in inst_to:
                    path.append((l, ni))
                    for l2, n2 in path:
                        lab_to[l2], inst_to[n2] = n2, l2
                    return True
                path.append((l, ni))
                stack.append((inst_to[ni], iter(adjacency(inst_to[ni]))))
                break
            else:
                stack.pop()
                if path:
                    path.pop()
        return False

    for li, (n, c, v) in enumerate(polys):
        if li not in lab_to and not augment(li, set()):
            fail(f"labels/{k:06d}.txt:{n}: polygon (class {c}) fits no remaining instance of its class "
                 f"(vertices must lie in the instance's box grown by 1 px)")
    for ni in range(n_inst):
        g = int(inst.ids[ni])
        what = f"instance {g} (class {id_class(g)}, tree {id_tree(g)}, {int(inst.area[ni])} px)"
        if ni not in inst_to:
            fail(f"labels/{k:06d}.txt: no polygon for {what}")
        li = inst_to[ni]
        q = iou.get((li, ni), 0.0)
        if inst.area[ni] >= 100 and q < 0.5:
            m, _, _ = inst.mask_window(ni)
            if cv2.connectedComponents(m, connectivity=4)[0] - 1 == 1:
                fail(f"labels/{k:06d}.txt:{polys[li][0]}: polygon IoU {q:.3f} < 0.5 with {what}")


# --------------------------------------------------------------------------
# colmap
# --------------------------------------------------------------------------

def data_lines(path):
    if not os.path.isfile(path):
        fail(f"missing {path}")
    with open(path) as f:
        return f.read().split("\n")


def check_intrinsics(K, got, where):
    """got: dict of name -> value in the target convention (cx, cy already in it)."""
    for name, want in (("fx", K["fx"]), ("fy", K["fy"]), ("cx", K["cx"] + 0.5), ("cy", K["cy"] + 0.5),
                       ("k1", K["k1"]), ("k2", K["k2"]), ("p1", K["p1"]), ("p2", K["p2"]), ("k3", K["k3"]),
                       ("k4", 0.0), ("k5", 0.0), ("k6", 0.0)):
        if name not in got:
            if want != 0.0:
                fail(f"{where}: no {name} but the camera has {name} = {want}")
            continue
        v = got[name]
        if not is_number(v) or abs(v - want) > 1e-6:
            extra = " (centre of the top-left pixel is (0.5, 0.5) here)" if name in ("cx", "cy") else ""
            fail(f"{where}: {name} = {v!r}, want {want!r}{extra}")


def check_colmap(run, exp, args):
    n_img = check_images_copy(run, exp, byte_identical=False)
    mdir = os.path.join(exp, "model")
    K = run.K
    if abs(K["skew"]) > 0:
        fail("camera has skew; no COLMAP OPENCV model carries it")
    cams = {}
    for n, line in enumerate(data_lines(os.path.join(mdir, "cameras.txt")), 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        v = s.split()
        cams[int(v[0])] = (n, v)
    if len(cams) != 1:
        fail(f"model/cameras.txt: {len(cams)} cameras, want 1")
    cam_id, (n, v) = next(iter(cams.items()))
    model = v[1]
    where = f"model/cameras.txt:{n}"
    names = {"OPENCV": ["fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"],
             "FULL_OPENCV": ["fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"]}.get(model)
    if names is None:
        fail(f"{where}: model {model}, want OPENCV or FULL_OPENCV")
    if int(v[2]) != K["width"] or int(v[3]) != K["height"]:
        fail(f"{where}: size {v[2]}x{v[3]}, want {K['width']}x{K['height']}")
    if len(v) != 4 + len(names):
        fail(f"{where}: {model} takes {len(names)} parameters, got {len(v) - 4}")
    check_intrinsics(K, dict(zip(names, (float(x) for x in v[4:]))), where)

    # images.txt, read the way COLMAP's read_model.py does: skip blank and
    # comment lines to find an image line, then the next line is its POINTS2D.
    lines = data_lines(os.path.join(mdir, "images.txt"))
    poses = run.poses(args.poses)
    seen = {}
    i = 0
    while i < len(lines):
        s = lines[i].strip()
        i += 1
        if not s or s.startswith("#"):
            continue
        v = s.split()
        where = f"model/images.txt:{i}"
        if len(v) != 10:
            fail(f"{where}: want IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, got {len(v)} fields")
        pts = lines[i].split() if i < len(lines) else []
        i += 1
        if len(pts) % 3:
            fail(f"{where}: POINTS2D line is not (X, Y, POINT3D_ID) triples")
        iid, cid, name = int(v[0]), int(v[8]), v[9]
        m = re.fullmatch(r"(\d{6})\.png", name)
        if not m:
            fail(f"{where}: NAME {name!r} is not NNNNNN.png")
        k = int(m.group(1))
        if k not in run.frames:
            fail(f"{where}: {name} is no frame")
        if iid != k + 1:
            fail(f"{where}: IMAGE_ID {iid} for {name}, want {k + 1}")
        if iid in seen:
            fail(f"{where}: IMAGE_ID {iid} twice")
        if cid != cam_id:
            fail(f"{where}: CAMERA_ID {cid}, want {cam_id}")
        qw, qx, qy, qz, tx, ty, tz = (float(x) for x in v[1:8])
        R_cw = quat_to_R(qx, qy, qz, qw)       # world -> camera
        t_cw = np.array([tx, ty, tz])
        T = poses[k][1]
        R_wc = R_cw.T
        c_w = -R_cw.T @ t_cw                   # projection centre
        if np.max(np.abs(R_wc - T[:3, :3])) > 1e-9:
            fail(f"{where}: rotation of {name} differs from the {args.poses} pose of frame {k} "
                 f"by {np.max(np.abs(R_wc - T[:3, :3])):.3g}")
        if np.max(np.abs(c_w - T[:3, 3])) > 1e-9:
            fail(f"{where}: camera centre -R^T T of {name} = {c_w.tolist()}, want {T[:3, 3].tolist()} "
                 f"({args.poses} pose of frame {k})")
        seen[iid] = k
    if len(seen) != len(run.frames):
        missing = sorted(set(k + 1 for k in run.frames) - set(seen))
        fail(f"model/images.txt: {len(seen)} images for {len(run.frames)} frames (missing IMAGE_ID {missing[:3]})")
    for n, line in enumerate(data_lines(os.path.join(mdir, "points3D.txt")), 1):
        s = line.strip()
        if s and not s.startswith("#"):
            fail(f"model/points3D.txt:{n}: want no points")
    return f"{n_img} images, camera {model}, poses {args.poses}"


# --------------------------------------------------------------------------
# nerfstudio
# --------------------------------------------------------------------------

def check_nerfstudio(run, exp, args):
    p = os.path.join(exp, "transforms.json")
    if not os.path.isfile(p):
        fail(f"missing {p}")
    with open(p) as f:
        doc = json.load(f)
    K = run.K
    if doc.get("camera_model") != "OPENCV":
        fail(f"transforms.json: camera_model {doc.get('camera_model')!r}, want OPENCV")
    if doc.get("w") != K["width"] or doc.get("h") != K["height"]:
        fail(f"transforms.json: w, h = {doc.get('w')}, {doc.get('h')}, want {K['width']}, {K['height']}")
    if abs(K["skew"]) > 0:
        fail("camera has skew; nerfstudio's OPENCV model does not carry it")
    got = {"fx": doc.get("fl_x"), "fy": doc.get("fl_y"), "cx": doc.get("cx"), "cy": doc.get("cy")}
    for name in ("k1", "k2", "p1", "p2", "k3"):
        if name in doc:
            got[name] = doc[name]
    if "k4" in doc:
        got["k4"] = doc["k4"]  # nerfstudio's k4 is an r^8 term; the camera has none
    check_intrinsics(K, got, "transforms.json")
    frames = doc.get("frames")
    if not isinstance(frames, list):
        fail("transforms.json: no frames list")
    if len(frames) != len(run.frames):
        fail(f"transforms.json: {len(frames)} frames for {len(run.frames)} camera frames")
    poses = run.poses(args.poses)
    seen = set()
    for i, fr in enumerate(frames):
        fp = fr.get("file_path")
        m = re.fullmatch(r"(?:\./)?images/(\d{6})\.png", str(fp))
        if not m:
            fail(f"transforms.json frame {i}: file_path {fp!r} is not images/NNNNNN.png")
        k = int(m.group(1))
        where = f"transforms.json frame {i} ({fp})"
        if k not in run.frames or k in seen:
            fail(f"{where}: no such camera frame, or listed twice")
        seen.add(k)
        for key in ("fl_x", "fl_y", "cx", "cy", "k1", "k2", "k3", "k4", "p1", "p2", "w", "h", "camera_model"):
            if key in fr and fr[key] != doc.get(key):
                fail(f"{where}: per-frame {key} {fr[key]!r} differs from the file's {doc.get(key)!r}")
        dp = fr.get("depth_file_path")
        if not re.fullmatch(r"(?:\./)?depth/%06d\.png" % k, str(dp)):
            fail(f"{where}: depth_file_path {dp!r}, want depth/{k:06d}.png")
        M = np.asarray(fr.get("transform_matrix"), dtype=np.float64)
        if M.shape != (4, 4):
            fail(f"{where}: transform_matrix is not 4x4")
        if np.max(np.abs(M[3] - [0, 0, 0, 1])) > 1e-12:
            fail(f"{where}: transform_matrix last row {M[3].tolist()}")
        T_cv = M @ FLIP_YZ  # nerfstudio camera axes (x right, y up, z back) -> OpenCV's
        T = poses[k][1]
        err = np.max(np.abs(T_cv - T))
        if err > 1e-9:
            fail(f"{where}: transform_matrix * diag(1,-1,-1,1) differs from the {args.poses} "
                 f"world_from_camera of frame {k} by {err:.3g}")
        dpath = os.path.join(exp, "depth", f"{k:06d}.png")
        d = read_png(dpath, "exported depth")
        if d.dtype != np.uint16 or d.ndim != 2:
            fail(f"depth/{k:06d}.png is not a 16-bit single-channel PNG (millimetres, "
                 f"nerfstudio's default depth_unit_scale_factor 1e-3)")
        t = run.depth(k)
        if d.shape != t.shape or not np.array_equal(d, t):
            fail(f"depth/{k:06d}.png differs from truth/depth/{k:06d}.png")
    check_images_copy(run, exp, byte_identical=False)
    return f"{len(frames)} frames, poses {args.poses}"


# --------------------------------------------------------------------------
# kitti
# --------------------------------------------------------------------------

def read_matrix_lines(path, n_per_line):
    if not os.path.isfile(path):
        fail(f"missing {path}")
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            v = s.split()
            if len(v) != n_per_line:
                fail(f"{path}:{n}: {len(v)} numbers, want {n_per_line}")
            rows.append([float(x) for x in v])
    return rows


def check_kitti(run, exp, args):
    p = run.path("ladar", "scans.csv")
    h, data = read_csv_table(p)
    t_s = col(h, data, "t_s", p)
    scan = col(h, data, "scan", p).astype(np.int64)
    beam = col(h, data, "beam", p).astype(np.int64)
    ang = col(h, data, "angle_rad", p)
    rng = col(h, data, "range_m", p)
    three_d = "elevation_rad" in h
    elev = col(h, data, "elevation_rad", p) if three_d else None
    max_r = ladar_max_range(run.dir)

    pc = run.path("truth", "ladar_clean.csv")
    hc, dc = read_csv_table(pc)
    c_scan = col(hc, dc, "scan", pc).astype(np.int64)
    c_beam = col(hc, dc, "beam", pc).astype(np.int64)
    c_id = col(hc, dc, "id", pc).astype(np.int64)
    nb = int(max(beam.max(initial=0), c_beam.max(initial=0))) + 1
    ckey = c_scan * nb + c_beam
    co = np.argsort(ckey, kind="stable")
    ckey_sorted, cid_sorted = ckey[co], c_id[co]

    lposes = read_tum(run.path("truth", "ladar_poses.tum"))
    fruits = None

    # scans in order of first appearance
    _, first = np.unique(scan, return_index=True)
    scan_order = scan[np.sort(first)]
    S = len(scan_order)
    if len(lposes) < S:
        fail(f"truth/ladar_poses.tum: {len(lposes)} poses for {S} scans")

    vdir, ldir = os.path.join(exp, "velodyne"), os.path.join(exp, "labels")
    for d in (vdir, ldir):
        if not os.path.isdir(d):
            fail(f"missing {d}")
    vb = sorted(n for n in os.listdir(vdir) if n.endswith(".bin"))
    lb = sorted(n for n in os.listdir(ldir) if n.endswith(".label"))
    want_b = [f"{k:06d}.bin" for k in range(S)]
    want_l = [f"{k:06d}.label" for k in range(S)]
    if vb != want_b:
        fail(f"velodyne/: {len(vb)} .bin files, want {want_b[0]}..{want_b[-1]} ({S} scans)")
    if lb != want_l:
        fail(f"labels/: {len(lb)} .label files, want {want_l[0]}..{want_l[-1]} ({S} scans)")

    poses_txt = read_matrix_lines(os.path.join(exp, "poses.txt"), 12)
    times_txt = read_matrix_lines(os.path.join(exp, "times.txt"), 1)
    if len(poses_txt) != S:
        fail(f"poses.txt: {len(poses_txt)} lines for {S} scans")
    if len(times_txt) != S:
        fail(f"times.txt: {len(times_txt)} lines for {S} scans")

    # calib.txt: `KEY: 12 numbers` lines; loaders read poses as Tr^-1 P Tr,
    # so poses.txt holds world_from_ladar only if Tr is the identity.
    cp = os.path.join(exp, "calib.txt")
    if not os.path.isfile(cp):
        fail(f"missing {cp}")
    calib = {}
    with open(cp) as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if not s:
                continue
            if ":" not in s:
                fail(f"calib.txt:{n}: not `KEY: values`")
            key, vals = s.split(":", 1)
            try:
                calib[key.strip()] = [float(x) for x in vals.split()]
            except ValueError:
                fail(f"calib.txt:{n}: not numbers")
    if "Tr" not in calib or len(calib["Tr"]) != 12:
        fail("calib.txt: no `Tr:` line with 12 numbers (SemanticKITTI loaders need it)")
    Tr = np.asarray(calib["Tr"]).reshape(3, 4)
    if np.max(np.abs(Tr - np.eye(4)[:3])) > 1e-9:
        fail("calib.txt: Tr is not the identity, so loaders would not read poses.txt as world_from_ladar")

    n_pts = 0
    for k, s_id in enumerate(scan_order):
        rows = np.nonzero(scan == s_id)[0]
        rows = rows[np.argsort(beam[rows], kind="stable")]
        if len(np.unique(beam[rows])) != len(rows):
            fail(f"ladar/scans.csv: scan {s_id} repeats a beam")
        hit = rows[rng[rows] < max_r]
        a, r = ang[hit], rng[hit]
        if three_d:
            e = elev[hit]
            dirs = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], 1)
        else:
            dirs = np.stack([np.zeros_like(a), np.cos(a), np.sin(a)], 1)
        want = r[:, None] * dirs

        raw = read_bytes(os.path.join(vdir, f"{k:06d}.bin"))
        if len(raw) % 16:
            fail(f"velodyne/{k:06d}.bin: {len(raw)} bytes is not a multiple of 16")
        pts = np.frombuffer(raw, dtype="<f4").reshape(-1, 4).astype(np.float64)
        if len(pts) != len(hit):
            fail(f"velodyne/{k:06d}.bin: {len(pts)} points, scan {s_id} has {len(hit)} beams with range < {max_r}")
        if len(pts):
            err = np.abs(pts[:, :3] - want).max(axis=1)
            bad = np.nonzero(err > 1e-5)[0]
            if len(bad):
                j = bad[0]
                fail(f"velodyne/{k:06d}.bin point {j} (beam {beam[hit][j]}): {pts[j, :3].tolist()}, "
                     f"want {want[j].tolist()}")
            if np.any(pts[:, 3] != 0.0):
                j = int(np.nonzero(pts[:, 3] != 0.0)[0][0])
                fail(f"velodyne/{k:06d}.bin point {j}: intensity {pts[j, 3]}, want 0")

        raw = read_bytes(os.path.join(ldir, f"{k:06d}.label"))
        if len(raw) != 4 * len(hit):
            fail(f"labels/{k:06d}.label: {len(raw) // 4} labels for {len(hit)} points")
        labels = np.frombuffer(raw, dtype="<u4").astype(np.int64)
        keys = s_id * nb + beam[hit]
        pos = np.searchsorted(ckey_sorted, keys)
        ok = (pos < len(ckey_sorted)) & (ckey_sorted[np.minimum(pos, len(ckey_sorted) - 1)] == keys)
        if not np.all(ok):
            j = int(np.nonzero(~ok)[0][0])
            fail(f"truth/ladar_clean.csv has no (scan {s_id}, beam {beam[hit][j]})")
        hid = cid_sorted[pos]
        for j, g in enumerate(hid.tolist()):
            c, tree = id_class(g), id_tree(g)
            if c == CLS_NOTHING:
                sem, ins = 0, 0
            elif c == CLS_GROUND:
                sem, ins = 72, 0
            elif c == CLS_TRUNK or c == CLS_BRANCH:
                sem, ins = 71, tree + 1
            elif c == CLS_LEAF:
                sem, ins = 70, tree + 1
            elif c == CLS_FRUIT:
                if fruits is None:
                    fruits = run.fruits()
                f = fruits.get(g)
                if f is None:
                    fail(f"fruit id {g} hit by scan {s_id} beam {beam[hit][j]} is not in truth/fruits.csv")
                sem, ins = (260 if f[2] else 261), tree + 1
            elif c == CLS_OCCLUDER:
                sem, ins = 262, 4096 + tree + 1
            else:
                fail(f"truth/ladar_clean.csv: id {g} has unknown class {c}")
            want_l = sem | (ins << 16)
            if labels[j] != want_l:
                fail(f"labels/{k:06d}.label point {j} (scan {s_id}, beam {beam[hit][j]}, id {g}): "
                     f"semantic {labels[j] & 0xFFFF} instance {labels[j] >> 16}, want {sem} / {ins}")

        P = np.asarray(poses_txt[k]).reshape(3, 4)
        T = lposes[k][1][:3]
        if np.max(np.abs(P - T)) > 1e-6:
            fail(f"poses.txt line {k + 1}: differs from truth/ladar_poses.tum row {k} by {np.max(np.abs(P - T)):.3g}")
        t_first = t_s[np.nonzero(scan == s_id)[0][0]]   # the scan's first row in scans.csv
        if not near(times_txt[k][0], t_first, 1e-6):
            fail(f"times.txt line {k + 1}: {times_txt[k][0]}, want {t_first} (scan {s_id}'s first beam)")
        n_pts += len(hit)
    return f"{S} scans, {n_pts} points, {'3-D' if three_d else '2-D'} pattern"


# --------------------------------------------------------------------------

def main(argv):
    ap = argparse.ArgumentParser(description="check a `grove export` folder against its run folder")
    ap.add_argument("format", choices=FORMATS)
    ap.add_argument("run_dir")
    ap.add_argument("export_dir")
    ap.add_argument("--poses", choices=("reported", "true"), default="reported")
    ap.add_argument("--leaves", action="store_true")
    args = ap.parse_args(argv)
    try:
        if not os.path.isdir(args.export_dir):
            fail(f"no export folder {args.export_dir}")
        run = Run(args.run_dir)
        fn = {"coco": check_coco, "yolo": lambda r, e, a: check_yolo(r, e, a, False),
              "yolo-seg": lambda r, e, a: check_yolo(r, e, a, True), "colmap": check_colmap,
              "nerfstudio": check_nerfstudio, "kitti": check_kitti}[args.format]
        summary = fn(run, args.export_dir, args)
    except Fail as e:
        print(f"check_export {args.format}: FAIL: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # malformed files count as failures too
        print(f"check_export {args.format}: FAIL: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    print(f"check_export {args.format}: ok ({summary})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
