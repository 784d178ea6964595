"""The simulator in the loop: a grove built once, then the camera rendered wherever a planner
asks, the arm moved by its own inverse kinematics, and the truth of what each frame shows — for
active perception (where should the arm look next?) — and the episode written as a Recording
that every score, `grove score`, `grove figures` and `grove report` read."""

import os

from . import _core


class _Part:
    def __init__(self, world):
        self._world = world


class Camera(_Part):
    """The scenario's camera (its lens, noise and exposure) over the world's grove."""

    @property
    def intrinsics(self):
        """width, height, fx, fy, cx, cy, skew, distortion [k1 k2 p1 p2 k3] (OpenCV's pixels)."""
        return self._world.intrinsics()

    def render(self, pose, t=0.0):
        """The frame the camera at `pose` (world_from_camera: 7 numbers tx ty tz qx qy qz qw, or a
        4×4 matrix; x right, y down, z along the view) delivers at time t: (rgb H×W×3 uint8, depth
        H×W float32 metres along the optical axis (NaN: no surface), ids H×W uint32). Each render is
        the episode's next frame (its noise stream), as a run's frames are."""
        return self._world.render(pose, float(t))

    @property
    def frames(self):
        """How many frames the episode has rendered."""
        return self._world.frames()


class Ladar(_Part):
    """The scenario's LADAR (its pattern, range, noise) over the world's grove (Embree)."""

    def scan(self, pose, t=0.0):
        """One scan by the LADAR at `pose` (world_from_ladar, held still over the scan) from time t:
        a structured array of its beams — t_s, scan, beam, angle_rad, elevation_rad, range_m (as
        reported: noisy; the max range where nothing returns), clean_range_m, id (what it hit; 0
        nothing), ox_m, oy_m, oz_m, dx, dy, dz (the true world ray). Each scan draws its noise from
        its own streams (the episode's scan number, the beam): the same calls give the same bytes."""
        return self._world.scan(pose, float(t))


class Gps(_Part):
    """The scenario's GPS (its preset's noise, bias, multipath)."""

    def fix(self, t):
        """A vehicle scenario's fix at time t of its drive (the last one at or before t, at the
        GPS's rate; the antenna is the LADAR's, as in `grove run`): the run's fix of that time,
        field for field (t_s, true and reported ENU, lat_deg, lon_deg, alt_m, quality)."""
        return self._world.gps_fix(float(t))[0]

    def fixes(self, t, positions):
        """Fixes at the GPS's rate along an antenna track: t (N s, increasing) and positions (N×3,
        ENU m, linear between): t_s, true_e_m, true_n_m, true_u_m, e_m, n_m, u_m (reported),
        lat_deg, lon_deg, alt_m (WGS-84, ellipsoidal), quality."""
        return self._world.gps_fixes(t, positions)


class Truth(_Part):
    """What only the simulator knows."""

    @property
    def fruits(self):
        """Every fruit: id, tree, x_m, y_m, z_m (its centre, world ENU), radius_m, ripe (truth/fruits.csv's rows)."""
        return self._world.fruits()

    def visible(self, ids, pose):
        """The fruit an ids image rendered at `pose` shows: a dict per fruit with id, ripe, u, v
        (its centre's pixel), radius_px and visible_fraction (the share of its projected disk that
        shows it: the fruit-detection scorer's test, where 0.3 counts it as visible)."""
        return self._world.visible(ids, pose)


class Arm(_Part):
    """The harvesting arm of an arm scenario, parked where the scenario parks it."""

    @property
    def base_pose(self):
        """world_from_base (7 numbers): the trailer's frame."""
        return self._world.arm_base_pose()

    def ik(self, target):
        """Joint angles (7, rad) that put the camera at the world_from_camera `target` (within
        10 µm and 1e-5 rad), seeded by the joints now; ValueError, saying how close the joints
        come, where none do."""
        return self._world.arm_ik(target)

    def reachable(self, target):
        """Whether some joint angles put the camera at `target` (ik would not raise)."""
        return self._world.arm_reachable(target)

    def set_joints(self, q):
        """Moves the arm to q (7 angles, rad; ValueError naming the joint outside its limits)."""
        self._world.arm_set_joints(q)

    @property
    def joints(self):
        return self._world.arm_joints()

    def camera_pose(self):
        """world_from_camera at the joints now: what camera.render takes."""
        return self._world.arm_camera_pose()

    def zigzag(self):
        """The scenario's stop-and-shoot zigzag as `grove run` plans it: a dict of `planned` (N×7
        camera poses), `reached` (N bool), and the frames the run renders of it, `capture_t` (M s)
        and `capture_poses` (M×7: the camera where the joints put it)."""
        return self._world.arm_zigzag()


class Vehicle(_Part):
    """The scouting vehicle of a vehicle scenario on its planned drive (its path, pure pursuit,
    vibration: as `grove run` drives it), at the pace the program sets: step(dt) moves its clock."""

    def step(self, dt):
        """Drives on for dt seconds (≥ 0; it stops at the drive's end); returns the drive's time."""
        return self._world.vehicle_step(float(dt))

    @property
    def t(self):
        return self._world.vehicle_t()

    @property
    def end_t(self):
        """When the drive ends (s)."""
        return self._world.vehicle_end()

    def pose(self, frame="vehicle"):
        """world_from_vehicle (the rear axle's centre) now, or where its "camera" or "ladar" sits
        (the GPS antenna is the LADAR's): what camera.render and ladar.scan take."""
        return self._world.vehicle_pose(frame)


class World:
    """A scenario's grove and sensors, built once (`World(scenario)`: a Scenario or its file), for
    a program that decides where to look. ScenarioError for a scenario the grove program would refuse."""

    def __init__(self, scenario):
        from .scenario import Scenario
        if not isinstance(scenario, Scenario):
            scenario = Scenario.load(scenario)  # a scenario file
        self.scenario = scenario
        self._world = _core.World(scenario._handle)
        self.camera = Camera(self._world)
        self.truth = Truth(self._world)
        self.ladar = Ladar(self._world)
        self.gps = Gps(self._world)
        self._parts = {}

    def _platform(self, name, check, part):
        if self._parts.get(name) is None:
            check()  # refuses a scenario whose platform is another
            self._parts[name] = part(self._world)
        return self._parts[name]

    @property
    def arm(self):
        """The arm (an arm scenario only: ValueError otherwise)."""
        return self._platform("arm", self._world.arm_joints, Arm)

    @property
    def vehicle(self):
        """The vehicle (a vehicle scenario only: ValueError otherwise)."""
        return self._platform("vehicle", self._world.vehicle_t, Vehicle)

    def record(self, out, pipeline=True):
        """Writes the episode as an ordinary run folder `out` (never an existing one): every frame
        rendered so far, in order (camera/ with the poses as the platform's reported-pose model
        reports them; truth/ depth, ids and true poses), every LADAR scan (ladar/scans.csv,
        truth/ladar_clean.csv, truth/ladar_poses.tum) and GPS fix (gps/fixes.nmea), the grove's
        truth, its whole-tree views when a frame was rendered (truth/tree_views/, as `grove run`
        draws them) and scenario.yaml. With `pipeline`, the scenario's stages then run on it as `grove
        run` runs them after its simulation — the reconstruction, detection, tracking, volumetry
        the scenario enables, scored against the truth into metrics.json (Run.summary: their
        headline). Returns it as a Run."""
        from .recording import Run
        path, summary = self._world.record(os.fspath(out), bool(pipeline))
        return Run(os.fspath(path), summary or None)
