#ifdef FIX_CLASS
// Registered by style_registry.cpp as "nve/polyhedron".
#else

#ifndef LMP_FIX_NVE_POLYHEDRON_H
#define LMP_FIX_NVE_POLYHEDRON_H

#include "fix.h"

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// fix nve/polyhedron: translation by velocity Verlet and rotation with the full inertia
/// tensor by NO_SQUISH (idem::rigid), seed paper eqs. 3-4. Integrates the angular momentum
/// kept by fix polyhedron/shapes and writes atom->omega (world frame) for the contact styles.
/// Spheres (types without a shape) rotate with I = 2/5 m r^2. Reference: docs/fix_nve_polyhedron.md.
class FixNVEPolyhedron : public Fix {
 public:
  FixNVEPolyhedron(class LAMMPS*, int, char**);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

 private:
  void kick(int i, double halfStep);
  FixPolyhedronShapes* shapes_ = nullptr;
  double dt_ = 0.0;
};

}  // namespace LAMMPS_NS

#endif
#endif
