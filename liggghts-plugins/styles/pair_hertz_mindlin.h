#ifdef PAIR_CLASS
// Registered by style_registry.cpp as "hertz/mindlin".
#else

#ifndef LMP_PAIR_HERTZ_MINDLIN_H
#define LMP_PAIR_HERTZ_MINDLIN_H

#include <vector>

#include "hertz_mindlin_materials.h"
#include "pair.h"

namespace LAMMPS_NS {

class FixContactHistoryIdem;

/// pair_style hertz/mindlin: Hertz normal + Mindlin–Deresiewicz tangential contact between
/// spheres (seed paper eqs. 5-14). A thin adapter: it fills core ContactKinematics for each
/// touching pair, calls idem::contact::hertzMindlin, and applies the result.
/// Reference page: docs/pair_hertz_mindlin.md.
class PairHertzMindlin : public Pair {
 public:
  explicit PairHertzMindlin(class LAMMPS*);
  ~PairHertzMindlin() override;

  void compute(int eflag, int vflag) override;
  void settings(int, char**) override;
  void coeff(int, char**) override;
  void init_style() override;
  double init_one(int, int) override;

 private:
  void allocate();

  idem::liggghts::HertzMindlinOptions options_;
  idem::liggghts::HertzMindlinMaterials materials_;
  FixContactHistoryIdem* history_ = nullptr;
  std::vector<double> maxRadius_;  // per type, of present and future (inserted) particles
};

}  // namespace LAMMPS_NS

#endif
#endif
