# The push scene of docs/accuracy.md at CI scale: the manual's chapter-3 push (SET disk off,
# 60/80 m Hertz spheres, DAMP 0.4) narrowed to 4 km as tests/stability/push_disk_off.py, with
# particles generated up to 5 km (not 10 km) and pushed 200 m. Why: a 10 km column collapses
# with impacts near 300 m/s whose Hertz overlap reaches the engine guard's R/2 at some DT and
# not at others (DT 0.0125 s: stopped at step 2593), and that scene's push is stopped after
# about 231 m at any DT (docs/stability.md §4). `vboxc --study dt push_4km.py --levels 3`.
START
SET disk off
BOX left 0.0 right 4100.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 4000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 4000.0 , 10.0 ) ( 4000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
GEN NUM 10000 rad discrete 60.0 80.0, x ( 10.0, 4000.0 ), y ( 10.0, 5000.0 ), COLOR black GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
CYC 3000
DEL RANGE y 4000.0 999000.0
CYC 1000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
PROP COLOR lg range y 0.0 2000.0
PROP COLOR green range y 2000.0 4000.0
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 200.0
STOP
