# Stability suite: the manual's push scene (chapter 3) as written (SET disk off), narrowed to
# 4 km and with a 1 km push, so it runs at small size. Two run phases, two predictions.
# STABILITY-EXPECT: stable (deposition, CYC 5000 and CYC 1000), warned (bonded push, IMPLE)
# Why, deposition: 60 m Hertz spheres at the bottom of a 10 km pile carry 112x their weight
#   per contact: sqrt(m/k_tran) = 0.0548 s, x0.845 for DAMP 0.4: guaranteed step 0.0654 s,
#   critical 0.0925 s. DT 0.05 is 0.76 of the guaranteed step.
# Why, push: after DEL the pile is 4 km; FRIC 0.3 makes the Mindlin shear springs stick and
#   the bonds (ebmod 2e8, circular section for spheres) add stiffness; rotation limits:
#   guaranteed 0.0472 s, critical 0.0668 s. DT 0.05 lies between them: a warning, not an error.
# Observed: LAMMPS, settled 4 km pile of these spheres, FRIC 0.3, undamped, no bonds: limit
#   0.085-0.087 s (x0.845 for DAMP 0.4 gives about 0.072 s), so the manual's DT 0.05 runs, at
#   about 0.7 of the limit. VBOX itself ran this scene at DT 0.05.
# Our engine (compiled, this geometry): deposition and push run to the end (residual 1e-4).
#   Wall contacts at the bottom of the pile reach about R/2 of Hertz overlap quasi-statically
#   under the push; the guard stops only contacts that are deep and closing fast (docs/physics.md).
START
SET disk off
BOX left 0.0 right 4100.0 bottom 0.0 height 11000.0 kn=0e10 ks=0e10 fric 0.00
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 4000.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR black
WALL ID 1, NODES ( 10.0 , 10000.0 ) ( 10.0 , 10.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR blue
WALL ID 2, NODES ( 4000.0 , 10.0 ) ( 4000.0 , 10000.0 ), kn=0e10 ks=0e10 fric 0.0 COLOR red
GEN NUM 10000 rad discrete 60.0 80.0, x ( 10.0, 4000.0 ), y ( 10.0, 10000.0 ), COLOR black GROUP ball_rand
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
HIST ID 1 INTERVAL 100 RESIDUAL
CYC 5000
DEL RANGE y 4000.0 999000.0
CYC 1000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
PROP COLOR lg range y 0.0 2000.0
PROP COLOR green range y 2000.0 4000.0
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 1000.0
STOP
