# The compiled twin of bench/engine's vboxsim scene (docs/performance.md): about 10,000
# Hertz spheres of radius 60 or 80 m in a 41.4 km wide box with a floor and two side walls,
# G = 2.9e9 Pa, nu = 0.2, rho = 2500 kg/m^3, sphere masses, DT 0.05 s, gravity 9.8 m/s^2.
# Phase 1 settles for 4,000 steps (DAMP 0.4, FRIC 0, no bonds); phase 2 bonds the pile
# (EBMOD = GBMOD = 2e8 Pa, TSTRENGTH 2e7, SSTRENGTH 4e7 Pa), sets FRIC 0.3 and pushes the
# left wall at 2 m/s for 200 m (2,000 steps). GEN places at random where vboxsim uses a
# lattice, so the pile is not the same, only its size and physics.
START
SET disk off
BOX left 0.0 right 41420.0 bottom 0.0 height 9000.0
WALL ID 0, NODES ( 0.0 , 10.0 ) ( 41410.0 , 10.0 )
WALL ID 1, NODES ( 10.0 , 8000.0 ) ( 10.0 , 10.0 )
WALL ID 2, NODES ( 41410.0 , 10.0 ) ( 41410.0 , 8000.0 )
GEN NUM 1000000 rad discrete 60.0 80.0, x ( 10.0, 41410.0 ), y ( 10.0, 6000.0 )
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
CYC 4000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 200.0
STOP
