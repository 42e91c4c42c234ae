#include "idem/shape/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace idem::shape {

namespace {

// Eberly 2002, "Subexpressions": the polynomial pieces of the face integrals.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};

Sub subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double temp0 = w0 + w1;
  s.f1 = temp0 + w2;
  const double temp1 = w0 * w0;
  const double temp2 = temp1 + w1 * temp0;
  s.f2 = temp2 + w2 * s.f1;
  s.f3 = w0 * temp1 + w1 * temp2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

}  // namespace

MassProperties computeMassProperties(const std::vector<Vec3>& vertices,
                                     const std::vector<Face>& faces) {
  // Integrate about the vertex mean: the monomials then stay O(size), which avoids the
  // cancellation a far-away origin would cause in I = integral(r^2) - m c^2.
  Vec3 origin = Vec3::Zero();
  for (const Vec3& v : vertices) origin += v;
  if (!vertices.empty()) origin /= static_cast<double>(vertices.size());

  // integral of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx (times 6, 24, 24, 24, 60, ..., 120)
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const Face& face : faces) {
    const Vec3 p0 = vertices[face[0]] - origin;
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      const Vec3 p1 = vertices[face[k]] - origin;
      const Vec3 p2 = vertices[face[k + 1]] - origin;
      const Vec3 d = (p1 - p0).cross(p2 - p0);  // (d0, d1, d2) of Eberly
      const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
      const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
      const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
      in[0] += d.x() * x.f1;
      in[1] += d.x() * x.f2;
      in[2] += d.y() * y.f2;
      in[3] += d.z() * z.f2;
      in[4] += d.x() * x.f3;
      in[5] += d.y() * y.f3;
      in[6] += d.z() * z.f3;
      in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
      in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
      in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
    }
  }
  constexpr double kMult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                                1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= kMult[i];

  MassProperties mp;
  mp.volume = in[0];
  if (mp.volume == 0.0) return mp;
  const Vec3 c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);  // relative to `origin`
  const double m = in[0];
  Mat3& I = mp.inertia;
  I(0, 0) = in[5] + in[6] - m * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = in[4] + in[6] - m * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = in[4] + in[5] - m * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(in[7] - m * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(in[8] - m * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(in[9] - m * c.z() * c.x());
  mp.centroid = origin + c;
  return mp;
}

PrincipalFrame principalFrame(const Mat3& inertia) {
  Mat3 sym = 0.5 * (inertia + inertia.transpose());
  const double threshold = 1e-12 * std::abs(sym.trace());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j && std::abs(sym(i, j)) <= threshold) sym(i, j) = 0.0;

  PrincipalFrame frame;
  if (sym(0, 1) == 0.0 && sym(0, 2) == 0.0 && sym(1, 2) == 0.0) {
    // Already principal: sort the axes (stable, so equal moments keep their order).
    int order[3] = {0, 1, 2};
    for (int i = 0; i < 3; ++i)
      for (int j = 2; j > i; --j)
        if (sym(order[j], order[j]) < sym(order[j - 1], order[j - 1]))
          std::swap(order[j], order[j - 1]);
    frame.axes.setZero();
    for (int k = 0; k < 3; ++k) {
      frame.moments[k] = sym(order[k], order[k]);
      frame.axes(order[k], k) = 1.0;
    }
  } else {
    const Eigen::SelfAdjointEigenSolver<Mat3> solver(sym);
    frame.moments = solver.eigenvalues();
    frame.axes = solver.eigenvectors();
  }
  if (frame.axes.determinant() < 0.0) frame.axes.col(2) *= -1.0;  // proper rotation
  return frame;
}

}  // namespace idem::shape
