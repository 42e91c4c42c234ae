// The shapes file ("iDEM-shapes 1"): the shape templates of a run as the CFD side needs them
// for the projected area A' of eq. 17, i.e. each template's face area vectors a_f = n_f A_f
// (outward unit normal times face area) in the body frame, at unit equivalent diameter.
// fix couple/foam writes it (from fix polyhedron/shapes), idemFoam's iDEM coupling model
// reads it; this is the only code that knows the format:
//
//     iDEM-shapes 1
//     templates <count>
//     template <index> <name without blanks> <faces>
//     <a_x> <a_y> <a_z>                 (one line per face, 17 significant digits)
//     ...
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// One template of a shapes file.
struct ShapeTemplateFaces {
  std::string name;                   ///< blanks become '_', empty becomes "unnamed"
  std::vector<Vec3> faceAreaVectors;  ///< a_f = n_f A_f, body frame, unit equivalent diameter
};

/// A shapes file that cannot be read; the message names the file and the template.
class ShapesFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Face area vectors n_f A_f of a polyhedron (body frame, in its own size).
std::vector<Vec3> faceAreaVectors(const ConvexPolyhedron& polyhedron);

/// Writes `templates` in the format above.
void writeShapesFile(std::ostream& out, const std::vector<ShapeTemplateFaces>& templates);

/// Reads a shapes file; `source` names it in the messages. Throws ShapesFileError.
std::vector<ShapeTemplateFaces> readShapesFile(std::istream& in, const std::string& source);
/// Reads the shapes file at `path`. Throws ShapesFileError (also if it cannot be opened).
std::vector<ShapeTemplateFaces> readShapesFile(const std::string& path);

}  // namespace idem::shape
