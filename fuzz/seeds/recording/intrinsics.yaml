width: 640
height: 480
fx: 800.5
fy: 801
cx: 320
cy: 240
skew: 0
distortion: [-0.2, 0.05, 0.001, -0.002, 0]  # k1 k2 p1 p2 k3
