#ifdef FIX_CLASS
// Registered by style_registry.cpp as "vtk/polyhedron".
#else

#ifndef LMP_FIX_VTK_POLYHEDRON_H
#define LMP_FIX_VTK_POLYHEDRON_H

#include <string>

#include "fix.h"

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// fix vtk/polyhedron: writes the true shapes of the group's particles (their faces in world
/// coordinates; spheres as their bounding polyhedron is not known: as points) every N steps as
/// legacy VTK polydata that ParaView opens, with per-particle id, type, equivalent diameter and
/// velocity. LIGGGHTS 3.8 cannot register dump styles, so this is a fix.
/// Reference page: docs/fix_vtk_polyhedron.md.
class FixVtkPolyhedron : public Fix {
 public:
  FixVtkPolyhedron(class LAMMPS*, int, char**);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;

 private:
  void write();
  std::string prefix_;
  FixPolyhedronShapes* shapes_ = nullptr;
  bigint lastWritten_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
