# push_ci.py - the manual's push scene (examples/push.py) scaled down for a quick run:
# a 12 km wide box instead of 40 km, a 2 km thick pile instead of 4 km, 1 km of
# shortening instead of 10 km. Same particles (60/80 m Hertz spheres), materials, time step,
# bonds and strata colours, so it shows the same physics in a minute on a laptop.
#   vboxc examples/push_ci.py -o push_ci && ./push_ci
START
SET disk off
BOX left 0.0 right 13000.0 bottom 0.0 height 6000.0
WALL ID 0, NODES (0.0, 10.0) (12000.0, 10.0), kn 0e10 ks 0e10 fric 0.0 COLOR black
WALL ID 1, NODES (10.0, 5000.0) (10.0, 10.0), kn 0e10 ks 0e10 fric 0.0 COLOR blue
WALL ID 2, NODES (12000.0, 10.0) (12000.0, 5000.0), kn 0e10 ks 0e10 fric 0.0 COLOR red
GEN NUM 100000 rad discrete 60.0 80.0, x (10.0, 12000.0), y (10.0, 4000.0), COLOR black
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.4, hertz
SET DT 5e-2, GRAVITY 0.0, -9.8
SET print 1000
CYC 4000
# erosion: keep the lower 2 km
DEL RANGE y 2000.0 999000.0
CYC 1000
PROP ebmod 2e8 gbmod 2e8 tstrength 2e7 sstrength 4e7 fric 0.3
PROP COLOR lg range y 0.0 500.0
PROP COLOR green range y 500.0 1000.0
PROP COLOR yellow range y 1000.0 1500.0
PROP COLOR red range y 1500.0 2000.0
WALL id 0 fric 0.3
WALL id 1 fric 0.3
WALL id 2 fric 0.3
WALL id 1 xv 2.0
IMPLE wall id 1 xmove 3000.0 print 500.0 ps 500.0 vtk 500.0 save 1500.0
EXP push_ci_final.dat
STOP
