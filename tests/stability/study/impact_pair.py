# A smooth scene for `vboxc --study dt` (docs/accuracy.md §4): two 70 m Hertz spheres meet at
# 2 m/s (PHYSICS §12 V3, no damping, no friction, no gravity) and separate; after 4 s the
# positions differ from the finest run only by the integration error, second order in DT.
START
SET disk off
BOX left -500.0 right 500.0 bottom -500.0 height 1000.0
BALL ID 1 X -71.0 Y 0.0 RAD 70.0 GROUP pair
BALL ID 2 X 71.0 Y 0.0 RAD 70.0 GROUP pair
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.0, hertz
INI xv 1.0 RANGE x -200.0 0.0
INI xv -1.0 RANGE x 0.0 200.0
SET DT 4e-2, GRAVITY 0.0, 0.0
CYC 100
STOP
