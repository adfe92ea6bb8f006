# Stability suite: 10^6 particles. The manual's material at a tenth of its size (6/8 m Hertz
# spheres) filling a 40 km x 7 km region (GEN stops when the region is full).
# STABILITY-EXPECT: stable
# Why: 6 m spheres at the bottom of a 7 km pile carry 778x their weight per contact:
#   sqrt(m/k_tran) x 0.845 (DAMP 0.4) gives guaranteed 6.95e-3 s, critical 9.8e-3 s.
#   DT 5e-3 is 0.72 of the guaranteed step. The Hertz step scales with R, and with the
#   load only as F^(-1/6), so a tenfold smaller particle needs about a tenfold smaller DT.
# Size: 1e6 particles x 2000 steps (bench size); the suite runs it with CYC cut to 100 steps
#   (runners/run_compiled_suite.py SHORT_RUNS: about 20 s, 0.6 GB): residual 2.0e-3, FRAC 0.4 -1.6e-3.
START
SET disk off
BOX left 0.0 right 41000.0 bottom 0.0 height 8000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 40000.0 , 10.0 ), fric 0.0
WALL ID 1, NODES ( 10.0 , 7000.0 ) ( 10.0 , 10.0 ), fric 0.0
WALL ID 2, NODES ( 40000.0 , 10.0 ) ( 40000.0 , 7000.0 ), fric 0.0
GEN NUM 1000000 rad discrete 6.0 8.0, x ( 10.0, 40000.0 ), y ( 10.0, 7000.0 ), GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-3, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 2000
STOP
