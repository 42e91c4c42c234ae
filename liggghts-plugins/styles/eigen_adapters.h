// LIGGGHTS per-atom arrays (double[3]) to the core's Eigen vectors, in one place.
#pragma once

#include <Eigen/Core>

namespace idem::liggghts {

inline Eigen::Vector3d toVec3(const double* a) { return Eigen::Vector3d(a[0], a[1], a[2]); }

}  // namespace idem::liggghts
