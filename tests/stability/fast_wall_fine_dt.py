# Stability suite: a wall moving fast enough to cross a particle radius in a few steps, at a DT
# small enough for the step checks: a 2 km x 1 km pile of the manual's 60/80 m Hertz spheres
# pushed by wall 1 at 2000.0 m/s with DT 1e-3 s for the push.
# STABILITY-EXPECT: refused
# Why: the wall advances 2 m per step, a thirtieth of the 60 m radius (classifyWallSpeed: no
#   warning), and the impact's stiffening gives critical 0.054 s (DT 1e-3 passes). But a wall
#   at 2000 m/s drives 2.98 R deep into a resting 60 m sphere (Johnson: (5mv²/(4h_n))^{2/5} =
#   179 m; classifyWallImpact: refused above R/2), so it passes particle centres and leaves
#   them on its passive side whatever DT: no DT resolves it.
# Observed: refused, so not compiled; through the C ABI (EngineSuite.FastWallDrivesThrough...)
#   the push at DT 1e-3 runs to the end without a guard stop or deep-contact warning and leaves
#   20 of the 75 particles behind the wall (residual 0.87); at 200 m/s (0.47 R) none.
START
SET disk off
BOX left 0.0 right 2100.0 bottom 0.0 height 1500.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 2000.0 , 10.0 ), fric 0.0
WALL ID 1, NODES ( 10.0 , 1000.0 ) ( 10.0 , 10.0 ), fric 0.0
WALL ID 2, NODES ( 2000.0 , 10.0 ) ( 2000.0 , 1000.0 ), fric 0.0
GEN NUM 2000 rad discrete 60.0 80.0, x ( 10.0, 2000.0 ), y ( 10.0, 1000.0 ), GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
SET DT 1e-3
WALL id 1 xv 2000.0
IMPLE wall id 1 xmove 500.0
STOP
