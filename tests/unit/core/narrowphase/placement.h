// Shared by the narrow-phase tests: seeded random rotations and placing a shape in the world.
#pragma once

#include <random>

#include "idem/narrowphase/types.h"
#include "idem/shape/convex_polyhedron.h"

namespace idem::narrowphase::testing {

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

inline Quat randomRotation(std::mt19937_64& rng) {
  return Quat(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1))
      .normalized();
}

/// Places the shape so that its INPUT frame (the frame box() was built in) maps to the world
/// by x_world = Q x_input + c, independent of the body-frame axis order.
inline Body placed(const shape::ConvexPolyhedron& s, const Vec3& c,
                   const Quat& Q = Quat::Identity()) {
  Body b;
  b.shape = &s;
  b.pose.position = c + Q * s.inputCentroid();
  b.pose.orientation = Q * Quat(Mat3(s.rotation().transpose()));
  return b;
}

}  // namespace idem::narrowphase::testing
