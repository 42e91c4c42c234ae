#ifdef PAIR_CLASS
// Registered by style_registry.cpp as "polyhedron/hertz/mindlin".
#else

#ifndef LMP_PAIR_POLYHEDRON_HERTZ_MINDLIN_H
#define LMP_PAIR_POLYHEDRON_HERTZ_MINDLIN_H

#include "idem/narrowphase/narrowphase.h"
#include "pair_hertz_mindlin.h"

namespace LAMMPS_NS {

class FixPolyhedronShapes;

/// pair_style polyhedron/hertz/mindlin: the Hertz–Mindlin–Deresiewicz law of hertz/mindlin
/// between convex polyhedra, with the seed paper's two-phase contact detection (Fig. 5): the
/// granular neighbour list on bounding spheres plus the skin finds the related pairs, the
/// narrow phase (idem::narrowphase, `detection fast|exact`) the true contact. Spheres among
/// them (types without a shape) use the sphere geometry with each other and the exact closest
/// point (spherePolyhedronContact) against a polyhedron. Reference:
/// docs/pair_polyhedron_hertz_mindlin.md.
class PairPolyhedronHertzMindlin : public PairHertzMindlin {
 public:
  explicit PairPolyhedronHertzMindlin(class LAMMPS* lmp) : PairHertzMindlin(lmp) {}
  void compute(int eflag, int vflag) override;

 protected:
  const char* styleName() const override { return "pair polyhedron/hertz/mindlin"; }
  int parseKeyword(int narg, char** arg, int iarg) override;
  const char* keywordList() const override;
  int geometryHistorySize() const override { return idem::narrowphase::SeparationCache::kSize; }
  void initGeometry() override;
  bool contactOf(int a, int b, double* geometryHistory, idem::contact::Contact& contact) override;

 private:
  idem::narrowphase::NarrowPhaseOptions narrowPhase_;
  FixPolyhedronShapes* shapes_ = nullptr;
  void beginPairsOf(int i) override;
  /// The rotation matrix and scaled shape of the neighbour loop's current atom, shared by all
  /// its pairs (-1: none; only inside compute(), while its orientation is this step's).
  int outerAtom_ = -1;
  idem::narrowphase::Mat3 outerRotation_;
  const idem::shape::ConvexPolyhedron* outerShape_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
