// A polyhedron against mesh triangles (triangle_wall.h): a flat mesh against the primitive plane,
// a face across a narrow strip and over a rim (the rim crossings), the bisector regions at a crease, the separating-axis contact at an active edge against the
// analytic depth, spheres on a flat mesh; under random rigid motions of the whole scene.
#include <gtest/gtest.h>

#include <random>

#include "idem/narrowphase/triangle_wall.h"
#include "idem/shape/generators.h"
#include "placement.h"

namespace idem::narrowphase {
namespace {

using testing::placed;
using testing::randomRotation;
using testing::uniform;

/// A triangle of a mesh whose neighbours across each edge have the given normals (or none).
WallTriangle meshTriangle(const std::array<Vec3, 3>& node,
                          const std::array<std::optional<Vec3>, 3>& neighbour,
                          std::array<bool, 3> owns = {true, true, true}) {
  WallTriangle t;
  t.node = node;
  t.normal = *triangleNormal(node);
  setSidePlanes(t, neighbour);
  t.ownsEdge = owns;
  return t;
}

/// The flat rectangle [-ax, ax] x [-ay, ay] at z = 0, cut into n x n rectangles of two
/// triangles, moved by (Q, p); with `activeRim` its boundary edges are active (LIGGGHTS's rim).
std::vector<WallTriangle> flatRectangle(double ax, double ay, int n, const Quat& Q, const Vec3& p,
                                        bool activeRim) {
  std::vector<std::array<Vec3, 3>> nodes;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = -ax + 2 * ax * i / n, x1 = -ax + 2 * ax * (i + 1) / n;
      const double y0 = -ay + 2 * ay * j / n, y1 = -ay + 2 * ay * (j + 1) / n;
      nodes.push_back({Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0)});
      nodes.push_back({Vec3(x0, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0)});
    }
  std::vector<WallTriangle> tris;
  for (auto& tri : nodes)
    for (Vec3& v : tri) v = Q * v + p;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    // every edge shared by two coplanar triangles is inside the square; owner: lower index
    std::array<std::optional<Vec3>, 3> neighbour;
    std::array<bool, 3> owns{{true, true, true}};
    for (int e = 0; e < 3; ++e) {
      const Vec3 a0 = nodes[k][e], a1 = nodes[k][(e + 1) % 3];
      for (std::size_t m = 0; m < nodes.size(); ++m) {
        if (m == k) continue;
        for (int f = 0; f < 3; ++f)
          if ((nodes[m][f] - a1).norm() < 1e-12 && (nodes[m][(f + 1) % 3] - a0).norm() < 1e-12) {
            neighbour[e] = *triangleNormal(nodes[m]);
            owns[e] = k < m;
          }
      }
    }
    tris.push_back(meshTriangle(nodes[k], neighbour, owns));
    if (activeRim)
      for (int e = 0; e < 3; ++e) tris.back().edgeActive[e] = !neighbour[e];
  }
  return tris;
}

/// The flat square [-a, a]^2 at z = 0, cut into n x n squares of two triangles, moved by (Q, p).
std::vector<WallTriangle> flatGrid(double a, int n, const Quat& Q, const Vec3& p) {
  return flatRectangle(a, a, n, Q, p, false);
}

/// The boundary edges and corners of flatGrid(a, ...) (unmoved) made active, as LIGGGHTS marks
/// a mesh's rim.
void activateBoundary(std::vector<WallTriangle>& mesh, double a) {
  const auto onBoundary = [a](const Vec3& x) {
    return std::max(std::abs(x.x()), std::abs(x.y())) > a - 1e-12;
  };
  for (WallTriangle& t : mesh)
    for (int k = 0; k < 3; ++k) {
      t.edgeActive[k] = onBoundary(0.5 * (t.node[k] + t.node[(k + 1) % 3]));
      t.cornerActive[k] = onBoundary(t.node[k]);
    }
}

/// A random displacement of length up to `slack`.
Vec3 randomShift(std::mt19937_64& rng, double slack) {
  Vec3 d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  d *= uniform(rng, 0, slack) / d.norm();
  return d;
}

