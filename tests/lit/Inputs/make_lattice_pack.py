# Writes lattice_pack.sav, the checkpoint of check/restored-pack.vbox and
# diag/restored-pack.vbox: the compressed lattice of lattice_r60_u1e-1.dat (60 m Hertz
# spheres of the manual's material, every contact at 0.1 R, as tests/stability/heavy_overlap.py)
# saved by the runtime before any step. Regenerate from this directory with
#   vboxc make_lattice_pack.py -o /tmp/make_lattice_pack && /tmp/make_lattice_pack --out .
START
SET disk off
BOX left 0.0 right 1560.0 bottom 0.0 height 1330.0 kn=0e10 ks=0e10 fric 0.0
WALL ID 0, NODES ( 0.0 , 60.0 ) ( 1560.0 , 60.0 ), FRIC 0.0
WALL ID 1, NODES ( 60.0 , 1330.0 ) ( 60.0 , 0.0 ), FRIC 0.0
LOAD lattice_r60_u1e-1.dat
PROP density 2.5e3, fric 0.0, shear 2.9e9, poiss 0.2, damp 0.0, hertz
SET DT 0.05, GRAVITY 0.0, 0.0
SAVE lattice_pack.sav
STOP
