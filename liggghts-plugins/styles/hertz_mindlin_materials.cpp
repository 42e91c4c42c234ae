#include "hertz_mindlin_materials.h"

#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "atom.h"
#include "error.h"
#include "fix_property_global.h"
#include "lammps.h"
#include "modify.h"

using namespace LAMMPS_NS;
using idem::contact::Material;
using idem::contact::RestitutionMapping;

namespace idem::liggghts {

int HertzMindlinOptions::parse(LAMMPS* lmp, const char* style, int narg, char** arg, int iarg) {
  const char* key = arg[iarg];
  const bool ours = !strcmp(key, "limitForce") || !strcmp(key, "restitutionMapping") ||
                    !strcmp(key, "tangential") || !strcmp(key, "tangential_damping") ||
                    !strcmp(key, "twisting_friction");
  if (!ours) return 0;
  if (iarg + 1 >= narg) {
    const std::string msg = std::string(style) + ": keyword " + key + " needs a value";
    lmp->error->all(FLERR, msg.c_str());
  }
  const char* value = arg[iarg + 1];
  auto reject = [&](const char* accepted) {
    const std::string msg = std::string(style) + ": " + key + " '" + value +
                            "' is not accepted; use " + accepted;
    lmp->error->all(FLERR, msg.c_str());
  };
  auto onOff = [&](bool& flag) {
    if (!strcmp(value, "on") || !strcmp(value, "yes"))
      flag = true;
    else if (!strcmp(value, "off") || !strcmp(value, "no"))
      flag = false;
    else
      reject("on or off");
  };
  if (!strcmp(key, "limitForce")) {
    onOff(limitForce);
  } else if (!strcmp(key, "tangential_damping")) {
    onOff(tangentialDamping);
  } else if (!strcmp(key, "twisting_friction")) {
    if (!strcmp(value, "off"))
      twisting = idem::contact::TwistingModel::Off;
    else if (!strcmp(value, "patch"))
      twisting = idem::contact::TwistingModel::Patch;
    else
      reject("off or patch");
  } else if (!strcmp(key, "tangential")) {
    if (!strcmp(value, "mindlin_deresiewicz"))
      tangential = idem::contact::TangentialLaw::MindlinDeresiewicz;
    else if (!strcmp(value, "history"))
      tangential = idem::contact::TangentialLaw::History;
    else
      reject("mindlin_deresiewicz or history");
  } else {
    if (!strcmp(value, "tsuji"))
      restitutionMapping = RestitutionMapping::Tsuji;
    else if (!strcmp(value, "exact"))
      restitutionMapping = RestitutionMapping::Exact;
    else
      reject("tsuji or exact");
  }
  return 2;
}

void HertzMindlinMaterials::read(LAMMPS* lmp, const char* style,
                                 const HertzMindlinOptions& options) {
  const int n = lmp->atom->ntypes;
  Modify* modify = lmp->modify;
  auto perType = [&](const char* name) {
    return static_cast<FixPropertyGlobal*>(
        modify->find_fix_property(name, "property/global", "peratomtype", n, 0, style));
  };
  auto perPair = [&](const char* name, bool required) {
    return static_cast<FixPropertyGlobal*>(modify->find_fix_property(
        name, "property/global", "peratomtypepair", n, n, style, required));
  };
  FixPropertyGlobal* youngs = perType("youngsModulus");
  FixPropertyGlobal* poisson = perType("poissonsRatio");
  FixPropertyGlobal* restitution = perPair("coefficientRestitution", true);
  FixPropertyGlobal* friction = perPair("coefficientFriction", true);
  FixPropertyGlobal* frictionDynamic = perPair("coefficientFrictionDynamic", false);

  ntypes_ = n;
  table_.assign(static_cast<size_t>(n) * n, {});
  std::map<std::pair<double, bool>, double> exactCache;  // e -> eta, solved once per value
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const Material mi{youngs->compute_vector(i - 1), poisson->compute_vector(i - 1)};
      const Material mj{youngs->compute_vector(j - 1), poisson->compute_vector(j - 1)};
      const double e = restitution->compute_array(i - 1, j - 1);
      const double mu = friction->compute_array(i - 1, j - 1);
      const double muD = frictionDynamic ? frictionDynamic->compute_array(i - 1, j - 1) : mu;
      try {
        auto p = idem::contact::makePairParameters(mi, mj, e, mu, muD, RestitutionMapping::Tsuji,
                                                   options.limitForce);
        if (options.restitutionMapping == RestitutionMapping::Exact) {
          auto key = std::make_pair(e, options.limitForce);
          auto it = exactCache.find(key);
          if (it == exactCache.end())
            it = exactCache.emplace(key, idem::contact::exactDampingRatio(e, options.limitForce))
                     .first;
          p.dampingRatio = it->second;
        }
        if (!options.tangentialDamping) p.tangentialDampingRatio = 0.0;
        table_[(i - 1) * n + (j - 1)] = p;
      } catch (const std::exception& ex) {
        const std::string msg = std::string(style) + ": atom types " + std::to_string(i) + " and " +
                                std::to_string(j) + ": " + ex.what();
        lmp->error->all(FLERR, msg.c_str());
      }
    }
}

}  // namespace idem::liggghts
