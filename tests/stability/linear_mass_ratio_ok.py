# Stability suite: neighbours whose masses differ by 1e4. The stiff lattice of
# linear_stiff_*.py (KN 1e12, 1 mm discs, 6 loaded contacts each) with half the particles,
# chosen at random (group light), given a density 1e4 times lower.
# STABILITY-EXPECT: stable
# Why: the light discs set the limit: m = 7.85e-7 kg, sqrt(m/(6 K)) = 5.12e-10 s; guaranteed
#   step 7.24e-10 s, critical 1.02e-9 s (the heavy ones: 100x longer).
#   DT 5e-10 s is 0.69 of the guaranteed step of the light discs: stable.
# Observed: LAMMPS, the same mixture (periodic lattice): limit 1.069e-9..1.092e-9 s.
START
SET disk on
BOX left 0.0 right 0.027 bottom 0.0 height 0.023 kn=1e12 ks=1e12 fric 0.0
WALL ID 0, NODES ( 0.0 , 0.001 ) ( 0.027 , 0.001 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 1, NODES ( 0.001 , 0.023 ) ( 0.001 , 0.0 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 2, NODES ( 0.0259885 , 0.0 ) ( 0.0259885 , 0.023 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 3, NODES ( 0.027 , 0.0220430326 ) ( 0.0 , 0.0220430326 ), KN 1e12 KS 1e12 FRIC 0.0
LOAD inputs/lattice_r1e-3_u1e-3_mixed.dat
PROP density 2.5e3, kn 1e12, ks 1e12, fric 0.0, damp 0.0
PROP density 0.25 range group light
SET DT 5e-10, GRAVITY 0.0, 0.0
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
