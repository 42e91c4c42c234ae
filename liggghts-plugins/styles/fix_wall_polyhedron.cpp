#include "fix_wall_polyhedron.h"

#include <cmath>
#include <cstring>

#include "atom.h"
#include "eigen_adapters.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "idem/narrowphase/contact_patch.h"
#include "idem/narrowphase/narrowphase.h"
#include "idem/narrowphase/walls.h"
#include "idem/shape/particle_size.h"
#include "mesh_wall_triangles.h"
#include "modify.h"

using namespace LAMMPS_NS;
using idem::liggghts::toVec3;
using idem::contact::BodyState;
using idem::contact::Vec3;
namespace np = idem::narrowphase;

FixWallPolyhedron::FixWallPolyhedron(LAMMPS* lmp, int narg, char** arg)
    : FixWallHertzMindlin(lmp, narg, arg) {
  if (primitive() == Primitive::ZCylinder && !inside())
    error->all(FLERR, "fix wall/polyhedron: zcylinder side out is not implemented for polyhedra; "
                      "use side in");
}

void FixWallPolyhedron::initGeometry() {
  shapes_ = FixPolyhedronShapes::find(modify, error, "fix wall/polyhedron");
}

bool FixWallPolyhedron::contactOf(int i, const Vec3& point, const Vec3& normal,
                                  idem::contact::Contact& contact) {
  if (!shapes_->isPolyhedron(i)) return FixWallHertzMindlin::contactOf(i, point, normal, contact);
  np::Body body;
  body.shape = &shapes_->scaledShape(i);
  const double* q = shapes_->quaternion(i);
  body.pose.position = toVec3(atom->x[i]);
  body.pose.orientation = np::Quat(q[0], q[1], q[2], q[3]);
  np::ContactResult result;
  if (primitive() == Primitive::ZCylinder) {
    np::CylinderWall wall;
    wall.radius = planePosition();
    wall.centreX = point[0] + planePosition() * normal[0];  // the axis: point + R (inward normal)
    wall.centreY = point[1] + planePosition() * normal[1];
    result = np::cylinderContact(body, wall);
  } else {
    // The penetrating corners as a sum of Hertz springs (a potential force: energy is kept, and
    // a face resting on the wall shares its load among its corners): the law sees the depth
    // whose Hertz force is the total, acting at the load centre moved to the mid-plane.
    result = np::planeSpringContact(body, np::PlaneWall{point, normal});
  }
  if (!result.colliding()) return false;
  const BodyState state{toVec3(atom->x[i]), toVec3(atom->v[i]), toVec3(atom->omega[i]), atom->rmass[i]};
  const auto c = np::makeWallContact(result, state, shapes_->equivalentDiameter(i), wallVelocity());
  if (!c) return false;
  contact = *c;
  // The twisting patch: the particle's cross-section with the plane (only when asked for).
  if (wantsPatchArea() && primitive() != Primitive::ZCylinder)
    contact.patchArea = np::sectionArea(body, point, normal);
  if (cornerDashpot() && primitive() != Primitive::ZCylinder) {
    // each corner's dashpot of eq. 7 with its own stiffness K d_k^{1/2}: their sum over the
    // law's K s^{1/2} (a second pass over the vertices, only when asked for)
    const np::VertexSpringSum springs = np::vertexSpringSum(body, np::PlaneWall{point, normal});
    contact.kinematics.dashpotStiffnessRatio = springs.rootDepthSum / std::sqrt(springs.effectiveDepth);
  }
  return true;
}

double FixWallPolyhedron::particleSize(int i) const {
  if (!shapes_->isPolyhedron(i)) return FixWallHertzMindlin::particleSize(i);
  const int t = shapes_->templateOf(i);
  if (templateSieve_.size() < static_cast<size_t>(shapes_->templateCount()))
    templateSieve_.assign(shapes_->templateCount(), -1.0);
  if (templateSieve_[t] < 0.0) templateSieve_[t] = idem::shape::squareSieveSize(shapes_->unitShape(t));
  return templateSieve_[t] * shapes_->equivalentDiameter(i);
}

bool FixWallPolyhedron::mayMeet(int i, const np::WallTriangle& t, double slack, bool fixed) const {
  if (!shapes_->isPolyhedron(i)) return FixWallHertzMindlin::mayMeet(i, t, slack, fixed);
  return np::polyhedronMayMeet(t, toVec3(atom->x[i]), shapes_->scaledShape(i).boundingRadius(),
                               slack, fixed);
}

