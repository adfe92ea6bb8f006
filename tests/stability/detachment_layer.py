# Stability suite: a zero-friction detachment layer under load (the manual's detachment
# example, section 5, at small size and self-contained): 4 km wide, 2 km pile; the lowest
# 500 m lose their bonds and their friction (FRIC 0, DEN 2.2e3) and the bonded layer above is
# pushed over them.
# STABILITY-EXPECT: stable
# Why: the layer's contacts have no shear stiffness (frictionless, unbonded) so they are
#   softer than the bonded layer above; the bonded 60 m spheres limit (rotation): guaranteed
#   0.0519 s, critical 0.0734 s on a 2 km pile. DT 0.05 is 0.96 of the guaranteed step.
#   (The same phase on the manual's 4 km pile is warned: see push_disk_off.py.)
START
SET disk off
BOX left 0.0 right 4100.0 bottom 0.0 height 3000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 4000.0 , 10.0 ), KN=0e10 KS=0e10 FRIC=0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 2500.0 ) ( 10.0 , 10.0 ), KN=0e10 KS=0e10 FRIC=0.0 COLOR blue
WALL ID 2, NODES ( 4000.0 , 10.0 ) ( 4000.0 , 2500.0 ), KN=0e10 KS=0e10 FRIC=0.0 COLOR red
GEN NUM 10000 rad discrete 60.0 80.0, x ( 10.0, 4000.0 ), y ( 10.0, 2500.0 ), GROUP ball_rand
PROP DENSITY 2.5e3, FRIC 0.0, SHEAR 2.9e9, POISS 0.2, DAMP 0.4, HERTZ
SET DT 5e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 3000
DEL RANGE y 2000.0 999000.0
CYC 500
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
PROP GROUP detachment RANGE y ( 0.0, 500.0)
BOND break RANGE GROUP detachment
PROP COLOR red FRIC 0.0 DEN 2.2e3 RANGE GROUP detachment
WALL ID 0 fric 0.0
WALL ID 1 fric 0.3
WALL ID 2 fric 0.3
WALL ID 1 XV 2.0
IMPLE WALL ID 1 XMOVE 500.0
STOP