/// The 18 triangles of flatGrid(3, 3) with an active rim against `trials` random centres over
/// and beside it: calls check(c, t) for every triangle t that keep(t, c) drops at a
/// neighbour-list build; returns how many it dropped.
template <class Keep, class Check>
int forEachDropped(std::mt19937_64& rng, int trials, Keep keep, Check check) {
  auto mesh = flatGrid(3.0, 3, Quat::Identity(), Vec3::Zero());
  activateBoundary(mesh, 3.0);
  int dropped = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec3 c(uniform(rng, -4, 4), uniform(rng, -4, 4), uniform(rng, -0.8, 0.8));
    for (const WallTriangle& t : mesh) {
      if (keep(t, c)) continue;
      ++dropped;
      check(c, t);
    }
  }
  return dropped;
}

/// A flat n x n mesh of [-3, 3]^2 under a random rigid motion, and a randomly turned shape
/// whose centre is over the mesh, up to 0.6 above it.
struct FlatScene {
  std::vector<WallTriangle> mesh;
  Vec3 point, normal;  // of the mesh's plane
  Body body;
};
FlatScene randomFlatScene(std::mt19937_64& rng, const shape::ConvexPolyhedron& b, int n) {
  const Quat Qm = randomRotation(rng);
  const Vec3 pm(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
  const Vec3 c =
      pm + Qm * Vec3(uniform(rng, -1.5, 1.5), uniform(rng, -1.5, 1.5), uniform(rng, 0.05, 0.6));
  return FlatScene{flatGrid(3.0, n, Qm, pm), pm, Qm * Vec3::UnitZ(), placed(b, c, randomRotation(rng))};
}

TEST(TriangleWall, FlatMeshSpringsAreThePlaneSprings) {
  // a box anywhere over a flat mesh of 18 triangles: the merged spring parts of the triangles
  // give the primitive plane's contact (walls.h) — one wall, not several
  std::mt19937_64 rng(5);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.6, 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const FlatScene scene = randomFlatScene(rng, b, 3);
    const Body& body = scene.body;
    const Mat3 R = rotationOf(body);
    std::vector<SpringPart> parts;
    for (const WallTriangle& t : scene.mesh) parts.push_back(triangleSprings(body, R, t));
    const ContactResult m = springContact(body, mergeSprings(parts));
    const ContactResult p = planeSpringContact(body, PlaneWall{scene.point, scene.normal});
    ASSERT_EQ(m.colliding(), p.colliding());
    if (!p.colliding()) continue;
    EXPECT_NEAR(m.overlap, p.overlap, 1e-12);
    EXPECT_NEAR((m.contactPoint - p.contactPoint).norm(), 0.0, 1e-11);
    EXPECT_NEAR((m.normal - p.normal).norm(), 0.0, 1e-12);
  }
}

TEST(TriangleWall, FacetSpringsAreTheSumOfTheTriangles) {
  // gathering a flat mesh's springs facet-wise (depths once, a taken corner not re-tested)
  // gives the sum of the triangles' own spring parts
  std::mt19937_64 rng(7);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.6, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const FlatScene scene = randomFlatScene(rng, b, 4);
    const Body& body = scene.body;
    const auto& mesh = scene.mesh;
    std::vector<Vec3> arms;
    cornerArms(body, rotationOf(body), arms);
    std::vector<SpringPart> parts;
    FacetSprings facet;
    beginFacet(facet, body, arms, mesh[0]);
    for (const WallTriangle& t : mesh) {
      parts.push_back(triangleSprings(body, arms, t));
      ASSERT_TRUE(onFacetPlane(facet, t, std::cos(1e-3), 1e-9));
      addTriangle(facet, body, arms, t);
    }
    const SpringPart sum = mergeSprings(parts);
    EXPECT_EQ(facet.sum.vertices, sum.vertices);
    EXPECT_NEAR(facet.sum.weight, sum.weight, 1e-12 * (1 + sum.weight));
    EXPECT_NEAR((facet.sum.weightedPoint - sum.weightedPoint).norm(), 0.0,
                1e-12 * (1 + sum.weight));
  }
}

/// The facet springs of `mesh` (one plane) against the body, gathered as fix wall/polyhedron does.
SpringPart facetSprings(const Body& body, const std::vector<WallTriangle>& mesh) {
  std::vector<Vec3> arms;
  cornerArms(body, rotationOf(body), arms);
  FacetSprings facet;
  beginFacet(facet, body, arms, mesh[0]);
  for (const WallTriangle& t : mesh) addTriangle(facet, body, arms, t);
  return facet.sum;
}

/// The strip [-w/2, w/2] x [-a, a] of n x n rectangles, its rims active, moved by (Q, p).
std::vector<WallTriangle> strip(double w, double a, int n, const Quat& Q, const Vec3& p) {
  return flatRectangle(0.5 * w, a, n, Q, p, true);
}

