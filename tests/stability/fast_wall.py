# Stability suite: a wall moving fast enough to cross a particle radius in a few steps:
# a 2 km x 1 km pile of the manual's 60/80 m Hertz spheres pushed by wall 1 at 2000.0 m/s.
# STABILITY-EXPECT: refused
# Why: the wall advances 2000 m/s x 0.05 s = 100 m per step, more than the 60 m radius: a
#   particle centre can pass to the wall's passive side in one step and fall through the
#   one-sided wall (classifyWallSpeed: refused at one radius per step). And at any DT the wall
#   drives 2.98 R deep into a resting 60 m sphere (Johnson, classifyWallImpact: refused; see
#   fast_wall_fine_dt.py), so SET FRAC is refused too. The impact also stiffens the contacts:
#   guaranteed 0.038 s, critical 0.054 s (warned at DT 0.05).
# Observed: through the C ABI the guard stops it 3 steps into the push at DT 0.05; pushed at DT
#   0.01 or 0.002 s the guard stops it too (a centre reaching the other body within a step).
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
WALL id 1 xv 2000.0
IMPLE wall id 1 xmove 500.0
STOP
