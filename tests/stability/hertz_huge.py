# Stability suite: Hertz with huge particles: 1 km spheres (G 2.9e9, nu 0.2, rho 2500),
# starting as a compressed triangular lattice (LOAD, overlap 1e-2 R, 6 loaded contacts each).
# STABILITY-EXPECT: stable
# Why: hertz_tiny.py scaled by 1e6: per contact k_n = 5.13e11 N/m, m = 1.05e13 kg;
#   sqrt(m/(6 k_n)) = 1.85 s; guaranteed step 2.61 s, critical 3.69 s. DT 2 s is 0.77 of the
#   guaranteed step. (A huge DT is right here: the check must not be an absolute cap.)
# Observed: LAMMPS, the same lattice (periodic): limit 3.69..3.77 s.
START
SET disk off
BOX left 0.0 right 27000.0 bottom 0.0 height 23000.0 kn=0e10 ks=0e10 fric 0.0
WALL ID 0, NODES ( 0.0 , 1000.0 ) ( 27000.0 , 1000.0 ), FRIC 0.0
WALL ID 1, NODES ( 1000.0 , 23000.0 ) ( 1000.0 , 0.0 ), FRIC 0.0
WALL ID 2, NODES ( 25885.0 , 0.0 ) ( 25885.0 , 23000.0 ), FRIC 0.0
WALL ID 3, NODES ( 27000.0 , 21957.2961 ) ( 0.0 , 21957.2961 ), FRIC 0.0
LOAD inputs/lattice_r1e3_u1e-2.dat
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.0, hertz
SET DT 2.0, GRAVITY 0.0, 0.0
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
