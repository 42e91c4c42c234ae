// Rigid-body motion of a particle with a full inertia tensor (seed paper eqs. 3-4 and 15):
// velocity Verlet for the translation and the NO_SQUISH symplectic splitting for the rotation
// (Miller et al., J. Chem. Phys. 116, 8649 (2002)), as LAMMPS's fix rigid uses it.
//
// Conventions: `orientation` maps body (principal) frame to world frame; `angularMomentum`
// and `torque` are in the world frame; principal moments are those of the body frame axes.
// The paper's axis-angle form of the orientation (eq. 15) is `axisAngle()` below; the
// integrator keeps a unit quaternion, which is the same rotation without its singularities.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace idem::rigid {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Angular velocity (world frame) from the world angular momentum: omega = R I^-1 R^T L.
Vec3 angularVelocity(const Quat& orientation, const Vec3& principalMoments,
                     const Vec3& angularMomentum);

/// World angular momentum from the world angular velocity: L = R I R^T omega.
Vec3 angularMomentum(const Quat& orientation, const Vec3& principalMoments,
                     const Vec3& angularVelocity);

/// Rotational kinetic energy 1/2 omega . L.
double rotationalEnergy(const Quat& orientation, const Vec3& principalMoments,
                        const Vec3& angularMomentum);

/// Free (torque-free) rotation over dt by NO_SQUISH: the symmetric split 3,2,1,2,3 of exact
/// rotations about the principal axes. Conserves |L| exactly and the energy to O(dt^2) with
/// no drift (symplectic, time-reversible). Returns the new orientation; L is unchanged in the
/// world frame by construction.
Quat freeRotation(const Quat& orientation, const Vec3& principalMoments,
                  const Vec3& angularMomentum, double dt);

/// sin x and cos x. NO_SQUISH turns a grain by |omega| dt per step, far below kSmallAngle in
/// any stable DEM run; there the Taylor series to x^9 and x^10 (truncation below 1e-19 relative)
/// take under half the instructions of libm's sincos, which was a third of nve/polyhedron's
/// step. Larger angles go to libm.
constexpr double kSmallAngle = 0.0625;
void sinCos(double x, double& s, double& c);

/// The paper's eq. 15: rotation matrix for angle theta about unit axis u.
Eigen::Matrix3d axisAngle(const Vec3& axis, double theta);

}  // namespace idem::rigid
