#ifdef FIX_CLASS
// Registered by style_registry.cpp as "wall/hertz/mindlin".
#else

#ifndef LMP_FIX_WALL_HERTZ_MINDLIN_H
#define LMP_FIX_WALL_HERTZ_MINDLIN_H

#include "fix.h"
#include "hertz_mindlin_materials.h"
#include "idem/contact/hertz_mindlin.h"

namespace LAMMPS_NS {

class FixContactHistoryIdem;

/// fix wall/hertz/mindlin: the Hertz–Mindlin–Deresiewicz law of pair hertz/mindlin between
/// spheres and one rigid wall primitive (xplane, yplane, zplane, zcylinder inside/outside)
/// with its own material type and an optional prescribed velocity.
/// Reference page: docs/fix_wall_hertz_mindlin.md.
class FixWallHertzMindlin : public Fix {
 public:
  FixWallHertzMindlin(class LAMMPS*, int, char**);
  void post_create() override;
  void pre_delete(bool) override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

 private:
  enum class Primitive { XPlane, YPlane, ZPlane, ZCylinder };
  /// Closest wall point and normal towards the particle, for centre x.
  bool wallFrame(const idem::contact::Vec3& x, idem::contact::Vec3& point,
                 idem::contact::Vec3& normal) const;

  Primitive primitive_ = Primitive::ZPlane;
  double position_ = 0.0;            // plane coordinate, or cylinder radius
  double axis_[2] = {0.0, 0.0};      // cylinder axis (x, y)
  bool inside_ = true;               // cylinder side the particles are on
  int materialType_ = 1;
  idem::contact::Vec3 velocity_ = idem::contact::Vec3::Zero();
  idem::contact::Vec3 displacement_ = idem::contact::Vec3::Zero();
  idem::liggghts::HertzMindlinOptions options_;
  idem::liggghts::HertzMindlinMaterials materials_;
  FixContactHistoryIdem* history_ = nullptr;
  double localForce_[3] = {0.0, 0.0, 0.0};
  double globalForce_[3] = {0.0, 0.0, 0.0};
  bigint reducedStep_ = -1;
};

}  // namespace LAMMPS_NS

#endif
#endif
