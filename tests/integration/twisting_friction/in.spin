# A grain resting on a plane under gravity, spinning about the vertical from the start.
# Variables: SHAPE (polyhedron/shapes spec of the grain, type 1), ALIGN (aligned|random),
# L (equivalent diameter of the grain [m]), W0 (initial spin about z [rad/s]), MU,
# FLOOR (wall: fix wall/polyhedron zplane 0; grain: a frozen 4 x 4 x 1 plate of type 2 whose
# top face is z = 0), TWIST (off|patch), GX (gravity's x component, a tilt: 0 for the spin),
# Z0 (initial centre height), TEND, NPRINT, OUT; POINT (contact_point, default section) and DET
# (detection, default fast) of the pair. Output: OUT.motion (t x y z vx vz Lx Ly Lz),
# OUT.q (dump of the grain's orientation quaternion every NPRINT steps).
atom_style    granular
atom_modify   map array
boundary      f f f
newton        off
communicate   single vel yes
units         si
processors    * 1 1
region        domain block -0.04 0.04 -0.04 0.04 -0.02 0.04 units box
create_box    2 domain
neighbor      0.001 bin
neigh_modify  delay 0
fix m1 all property/global youngsModulus peratomtype 1e7 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.3 0.3 0.3 0.3
fix m4 all property/global coefficientFriction peratomtypepair 2 ${MU} ${MU} ${MU} ${MU}
create_atoms  1 single 0.0 0.0 ${Z0} units box
group         grain type 1
fix shapes all polyhedron/shapes type 1 ${SHAPE} type 2 box 4 4 1 orientation ${ALIGN} seed 11
variable dia equal ${L}*${idem_bounding_ratio_1}
set           atom 1 diameter ${dia} density 2650 omegaz ${W0}
include       ${dir}/floor_${FLOOR}.in
variable      POINT index section
variable      DET index fast
pair_style    polyhedron/hertz/mindlin detection ${DET} twisting_friction ${TWIST} contact_point ${POINT}
pair_coeff    * *
fix integr all nve/polyhedron
variable gz equal -sqrt(9.81*9.81-${GX}*${GX})
fix grav all gravity 9.81 vector ${GX} 0 ${gz}
include       ${dir}/freeze_${FLOOR}.in
timestep      1e-5
variable t  equal step*dt
variable xc equal xcm(grain,x)
variable yc equal xcm(grain,y)
variable zc equal xcm(grain,z)
variable vx equal vcm(grain,x)
variable vz equal vcm(grain,z)
variable mg equal mass(grain)
variable lx equal f_shapes[2]
variable ly equal f_shapes[3]
variable lz equal f_shapes[4]
thermo_style  custom step v_zc f_shapes[4]
thermo_modify format float %.12g
thermo        10000
run 0
print "grain mass ${mg}"
fix out all print ${NPRINT} "${t} ${xc} ${yc} ${zc} ${vx} ${vz} ${lx} ${ly} ${lz}" file ${OUT}.motion screen no title "t x y z vx vz Lx Ly Lz"
dump q grain custom ${NPRINT} ${OUT}.q id f_shapes[3] f_shapes[4] f_shapes[5] f_shapes[6] x y z
dump_modify q sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
variable nsteps equal round(${TEND}/dt)
run ${nsteps}
