# Stability suite: very stiff linear contacts (KN = KS = 1e12 per ball, K = 5e11 N/m per
# contact) on light 1 mm discs (m = 7.85e-3 kg), starting as a compressed triangular lattice
# (LOAD, overlap 1e-3 R, every particle in 6 loaded contacts), frictionless, undamped.
# STABILITY-EXPECT: warned
# Why: the checker reads the LOAD file (packStatistics: coordination 6, overlap 1e-3 R);
#   sqrt(m/k_tran) = sqrt(m/(6 K)) = 5.12e-8 s; guaranteed step 7.24e-8 s, critical 1.023e-7 s.
#   DT 1.02e-7 s is at the critical step (0.997 of it), not above it: warned, not refused.
# Observed: LAMMPS, the same lattice (periodic): limit 1.023e-7..1.046e-7 s, i.e. right here.
#   Our engine, this bounded lattice (limit 9.08e-8 s over 2000 steps, docs/stability.md §4):
#   the guard stops it with its message, which a warned scene allows.
# The walls just touch the lattice (inputs/make_lattices.py).
START
SET disk on
BOX left 0.0 right 0.027 bottom 0.0 height 0.023 kn=1e12 ks=1e12 fric 0.0
WALL ID 0, NODES ( 0.0 , 0.001 ) ( 0.027 , 0.001 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 1, NODES ( 0.001 , 0.023 ) ( 0.001 , 0.0 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 2, NODES ( 0.0259885 , 0.0 ) ( 0.0259885 , 0.023 ), KN 1e12 KS 1e12 FRIC 0.0
WALL ID 3, NODES ( 0.027 , 0.0220430326 ) ( 0.0 , 0.0220430326 ), KN 1e12 KS 1e12 FRIC 0.0
LOAD inputs/lattice_r1e-3_u1e-3.dat
PROP density 2.5e3, kn 1e12, ks 1e12, fric 0.0, damp 0.0
SET DT 1.02e-7, GRAVITY 0.0, 0.0
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
