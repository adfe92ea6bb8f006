# Stability suite: particles leaving BOX. A 1 km pile of the manual's spheres stands on a
# floor wall with no side walls; it slumps sideways and the particles whose centres leave
# BOX (x < 0 or x > 2000) are removed, counted and reported; a group thrown upwards at
# 300 m/s leaves through the top.
# STABILITY-EXPECT: stable
# Why: removal takes stiffness away, never adds it. 1 km pile: guaranteed 0.095 s; counting
#   the thrown group's 300 m/s as an impact speed (it leaves BOX before it can come back):
#   guaranteed 0.0555 s. DT 0.05 passes either way. The run must report the removed count.
# Our engine: runs to the end; 22 particles removed and reported, residual 7e-5.
START
SET disk off
BOX left 0.0 right 2000.0 bottom 0.0 height 1500.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( -1000.0 , 10.0 ) ( 3000.0 , 10.0 ), fric 0.0
GEN NUM 2000 rad discrete 60.0 80.0, x ( 600.0, 1400.0 ), y ( 10.0, 1000.0 ), GROUP pile
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
PROP GROUP thrown RANGE y ( 800.0, 1000.0 )
SET DT 5e-2, GRAVITY 0.0, -9.8
INI yv 300.0 RANGE GROUP thrown
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 3000
STOP
