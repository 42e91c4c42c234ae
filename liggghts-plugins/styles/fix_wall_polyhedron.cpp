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
