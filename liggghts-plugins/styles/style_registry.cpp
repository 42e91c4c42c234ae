#include "style_registry.h"

#include <map>
#include <string>

#include "compute_pair_idem_local.h"
#include "fix_contact_history_idem.h"
#ifndef IDEM_WITHOUT_COUPLER
#include "fix_couple_foam.h"
#endif
#include "fix_nve_polyhedron.h"
#include "fix_polyhedron_shapes.h"
#include "fix_vtk_polyhedron.h"
#include "fix_wall_hertz_mindlin.h"
#include "fix_wall_polyhedron.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair_hertz_mindlin.h"
#include "pair_polyhedron_hertz_mindlin.h"

namespace LAMMPS_NS {

// Modify::fix_map / compute_map are private and Input::command_map is protected in 3.8.
// The explicit-instantiation member-pointer idiom reaches them in legal C++ ([temp.explicit]:
// access checking does not apply to the names in an explicit instantiation), so LIGGGHTS
// itself is used unchanged.
typedef Fix* (*IdemFixCreator)(LAMMPS*, int, char**);
typedef Compute* (*IdemComputeCreator)(LAMMPS*, int, int, char**);
typedef void (*IdemCommandCreator)(LAMMPS*, int, char**);

}  // namespace LAMMPS_NS

namespace {

using namespace LAMMPS_NS;

template <typename Tag, typename Tag::type Member>
struct MemberAccess {
  friend typename Tag::type memberOf(Tag) { return Member; }
};

struct FixMapTag {
  using type = std::map<std::string, IdemFixCreator>* Modify::*;
  friend type memberOf(FixMapTag);
};
struct ComputeMapTag {
  using type = std::map<std::string, IdemComputeCreator>* Modify::*;
  friend type memberOf(ComputeMapTag);
};
struct CommandMapTag {
  using type = std::map<std::string, IdemCommandCreator>* Input::*;
  friend type memberOf(CommandMapTag);
};
template struct MemberAccess<FixMapTag, &Modify::fix_map>;
template struct MemberAccess<ComputeMapTag, &Modify::compute_map>;
template struct MemberAccess<CommandMapTag, &Input::command_map>;

template <class T>
Pair* createPair(LAMMPS* lmp) {
  return new T(lmp);
}
template <class T>
Compute* createCompute(LAMMPS* lmp, int iarg, int narg, char** arg) {
  return new T(lmp, iarg, narg, arg);
}
template <class T>
Fix* createFix(LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

struct PairEntry {
  const char* name;
  Pair* (*create)(LAMMPS*);
};
struct ComputeEntry {
  const char* name;
  Compute* (*create)(LAMMPS*, int, int, char**);
};
struct FixEntry {
  const char* name;
  Fix* (*create)(LAMMPS*, int, char**);
};

// The registration table: one line per style.
const PairEntry kPairs[] = {
    {"hertz/mindlin", &createPair<PairHertzMindlin>},
    {"polyhedron/hertz/mindlin", &createPair<PairPolyhedronHertzMindlin>},
};
const ComputeEntry kComputes[] = {
    {"pair/idem/local", &createCompute<ComputePairIdemLocal>},
};
const FixEntry kFixes[] = {
    {"wall/hertz/mindlin", &createFix<FixWallHertzMindlin>},
    {"wall/polyhedron", &createFix<FixWallPolyhedron>},
    {"contacthistory/idem", &createFix<FixContactHistoryIdem>},
    {"polyhedron/shapes", &createFix<FixPolyhedronShapes>},
    {"nve/polyhedron", &createFix<FixNVEPolyhedron>},
    {"vtk/polyhedron", &createFix<FixVtkPolyhedron>},
#ifndef IDEM_WITHOUT_COUPLER
    {"couple/foam", &createFix<FixCoupleFoam>},
#endif
};

}  // namespace

namespace idem::liggghts {

void registerStyles(LAMMPS_NS::LAMMPS* lmp) {
  if (lmp->force)
    for (const auto& e : kPairs) (*lmp->force->pair_map)[e.name] = e.create;
  if (lmp->modify) {
    auto* fixMap = lmp->modify->*memberOf(FixMapTag{});
    for (const auto& e : kFixes) (*fixMap)[e.name] = e.create;
    auto* computeMap = lmp->modify->*memberOf(ComputeMapTag{});
    for (const auto& e : kComputes) (*computeMap)[e.name] = e.create;
  }
}

std::vector<std::string> registeredStyleNames() {
  std::vector<std::string> names;
  for (const auto& e : kPairs) names.push_back(std::string("pair ") + e.name);
  for (const auto& e : kFixes) names.push_back(std::string("fix ") + e.name);
  for (const auto& e : kComputes) names.push_back(std::string("compute ") + e.name);
  return names;
}

const char* version() { return IDEM_VERSION; }

}  // namespace idem::liggghts
