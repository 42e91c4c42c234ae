// LIGGGHTS adapter: the per-type-pair constants of the Hertz–Mindlin–Deresiewicz law, read from
// LIGGGHTS's usual `fix property/global` entries and turned into core PairParameters once per run.
#pragma once

#include <string>
#include <vector>

#include "idem/contact/hertz_mindlin.h"
#include "idem/contact/twisting.h"
#include "pointers.h"

namespace idem::liggghts {

/// Keywords shared by pair hertz/mindlin and fix wall/hertz/mindlin.
struct HertzMindlinOptions {
  idem::contact::RestitutionMapping restitutionMapping = idem::contact::RestitutionMapping::Tsuji;
  bool limitForce = false;
  /// Tangential law (keyword `tangential mindlin_deresiewicz|history`).
  idem::contact::TangentialLaw tangential = idem::contact::TangentialLaw::MindlinDeresiewicz;
  /// LIGGGHTS's `tangential_damping on|off` (on: the tangential dashpot of either law).
  bool tangentialDamping = true;
  /// Twisting friction of the contact patch (keyword `twisting_friction off|patch`).
  idem::contact::TwistingModel twisting = idem::contact::TwistingModel::Off;

  /// Consumes `keyword value` at arg[iarg] if it is one of ours; returns the number of
  /// arguments consumed (0 if the keyword is not one of these).
  int parse(LAMMPS_NS::LAMMPS* lmp, const char* style, int narg, char** arg, int iarg);
  static const char* keywordList() {
    return "tangential mindlin_deresiewicz|history, limitForce on|off, tangential_damping on|off, "
           "restitutionMapping tsuji|exact, twisting_friction off|patch";
  }
};

class HertzMindlinMaterials {
 public:
  /// Reads youngsModulus, poissonsRatio (peratomtype), coefficientRestitution,
  /// coefficientFriction and the optional coefficientFrictionDynamic (peratomtypepair) for
  /// all atom types; errors name `style` and the missing or impossible property.
  void read(LAMMPS_NS::LAMMPS* lmp, const char* style, const HertzMindlinOptions& options);

  const idem::contact::PairParameters& pair(int typeI, int typeJ) const {
    return table_[(typeI - 1) * ntypes_ + (typeJ - 1)];
  }
  int ntypes() const { return ntypes_; }

 private:
  int ntypes_ = 0;
  std::vector<idem::contact::PairParameters> table_;
};

}  // namespace idem::liggghts
