# The dissertation's quantitative claims of chapters 5–9, each tied to what the testbed measured in
# the committed reference sweeps (results/reference/<sweep>/summary.csv), for `grove report`'s
# "dissertation claims" page. Source: the dissertation's plain text (shared/reference/), quotes
# verbatim ("…" joins two exact fragments of one passage).
#
# The measure: select the rows of <sweep>/summary.csv whose columns equal every `where` value
# (numerically when both sides parse as numbers, else as strings). The selected rows may then differ
# only in `seed` among the scenario's parameter columns (seed, grove.*, platform.*, sensors.*,
# pipeline.*). Per row: metric, or with `versus` metric / versus (ratio) or metric − versus
# (difference), its magnitude with `absolute: true`; a row whose value is empty, null or not finite is left out (n counts the rest).
# One row: the value itself, no interval. Several: their mean ± the 95 % Student-t half-width
# (t(0.975, n − 1) · s / √n). `scale` multiplies mean and half-width. Verdict: the interval (or the
# value) lies entirely inside the test's region → reproduced; entirely outside → refuted; across
# its edge → inconclusive; no value left, or `not_measurable` → not measurable. Regions are closed:
# at_least x is [x, ∞), at_most x is (−∞, x], within [lo, hi].
# results/reference/check_claims.py implements this independently and prints every verdict.
#
# Each test was written from the claim's own words before its verdict was computed; where the
# dissertation gives no bar, the test_reason says which bar was taken and why.
#
# crowns: the reference sweeps per crown structure (grove.canopy.structure), each a folder beside
# this file. The first crown's sweeps are the claims' own verdicts; each claim is measured the same
# way on every other crown whose folder has its sweep, and the report shows each beside the first.
crowns:
  shell: .         # results/reference/<sweep>/: made on the shell crown, the default until 2026-12-25
  shoots: shoots   # results/reference/shoots/<sweep>/: re-run on the shoots crown, the default since
