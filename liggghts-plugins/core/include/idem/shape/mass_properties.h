// Exact mass properties of a closed polyhedral surface, and its principal frame.
//
// Algorithm: divergence theorem over the boundary triangles, D. Eberly, "Polyhedral Mass
// Properties (Revisited)", Geometric Tools 2002 (a simplification of B. Mirtich, "Fast and
// accurate computation of polyhedral mass properties", J. Graphics Tools 1(2), 1996).
// Polygon faces are fanned into triangles, which is exact for planar faces. The inertia
// tensor is what the seed paper's eq. 4 needs as I_p (times the density).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products on Vec3
#include <vector>

namespace idem::shape {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Face = std::vector<int>;  ///< vertex indices, counter-clockwise seen from outside

/// Volume, centroid and inertia of a homogeneous body of UNIT density.
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  /// Inertia tensor about the centroid, axes of the input frame, unit density:
  /// I = integral (|r|^2 1 - r r^T) dV with r measured from the centroid.
  Mat3 inertia = Mat3::Zero();
};

/// Mass properties of the closed surface given by `faces` over `vertices`. Faces must be
/// oriented counter-clockwise seen from outside (the volume is negative otherwise).
MassProperties computeMassProperties(const std::vector<Vec3>& vertices,
                                     const std::vector<Face>& faces);

/// Principal moments and axes of a symmetric inertia tensor.
struct PrincipalFrame {
  Vec3 moments = Vec3::Zero();  ///< I1 <= I2 <= I3 (ascending, as Eigen returns them)
  /// Rotation whose COLUMNS are the principal axes expressed in the input frame
  /// (det = +1), so  I_input = axes * diag(moments) * axes^T  and a vector maps
  /// input -> principal as  x_principal = axes^T x_input.
  Mat3 axes = Mat3::Identity();
};

/// Principal frame via Eigen::SelfAdjointEigenSolver. Off-diagonal terms below
/// 1e-12 * trace are treated as zero first, so bodies whose input frame is already
/// principal (boxes, regular solids) keep their axes instead of an arbitrary rotation
/// inside a degenerate eigenspace; the axes are then a signed permutation.
PrincipalFrame principalFrame(const Mat3& inertia);

}  // namespace idem::shape
