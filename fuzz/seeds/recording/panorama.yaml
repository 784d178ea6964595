projection: pushbroom
px_per_m: 412.5
depth_m: 1.94
x0_m: -0.6
y0_m: -1.2
width: 1649
height: 990
world_from_view:
  tx: 2
  ty: -1.5
  tz: 1.2
  qx: 0.5
  qy: -0.5
  qz: 0.5
  qw: -0.5
