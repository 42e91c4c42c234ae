// Registration of iDEM's LIGGGHTS styles into the run-time maps of Debian's LIGGGHTS 3.8.
//
// How to add a style:
//   1. write the class, one file pair named after the style (pair_hertz_mindlin.{h,cpp});
//   2. add one line to the table in style_registry.cpp;
//   3. add its reference page under docs/.
#pragma once

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace idem::liggghts {

/// Kind of a style, i.e. which LIGGGHTS factory map it goes into.
enum class StyleKind { Pair, Fix, Compute, Command };

/// Adds every iDEM style to the maps of `lmp` (idempotent). Called whenever LIGGGHTS has
/// (re)created its Force and Modify objects: at start-up and after `clear`.
void registerStyles(LAMMPS_NS::LAMMPS* lmp);

/// Names of the registered styles, "pair hertz/mindlin", ... (for the start-up banner).
std::vector<std::string> registeredStyleNames();

/// Project version string.
const char* version();

}  // namespace idem::liggghts