/// A face pressed a depth d into `mesh`, carried by four springs at that depth (corners on the
/// mesh and rim crossings) whose load centre is `load`.
void expectFourSpringsAt(const Body& body, const std::vector<WallTriangle>& mesh, double d,
                         const Vec3& load) {
  const SpringPart springs = facetSprings(body, mesh);
  ASSERT_EQ(springs.vertices, 4);
  EXPECT_NEAR(springs.weight, 4 * d * std::sqrt(d), 1e-12);
  EXPECT_NEAR((body.pose.position + springs.weightedPoint / springs.weight - load).norm(), 0.0,
              1e-11);
}

TEST(TriangleWall, FaceAcrossANarrowStripIsCarriedAtTheStrip) {
  // an aligned box (1 x 1 x 0.5) pressed a depth d into a strip 0.4 wide, centred at x0 across
  // it: no corner is over the strip, and the springs are the four crossings of the box's bottom
  // edges with the strip's rims: effective depth (4 d^{3/2})^{2/3} as for the face on a plane,
  // load centre at the strip's middle below the box (x = 0, y = 0)
  std::mt19937_64 rng(17);
  const shape::ConvexPolyhedron b = shape::box(1.0, 1.0, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 p(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    const double d = uniform(rng, 1e-5, 0.01), x0 = uniform(rng, -0.25, 0.25);
    const double y0 = uniform(rng, -0.5, 0.5);
    const auto mesh = strip(0.4, 2.0, 1 + trial % 3, Q, p);
    const Body body = placed(b, Q * Vec3(x0, y0, 0.25 - d) + p, Q);
    expectFourSpringsAt(body, mesh, d, Q * Vec3(0, y0, -d) + p);
    const ContactResult m = springContact(body, facetSprings(body, mesh));
    const ContactResult plane = planeSpringContact(body, PlaneWall{p, Q * Vec3::UnitZ()});
    ASSERT_TRUE(m.colliding());
    EXPECT_NEAR(m.overlap, plane.overlap, 1e-12);
  }
}

TEST(TriangleWall, RimCrossingsDoNotDependOnTheTriangulation) {
  // a box anywhere over and beyond the edges of a square mesh: the facet's springs (corners on
  // the mesh and rim crossings) are the same for a mesh of 2, 8 or 18 triangles — the internal
  // edges are not rims — and equal the triangles' own springs summed
  std::mt19937_64 rng(19);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.6, 0.3);
  int crossed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Quat Qm = randomRotation(rng);
    const Vec3 pm(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    const Vec3 c = pm + Qm * Vec3(uniform(rng, -3.5, 3.5), uniform(rng, -3.5, 3.5),
                                  uniform(rng, -0.1, 0.4));
    const Body body = placed(b, c, randomRotation(rng));
    std::array<SpringPart, 3> byGrid;
    for (int n = 1; n <= 3; ++n) {
      const auto mesh = strip(6.0, 3.0, n, Qm, pm);
      byGrid[n - 1] = facetSprings(body, mesh);
      std::vector<SpringPart> parts;
      for (const WallTriangle& t : mesh) parts.push_back(triangleSprings(body, rotationOf(body), t));
      const SpringPart sum = mergeSprings(parts);
      EXPECT_EQ(sum.vertices, byGrid[n - 1].vertices);
      EXPECT_NEAR(sum.weight, byGrid[n - 1].weight, 1e-12);
    }
    for (int n = 1; n < 3; ++n) {
      EXPECT_EQ(byGrid[n].vertices, byGrid[0].vertices);
      EXPECT_NEAR(byGrid[n].weight, byGrid[0].weight, 1e-12);
      EXPECT_NEAR((byGrid[n].weightedPoint - byGrid[0].weightedPoint).norm(), 0.0, 1e-11);
    }
    // crossings happened: more springs than the corners that lie over the mesh
    const Mat3 R = rotationOf(body);
    int over = 0;
    for (const Vec3& v : b.vertices()) {
      const Vec3 x = Qm.conjugate() * (c + R * v - pm);
      over += x.z() < 0.0 && std::abs(x.x()) < 3.0 && std::abs(x.y()) < 3.0;
    }
    crossed += byGrid[0].vertices > over;
  }
  EXPECT_GT(crossed, 20);
}