void FixWallPolyhedron::meshContacts(int i, std::vector<MeshContact>& out) {
  if (!shapes_->isPolyhedron(i)) return FixWallHertzMindlin::meshContacts(i, out);
  np::Body body;
  body.shape = &shapes_->scaledShape(i);
  const double* q = shapes_->quaternion(i);
  body.pose.position = toVec3(atom->x[i]);
  body.pose.orientation = np::Quat(q[0], q[1], q[2], q[3]);
  const np::Mat3 R = np::rotationOf(body);
  const BodyState state{body.pose.position, toVec3(atom->v[i]), toVec3(atom->omega[i]),
                        atom->rmass[i]};
  const double L = shapes_->equivalentDiameter(i);
  auto add = [&](const np::ContactResult& r, int k, const Facet* facet) {
    const auto& cand = mesh().candidate(k);
    const auto c = np::makeWallContact(r, state, L, mesh().velocityAt(cand, r.contactPoint));
    if (!c) return;
    out.push_back(MeshContact{*c, mesh().materialType(cand), mesh().key(cand), k});
    MeshContact& added = out.back();
    if (!facet) {  // an edge or corner contact keeps the record of its own triangle only
      added.members[added.memberCount++] = k;
      return;
    }
    for (int m : facet->candidates)
      if (added.memberCount < MeshContact::kMembers) added.members[added.memberCount++] = m;
  };
  const np::Tolerances tolerances;
  const double sameDirection = std::cos(tolerances.featureAngle);
  int nFacets = 0;
  if (samePlaneListing_ != mesh().listing()) listSamePlanes();
  np::cornerArms(body, R, arms_);
  for (int k = mesh().firstCandidate(i); k < mesh().lastCandidate(i); ++k) {
    const np::WallTriangle& t = mesh().triangle(mesh().candidate(k));
    if (np::reachesActiveFeature(body, t) && np::featureContactPossible(body, arms_, t)) {
      if (const auto feature = np::triangleFeatureContact(body, R, t, tolerances)) {
        if (feature->colliding()) add(*feature, k, nullptr);
        continue;
      }
    }
    int g = 0;  // the facet of this triangle's plane, else a new one
    while (g < nFacets && !inFacetPlane(i, facets_[g], k, sameDirection)) ++g;
    if (g == nFacets) {
      if (++nFacets > static_cast<int>(facets_.size())) facets_.emplace_back();
      np::beginFacet(facets_[g].springs, body, arms_, t);
      facets_[g].candidates.clear();
      facets_[g].main = -1;
      facets_[g].mainCount = 0;
      facets_[g].begun = k;
    }
    Facet& f = facets_[g];
    const int taken = np::addTriangle(f.springs, body, arms_, t);
    if (taken == 0) continue;
    f.candidates.push_back(k);
    if (taken > f.mainCount) f.main = k, f.mainCount = taken;  // the key: most corners
  }
  for (int g = 0; g < nFacets; ++g) {
    const Facet& f = facets_[g];
    if (f.main < 0) continue;
    const np::ContactResult r = np::springContact(body, f.springs.sum, tolerances);
    if (r.colliding()) add(r, f.main, &f);
  }
}

bool FixWallPolyhedron::inFacetPlane(int i, const Facet& f, int k, double cosAngle) const {
  const std::uint64_t listed = samePlane_[k];
  if (!(listed & kNotListed)) return (listed >> (f.begun - mesh().firstCandidate(i))) & 1u;
  const double L = shapes_->equivalentDiameter(i);
  return np::onFacetPlane(f.springs, mesh().triangle(mesh().candidate(k)), cosAngle, 1e-3 * L);
}

void FixWallPolyhedron::listSamePlanes() {
  // onFacetPlane(facet begun by a, b) is coplanar(a, b): the facet's plane is a's, oriented
  samePlaneListing_ = mesh().listing();
  samePlane_.assign(mesh().candidateCount(), kNotListed);
  const double sameDirection = std::cos(np::Tolerances{}.featureAngle);
  for (int i = 0; i < atom->nlocal; ++i) {
    const int first = mesh().firstCandidate(i), last = mesh().lastCandidate(i);
    if (first == last || !shapes_->isPolyhedron(i)) continue;
    bool moves = false;
    for (int k = first; k < last; ++k) moves = moves || mesh().moves(mesh().candidate(k));
    if (moves) continue;
    const double L = shapes_->equivalentDiameter(i);
    for (int k = first; k < last && k - first < 63; ++k) {
      std::uint64_t bits = 0;
      for (int j = first; j < k; ++j)
        if (np::coplanar(mesh().triangle(mesh().candidate(j)), mesh().triangle(mesh().candidate(k)),
                         sameDirection, 1e-3 * L))
          bits |= std::uint64_t(1) << (j - first);
      samePlane_[k] = bits;
    }
  }
}
