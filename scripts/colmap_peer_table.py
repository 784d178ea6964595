"""The points table of scripts/colmap_peer.sh: COLMAP's clouds (known poses; SfM aligned Sim(3))
beside the run's built-in reconstruction methods, each as `grove score --kind points` scored it,
with the wall time of each: COLMAP's steps (OUT/timings.csv), the built-in methods' matching and
solve (RUN/recon/timing.csv; "in the run" for a run made before it was written).

usage: colmap_peer_table.py OUT SFM RUN   (SFM: the SfM model's folder, or none)
       colmap_peer_table.py centres IMAGES_TXT   (each image's name and reported camera centre:
                                                  model_aligner's reference)"""
import csv, json, os, sys


def camera_centres(images_txt):
    """Each image's name and camera centre c = −Rᵀ t, from a COLMAP images.txt (world-to-camera)."""
    lines = [l for l in open(images_txt) if not l.startswith("#")]
    centres = []
    for line in lines[::2]:  # an image's line, then its points' line
        f = line.split()
        qw, qx, qy, qz, tx, ty, tz = (float(v) for v in f[1:8])
        r = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
             [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
             [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
        centres.append((f[9], [-(r[0][k] * tx + r[1][k] * ty + r[2][k] * tz) for k in range(3)]))
    return centres


if sys.argv[1] == "centres":
    for name, c in camera_centres(sys.argv[2]):
        print(f"{name} {c[0]:.9f} {c[1]:.9f} {c[2]:.9f}")
    sys.exit(0)
out, sfm, run = sys.argv[1], sys.argv[2], sys.argv[3]
times = {r["step"]: float(r["seconds"]) for r in csv.DictReader(open(os.path.join(out, "timings.csv")))}
# The built-in methods' own wall time: their front end's matching and their solve (the run's
# recon/timing.csv), against COLMAP's features, matching and triangulation or mapping.
recon_timing = os.path.join(run, "recon", "timing.csv")
builtin = {r["method"]: float(r["total_s"]) for r in csv.DictReader(open(recon_timing))} if os.path.exists(recon_timing) else {}
rows = {}
for name in ("colmap_known_poses", "colmap_sfm_aligned"):
    f = os.path.join(out, "scores", name, "score.json")
    if os.path.exists(f):
        for method, s in json.load(open(f))["points"].items():
            rows["COLMAP, known poses" if name == "colmap_known_poses" and method.endswith("(yours)") else
                 "COLMAP SfM, aligned Sim(3)" if method.endswith("(yours)") else method] = s
wall = {"COLMAP, known poses": times.get("features", 0) + times.get("matching", 0) + times.get("triangulation", 0),
        "COLMAP SfM, aligned Sim(3)": times.get("features", 0) + times.get("matching", 0) + times.get("sfm", 0) + times.get("align", 0)}
def f(v, scale=1.0, digits=3):
    return "n/a" if v is None else f"{v * scale:.{digits}f}"
lines = ["| method | accuracy median (mm) | p95 (mm) | over 1 in | completeness 5 mm | F 5 mm | completeness 1 in | F 1 in | n | wall (s) |",
         "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
for method, s in rows.items():
    lines.append(f"| {method} | {f(s['accuracy_median_m'], 1000, 1)} | {f(s['accuracy_p95_m'], 1000, 1)} | {f(s['over_1in_share'])} | "
                 f"{f(s['completeness_5mm'])} | {f(s['f_5mm'])} | {f(s['completeness_1in'])} | {f(s['f_1in'])} | {s['points']} | "
                 f"{f(wall[method], 1, 0) if method in wall else f(builtin[method], 1, 1) if method in builtin else 'in the run'} |")
if sfm == "none":
    lines.append("| COLMAP SfM, aligned Sim(3) | no model (mapper or alignment failed: sfm.log, align.log) | | | | | | | | |")
else:
    # A Sim(3) from camera centres on a line leaves the turn about that line free.
    centres = [c for _, c in camera_centres(os.path.join(out, "export", "model", "images.txt"))]
    n = len(centres)
    mean = [sum(c[k] for c in centres) / n for k in range(3)]
    cov = [[sum((c[i] - mean[i]) * (c[j] - mean[j]) for c in centres) / n for j in range(3)] for i in range(3)]
    # The covariance's eigenvalues from its characteristic polynomial's invariants.
    tr = cov[0][0] + cov[1][1] + cov[2][2]
    minors = (cov[0][0] * cov[1][1] - cov[0][1] ** 2 + cov[0][0] * cov[2][2] - cov[0][2] ** 2 +
              cov[1][1] * cov[2][2] - cov[1][2] ** 2)
    if tr > 0 and minors / tr ** 2 < 1e-4:  # the second eigenvalue under ~1e-4 of the first: a line
        lines.append("")
        lines.append("The camera centres lie on a line: the SfM model's alignment to them leaves its turn about that "
                     "line free, so its row measures that, not COLMAP's SfM.")
open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
print(f"colmap_peer: {len(rows)} rows in {os.path.join(out, 'table.md')}")
