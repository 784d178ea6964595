"""The simulator in the loop: a World renders what `grove run` renders, byte for byte, at the
poses the run used; the arm's IK and limits; the truth of what a frame shows; the episode
recorded as a Recording; and every bad argument refused by name."""

import os
import subprocess
import threading

import cv2
import numpy as np
import pytest

import virtual_grove as vg
from conftest import SMALL, SOURCE

ARM = SOURCE / "tests/data/sweep/tiny_sweep.yaml"  # one tree, the arm's zigzag of 4 shots


@pytest.fixture(scope="module")
def world():
    return vg.World(vg.Scenario.load(ARM))


@pytest.fixture(scope="module")
def arm_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("arm") / "run"
    subprocess.run([vg.program(), "run", str(ARM), "--out", str(out), "--quiet"], check=True, capture_output=True)
    return vg.Recording(out)


def _millimetres(depth):  # as truth/depth holds it: to the nearest mm, halves away from zero
    mm = np.floor(depth.astype(np.float64) * 1000 + 0.5)
    return np.where(np.isnan(depth), 0, np.clip(mm, 1, 65535)).astype(np.uint16)


def test_the_world_renders_the_runs_frames_byte_for_byte(arm_run):
    world = vg.World(vg.Scenario.load(ARM))  # its own: the frame count keys the noise
    zigzag = world.arm.zigzag()
    assert zigzag["planned"].shape == (4, 7) and zigzag["reached"].all()
    assert len(zigzag["capture_t"]) == arm_run.frame_count == 4
    t, _ = arm_run.poses("truth/camera_poses.tum")
    np.testing.assert_allclose(zigzag["capture_t"], t, atol=1e-6)
    for k, (when, pose) in enumerate(zip(zigzag["capture_t"], zigzag["capture_poses"])):
        rgb, depth, ids = world.camera.render(pose, when)
        assert rgb.shape == (480, 640, 3) and rgb.dtype == np.uint8
        assert np.array_equal(rgb, arm_run.rgb(k))
        assert np.array_equal(ids, arm_run.ids(k))
        mm = cv2.imread(os.path.join(arm_run.path, f"truth/depth/{k:06d}.png"), cv2.IMREAD_UNCHANGED)
        assert np.array_equal(_millimetres(depth), mm)
    assert world.camera.frames == 4
    assert world.camera.intrinsics == arm_run.intrinsics


def test_the_visible_fruit_are_the_detection_scorers(world):
    pose = world.arm.zigzag()["capture_poses"][0]
    rgb, depth, ids = world.camera.render(pose)
    shown = world.truth.visible(ids, pose)
    assert shown, "the tiny tree's 100 fruit: some in view"
    fruit_ids = set(world.truth.fruits["id"])
    for f in shown:
        assert f["id"] in fruit_ids and 0 < f["visible_fraction"] <= 1
        # Every fruit with pixels near its projected centre shows in the ids image there.
        u, v = int(round(f["u"])), int(round(f["v"]))
        if f["visible_fraction"] > 0.9 and 0 <= u < 640 and 0 <= v < 480:
            assert ids[v, u] == f["id"]
    # Every fruit the image shows 20 pixels of has its disk there, and the other way round.
    fruit_pixels = ids[vg.class_of(ids) == vg.CLASSES["fruit"]]
    counts = dict(zip(*np.unique(fruit_pixels, return_counts=True)))
    assert {i for i, n in counts.items() if n >= 20} <= {f["id"] for f in shown}
    assert {f["id"] for f in shown} <= set(counts)


def test_the_arm_moves_where_ik_puts_it(world):
    target = world.arm.zigzag()["planned"][2]
    q = world.arm.ik(target)
    assert q.shape == (7,)
    world.arm.set_joints(q)
    np.testing.assert_allclose(world.arm.joints, q)
    pose = world.arm.camera_pose()
    np.testing.assert_allclose(pose[:3], target[:3], atol=1e-4)
    assert abs(abs(np.dot(pose[3:], target[3:])) - 1) < 1e-8
    far = target.copy()
    far[0] += 5.0  # 5 m away: out of reach
    assert not world.arm.reachable(far)
    with pytest.raises(ValueError, match=r"target: out of the arm's reach: its joints come no closer than \d"):
        world.arm.ik(far)
    base = world.arm.base_pose
    assert base.shape == (7,)


