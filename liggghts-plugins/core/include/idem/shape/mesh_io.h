// Readers for shape files: OFF, OBJ (v/f lines) and STL (ASCII and binary).
//
// Errors are std::invalid_argument (bad content) or std::runtime_error (cannot open/read)
// and name the file, the line (for text formats) and the problem.
#pragma once

#include <string>
#include <vector>

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// A face list as read from a file, before any checks of geometry.
struct FaceList {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
};

/// OFF: optional "OFF" keyword, then "nv nf ne", nv lines "x y z", nf lines "k i1 .. ik"
/// (0-based; trailing colour values ignored). '#' starts a comment.
FaceList readOff(const std::string& path);

/// OBJ: "v x y z [w]" and "f i j k ..." lines; indices are 1-based, may be negative
/// (relative) and may carry "/vt/vn" suffixes, which are ignored; other lines are ignored.
FaceList readObj(const std::string& path);

/// STL, ASCII ("solid ... facet ... vertex x y z ... endsolid") or binary (80-byte header,
/// uint32 count, 50 bytes per triangle), told apart by the binary size rule. Vertices with
/// identical coordinates are welded (STL repeats them per triangle).
FaceList readStl(const std::string& path);

/// Reads .off / .obj / .stl (by extension, case-insensitive) and builds the polyhedron with
/// ConvexPolyhedron::fromFaces; geometry errors are prefixed with the file name. STL uses a
/// relative tolerance of at least 1e-6 because it stores single-precision coordinates.
ConvexPolyhedron readPolyhedron(const std::string& path, const Tolerances& tolerances = {});

}  // namespace idem::shape
