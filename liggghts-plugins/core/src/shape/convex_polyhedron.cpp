#include "idem/shape/convex_polyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "idem/shape/convex_hull.h"

namespace idem::shape {

namespace {

std::string str(const Vec3& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("ConvexPolyhedron: " + what);
}

double boundingBoxDiagonal(const std::vector<Vec3>& points) {
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

// Checks shared by point-cloud and face-list input; returns the bounding-box diagonal D.
double validatePoints(const std::vector<Vec3>& points, const Tolerances& tol,
                      const std::string& noun) {
  const std::string nouns = noun == "vertex" ? "vertices" : noun + "s";
  if (!(tol.relative > 0.0) || !(tol.minRelativeVolume >= 0.0))
    reject("tolerances must be positive (relative > 0, minRelativeVolume >= 0)");
  if (points.size() < 4)
    reject("got " + std::to_string(points.size()) + " " + nouns +
           "; a polyhedron needs at least 4 that do not lie in one plane");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      reject(noun + " " + std::to_string(i) + " has a non-finite coordinate " + str(points[i]) +
             "; all coordinates must be finite numbers");
  const double diagonal = boundingBoxDiagonal(points);
  const double eps = tol.relative * diagonal;

  // Duplicates: sweep along x so that only neighbours within eps in x are compared.
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points[a].x() < points[b].x(); });
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const Vec3& p = points[order[a]];
      const Vec3& q = points[order[b]];
      if (q.x() - p.x() > eps) break;
      if ((q - p).norm() <= eps) {
        std::ostringstream os;
        os << nouns << " " << std::min(order[a], order[b]) << " and "
           << std::max(order[a], order[b]) << " coincide " << str(p)
           << " (closer than the tolerance " << tol.relative << " x bounding-box diagonal); every "
           << noun << " must be distinct";
        reject(os.str());
      }
    }

  // Collinear / coplanar: distance to the line through p0 and the point farthest from it,
  // then to the plane through those and the point farthest from that line.
  const Vec3& p0 = points[0];
  std::size_t i1 = 0, i2 = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - p0).squaredNorm() > (points[i1] - p0).squaredNorm()) i1 = i;
  const Vec3 axis = (points[i1] - p0).normalized();
  auto lineDistance = [&](const Vec3& p) { return (p - p0 - axis * axis.dot(p - p0)).norm(); };
  for (std::size_t i = 1; i < points.size(); ++i)
    if (lineDistance(points[i]) > lineDistance(points[i2])) i2 = i;
  if (lineDistance(points[i2]) <= eps)
    reject("all " + std::to_string(points.size()) + " " + nouns +
           " are collinear; a polyhedron needs at least 4 that do not lie in one plane");
  const Vec3 normal = axis.cross(points[i2] - p0).normalized();
  double offPlane = 0.0;
  for (const Vec3& p : points) offPlane = std::max(offPlane, std::abs(normal.dot(p - p0)));
  if (offPlane <= eps)
    reject("all " + std::to_string(points.size()) + " " + nouns +
           " are coplanar; a polyhedron needs at least 4 that do not lie in one plane");
  return diagonal;
}

// Newell's method: robust normal (times twice the area) of a possibly non-planar polygon.
Vec3 newellVector(const std::vector<Vec3>& v, const Face& f) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < f.size(); ++i) n += v[f[i]].cross(v[f[(i + 1) % f.size()]]);
  return n;
}

}  // namespace

double equivalentDiameter(double volume) { return std::cbrt(6.0 * volume / M_PI); }

ConvexPolyhedron ConvexPolyhedron::fromPoints(const std::vector<Vec3>& points,
                                              const Tolerances& tolerances) {
  validatePoints(points, tolerances, "point");
  return fromHullOfValidPoints(points, tolerances);
}

ConvexPolyhedron ConvexPolyhedron::fromFaces(const std::vector<Vec3>& vertices,
                                             const std::vector<Face>& faces,
                                             const Tolerances& tolerances) {
  const double diagonal = validatePoints(vertices, tolerances, "vertex");
  const double eps = tolerances.relative * diagonal;
  if (faces.size() < 4)
    reject("got " + std::to_string(faces.size()) + " faces; a closed polyhedron has at least 4");
  std::vector<bool> used(vertices.size(), false);
  std::map<Edge, int> edgeUse;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    if (face.size() < 3)
      reject("face " + std::to_string(f) + " has " + std::to_string(face.size()) +
             " vertices; faces need at least 3");
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      if (a < 0 || a >= static_cast<int>(vertices.size()))
        reject("face " + std::to_string(f) + " refers to vertex " + std::to_string(a) +
               "; valid indices are 0.." + std::to_string(vertices.size() - 1));
      if (a == b) reject("face " + std::to_string(f) + " repeats vertex " + std::to_string(a));
      used[a] = true;
      ++edgeUse[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (!used[i]) reject("vertex " + std::to_string(i) + " is not used by any face");
  for (const auto& [edge, count] : edgeUse)
    if (count != 2)
      reject("edge (" + std::to_string(edge[0]) + ", " + std::to_string(edge[1]) + ") is used by " +
             std::to_string(count) +
             " face(s); a closed surface shares every edge between exactly 2 faces (the mesh "
             "has a hole, a T-junction or a non-manifold edge)");

  // Convexity, orientation-free: every vertex lies on one side of every face plane.
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Vec3 n = newellVector(vertices, faces[f]);
    if (n.norm() <= eps * eps) continue;  // degenerate sliver: its plane is undefined
    const Vec3 unit = n.normalized();
    Vec3 centre = Vec3::Zero();
    for (int v : faces[f]) centre += vertices[v];
    centre /= static_cast<double>(faces[f].size());
    std::size_t lo = 0, hi = 0;
    std::vector<double> s(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      s[i] = unit.dot(vertices[i] - centre);
      if (s[i] < s[lo]) lo = i;
      if (s[i] > s[hi]) hi = i;
    }
    if (s[hi] > eps && s[lo] < -eps) {
      std::ostringstream os;
      os << "non-convex input: vertex " << hi << " lies " << s[hi] << " on one side of the plane"
         << " of face " << f << " and vertex " << lo << " lies " << -s[lo] << " on the other"
         << " (tolerance " << eps << "); only convex polyhedra are accepted (every vertex on"
         << " the inner side of every face plane); use fromPoints for the convex hull";
      reject(os.str());
    }
  }
  ConvexPolyhedron p = fromHullOfValidPoints(vertices, tolerances);
  return p;
}

