#include "fix_nve_polyhedron.h"

#include <cstring>

#include "atom.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "idem/rigid/rigid_body.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using idem::rigid::Quat;
using idem::rigid::Vec3;

FixNVEPolyhedron::FixNVEPolyhedron(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 3) error->all(FLERR, "fix nve/polyhedron takes no arguments: fix ID group nve/polyhedron");
  time_integrate = 1;
}

int FixNVEPolyhedron::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE; }

void FixNVEPolyhedron::init() {
  shapes_ = FixPolyhedronShapes::find(modify, error, "fix nve/polyhedron");
  if (!atom->torque_flag) error->all(FLERR, "fix nve/polyhedron requires atom_style sphere or granular");
  dt_ = update->dt;
}

void FixNVEPolyhedron::reset_dt() { dt_ = update->dt; }

namespace {
Quat toQuat(const double* q) { return Quat(q[0], q[1], q[2], q[3]); }
}  // namespace

// Half-step kick of the momenta: v += dt/2 F/m, L += dt/2 T (eqs. 3-4).
void FixNVEPolyhedron::kick(int i, double halfStep) {
  const double dtfm = halfStep / atom->rmass[i];
  double* l = shapes_->angularMomentum(i);
  for (int d = 0; d < 3; ++d) {
    atom->v[i][d] += dtfm * atom->f[i][d];
    l[d] += halfStep * atom->torque[i][d];
  }
}

void FixNVEPolyhedron::initial_integrate(int) {
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (shapes_->templateOf(i) == FixPolyhedronShapes::kUnadopted) continue;  // adopted in pre_force
    kick(i, 0.5 * dt_);
    for (int d = 0; d < 3; ++d) atom->x[i][d] += dt_ * atom->v[i][d];
    double moments[3];
    shapes_->principalMoments(i, moments);
    const Vec3 inertia(moments[0], moments[1], moments[2]);
    double* q = shapes_->quaternion(i);
    const double* l = shapes_->angularMomentum(i);
    const Vec3 angmom(l[0], l[1], l[2]);
    const Quat rotated = idem::rigid::freeRotation(toQuat(q), inertia, angmom, dt_);
    q[0] = rotated.w();
    q[1] = rotated.x();
    q[2] = rotated.y();
    q[3] = rotated.z();
    const Vec3 w = idem::rigid::angularVelocity(rotated, inertia, angmom);
    for (int d = 0; d < 3; ++d) atom->omega[i][d] = w[d];
  }
}

void FixNVEPolyhedron::final_integrate() {
  const int nlocal = atom->nlocal;
  const int* mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (shapes_->templateOf(i) == FixPolyhedronShapes::kUnadopted) continue;
    kick(i, 0.5 * dt_);
    double moments[3];
    shapes_->principalMoments(i, moments);
    const double* l = shapes_->angularMomentum(i);
    const Vec3 w = idem::rigid::angularVelocity(toQuat(shapes_->quaternion(i)),
                                                Vec3(moments[0], moments[1], moments[2]),
                                                Vec3(l[0], l[1], l[2]));
    for (int d = 0; d < 3; ++d) atom->omega[i][d] = w[d];
  }
}
