// Shape generators: the seed paper's polyhedron family (section 3.2, Table 2: convex hull of
// N_corners = 25 random corners on a spheroid of aspect ratio AR), boxes and the Platonic
// solids. Every generator is a pure function of its arguments (the random one of its seed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "idem/shape/convex_polyhedron.h"

namespace idem::shape {

/// `count` points distributed uniformly BY SURFACE AREA on the spheroid
/// x^2/a^2 + y^2/a^2 + z^2/c^2 = 1, reproducible from `seed` on every platform.
///
/// Method: a uniform direction n on the unit sphere (rejection from the cube [-1,1]^3, then
/// normalisation: no trigonometry, so the stream is bit-reproducible), mapped to A n with
/// A = diag(a, a, c) and kept with probability min(a,c) |A^-1 n| (the area stretch of that
/// map divided by its maximum). Plain "sphere then scale" would crowd corners at the poles
/// of a prolate spheroid; the paper does not say which it used.
/// Random numbers: std::mt19937_64 and our own 53-bit uniform doubles, because the
/// std::*_distribution outputs differ between standard libraries.
std::vector<Vec3> spheroidSurfacePoints(int count, double a, double c, std::uint64_t seed);

/// The seed paper's irregular particle: convex hull of `corners` random points on a spheroid
/// with semi-axes a = b = 1 and c = aspectRatio along z (AR < 1 oblate, AR = 1
/// quasi-spherical, AR > 1 prolate; Table 2 uses corners = 25, AR in {0.5, 0.75, 1, 1.5, 2}).
/// Scale it with scaledToEquivalentDiameter. Note the body frame orders axes by inertia, so
/// a prolate particle's long axis becomes body x.
ConvexPolyhedron randomSpheroidPolyhedron(int corners, double aspectRatio, std::uint64_t seed);

/// Box with edge LENGTHS a, b, c along x, y, z (not half-lengths).
ConvexPolyhedron box(double a, double b, double c);

enum class RegularSolid { Tetrahedron, Cube, Octahedron, Dodecahedron, Icosahedron };

/// Platonic solid with the given edge length, centred at the origin.
ConvexPolyhedron regularSolid(RegularSolid kind, double edgeLength);

/// "tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron" (for input scripts);
/// throws std::invalid_argument listing these for anything else.
RegularSolid regularSolidFromName(const std::string& name);

}  // namespace idem::shape
