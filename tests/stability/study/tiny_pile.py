# The `vboxc --study dt` test scene (tests/stability/runners/check_study.py): about 150 of the manual's
# 60/80 m Hertz spheres settle in a 1 km box and a wall pushes them 50 m, with bonds, so the
# levels DT 0.05 s and 0.025 s differ measurably in a few seconds of running.
START
SET disk off
BOX left 0.0 right 1100.0 bottom 0.0 height 1500.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 1000.0 , 10.0 ), fric 0.0
WALL ID 1, NODES ( 10.0 , 1000.0 ) ( 10.0 , 10.0 ), fric 0.0
WALL ID 2, NODES ( 1000.0 , 10.0 ) ( 1000.0 , 1000.0 ), fric 0.0
GEN NUM 150 rad discrete 60.0 80.0, x ( 10.0, 1000.0 ), y ( 10.0, 1000.0 ), GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
CYC 1000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e6 sstrength 4e6 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 50.0
STOP
