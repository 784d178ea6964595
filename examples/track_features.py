"""A feature tracker made outside Virtual Grove, to show the path any tracker takes: it reads a
run's camera frames (RUN/camera/NNNNNN.png, the pixels the robot logged), tracks corners through
them with OpenCV's pyramidal Lucas-Kanade and writes the tracks as CSV (track, frame, u, v) that
`grove score RUN --kind tracks` scores against the true flow.

usage: python3 track_features.py RUN TRACKS_CSV

Shi-Tomasi corners (up to 300, quality 0.01, 7 px apart) in the first frame, carried frame to
frame (21 x 21 window, 3 pyramid levels); a track ends where LK loses it or where tracking its
new position back to the previous frame misses by over 1 px (the forward-backward check). Pixels
are OpenCV's, as the Recording's: the top-left pixel's centre at (0, 0)."""
import csv
import glob
import os
import sys

import cv2
import numpy as np

LK = dict(winSize=(21, 21), maxLevel=3, criteria=(cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 30, 0.01))


def main():
    run, out = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(run, "camera", "[0-9]" * 6 + ".png")))
    if not files:
        sys.exit(f"track_features: {run}/camera holds no frames NNNNNN.png")
    gray = [cv2.imread(f, cv2.IMREAD_GRAYSCALE) for f in files]
    corners = cv2.goodFeaturesToTrack(gray[0], maxCorners=300, qualityLevel=0.01, minDistance=7)
    points = corners.reshape(-1, 2).astype(np.float32)
    alive = np.arange(len(points))  # the track each point continues
    rows = [(int(t), 0, float(u), float(v)) for t, (u, v) in zip(alive, points)]
    for frame in range(1, len(gray)):
        if len(points) == 0:
            break
        moved, ok, _ = cv2.calcOpticalFlowPyrLK(gray[frame - 1], gray[frame], points, None, **LK)
        back, ok_back, _ = cv2.calcOpticalFlowPyrLK(gray[frame], gray[frame - 1], moved, None, **LK)
        keep = (ok.ravel() == 1) & (ok_back.ravel() == 1) & (np.linalg.norm(back - points, axis=1) <= 1.0)
        points, alive = moved[keep], alive[keep]
        rows += [(int(t), frame, float(u), float(v)) for t, (u, v) in zip(alive, points)]
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["track", "frame", "u", "v"])
        w.writerows((t, k, f"{u:.3f}", f"{v:.3f}") for t, k, u, v in rows)
    print(f"track_features: {len(corners)} corners tracked through {len(gray)} frames, {len(rows)} positions -> {out}")


if __name__ == "__main__":
    main()