ConvexPolyhedron ConvexPolyhedron::fromHullOfValidPoints(const std::vector<Vec3>& points,
                                                         const Tolerances& tolerances) {
  const double diagonal = boundingBoxDiagonal(points);
  PolygonMesh hull = convexHull(points, tolerances.relative * diagonal);
  const MassProperties mp = computeMassProperties(hull.vertices, hull.faces);
  const double minVolume = tolerances.minRelativeVolume * diagonal * diagonal * diagonal;
  if (!(mp.volume >= minVolume) || !(mp.volume > 0.0)) {
    std::ostringstream os;
    os << "volume " << mp.volume << " is below the accepted minimum " << minVolume << " ("
       << tolerances.minRelativeVolume
       << " x bounding-box diagonal^3): the points are nearly coplanar or collinear";
    reject(os.str());
  }
  const PrincipalFrame frame = principalFrame(mp.inertia);

  ConvexPolyhedron p;
  p.rotation_ = frame.axes.transpose();
  p.inputCentroid_ = mp.centroid;
  p.principalMoments_ = frame.moments;
  p.volume_ = mp.volume;
  p.vertices_.reserve(hull.vertices.size());
  for (const Vec3& v : hull.vertices) {
    p.vertices_.push_back(p.toBody(v));
    p.boundingRadius_ = std::max(p.boundingRadius_, p.vertices_.back().norm());
  }
  p.faces_ = std::move(hull.faces);
  const int nv = static_cast<int>(p.vertices_.size());
  std::vector<std::vector<int>> neighbours(nv), vertexFaces(nv);
  for (int fi = 0; fi < static_cast<int>(p.faces_.size()); ++fi) {
    const Face& f = p.faces_[fi];
    const Vec3 n = newellVector(p.vertices_, f);
    p.faceAreas_.push_back(0.5 * n.norm());
    p.faceNormals_.push_back(n.normalized());
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      if (a < b) p.edges_.push_back({a, b});  // each edge appears once as a < b
      neighbours[a].push_back(b);
      vertexFaces[a].push_back(fi);
    }
  }
  auto compress = [nv](const std::vector<std::vector<int>>& rows, Adjacency& out) {
    for (int v = 0; v < nv; ++v) {
      out.indices.insert(out.indices.end(), rows[v].begin(), rows[v].end());
      out.offsets.push_back(static_cast<int>(out.indices.size()));
    }
  };
  compress(neighbours, p.neighbours_);
  compress(vertexFaces, p.vertexFaces_);
  std::sort(p.edges_.begin(), p.edges_.end());
  return p;
}

double ConvexPolyhedron::surfaceArea() const {
  return std::accumulate(faceAreas_.begin(), faceAreas_.end(), 0.0);
}

Mat3 ConvexPolyhedron::inertiaTensor(double density) const {
  return (density * principalMoments_).asDiagonal();
}

double ConvexPolyhedron::equivalentDiameter() const { return shape::equivalentDiameter(volume_); }

ConvexPolyhedron ConvexPolyhedron::scaled(double factor) const {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw std::invalid_argument("ConvexPolyhedron::scaled: factor must be finite and > 0, got " +
                                std::to_string(factor));
  ConvexPolyhedron p = *this;
  for (Vec3& v : p.vertices_) v *= factor;
  for (double& a : p.faceAreas_) a *= factor * factor;
  p.volume_ *= factor * factor * factor;
  p.principalMoments_ *= std::pow(factor, 5);
  p.boundingRadius_ *= factor;
  return p;
}

ConvexPolyhedron ConvexPolyhedron::scaledToEquivalentDiameter(double diameter) const {
  if (!(diameter > 0.0) || !std::isfinite(diameter))
    throw std::invalid_argument(
        "ConvexPolyhedron::scaledToEquivalentDiameter: diameter must be finite and > 0, got " +
        std::to_string(diameter));
  return scaled(diameter / equivalentDiameter());
}

int ConvexPolyhedron::supportingFaceIndex(const Vec3& direction) const {
  int best = 0;
  for (int f = 1; f < static_cast<int>(faceNormals_.size()); ++f)
    if (faceNormals_[f].dot(direction) > faceNormals_[best].dot(direction)) best = f;
  return best;
}

std::vector<Vec3> ConvexPolyhedron::supportingFace(const Vec3& direction) const {
  std::vector<Vec3> out;
  for (int v : faces_[supportingFaceIndex(direction)]) out.push_back(vertices_[v]);
  return out;
}

}  // namespace idem::shape
