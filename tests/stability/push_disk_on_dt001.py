# Stability suite: push_disk_on.py with the time step the checker suggests (SET DT 0.01).
# STABILITY-EXPECT: stable
# Why: DT 0.01 s is below the guaranteed step 0.0159 s of the 60 m Hertz disks
#   (critical 0.0225 s); see push_disk_on.py. 25000 steps cover the same 250 s.
# Observed: LAMMPS: 0.01 is stable for the disc-mass pile (PHYSICS.md section 9). Our engine:
#   stable, energy residual 1e-3 (tests/unit/runtime/stability/EngineSuiteTest.cpp).
START
SET disk on
BOX left 0.0 right 4100.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 4000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 4000.0 , 10.0 ) ( 4000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
GEN NUM 10000 rad discrete 60.0 80.0, x ( 10.0, 4000.0 ), y ( 10.0, 10000.0 ), COLOR black GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 1e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 25000
STOP
