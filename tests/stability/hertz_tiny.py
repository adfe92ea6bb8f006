# Stability suite: Hertz with tiny particles: 1 mm spheres (G 2.9e9, nu 0.2, rho 2500),
# starting as a compressed triangular lattice (LOAD, overlap 1e-2 R, 6 loaded contacts each).
# STABILITY-EXPECT: stable
# Why: hn = 2.65e5 N/m^1.5 (R~ = R); at the overlap U = 1e-5 m the tangent stiffness per
#   contact k_n = 5.13e5 N/m; sqrt(m/(6 k_n)) = 1.85e-6 s; guaranteed step 2.61e-6 s,
#   critical 3.69e-6 s. DT 2e-6 s is 0.77 of the guaranteed step. Everything scales with R:
#   hertz_huge.py is the same scene 1e6 times larger, with every time 1e6 times longer.
# Observed: LAMMPS, the same lattice (periodic): limit 3.69e-6..3.77e-6 s; with FRIC 0.5 the
#   shear springs lower it to 1.75e-6..1.79e-6 s (the checker then gives 1.75e-6 guaranteed).
START
SET disk off
BOX left 0.0 right 0.027 bottom 0.0 height 0.023 kn=0e10 ks=0e10 fric 0.0
WALL ID 0, NODES ( 0.0 , 0.001 ) ( 0.027 , 0.001 ), FRIC 0.0
WALL ID 1, NODES ( 0.001 , 0.023 ) ( 0.001 , 0.0 ), FRIC 0.0
WALL ID 2, NODES ( 0.025885 , 0.0 ) ( 0.025885 , 0.023 ), FRIC 0.0
WALL ID 3, NODES ( 0.027 , 0.0219572961 ) ( 0.0 , 0.0219572961 ), FRIC 0.0
LOAD inputs/lattice_r1e-3_u1e-2.dat
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.0, hertz
SET DT 2e-6, GRAVITY 0.0, 0.0
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
