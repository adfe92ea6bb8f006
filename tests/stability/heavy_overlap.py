# Stability suite: particles loaded with heavy initial overlap: 60 m Hertz spheres (the
# manual's material) starting as a triangular lattice compressed to 10 % of R (U = 6 m).
# STABILITY-EXPECT: refused
# Why: the checker reads the LOAD file (overlap 0.1 R, coordination 6). At U = 6 m a contact
#   carries 3.9e11 N with tangent k_n = 9.7e10 N/m (the manual's DT 0.05 would be fine:
#   guaranteed step 0.088 s); critical 0.1245 s. DT 0.15 s is above the critical step.
#   Without the overlap (GEN, no load) the checker would see no stiffness at all.
# Observed: LAMMPS, the same lattice (periodic): limit 0.1245..0.1272 s; 0.15 diverges.
START
SET disk off
BOX left 0.0 right 1560.0 bottom 0.0 height 1330.0 kn=0e10 ks=0e10 fric 0.0
WALL ID 0, NODES ( 0.0 , 60.0 ) ( 1560.0 , 60.0 ), FRIC 0.0
WALL ID 1, NODES ( 60.0 , 1330.0 ) ( 60.0 , 0.0 ), FRIC 0.0
WALL ID 2, NODES ( 1491.0 , 0.0 ) ( 1491.0 , 1330.0 ), FRIC 0.0
WALL ID 3, NODES ( 1560.0 , 1265.99586 ) ( 0.0 , 1265.99586 ), FRIC 0.0
LOAD inputs/lattice_r60_u1e-1.dat
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.0, hertz
SET DT 0.15, GRAVITY 0.0, 0.0
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
