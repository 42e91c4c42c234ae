# A permeable plane (opening 2 mm) under a 1 mm and a 4 mm sphere falling on it: the small one
# passes, the large one is stopped; after fix_modify ... sealed a second small sphere is stopped.
atom_style    granular
atom_modify   map array
boundary      f f f
newton        off
communicate   single vel yes
units         si
region        box block -0.02 0.02 -0.02 0.02 -0.05 0.05 units box
create_box    1 box
neighbor      0.001 bin
neigh_modify  delay 0
fix m1 all property/global youngsModulus peratomtype 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style    hertz/mindlin
pair_coeff    * *
create_atoms  1 single -0.01 0 0.01 units box
create_atoms  1 single  0.01 0 0.01 units box
set atom 1 diameter 0.001 density 2650
set atom 2 diameter 0.004 density 2650
fix sieve all wall/hertz/mindlin zplane 0.0 permeable 0.002
fix integr all nve/sphere
fix grav all gravity 9.81 vector 0 0 -1
timestep 1e-5
run 10000
variable z1 equal z[1]
variable z2 equal z[2]
print "OPEN z_small ${z1} z_large ${z2}"
fix_modify sieve permeable sealed
create_atoms  1 single 0.0 0 0.01 units box
set atom 3 diameter 0.001 density 2650
run 10000
variable z3 equal z[3]
print "SEALED z_small ${z3}"
