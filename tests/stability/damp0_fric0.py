# Stability suite: DAMP 0 with FRIC 0: nothing dissipates. A linear pile (KN = KS = 1e9,
# 0.4/0.5 m discs, 30 m high) settles under gravity with no damping and no friction, so it
# never comes to rest and the energy ledger's residual is the integration error alone.
# STABILITY-EXPECT: stable
# Why: K = 5e8 N/m per contact, 0.4 m discs (m = 1257 kg): sqrt(m/(4 K)) = 7.9e-4 s (no
#   damping factor); guaranteed step 1.12e-3 s, critical 1.59e-3 s. DT 5e-4 s is 0.45 of
#   the guaranteed step. Energy must stay bounded, and its residual shrink as DT shrinks.
# Observed: LAMMPS, a settled pile of the same discs (KN 1e9, undamped): limit 1.39e-3 s.
# Our engine: runs 20000 steps, residual 0.023 (10 particles bounced out of the open top).
#   Relative residual after 2 s: 0.46 at DT 1e-3 (stable but far from accurate near the
#   limit), 2.0e-3 at 5e-4, 2.0e-3 at 2.5e-4, 4e-4 at 1.25e-4: collisions make the
#   convergence irregular; docs/accuracy.md has the DT study.
START
SET disk on
BOX left 0.0 right 22.0 bottom 0.0 height 40.0 kn=1e9 ks=1e9 fric 0.0
WALL ID 0, NODES ( 0.0 , 1.0 ) ( 21.0 , 1.0 ), KN 1e9 KS 1e9 FRIC 0.0
WALL ID 1, NODES ( 1.0 , 35.0 ) ( 1.0 , 1.0 ), KN 1e9 KS 1e9 FRIC 0.0
WALL ID 2, NODES ( 21.0 , 1.0 ) ( 21.0 , 35.0 ), KN 1e9 KS 1e9 FRIC 0.0
GEN NUM 1000 rad discrete 0.4 0.5, x ( 1.0, 21.0 ), y ( 1.0, 31.0 ), GROUP pile
PROP density 2.5e3, kn 1e9, ks 1e9, fric 0.0, damp 0.0
SET DT 5e-4, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 20000
STOP
