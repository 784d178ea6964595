<!-- An R1207-like 7-DOF serial arm (Robotics Research K-1207: alternating roll and pitch axes,
     about 1.3 m reach from the shoulder) on a stationary trailer welded to the world (a body
     without a joint). Frame: the trailer's, x forward, z up; the arm stands straight up at zero.
     The camera site's z axis is the optical axis, x image right, y image down (OpenCV); the
     MJCF camera beside it looks along its own -z with y up (MuJoCo's convention): the same view.
     Virtual Grove moves both to the scenario's mount and writes each arm run's copy, trailer
     parked and camera mounted, to <run>/arm/arm.xml. Position servos on every joint hold the
     arm against gravity (the "home" key: a working pose, the servos' targets at it). -->
<mujoco model="r1207_like">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 -9.81"/>
  <default>
    <!-- armature: the geared drives' reflected inertia; damping: the servos' velocity loop
         (MuJoCo integrates joint damping implicitly, so it may be stiff) -->
    <joint type="hinge" damping="1500" armature="2"/>
    <position kp="500000" ctrllimited="true"/>
    <geom rgba="0.75 0.75 0.78 1" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="trailer">
      <geom name="trailer_deck" type="box" size="0.7 0.45 0.15" pos="0 0 0.15" mass="300"/>
      <body name="link1" pos="0 0 0.30">
        <joint name="j1_roll" axis="0 0 1" range="-3.05 3.05"/>
        <geom type="cylinder" size="0.09 0.10" pos="0 0 0.10" mass="12"/>
        <body name="link2" pos="0 0 0.20">
          <joint name="j2_pitch" axis="0 1 0" range="-1.90 1.90"/>
          <geom type="capsule" fromto="0 0 0 0 0 0.275" size="0.07" mass="8"/>
          <body name="link3" pos="0 0 0.275">
            <joint name="j3_roll" axis="0 0 1" range="-3.05 3.05"/>
            <geom type="capsule" fromto="0 0 0 0 0 0.275" size="0.065" mass="7"/>
            <body name="link4" pos="0 0 0.275">
              <joint name="j4_pitch" axis="0 1 0" range="-2.60 2.60"/>
              <geom type="capsule" fromto="0 0 0 0 0 0.275" size="0.06" mass="6"/>
              <body name="link5" pos="0 0 0.275">
                <joint name="j5_roll" axis="0 0 1" range="-3.05 3.05"/>
                <geom type="capsule" fromto="0 0 0 0 0 0.275" size="0.055" mass="5"/>
                <body name="link6" pos="0 0 0.275">
                  <joint name="j6_pitch" axis="0 1 0" range="-2.00 2.00"/>
                  <geom type="capsule" fromto="0 0 0 0 0 0.12" size="0.05" mass="3"/>
                  <body name="link7" pos="0 0 0.12">
                    <joint name="j7_roll" axis="0 0 1" range="-3.05 3.05"/>
                    <geom type="cylinder" size="0.05 0.04" pos="0 0 0.04" mass="1.5"/>
                    <site name="flange" pos="0 0 0.08"/>
                    <site name="camera" pos="0 0 0.08"/>
                    <camera name="camera" pos="0 0 0.08" quat="0 1 0 0" fovy="45"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="j1" joint="j1_roll" ctrlrange="-3.05 3.05"/>
    <position name="j2" joint="j2_pitch" ctrlrange="-1.90 1.90"/>
    <position name="j3" joint="j3_roll" ctrlrange="-3.05 3.05"/>
    <position name="j4" joint="j4_pitch" ctrlrange="-2.60 2.60"/>
    <position name="j5" joint="j5_roll" ctrlrange="-3.05 3.05"/>
    <position name="j6" joint="j6_pitch" ctrlrange="-2.00 2.00"/>
    <position name="j7" joint="j7_roll" ctrlrange="-3.05 3.05"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0.6 0 1.2 0 0.8 0" ctrl="0 0.6 0 1.2 0 0.8 0"/>
  </keyframe>
</mujoco>