TEST(TriangleWall, FaceOverhangingARimIsCarriedToTheRim) {
  // an aligned box 1 x 0.6 x 0.3 whose face overhangs the rim x = 3 of the square mesh by 0.3:
  // two corners on the mesh (x = 2.2) and two crossings at the rim (x = 3), all at depth d; the
  // load centre is the middle of the footprint's part on the mesh, x = 2.6
  std::mt19937_64 rng(23);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.6, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 p(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    const double d = uniform(rng, 1e-5, 0.01), y0 = uniform(rng, -2, 2);
    const auto mesh = strip(6.0, 3.0, 1 + trial % 3, Q, p);
    const Body body = placed(b, Q * Vec3(2.7, y0, 0.15 - d) + p, Q);
    expectFourSpringsAt(body, mesh, d, Q * Vec3(2.6, y0, -d) + p);
  }
}

TEST(TriangleWall, FeatureContactImpossibleMeansTheFacePart) {
  // wherever featureContactPossible says no, the separating-axis test gives no edge or corner
  // contact (the face part applies): random grains over and beyond the rims of a strip whose
  // boundary edges and corners are active, their centres up to 0.3 above its plane (0.3: the
  // grains' bounding radius)
  std::mt19937_64 rng(29);
  const shape::ConvexPolyhedron b = shape::randomSpheroidPolyhedron(25, 1.0, 11).scaledToEquivalentDiameter(0.5);
  int skipped = 0, features = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Quat Qm = randomRotation(rng);
    const Vec3 pm(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    auto mesh = strip(1.0, 1.0, 1 + trial % 2, Qm, pm);
    for (WallTriangle& t : mesh)
      for (int k = 0; k < 3; ++k) t.cornerActive[k] = t.edgeActive[k] || t.edgeActive[(k + 2) % 3];
    const Vec3 c = pm + Qm * Vec3(uniform(rng, -1.0, 1.0), uniform(rng, -1.2, 1.2),
                                  uniform(rng, 0.05, 0.3));
    const Body body = placed(b, c, randomRotation(rng));
    const Mat3 R = rotationOf(body);
    std::vector<Vec3> arms;
    cornerArms(body, R, arms);
    for (const WallTriangle& t : mesh) {
      const auto feature = triangleFeatureContact(body, R, t);
      const bool contact = feature && feature->colliding();
      features += contact;
      if (featureContactPossible(body, arms, t)) continue;
      ++skipped;
      ASSERT_FALSE(contact) << "trial " << trial << ": an edge or corner contact the test ruled out";
    }
  }
  EXPECT_GT(skipped, 500);   // the test does rule out
  EXPECT_GT(features, 100);  // and there were edge and corner contacts to miss
}

TEST(TriangleWall, BisectorRegionsPartitionSpaceAtACrease) {
  // two triangles sharing edge a-b, folded by +-40 deg (valley and ridge): every point near
  // the shared edge lies in exactly one of the two regions
  std::mt19937_64 rng(9);
  for (double fold : {-40.0, -5.0, 0.0, 5.0, 40.0}) {
    const double f = fold * M_PI / 180.0;
    const Vec3 a(0, -1, 0), b(0, 1, 0), c(-1, 0, 0), d(std::cos(f), 0, std::sin(f));
    const std::array<Vec3, 3> n0{{a, b, c}}, n1{{b, a, d}};
    const Vec3 m0 = *triangleNormal(n0), m1 = *triangleNormal(n1);
    const WallTriangle t0 = meshTriangle(n0, {m1, std::nullopt, std::nullopt}, {true, true, true});
    const WallTriangle t1 = meshTriangle(n1, {m0, std::nullopt, std::nullopt}, {false, true, true});
    for (int k = 0; k < 2000; ++k) {
      const Vec3 x(uniform(rng, -0.2, 0.2), uniform(rng, -0.3, 0.3), uniform(rng, -0.2, 0.2));
      EXPECT_EQ(int(inRegion(t0, x)) + int(inRegion(t1, x)), 1) << "fold " << fold;
    }
  }
}

