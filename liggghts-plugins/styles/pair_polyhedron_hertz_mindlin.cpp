#include "pair_polyhedron_hertz_mindlin.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "atom.h"
#include "eigen_adapters.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "idem/narrowphase/contact_patch.h"
#include "idem/narrowphase/sphere_polyhedron.h"
#include "modify.h"

using namespace LAMMPS_NS;
using idem::liggghts::toVec3;
using idem::contact::BodyState;
using idem::contact::Vec3;
namespace np = idem::narrowphase;

int PairPolyhedronHertzMindlin::parseKeyword(int narg, char** arg, int iarg) {
  if (!strcmp(arg[iarg], "contact_point")) {
    const char* value = iarg + 1 < narg ? arg[iarg + 1] : "";
    if (!strcmp(value, "section"))
      narrowPhase_.fast.facePoint = np::FacePoint::SectionCentroid;
    else if (!strcmp(value, "depth_weighted"))
      narrowPhase_.fast.facePoint = np::FacePoint::DepthWeighted;
    else
      error->all(FLERR, (std::string("pair polyhedron/hertz/mindlin: contact_point '") + value +
                         "' is not accepted; use section or depth_weighted").c_str());
    return 2;
  }
  if (strcmp(arg[iarg], "detection")) return 0;
  if (iarg + 1 >= narg) error->all(FLERR, "pair polyhedron/hertz/mindlin: detection needs fast or exact");
  try {
    narrowPhase_.method = np::methodFromName(arg[iarg + 1]);
  } catch (const std::exception& e) {
    const std::string msg = std::string("pair polyhedron/hertz/mindlin: detection: ") + e.what();
    error->all(FLERR, msg.c_str());
  }
  return 2;
}

const char* PairPolyhedronHertzMindlin::keywordList() const {
  static const std::string list =
      std::string("detection fast|exact, contact_point section|depth_weighted, ") +
      idem::liggghts::HertzMindlinOptions::keywordList();
  return list.c_str();
}

void PairPolyhedronHertzMindlin::initGeometry() {
  shapes_ = FixPolyhedronShapes::find(modify, error, "pair polyhedron/hertz/mindlin");
}

void PairPolyhedronHertzMindlin::compute(int eflag, int vflag) {
  outerAtom_ = -1;
  PairHertzMindlin::compute(eflag, vflag);
  outerAtom_ = -1;
}

void PairPolyhedronHertzMindlin::beginPairsOf(int i) {
  outerAtom_ = -1;
  if (!shapes_->isPolyhedron(i)) return;
  const double* q = shapes_->quaternion(i);
  outerRotation_ = np::rotationOf(np::Quat(q[0], q[1], q[2], q[3]));
  outerShape_ = &shapes_->scaledShape(i);
  outerAtom_ = i;
}

bool PairPolyhedronHertzMindlin::contactOf(int a, int b, double* geometryHistory,
                                           idem::contact::Contact& contact) {
  const bool polyA = shapes_->isPolyhedron(a), polyB = shapes_->isPolyhedron(b);
  if (!polyA && !polyB) {
    lastContactType_ = 0;
    return PairHertzMindlin::contactOf(a, b, geometryHistory, contact);
  }
  double** x = atom->x;
  auto body = [&](int i) {
    np::Body bi;
    const bool outer = i == outerAtom_;
    bi.shape = outer ? outerShape_ : &shapes_->scaledShape(i);
    const double* q = shapes_->quaternion(i);
    bi.pose.position = toVec3(x[i]);
    bi.pose.orientation = np::Quat(q[0], q[1], q[2], q[3]);
    if (outer) bi.rotation = &outerRotation_;
    return bi;
  };
  np::ContactResult result;
  double patchArea = 0.0;  // a sphere's contact: the Hertz circle
  if (polyA && polyB) {
    np::SeparationCache cache = np::SeparationCache::fromArray(geometryHistory);
    const np::Body bodyA = body(a), bodyB = body(b);
    result = np::collide(bodyA, bodyB, narrowPhase_, cache);
    cache.toArray(geometryHistory);
    if (result.colliding() && wantsPatchArea())
      patchArea = np::overlapPatchArea(bodyA, bodyB, result.contactPoint, result.normal);
  } else {
    // A sphere against a polyhedron, either method: the exact closest point
    // (sphere_polyhedron.h, the sphere as body i); here a is body i.
    const int sphere = polyA ? b : a;
    result = np::spherePolyhedronContact(toVec3(x[sphere]), atom->radius[sphere],
                                         body(polyA ? a : b));
    if (polyA) {
      result.normal = -result.normal;
      std::swap(result.witnessI, result.witnessJ);
      std::swap(result.featureI, result.featureJ);
    }
  }
  if (!result.colliding()) return false;
  lastContactType_ = static_cast<int>(result.type);
  const BodyState stateA{toVec3(x[a]), toVec3(atom->v[a]), toVec3(atom->omega[a]), atom->rmass[a]};
  const BodyState stateB{toVec3(x[b]), toVec3(atom->v[b]), toVec3(atom->omega[b]), atom->rmass[b]};
  // eq. 10 from the equivalent diameters: a sphere's is its diameter
  auto diameter = [&](int i, bool poly) {
    return poly ? shapes_->equivalentDiameter(i) : 2.0 * atom->radius[i];
  };
  const auto c = np::makeContact(result, stateA, diameter(a, polyA), stateB, diameter(b, polyB));
  if (!c) return false;
  contact = *c;
  contact.patchArea = patchArea;
  return true;
}
