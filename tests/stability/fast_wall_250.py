# Stability suite: a wall fast enough to drive particles through itself although the step
# checks pass: the pile of fast_wall*.py pushed by wall 1 at 250.0 m/s with DT 1e-3 s.
# STABILITY-EXPECT: refused
# Why: the wall advances 0.25 m per step, R/240 (classifyWallSpeed: nothing), and the impact's
#   stiffening leaves DT 1e-3 far below the critical step. But it drives a resting 60 m sphere
#   0.56 R deep (Johnson), and a sphere backed by the pile about twice as deep: past R/2 free
#   (classifyWallImpact: refused) the wall reaches centres whatever DT.
# Observed: refused, so not compiled; through the C ABI (EngineSuite.FastWallDrivesThrough...)
#   the push at DT 1e-3 runs to the end without a guard stop or a deep-contact count and leaves
#   3 of the 75 particles behind the wall, with a residual of only 2.3e-2 (below the summary's
#   0.1 flag: silently wrong); at 220 m/s (0.51 R) none, at 200 m/s (0.47 R) none.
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
WALL id 1 xv 250.0
IMPLE wall id 1 xmove 500.0
STOP