TEST(TriangleWall, ActiveEdgeIntoABoxFaceHasTheAnalyticDepth) {
  // the boundary edge y = 0 of a large triangle (region y > 0, plane z = 0) reaches a depth
  // delta into the +y face of a box of half-size h beside it: the contact is the edge into the
  // face, depth delta, normal -y, at the middle of the edge's part inside the box, mid-depth
  std::mt19937_64 rng(13);
  const double h = 0.5;
  const shape::ConvexPolyhedron b = shape::box(2 * h, 2 * h, 2 * h);
  for (int trial = 0; trial < 200; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 p(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    const double delta = uniform(rng, 1e-4, 0.2), x0 = uniform(rng, -0.3, 0.3);
    const double z0 = uniform(rng, -0.2, 0.2);  // the box straddles the triangle's plane
    WallTriangle t =
        meshTriangle({Q * Vec3(-5, 0, 0) + p, Q * Vec3(5, 0, 0) + p, Q * Vec3(0, 5, 0) + p},
                     {std::nullopt, std::nullopt, std::nullopt});
    t.edgeActive = {true, true, true};
    const Body body = placed(b, Q * Vec3(x0, -h + delta, z0) + p, Q);
    const auto r = triangleFeatureContact(body, rotationOf(body), t);
    ASSERT_TRUE(r.has_value());
    ASSERT_TRUE(r->colliding());
    EXPECT_NEAR(r->overlap, delta, 1e-12);
    EXPECT_NEAR((r->normal - Q * Vec3(0, -1, 0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(r->featureJ, Feature::Edge);
    EXPECT_EQ(r->featureI, Feature::Face);
    EXPECT_NEAR((r->contactPoint - (Q * Vec3(x0, 0.5 * delta, 0) + p)).norm(), 0.0, 1e-11);
    // the same edge inactive (shared with a coplanar neighbour): the face part applies
    t.edgeActive = {false, false, false};
    EXPECT_FALSE(triangleFeatureContact(body, rotationOf(body), t).has_value());
  }
}

TEST(TriangleWall, SeparatedWhenAnAxisSeparates) {
  const shape::ConvexPolyhedron b = shape::box(1, 1, 1);
  WallTriangle t = meshTriangle({Vec3(-5, 0, 0), Vec3(5, 0, 0), Vec3(0, 5, 0)},
                                {std::nullopt, std::nullopt, std::nullopt});
  t.edgeActive = {true, true, true};
  const Body body = placed(b, Vec3(0, -0.51, 0), Quat::Identity());  // 0.01 beside the edge
  const auto r = triangleFeatureContact(body, rotationOf(body), t);
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->colliding());
}

TEST(TriangleWall, SphereOnAFlatMeshTouchesOneTriangle) {
  // a sphere over a flat mesh (also exactly above shared edges and diagonals) gets one face
  // contact, at the foot of the perpendicular, at the distance of the plane
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    const Quat Q = randomRotation(rng);
    const Vec3 p(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    const auto mesh = flatGrid(3.0, 3, Q, p);
    const bool onEdge = trial % 3 == 0;  // exactly above a grid line x = 1 or a diagonal x = y
    const double u = uniform(rng, -2.5, 2.5);
    const Vec3 local = onEdge ? (trial % 2 ? Vec3(1.0, u, 0.4) : Vec3(u, u, 0.4))
                              : Vec3(uniform(rng, -2.5, 2.5), u, uniform(rng, 0.1, 0.45));
    const Vec3 c = Q * local + p;
    int contacts = 0;
    for (const WallTriangle& t : mesh)
      if (const auto frame = sphereTriangleFrame(c, 0.5, t)) {
        ++contacts;
        EXPECT_NEAR((frame->point - (Q * Vec3(local.x(), local.y(), 0) + p)).norm(), 0.0, 1e-12);
      }
    EXPECT_EQ(contacts, 1) << "at " << local.transpose();
  }
}

TEST(TriangleWall, SphereBesideAnActiveEdgeTouchesTheEdge) {
  WallTriangle t = meshTriangle({Vec3(-5, 0, 0), Vec3(5, 0, 0), Vec3(0, 5, 0)},
                                {std::nullopt, std::nullopt, std::nullopt});
  const Vec3 c(0.5, -0.3, 0.4);                              // 0.5 from the edge y = z = 0
  EXPECT_FALSE(sphereTriangleFrame(c, 0.6, t).has_value());  // edge inactive
  t.edgeActive = {true, true, true};
  const auto frame = sphereTriangleFrame(c, 0.6, t);
  ASSERT_TRUE(frame.has_value());
  EXPECT_NEAR((frame->point - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((frame->normal - Vec3(0, -0.6, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_FALSE(sphereTriangleFrame(c, 0.49, t).has_value());
}

TEST(TriangleWall, DistanceToTriangleIsToItsClosestPoint) {
  // against the least distance to a fine sample of the triangle (never below it, within the
  // sample's spacing)
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<Vec3, 3> node;
    for (Vec3& v : node) v = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const WallTriangle t = meshTriangle(node, {std::nullopt, std::nullopt, std::nullopt});
    const Vec3 x(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    const int n = 400;
    double sampled = 1e300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 q = node[0] + (node[1] - node[0]) * i / n + (node[2] - node[0]) * j / n;
        sampled = std::min(sampled, (x - q).norm());
      }
    const double d = distanceToTriangle(t, x);
    EXPECT_LE(d, sampled + 1e-12);
    EXPECT_GT(d, sampled - 8.0 / n);
  }
}

TEST(TriangleWall, SphereMayMeetKeepsEveryTriangleASphereCanReach) {
  // a flat mesh with active boundary edges and corners: a triangle that sphereMayMeet drops
  // at a neighbour-list build gives no contact to the sphere moved by up to the slack; and the
  // test drops triangles (the point of it)
  std::mt19937_64 rng(23);
  const double r = 0.5, slack = 0.2;
  int checked = 0;
  const int dropped = forEachDropped(
      rng, 2000, [&](const WallTriangle& t, const Vec3& c) { return sphereMayMeet(t, c, r, slack, true); },
      [&](const Vec3& c, const WallTriangle& t) {
        for (int m = 0; m < 20; ++m) {
          ++checked;
          EXPECT_FALSE(sphereTriangleFrame(c + randomShift(rng, slack), r, t).has_value())
              << "at " << c.transpose();
        }
      });
  EXPECT_GT(dropped, 2000 * 10);  // of 18 triangles, most are out of reach of most spheres
  EXPECT_GT(checked, 0);
}

TEST(TriangleWall, PolyhedronMayMeetKeepsEveryTriangleACornerCanReach) {
  // a box over a flat mesh with active boundary edges and corners: a triangle that
  // polyhedronMayMeet drops at a neighbour-list build gets no corner and no feature contact of
  // the box moved by up to the slack and turned anyhow; the test drops triangles; at a crease
  // (no prism region) it drops none
  std::mt19937_64 rng(29);
  const shape::ConvexPolyhedron b = shape::box(1.0, 0.6, 0.3);
  const double r = b.boundingRadius(), slack = 0.2;
  const int dropped = forEachDropped(
      rng, 1000, [&](const WallTriangle& t, const Vec3& c) { return polyhedronMayMeet(t, c, r, slack, true); },
      [&](const Vec3& c, const WallTriangle& t) {
        ASSERT_TRUE(regionIsPrism(t));
        for (int m = 0; m < 10; ++m) {
          const Vec3 shifted = c + randomShift(rng, slack);
          const Body body = placed(b, shifted, randomRotation(rng));
          const Mat3 R = rotationOf(body);
          EXPECT_EQ(triangleSprings(body, R, t).vertices, 0) << "at " << c.transpose();
          if (reachesActiveFeature(body, t)) {
            const auto feature = triangleFeatureContact(body, R, t);
            EXPECT_FALSE(feature && feature->colliding()) << "at " << c.transpose();
          }
        }
      });
  EXPECT_GT(dropped, 1000 * 8);  // of 18 triangles, most are out of reach of most boxes
  const Vec3 a(0, -1, 0), e(0, 1, 0), f(-1, 0, 0), g(std::cos(0.3), 0, std::sin(0.3));
  const std::array<Vec3, 3> n0{{a, e, f}}, n1{{e, a, g}};
  const WallTriangle creased = meshTriangle(n0, {*triangleNormal(n1), std::nullopt, std::nullopt});
  EXPECT_FALSE(regionIsPrism(creased));
  EXPECT_TRUE(polyhedronMayMeet(creased, Vec3(30, 30, 30), r, slack, true));
  EXPECT_TRUE(polyhedronMayMeet(creased, Vec3(30, 30, 30), r, slack, false));  // a moving mesh
  const auto flat = flatGrid(3.0, 3, Quat::Identity(), Vec3::Zero());
  EXPECT_TRUE(polyhedronMayMeet(flat[0], Vec3(30, 30, 30), r, slack, false));
}

TEST(TriangleWall, DegenerateTriangleHasNoNormal) {
  EXPECT_FALSE(triangleNormal({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0, 0)}).has_value());
  EXPECT_FALSE(triangleNormal({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)}).has_value());
  EXPECT_TRUE(triangleNormal({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}).has_value());
}

}  // namespace
}  // namespace idem::narrowphase
