# A push-like benchmark scene (the manual's push.py at a quarter of its width): Hertz, sphere
# masses, 3 walls; phase 1 settles without bonds, phase 2 pushes with elastic bonds.
START
SET disk off
BOX left 0.0 right 10000.0 bottom 0.0 height 6000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 9990.0 , 10.0 )
WALL ID 1, NODES ( 10.0 , 5000.0 ) ( 10.0 , 10.0 )
WALL ID 2, NODES ( 9990.0 , 10.0 ) ( 9990.0 , 5000.0 )
GEN NUM 100000 rad discrete 60.0 80.0, x ( 10.0, 9990.0 ), y ( 10.0, 4000.0 ) GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
CYC 2000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 200.0
STOP
