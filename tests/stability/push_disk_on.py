# Stability suite: the manual's push scene (chapter 3, deposition) with SET disk on, narrowed
# to 4 km so it runs at small size; the pile is still 10 km high, so the load is the manual's.
# STABILITY-EXPECT: refused
# Why: disc masses (rho*pi*R^2, unit thickness) are 4R/3 = 80x lighter than the spheres the
#   manual uses, so the Hertz contacts of the bottom 60 m particles (84x their weight each,
#   4 contacts) give sqrt(m/k_tran) = 0.0133 s; with DAMP 0.4 (x0.845) the guaranteed step is
#   0.0159 s and the critical step 0.0225 s. DT 0.05 is 2.2x the critical step.
#   The Rayleigh step (0.192 s) does not see the mass convention and would pass it.
# Observed: LAMMPS, push-like pile with disc masses: DT 0.05, 0.03, 0.02 diverge within
#   100 steps, 0.01 is stable (PHYSICS.md section 9); settled 5 km pile: limit 0.027 s.
# Our engine (C ABI, this geometry): stopped by the guard at step 50 (DT 0.05) and step 289
#   (DT 0.03); DT 0.02 and 0.01 run.
START
SET disk on
BOX left 0.0 right 4100.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 4000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 4000.0 , 10.0 ) ( 4000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
GEN NUM 10000 rad discrete 60.0 80.0, x ( 10.0, 4000.0 ), y ( 10.0, 10000.0 ), COLOR black GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 5000
STOP
