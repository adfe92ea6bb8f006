# Stability suite: enormous bond strengths (tstrength 1e30, sstrength 1e30) on a small push scene:
# the manual's 60/80 m Hertz spheres, a 2 km x 1 km bonded layer pushed 200 m by wall 1.
# STABILITY-EXPECT: stable
# Why: bonds that never break keep their springs (ebmod 2e8: k_n A = 1.9e10 N/m on 60 m
#   spheres) for the whole push; strength never enters the time step, stiffness does:
#   guaranteed 0.0567 s, critical 0.080 s. The run must stay bounded with every bond intact.
#   Deposition (2 km pile, fric 0): guaranteed 0.085 s. DT 0.05 passes both phases.
# Our engine: runs to the end, all 228 bonds intact, residual 1.3e-3.
START
SET disk off
BOX left 0.0 right 2100.0 bottom 0.0 height 2500.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 2000.0 , 10.0 ), fric 0.0
WALL ID 1, NODES ( 10.0 , 2000.0 ) ( 10.0 , 10.0 ), fric 0.0
WALL ID 2, NODES ( 2000.0 , 10.0 ) ( 2000.0 , 2000.0 ), fric 0.0
GEN NUM 4000 rad discrete 60.0 80.0, x ( 10.0, 2000.0 ), y ( 10.0, 2000.0 ), GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 3000
DEL RANGE y 1000.0 999000.0
CYC 500
PROP ebmod 2e8 gbmod 2e8 tstrength 1e30 sstrength 1e30 fric 0.3
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 200.0
STOP
