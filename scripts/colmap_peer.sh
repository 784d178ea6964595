#!/usr/bin/env bash
# COLMAP as a peer, measured: a run's frames through Debian's COLMAP, its clouds scored by
# `grove score --kind points` beside every built-in reconstruction method of the run.
#
#   scripts/colmap_peer.sh RUN OUT [--frames N] [--matcher exhaustive|sequential] [--grove PATH]
#
#   known poses  grove export --format colmap (the reported poses), feature_extractor (the camera's
#                intrinsics fixed), the matcher, point_triangulator (nothing refined)
#   SfM          mapper on the same matches (intrinsics fixed), its largest model aligned Sim(3) to
#                the reported camera centres (model_aligner), then scored the same way
# OUT (new) gets export/, db.db, known/, sfm/, aligned/, scores/, timings.csv (wall seconds per
# step) and table.md (the points table of both rows and the built-in methods). --frames N keeps the
# first N frames (the true surface scored is still every frame's: completeness reads low). COLMAP's threads make a rerun's clouds differ a little (about 1 % of the points).
set -euo pipefail

usage() { echo "usage: scripts/colmap_peer.sh RUN OUT [--frames N] [--matcher exhaustive|sequential] [--grove PATH]" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
run=$1 out=$2
shift 2
frames=0 matcher=exhaustive grove=build/app/grove
while [[ $# -gt 0 ]]; do
  case "$1" in
    --frames) frames=${2:?}; shift 2 ;;
    --matcher) matcher=${2:?}; shift 2 ;;
    --grove) grove=${2:?}; shift 2 ;;
    *) usage ;;
  esac
done
[[ $matcher == exhaustive || $matcher == sequential ]] || usage
[[ $frames =~ ^[0-9]+$ ]] || usage
command -v colmap >/dev/null || { echo "colmap_peer: no colmap; run scripts/install-deps.sh --test" >&2; exit 2; }
[[ -d $run ]] || { echo "colmap_peer: $run: is no run folder" >&2; exit 2; }
[[ -e $out ]] && { echo "colmap_peer: $out: exists; give a new folder" >&2; exit 2; }
export QT_QPA_PLATFORM=offscreen
mkdir -p "$out"
echo "step,seconds" > "$out/timings.csv"
timed() {  # timed STEP COMMAND...: runs it, its output in OUT/STEP.log, its wall time in timings.csv
  local step=$1 start end
  shift
  start=$(date +%s%N)
  if ! "$@" > "$out/$step.log" 2>&1; then
    echo "colmap_peer: $step failed (its output: $out/$step.log)" >&2
    return 1
  fi
  end=$(date +%s%N)
  local ms=$(((end - start) / 1000000))
  printf '%s,%d.%d\n' "$step" $((ms / 1000)) $((ms % 1000 / 100)) >> "$out/timings.csv"
}

timed export "$grove" export "$run" --format colmap --out "$out/export"
model="$out/export/model"
if [[ $frames -gt 0 ]]; then  # the first N frames: images N + 1 … and their lines go
  find "$out/export/images" -name '*.png' | sort | tail -n +$((frames + 1)) | xargs -r rm
  awk -v n="$frames" '/^#/ { print; next } { if (++line % 2 == 1) keep = ($1 <= n); if (keep) print }' \
    "$model/images.txt" > "$model/images.kept" && mv "$model/images.kept" "$model/images.txt"
fi
read -r _ camera_model _ _ params < <(grep -v '^#' "$model/cameras.txt")
timed features colmap feature_extractor --database_path "$out/db.db" --image_path "$out/export/images" \
  --ImageReader.single_camera 1 --ImageReader.camera_model "$camera_model" \
  --ImageReader.camera_params "${params// /,}" --SiftExtraction.use_gpu 0
# COLMAP numbers the database's images as its threads finish them: the model's ids become the
# database's, by name (COLMAP's FAQ on known poses), and its camera the database's one.
/usr/bin/python3 -I - "$out/db.db" "$model/images.txt" <<'PY'
import sqlite3, sys
db, images = sys.argv[1], sys.argv[2]
ids = {name: (image_id, camera_id) for image_id, name, camera_id in
       sqlite3.connect(db).execute("select image_id, name, camera_id from images")}
out, image_line = [], True  # after the comments, an image's line, then its POINTS2D line
for line in open(images).read().splitlines():
    if line.startswith("#"):
        out.append(line)
        continue
    if image_line:
        f = line.split()
        image_id, camera_id = ids[f[9]]
        f[0], f[8] = str(image_id), str(camera_id)
        line = " ".join(f)
    out.append(line)
    image_line = not image_line
open(images, "w").write("\n".join(out) + "\n")
PY
timed matching colmap "${matcher}_matcher" --database_path "$out/db.db" --SiftMatching.use_gpu 0
mkdir -p "$out/known" "$out/sfm" "$out/aligned" "$out/scores"
timed triangulation colmap point_triangulator --database_path "$out/db.db" --image_path "$out/export/images" \
  --input_path "$model" --output_path "$out/known" --Mapper.ba_refine_focal_length 0 \
  --Mapper.ba_refine_principal_point 0 --Mapper.ba_refine_extra_params 0
timed score_known "$grove" score "$run" --kind points "$out/known/points3D.bin" --out "$out/scores/colmap_known_poses"

sfm=none
if timed sfm colmap mapper --database_path "$out/db.db" --image_path "$out/export/images" --output_path "$out/sfm" \
     --Mapper.ba_refine_focal_length 0 --Mapper.ba_refine_principal_point 0 --Mapper.ba_refine_extra_params 0; then
  # The model with the most registered images.
  best=0
  for m in "$out"/sfm/*/; do
    [[ -f $m/images.bin ]] || continue
    n=$(colmap model_analyzer --path "$m" 2>&1 | sed -n 's/.*Registered images: \([0-9]*\).*/\1/p')
    if [[ ${n:-0} -gt $best ]]; then best=$n sfm=$m; fi
  done
fi
if [[ $sfm != none ]]; then
  # The reported camera centres, model_aligner's reference.
  /usr/bin/python3 -I "$(dirname "$0")/colmap_peer_table.py" centres "$model/images.txt" > "$out/reference_centres.txt"
  if timed align colmap model_aligner --input_path "$sfm" --output_path "$out/aligned" \
       --ref_images_path "$out/reference_centres.txt" --ref_is_gps 0 --alignment_type custom \
       --robust_alignment 1 --robust_alignment_max_error 0.05; then
    timed score_sfm "$grove" score "$run" --kind points "$out/aligned/points3D.bin" --out "$out/scores/colmap_sfm_aligned"
  else
    sfm=none
  fi
fi
/usr/bin/python3 -I "$(dirname "$0")/colmap_peer_table.py" "$out" "$sfm" "$run"