claims:
  # ---------------------------------------------------------------- chapter 5: fruit detection
  - id: table5-1-ripe-detection-rate
    chapter: 5
    published_in: "Table 5-1"
    claim: "Leaf detection, colour-blind, finds 86.6 % (13 of 15) of the ripe fruit in a ripe-fruit scene."
    quote: "Counted number of fruit was shown in Table 5-1. … | Number of fruit | 15 | 14 | … | Detection rate | 86.6% | 57.14% |"
    published: "86.6 % of ripe fruit detected (13 of 15, Fig 5-7 A)"
    published_value: 86.6
    unit: "%"
    sweep: fruit_detection
    where: {grove.light.sun_azimuth_deg: 180, pipeline.detection.segment_size_px: 8}
    metric: detection.leaf_points.front_lit.ripe.recall
    scale: 100
    test: {within: [59.5, 98.3]}
    test_reason: "86.6 % rests on 15 fruit: its 95 % Clopper–Pearson interval for 13 of 15 is 59.5–98.3 %; the testbed reproduces the figure when its whole interval is a rate consistent with that count."
    conditions: "Front-lit (sun behind the camera), the printed code's 8-px segment disk, every leaf-detection point scored one to one against the fruit each frame shows (≥ 30 % of its disk); 5 seeds, 1,913 visible ripe fruit instances in all."
  - id: table5-1-unripe-detection-rate
    chapter: 5
    published_in: "Table 5-1"
    claim: "Leaf detection finds 57.14 % (8 of 14) of the green fruit in an unripe-fruit scene."
    quote: "Counted number of fruit was shown in Table 5-1. … | Number of fruit | 15 | 14 | … | Detection rate | 86.6% | 57.14% |"
    published: "57.14 % of unripe fruit detected (8 of 14, Fig 5-7 B)"
    published_value: 57.14
    unit: "%"
    sweep: fruit_detection
    where: {grove.light.sun_azimuth_deg: 180, pipeline.detection.segment_size_px: 8}
    metric: detection.leaf_points.front_lit.unripe.recall
    scale: 100
    test: {within: [28.9, 82.3]}
    test_reason: "57.14 % rests on 14 fruit: its 95 % Clopper–Pearson interval for 8 of 14 is 28.9–82.3 %; reproduced when the testbed's whole interval lies in it."
    conditions: "As the ripe claim: front-lit, 8-px segments, leaf-detection points scored one to one; 5 seeds, 1,737 visible unripe fruit instances."
  - id: table5-1-ripe-detected-more
    chapter: 5
    published_in: "Table 5-1"
    claim: "Leaf detection detects ripe (mature) fruit more often than unripe (immature) fruit."
    quote: "Counted number of fruit was shown in Table 5-1. Mature fruit was detected more than immature fruit."
    published: "86.6 % ripe vs 57.14 % unripe"
    published_value: null
    unit: "percentage points (ripe − unripe recall)"
    sweep: fruit_detection
    where: {grove.light.sun_azimuth_deg: 180, pipeline.detection.segment_size_px: 8}
    metric: detection.leaf_points.front_lit.ripe.recall
    versus: detection.leaf_points.front_lit.unripe.recall
    combine: difference
    scale: 100
    test: {at_least: 0}
    test_reason: "'Detected more' is a sign: the ripe recall less the unripe recall, paired by seed, must be above zero."
    conditions: "Same points as the two rate claims (front-lit, 8-px segments, 5 seeds); the difference is taken per seed before the mean."
  # ---------------------------------------------------------------- chapter 6: tracking
  - id: fig6-4-mesh-diverges-over-10pct-occlusion
    chapter: 6
    published_in: "Fig 6-4 B"
    claim: "With more than about 10 % of the features occluded (18.99 % in Fig 6-4 B) the active mesh's estimate diverges."
    quote: "When an occlusion of over 10% occurs, the estimation diverges as illustrated in Figure 6-4 B) because too many occlusions violate the assumption of an active mesh."
    published: "diverges above 10 % occlusion (Fig 6-4 B: 18.99 %)"
    published_value: null
    unit: "px per frame (error growth with track age)"
    sweep: tracking_models
    where: {pipeline.tracking.dropout: 0.2, pipeline.tracking.noise_px: 0}
    metric: tracking.active_mesh_as_printed.error_growth_px_per_frame
    test: {at_least: 0}
    test_reason: "Diverging means the error grows as the estimate goes on: the least-squares slope of the error against each track's age must be positive."
    conditions: "The dissertation's assumptions (each feature measured where it truly is, no noise: 'only the effect of occlusion'), 20 % per-frame dropout as the occlusion, the mesh with eq 6-3's α as printed; 5 seeds along a rendered row."
  - id: fig6-14-tree-below-feature-noise
    chapter: 6
    published_in: "Fig 6-14 B"
    claim: "The multilayered active tree's error is smaller than the noise on the features it is given."
    quote: "Figure 6-14 B) shows that the norm error of a multilayered active tree was smaller than that of noise-added features."
    published: "tree's norm error below the noise-added features'"
    published_value: null
    unit: "× (tree error / noisy features' error)"
    sweep: tracking_models
    where: {pipeline.tracking.dropout: 0, pipeline.tracking.noise_px: 2}
    metric: tracking.active_tree_per_layer_noise.median_error_px
    versus: tracking.lk_nodes.median_error_px
    combine: ratio
    test: {at_most: 1}
    test_reason: "'Smaller than' the noise-added features: the tree's median error over the noisy measurements' own (lk_nodes on the truth measurement is exactly the noise-added features) must be below 1."
    conditions: "Features consistently detected (no dropout), Gaussian noise σ = 2 px on every measurement (the sweep's middle level: the dissertation gives none), less on higher layers as it assigned it (σ / 2^l); paired by seed over 5 seeds."
  - id: ch6-tree-ten-times-faster
    chapter: 6
    published_in: "Ch 6 Conclusions"
    claim: "The multilayered active tree computes more than ten times faster than the active mesh."
    quote: "The optical flow through these methods resulted in resistance to noise. The computation speed of was faster over ten times than that of an active mesh."
    published: "over 10 × faster than the active mesh"
    published_value: 10
    unit: "×"
    not_measurable: "Speed is wall time: each run writes it to tracking/timing.csv (ms per frame), not to metrics.json, so no committed summary.csv holds it; and on the shared 2-core machine the reference sweeps ran on, wall times of trackers in one process are not a controlled comparison."
  # ---------------------------------------------------------------- chapter 7: mosaicing
  - id: fig7-13-roll-leaves-the-mosaic
    chapter: 7
    published_in: "Fig 7-13"
    claim: "A camera whose image axis is not parallel to the travel makes the lengthy mosaic drift out of its upper or lower boundary before long."
    quote: "If the horizontal axis of an image and the direction of a camera motion are not parallel, the mosaicing image will be out of the upper or lower boundary before long as shown in Figure 7-13."
    published: "out of the upper or lower boundary before long"
    published_value: null
    unit: "px per 10 m (vertical drift toward the boundary)"
    sweep: mosaic_row
    where: {platform.vehicle.vibration.amplitude_m: 0.01, platform.vehicle.camera_mount.y_m: 0, platform.vehicle.camera_mount.roll_deg: 2}
    metric: mosaic.crop_edge.vertical_deviation_px_per_10m
    absolute: true
    test: {at_least: 12}
    test_reason: "Table 7-1's 640×480 mosaic tile holds the 320×240 video with 120 px to spare above and below; 'before long' read as within 100 m of row (a grove row is longer) is a drift of at least 12 px per 10 m, up or down: its magnitude counts."
    conditions: "The crop-edge method on the scouting camera (Table 7-1, 10 fps) along a 6.4-m pass at 0.4 m/s, near the canopy (alley centre), 1 cm vibration, camera rolled 2°; one run, no interval."
  - id: fig7-9-crop-edge-less-discord
    chapter: 7
    published_in: "Fig 7-9; Ch 10"
    claim: "The crop-edge mosaic shows less parallax discordance than ordinary homography mosaicing (the MATLAB panorama demo)."
    quote: "A cropping edge mosaicing method showed that it can minimize the discordance caused by the parallax effect."
    published: "minimises parallax discordance (against the MATLAB demo's skewed panorama)"
    published_value: null
    unit: "× (crop-edge seam discord / homography chain's)"
    sweep: mosaic_row
    where: {platform.vehicle.vibration.amplitude_m: 0.01, platform.vehicle.camera_mount.y_m: 0, platform.vehicle.camera_mount.roll_deg: 0}
    metric: mosaic.crop_edge.seam_discord
    versus: mosaic.homography_chain.seam_discord
    combine: ratio
    test: {at_most: 1}
    test_reason: "'Minimize the discordance' against the alternative it was shown beside: the crop-edge mosaic's seam discord (grey levels across its seams) must not exceed plain homography chaining's on the same frames."
    conditions: "Near the canopy (alley centre, the most parallax), 1 cm vibration, no roll; both methods on the same 10-fps frames of one run, no interval."
  # ---------------------------------------------------------------- chapter 8: 3D reconstruction
  - id: fig8-11-eight-point-noise
    chapter: 8
    published_in: "Fig 8-11"
    claim: "Noise within ±4 px on the interest points gives the 8-point algorithm a reconstruction error of about 6.33 in at 15 in from the object."
    quote: "The norm error of reconstruction was 6.3264 [in] when cameras were placed at 15 [in] away from the object in this test."
    published: "6.3264 in at ±4 px, 15 in away"
    published_value: 6.3264
    unit: "in"
    sweep: eight_point_vs_plucker
    where: {pipeline.reconstruct.pixel_noise_px: 4, pipeline.reconstruct.max_matches_per_pair: 12}
    metric: recon_control.eight_point.median_error_in
    test: {within: [3.16, 12.65]}
    test_reason: "Reproducing a single published magnitude from a different scene: the same order, within a factor of two of 6.3264 in either way."
    conditions: "Truth correspondences with uniform ±4 px noise added (the purposely added noise of Fig 8-11), 12 correspondences a pair (the icosahedron base model's 12 vertices), the arm's 20-shot scan at 15 in; median error (the dissertation's 'norm error' is unstated in kind); one run."
  - id: fig8-12-integer-pixels-unacceptable
    chapter: 8
    published_in: "Fig 8-12 B"
    claim: "Integer pixel coordinates (round-off) alone make the 8-point reconstruction unacceptable."
    quote: "However, in the case of integer type interest points, the reconstruction was unacceptable in both systems."
    published: "unacceptable with integer-pixel interest points"
    published_value: null
    unit: "in"
    sweep: eight_point_vs_plucker
    where: {pipeline.reconstruct.pixel_noise_px: 0.5, pipeline.reconstruct.max_matches_per_pair: 12}
    metric: recon_control.eight_point.median_error_in
    test: {at_least: 1}
    test_reason: "Unacceptable for harvesting read as the median vertex off by at least 1 in — the testbed's own outlier bar (outlier_share: error over 1 in), a third of a fruit's diameter."
    conditions: "Truth correspondences with uniform ±0.5 px noise (integer round-off's size), 12 correspondences a pair as in Fig 8-11, at 15 in; one run."
  - id: fig8-23-locally-correct-globally-offset
    chapter: 8
    published_in: "Fig 8-23"
    claim: "With an error in the arm's reported motion (about 3 in between samples), each reconstruction is locally correct but offset globally."
    quote: "… which means reconstruction is locally correct. However, since the motion information from the robot manipulator is not quite accurate, reconstructed icosahedrons at each motion did not coincide globally as shown in Figure 8-23 C)."
    published: "locally correct, globally offset (motion error about 3 in)"
    published_value: null
    unit: "× (raw error / error after per-pair alignment)"
    sweep: pose_bias_vs_jitter
    where: {platform.arm.reported_pose_error.bias_position_m: 0.0762, platform.arm.reported_pose_error.position_m: 0}
    metric: recon.plucker.median_error_m
    versus: recon.plucker.aligned_median_error_m
    combine: ratio
    test: {at_least: 10}
    test_reason: "Locally correct yet globally discordant: the raw error (global offset) must dominate the error left after each pair's best similarity onto the truth (its shape) by an order of magnitude."
    conditions: "Plücker triangulation on the real front end (guided matching) with a constant 3-in bias on the reported poses and no per-frame jitter, 20 shots at 15 in; one run."
  - id: fig8-25-plucker-beats-eight-point
    chapter: 8
    published_in: "Fig 8-25"
    claim: "Plücker-line triangulation from the arm's motion reconstructs better than the 8-point algorithm."
    quote: "Therefore, it is regarded that a Plücker coordinates system using a single point to compute, yields better performance than an 8 point algorithm using a set of coupled points for 3D reconstruction."
    published: "Plücker better; the 8-point's reconstruction 'looks impractical'"
    published_value: null
    unit: "× (8-point error / Plücker error)"
    sweep: eight_point_vs_plucker
    where: {pipeline.reconstruct.pixel_noise_px: 0, pipeline.reconstruct.max_matches_per_pair: 1000}
    metric: recon.eight_point.median_error_in
    versus: recon.plucker.median_error_in
    combine: ratio
    test: {at_least: 1}
    test_reason: "'Better performance' is the comparison itself: the 8-point's median error over Plücker's must exceed 1."
    conditions: "Both on the real front end of the indoor-like experiment (unguided matching for the 8-point, guided for Plücker), no added noise, up to 1000 matches a pair, 20 shots at 15 in; one run."
  # ---------------------------------------------------------------- chapter 9: LADAR volumetry
  - id: ch9-volume-with-accurate-motion
    chapter: 9
    published_in: "Fig 9-9; Ch 9 Conclusion"
    claim: "Given accurate motion, the vertical-lateral LADAR scan reconstructs the canopies and their volumes well."
    quote: "The visual result shows that the algorithm works well. However, this result is obtained under the assumption that motion information is accurate."
    published: "works well with accurate motion (visual result, no figure)"
    published_value: null
    unit: "% (median |volume error|)"
    sweep: ladar_volume
    where: {sensors.ladar.beams: 180, sensors.gps.preset: rtk, platform.vehicle.speed_mps: 0.4, platform.vehicle.vibration.amplitude_m: 0}
    metric: volumetry.volume_errors.delaunay.median_abs_pct
    test: {at_most: 10}
    test_reason: "The dissertation states no accuracy; 'works well' read as the ±10 % bar usual for canopy volume (the testbed's within_10pct_share): each seed's median |error| of the fully seen canopies against their true hulls at most 10 %."
    conditions: "The dissertation's 180-beam LADAR on the rear axle, RTK GPS (the accurate motion), 0.4 m/s, no vibration, Delaunay tetrahedra as in Fig 9-15; 8 trees a grove seen from both alleys, 5 seeds."
  - id: ch9-volume-sensitive-to-positioning
    chapter: 9
    published_in: "Ch 9 Conclusion"
    claim: "The volumes are sensitive to the motion: a positioning system less accurate than assumed spoils them."
    quote: "However, since the precision of result is sensitive to motions, a more accurate positioning system is needed."
    published: "sensitive to motion; a more accurate positioning system is needed"
    published_value: null
    unit: "% (median |volume error|)"
    sweep: ladar_volume
    where: {sensors.ladar.beams: 180, sensors.gps.preset: dgps, platform.vehicle.speed_mps: 0.4, platform.vehicle.vibration.amplitude_m: 0}
    metric: volumetry.volume_errors.delaunay.median_abs_pct
    test: {at_least: 10}
    test_reason: "The counterpart of the accurate-motion claim: with DGPS, a receiver of the dissertation's kind, the median |volume error| must fail the same ±10 % bar."
    conditions: "As the accurate-motion claim but DGPS; a seed whose volumetry scored no canopy (none fully seen one to one) has no value and is left out of the mean."
  - id: table9-1-field-volumes
    chapter: 9
    published_in: "Table 9-1"
    claim: "The field grove's 12 canopies measured 11.079–64.874 m³ and 1.5466–2.9033 m high."
    quote: "The entire volume of a canopy is summation of each volume of tetrahedron, and the height of a canopy is just the maximum Z axis value among vertices. The results of each canopy are shown in Table 8-1."
    published: "12 canopies, 11.079–64.874 m³, 1.5466–2.9033 m"
    published_value: null
    unit: "m³"
    not_measurable: "Table 9-1 lists field trees of a real grove, with no ground truth to score them against; the testbed's canopies are drawn from the scenario's own ranges (1.8–2.8 m high), so matching their sizes would test the scenario, not the method. Its accuracy claims are the two above."
