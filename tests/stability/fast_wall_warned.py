# Stability suite: a wall moving fast enough to cross a particle radius in a few steps:
# a 2 km x 1 km pile of the manual's 60/80 m Hertz spheres pushed by wall 1 at 200.0 m/s.
# STABILITY-EXPECT: warned
# Why: the wall advances 200 m/s x 0.05 s = 10 m per step, a sixth of the 60 m radius
#   (classifyWallSpeed: warned above a tenth), and drives a resting 60 m sphere 0.47 R deep
#   (Johnson: 28 m; classifyWallImpact: warned above R/4, refused above R/2). Its impacts
#   (3.99e12 N on a 60 m sphere) raise the contact stiffness: guaranteed 0.060 s, critical
#   0.085 s, so DT 0.05 itself passes.
# Observed: LAMMPS, a 60 m sphere hitting another at 200 m/s, undamped: gains energy above
#   0.216..0.221 s; at 2 m/s above 0.498..0.509 s (both above the predicted critical steps).
#   Our engine runs it to the end (residual 4.3e-3); the pile behind the struck spheres drives
#   contacts to 0.90 R (52 counted as physically deep by the guard, which warns), and no
#   particle passes the wall (also at DT 1e-3; at 250 m/s 3 do: fast_wall_250.py).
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
WALL id 1 xv 200.0
IMPLE wall id 1 xmove 500.0
STOP