def test_an_episode_at_the_runs_poses_is_the_run(arm_run, tmp_path):
    # The zigzag's frames rendered from Python and recorded: the scenario's pipeline (truth
    # correspondences, every reconstruction method) scores the episode as it scored the run.
    world = vg.World(vg.Scenario.load(ARM))
    zigzag = world.arm.zigzag()
    for when, pose in zip(zigzag["capture_t"], zigzag["capture_poses"]):
        world.camera.render(pose, when)
    episode = world.record(tmp_path / "episode")
    assert episode.summary and "plucker" in episode.summary
    with open(os.path.join(arm_run.path, "metrics.json"), encoding="utf-8") as f:
        assert open(os.path.join(episode.path, "metrics.json"), encoding="utf-8").read() == f.read()
    for program in (["figures", episode.path], ["report", episode.path, "--out", str(tmp_path / "report")]):
        done = subprocess.run([vg.program(), *program], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    assert (tmp_path / "report/report.html").exists()


def test_the_episode_records_as_a_recording(world, tmp_path):
    episode = vg.World(vg.Scenario.load(ARM))
    poses = episode.arm.zigzag()["planned"][[3, 0]]  # a plan of its own: the last shot, then the first
    frames = [episode.camera.render(p, t) for t, p in zip((1.0, 2.0), poses)]
    run = episode.record(tmp_path / "episode", pipeline=False)
    assert run.frame_count == 2 and run.metrics is None
    for k, (rgb, depth, ids) in enumerate(frames):
        assert np.array_equal(run.rgb(k), rgb) and np.array_equal(run.ids(k), ids)
    t, true_poses = run.poses("truth/camera_poses.tum")
    np.testing.assert_allclose(t, [1.0, 2.0])
    np.testing.assert_allclose(true_poses[:, :3], poses[:, :3], atol=1e-6)
    assert len(run.fruits) == len(episode.truth.fruits)
    # The built-in scorers read it as a run: grove score of the reported trajectory.
    score = subprocess.run([vg.program(), "score", run.path, "--kind", "trajectory", os.path.join(run.path, "camera/poses.tum")],
                           capture_output=True, text=True)
    assert score.returncode == 0, score.stderr
    with pytest.raises(vg.RecordingError, match="exists"):
        episode.record(tmp_path / "episode")


def test_bad_arguments_are_refused_by_name(world):
    good = world.arm.zigzag()["planned"][0]
    with pytest.raises(ValueError, match=r"pose: shape 6; a pose is 7 numbers \(tx ty tz qx qy qz qw\) or a 4×4 matrix"):
        world.camera.render(good[:6])
    bad = good.copy()
    bad[3:] *= 2
    with pytest.raises(ValueError, match="pose: the quaternion .* has norm 2, not 1"):
        world.camera.render(bad)
    shear = np.eye(4)
    shear[0, 1] = 0.5
    with pytest.raises(ValueError, match="pose: the 4×4 matrix is not a rigid transform"):
        world.camera.render(shear)
    with pytest.raises(ValueError, match="pose: holds a number that is not finite"):
        world.camera.render(np.full(7, np.nan))
    with pytest.raises(ValueError, match="target: the quaternion"):
        world.arm.ik(bad)
    with pytest.raises(ValueError, match=r"q\[1\]: 9 rad is outside joint q2's limits \["):
        world.arm.set_joints([0, 9, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="q: 7 joint angles"):
        world.arm.set_joints([0, 0])
    with pytest.raises(ValueError, match="ids: an H×W uint32 array of the camera's 480×640 pixels"):
        world.truth.visible(np.zeros((10, 10), np.uint32), good)
    errors = []
    thread = threading.Thread(target=lambda: errors.append(pytest.raises(RuntimeError, world.camera.render, good)))
    thread.start()
    thread.join()
    assert errors and "use it from the thread that made it" in str(errors[0].value)
    vehicle = vg.World(vg.Scenario.from_dict(SMALL))
    with pytest.raises(ValueError, match="world.arm: the scenario's platform.type is vehicle, not arm"):
        vehicle.arm


def test_a_ladar_scan_meets_the_ground_where_it_is():
    # The quickstart's line scanner (180 beams over 180°, σ 1 cm) 0.5 m over the alley, turned over
    # (a half turn about x: its beams sweep the y–z plane below it): a ground return at h / |sin a|.
    world = vg.World(vg.Scenario.load(SOURCE / "scenarios/quickstart.yaml"))
    pose = [2.0, -3.0, 0.5, 1.0, 0.0, 0.0, 0.0]
    beams = world.ladar.scan(pose, t=4.0)
    assert len(beams) == 180 and set(beams["scan"]) == {0}
    assert beams["t_s"][0] == 4.0 and np.all(np.diff(beams["t_s"]) > 0) and beams["t_s"][-1] < 4.2
    ground = vg.class_of(beams["id"]) == vg.CLASSES["ground"]
    assert ground.sum() > 150
    np.testing.assert_allclose(beams["clean_range_m"][ground], 0.5 / np.abs(np.sin(beams["angle_rad"][ground])), atol=1e-9)
    origins = np.stack([beams["ox_m"], beams["oy_m"], beams["oz_m"]], axis=1)
    directions = np.stack([beams["dx"], beams["dy"], beams["dz"]], axis=1)
    np.testing.assert_allclose(origins, np.tile(pose[:3], (180, 1)), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(directions, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose((origins + directions * beams["clean_range_m"][:, None])[ground, 2], 0.0, atol=1e-9)
    noise = beams["range_m"][ground] - beams["clean_range_m"][ground]
    assert 0.007 < noise.std() < 0.013
    assert set(world.ladar.scan(pose)["scan"]) == {1}  # the episode's next scan
    again = vg.World(vg.Scenario.load(SOURCE / "scenarios/quickstart.yaml")).ladar.scan(pose, t=4.0)
    assert np.array_equal(again, beams)  # same seed, same scan number: the same bytes


def test_gps_fixes_along_a_track():
    world = vg.World(vg.Scenario.load(SOURCE / "scenarios/quickstart.yaml"))  # RTK at 1 Hz
    fixes = world.gps.fixes([0.0, 10.0], [[0.0, 0.0, 1.0], [10.0, 0.0, 1.0]])
    assert len(fixes) == 11
    np.testing.assert_allclose(fixes["t_s"], np.arange(11.0))
    np.testing.assert_allclose(fixes["true_e_m"], np.arange(11.0), atol=1e-12)
    error = np.hypot(fixes["e_m"] - fixes["true_e_m"], fixes["n_m"] - fixes["true_n_m"])
    assert error.max() < 0.15 and set(fixes["quality"]) == {4}
    assert abs(fixes["lat_deg"][0] - 29.64) < 1e-5 and abs(fixes["lon_deg"][0] + 82.35) < 1e-5
    with pytest.raises(ValueError, match=r"t\[1\]: 0 s; times must be finite and increasing"):
        world.gps.fixes([0.0, 0.0], [[0, 0, 0], [1, 0, 0]])
    with pytest.raises(ValueError, match=r"positions: an N×3 array \(ENU, m\), one row per time of t \(2\)"):
        world.gps.fixes([0.0, 1.0], [[0, 0, 0]])
    with pytest.raises(ValueError, match="pose: shape 3"):
        world.ladar.scan([0, 0, 1])


def test_the_vehicle_drives_the_runs_drive_at_the_programs_pace(small_run, tmp_path):
    world = vg.World(vg.Scenario.from_dict(SMALL))
    t, path = small_run.poses("truth/vehicle_path.tum")
    assert world.vehicle.t == 0.0 and abs(world.vehicle.end_t - 3.0) < 0.02
    np.testing.assert_allclose(world.vehicle.pose()[:3], path[0, :3], atol=2e-6)
    # The run's camera frames (2 a second), rendered where the drive has the camera then.
    for k in range(small_run.frame_count):
        if k:
            world.vehicle.step(0.5)
        rgb, _, ids = world.camera.render(world.vehicle.pose("camera"), world.vehicle.t)
        assert np.array_equal(rgb, small_run.rgb(k)) and np.array_equal(ids, small_run.ids(k))
    assert world.vehicle.step(10.0) == world.vehicle.end_t  # it stops at the drive's end
    # The GPS at any time of the drive: the run's fix of that time.
    for k, logged in enumerate(small_run.gps_fixes):
        fix = world.gps.fix(min(0.5 * k + 0.2, world.vehicle.end_t))  # between two fixes: the one before
        assert fix["t_s"] == 0.5 * k
        assert fix["quality"] == logged["quality"]
        assert (fix["lat_deg"], fix["lon_deg"]) == pytest.approx((logged["lat_deg"], logged["lon_deg"]), abs=1e-7)
    with pytest.raises(ValueError, match=r"t: -1 s is outside the drive's 0 … 3"):
        world.gps.fix(-1)
    row = np.searchsorted(t, 1.5)
    back = vg.World(vg.Scenario.from_dict(SMALL))
    back.vehicle.step(1.5)
    np.testing.assert_allclose(back.vehicle.pose()[:3], path[row, :3], atol=2e-6)
    # A scan and a GPS track from where it stands, recorded with the frames as one Recording.
    back.camera.render(back.vehicle.pose("camera"), 1.5)
    beams = back.ladar.scan(back.vehicle.pose("ladar"), 1.5)
    antenna = back.vehicle.pose("ladar")[:3]
    back.gps.fixes([0.0, 2.0], [antenna, antenna])
    run = back.record(tmp_path / "drive")
    assert run.frame_count == 1 and len(run.gps_fixes) == 5  # 2 Hz over 2 s
    np.testing.assert_allclose(run.ladar_scans["range_m"], beams["range_m"], atol=1e-6)
    np.testing.assert_allclose(run.ladar_clean["range_m"], beams["clean_range_m"], atol=1e-6)
    assert run.poses("truth/ladar_poses.tum")[1].shape == (1, 7)
    with pytest.raises(ValueError, match=r"dt: -1 s; a step is finite and at least 0"):
        back.vehicle.step(-1)
    with pytest.raises(ValueError, match="frame: 'lidar' is none of vehicle, camera, ladar"):
        back.vehicle.pose("lidar")
    with pytest.raises(ValueError, match="world.vehicle: the scenario's platform.type is arm, not vehicle"):
        vg.World(vg.Scenario.load(ARM)).vehicle


def test_what_a_hostile_caller_tries_is_refused_and_leaves_the_world_whole(tmp_path):
    # An arm whose scan plan fails is refused each time it is asked for (never half made).
    bad = vg.World(vg.Scenario.load(ARM).with_values({"platform.arm.path.tree": 2}))
    for _ in range(2):
        with pytest.raises(vg.ScenarioError, match="platform.arm.path.tree: tree 2 is not in the grove") as e:
            bad.arm.zigzag()
        assert e.value.file == "<dict>"
    world = vg.World(str(ARM))  # a file is a scenario too
    # Every call from another thread is refused, the LADAR's and the recording's too.
    pose = world.arm.zigzag()["planned"][0]
    for call in (lambda: world.ladar.scan(pose), lambda: world.record(tmp_path / "x"), lambda: world.arm.ik(pose)):
        errors = []
        thread = threading.Thread(target=lambda: errors.append(pytest.raises(RuntimeError, call)))
        thread.start()
        thread.join()
        assert errors and "use it from the thread that made it" in str(errors[0].value)
    # A q with one angle out of range changes no joint.
    before = world.arm.joints.copy()
    with pytest.raises(ValueError, match=r"q\[3\]"):
        world.arm.set_joints([0, 0, 0, 100, 0, 0, 0])
    np.testing.assert_array_equal(world.arm.joints, before)
    with pytest.raises(ValueError, match="pose: None; a pose is 7 numbers"):
        world.camera.render(None)
    with pytest.raises(ValueError, match="out: an empty path"):
        world.record("")
    with pytest.raises(ValueError, match=r"positions\[0\]: holds a number that is not finite"):
        world.gps.fixes([0, 1], [[0, 0, np.nan], [1, 1, 1]])
    with pytest.raises(ValueError, match=r"t: 1e\+12 s at 1 Hz is 1e\+12 fixes, over the 1e\+07 one call gives"):
        world.gps.fixes([0, 1e12], [[0, 0, 0], [1, 1, 1]])
