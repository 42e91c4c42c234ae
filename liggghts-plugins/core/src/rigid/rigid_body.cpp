#include "idem/rigid/rigid_body.h"

#include <cmath>

namespace idem::rigid {

namespace {

using Vec4 = Eigen::Vector4d;  // quaternion components (w, x, y, z)

Vec4 toVec4(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }
Quat toQuat(const Vec4& v) { return Quat(v[0], v[1], v[2], v[3]); }

// Permutation P_k of Miller et al. (2002), eq. 16, applied to a 4-vector (k a template
// argument: the sub-steps' axes are fixed, so no sub-step selects its permutation at run time).
template <int k>
Vec4 permute(const Vec4& a) {
  static_assert(k >= 1 && k <= 3, "principal axes 1-3");
  if constexpr (k == 1) return Vec4(-a[1], a[0], a[3], -a[2]);
  if constexpr (k == 2) return Vec4(-a[2], -a[3], a[0], a[1]);
  if constexpr (k == 3) return Vec4(-a[3], a[2], -a[1], a[0]);
}

}  // namespace

void sinCos(double x, double& s, double& c) {
  if (std::abs(x) < kSmallAngle) {
    const double x2 = x * x;
    s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
    c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 +
                                                   x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
    return;
  }
  s = std::sin(x);
  c = std::cos(x);
}

namespace {

// Exact free rotation about principal axis k for time dt (Miller et al. eq. 21).
template <int k>
void rotateAbout(Vec4& p, Vec4& q, const Vec3& moments, double dt) {
  const Vec4 kq = permute<k>(q);
  const Vec4 kp = permute<k>(p);
  const double inertia = moments[k - 1];
  const double phi = inertia > 0.0 ? p.dot(kq) / (4.0 * inertia) : 0.0;
  double s, c;
  sinCos(dt * phi, s, c);
  p = c * p + s * kp;
  q = c * q + s * kq;
}

// Conjugate momentum p = 2 S(q) (0, L_body) (Miller et al. eq. 13).
Vec4 conjugateMomentum(const Vec4& q, const Vec3& lBody) {
  return 2.0 * Vec4(-q[1] * lBody[0] - q[2] * lBody[1] - q[3] * lBody[2],
                    q[0] * lBody[0] - q[3] * lBody[1] + q[2] * lBody[2],
                    q[3] * lBody[0] + q[0] * lBody[1] - q[1] * lBody[2],
                    -q[2] * lBody[0] + q[1] * lBody[1] + q[0] * lBody[2]);
}

}  // namespace

Vec3 angularVelocity(const Quat& orientation, const Vec3& principalMoments,
                     const Vec3& angularMomentum) {
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  const Vec3 lBody = r.transpose() * angularMomentum;
  Vec3 wBody;
  for (int d = 0; d < 3; ++d) wBody[d] = principalMoments[d] > 0.0 ? lBody[d] / principalMoments[d] : 0.0;
  return r * wBody;
}

Vec3 angularMomentum(const Quat& orientation, const Vec3& principalMoments,
                     const Vec3& angularVelocity) {
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  return r * principalMoments.cwiseProduct(r.transpose() * angularVelocity);
}

double rotationalEnergy(const Quat& orientation, const Vec3& principalMoments,
                        const Vec3& angularMomentum) {
  return 0.5 * angularVelocity(orientation, principalMoments, angularMomentum).dot(angularMomentum);
}

Quat freeRotation(const Quat& orientation, const Vec3& principalMoments,
                  const Vec3& angularMomentum, double dt) {
  const Quat unit = orientation.normalized();
  Vec4 q = toVec4(unit);
  const Vec3 lBody = unit.toRotationMatrix().transpose() * angularMomentum;
  Vec4 p = conjugateMomentum(q, lBody);
  rotateAbout<3>(p, q, principalMoments, 0.5 * dt);
  rotateAbout<2>(p, q, principalMoments, 0.5 * dt);
  rotateAbout<1>(p, q, principalMoments, dt);
  rotateAbout<2>(p, q, principalMoments, 0.5 * dt);
  rotateAbout<3>(p, q, principalMoments, 0.5 * dt);
  return toQuat(q).normalized();
}

Eigen::Matrix3d axisAngle(const Vec3& axis, double theta) {
  const Vec3 u = axis.normalized();
  const double c = std::cos(theta), s = std::sin(theta), t = 1.0 - c;
  Eigen::Matrix3d r;
  r << c + u.x() * u.x() * t, u.x() * u.y() * t - u.z() * s, u.x() * u.z() * t + u.y() * s,
      u.y() * u.x() * t + u.z() * s, c + u.y() * u.y() * t, u.y() * u.z() * t - u.x() * s,
      u.z() * u.x() * t - u.y() * s, u.z() * u.y() * t + u.x() * s, c + u.z() * u.z() * t;
  return r;  // eq. 15
}

}  // namespace idem::rigid
