#ifdef FIX_CLASS
// Registered by style_registry.cpp as "nve/polyhedron".
#else

#ifndef LMP_FIX_NVE_POLYHEDRON_H
#define LMP_FIX_NVE_POLYHEDRON_H

#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// fix nve/polyhedron: translation by velocity Verlet and rotation with the full inertia
/// tensor by NO_SQUISH (idem::rigid), seed paper eqs. 3-4. Integrates the angular momentum
/// kept by fix polyhedron/shapes and writes atom->omega (world frame) for the contact styles.
/// Spheres (types without a shape) rotate with I = 2/5 m r^2. Warns (once per run) when the
/// time step exceeds kRayleighFraction of the Rayleigh time of the smallest grain present,
/// checked at every reneighbouring so that inserted grains count. Reference:
/// docs/fix_nve_polyhedron.md.
class FixNVEPolyhedron : public Fix {
 public:
  FixNVEPolyhedron(class LAMMPS*, int, char**);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void pre_neighbor() override;
  void reset_dt() override;

  /// Largest stable fraction of the Rayleigh time for loaded polyhedral fines
  /// (tests/integration/fines_time_step: they gain energy at 24 % and are shot out at 30 %;
  /// 19 % is stable).
  static constexpr double kRayleighFraction = 0.2;

 private:
  void kick(int i, double halfStep);
  void checkTimeStep();
  FixPolyhedronShapes* shapes_ = nullptr;
  double dt_ = 0.0;
  std::vector<double> shearModulus_, poissonsRatio_;  // per type (index 1..ntypes); empty: no check
  bool warned_ = false;
};

}  // namespace LAMMPS_NS

#endif
#endif
