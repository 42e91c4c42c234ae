#include "mesh_wall_triangles.h"

#include <algorithm>
#include <cstring>

#include "atom.h"
#include "error.h"
#include "fix_mesh_surface.h"
#include "fix_neighlist_mesh.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "tri_mesh.h"

using namespace LAMMPS_NS;
namespace np = idem::narrowphase;
using np::Vec3;

namespace {
Vec3 vec(const double* x) { return Vec3(x[0], x[1], x[2]); }
}  // namespace

MeshWallTriangles::MeshWallTriangles(LAMMPS* lmp, const char* style, int narg, char** arg,
                                     int& iarg)
    : Pointers(lmp), style_(style) {
  auto fail = [&](const std::string& what) {
    error->all(FLERR, (style_ + ": mesh: " + what).c_str());
  };
  if (iarg + 1 >= narg || strcmp(arg[iarg], "n_meshes"))
    fail("expected 'mesh n_meshes N meshes ID1 ... IDN' (as fix wall/gran)");
  const int n = force->inumeric(FLERR, arg[iarg + 1]);
  if (n < 1) fail("n_meshes must be >= 1");
  iarg += 2;
  if (iarg >= narg || strcmp(arg[iarg], "meshes"))
    fail("expected 'meshes ID1 ... IDN' after n_meshes");
  if (iarg + n >= narg) fail("meshes lists fewer IDs than n_meshes = " + std::to_string(n));
  for (int k = 1; k <= n; ++k) {
    const char* id = arg[iarg + k];
    const int f = modify->find_fix(id);
    if (f < 0)
      fail(std::string("no fix with ID '") + id + "'; meshes must name fix mesh/surface IDs");
    auto* mesh = dynamic_cast<FixMeshSurface*>(modify->fix[f]);
    if (!mesh || strncmp(modify->fix[f]->style, "mesh/surface", 12))
      fail(std::string("fix '") + id + "' is a fix " + modify->fix[f]->style +
           ", not a fix mesh/surface");
    meshes_.push_back(mesh);
  }
  iarg += 1 + n;
  triangles_.resize(meshes_.size());
}

void MeshWallTriangles::createNeighbourLists(int igroup) {
  for (FixMeshSurface* m : meshes_) m->createWallNeighList(igroup);
}

int MeshWallTriangles::key(const Candidate& c) const {
  return keyOffset_[c.mesh] + meshes_[c.mesh]->triMesh()->id(c.tri) + 1;
}

int MeshWallTriangles::materialType(const Candidate& c) const {
  return meshes_[c.mesh]->atomTypeWall();
}

void MeshWallTriangles::check(const double* radius, const int* mask, int groupbit, int nlocal) {
  auto fail = [&](const std::string& what) { error->one(FLERR, (style_ + ": " + what).c_str()); };
  keyOffset_.assign(meshes_.size() + 1, 0);
  feedsMesh_.assign(meshes_.size(), false);
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    feedsMesh_[m] = meshes_[m]->get_module("stress") || meshes_[m]->get_module("servo");
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    TriMesh* mesh = meshes_[m]->triMesh();
    keyOffset_[m + 1] = keyOffset_[m] + mesh->sizeGlobal();
    for (int i = 0; i < mesh->sizeLocal(); ++i) {
      std::array<Vec3, 3> node;
      for (int k = 0; k < 3; ++k) {
        double x[3];
        mesh->node(i, k, x);
        node[k] = vec(x);
      }
      const std::string which =
          std::string("mesh ") + meshes_[m]->id + ", triangle " + std::to_string(mesh->id(i));
      if (!np::triangleNormal(node)) fail(which + " is degenerate (zero area)");
      int onEdge[3] = {0, 0, 0};
      for (int j = 0; j < mesh->nNeighs(i); ++j) {
        const int local = mesh->map(mesh->neighFaces(i, j), 0);
        int ie = -1, je = -1;
        if (local >= 0 && mesh->shareEdge(i, local, ie, je)) ++onEdge[ie];
      }
      for (int k = 0; k < 3; ++k)
        if (onEdge[k] > 1)
          fail(which + " is non-manifold: its edge " + std::to_string(k) + " is shared by " +
               std::to_string(onEdge[k] + 1) + " triangles (at most 2 accepted)");
    }
  }
  checkRadii(radius, mask, groupbit, nlocal);
}

void MeshWallTriangles::checkRadii(const double* radius, const int* mask, int groupbit,
                                   int nlocal) {
  auto fail = [&](const std::string& what) { error->one(FLERR, (style_ + ": " + what).c_str()); };
  // fix neighlist/mesh finds atoms within radius + skin of a triangle in bins reaching
  // 0.5 (cutneighmax - skin) + skin: a larger grain would be missed
  const double rmax = 0.5 * (neighbor->cutneighmax - neighbor->skin);
  for (int i = 0; i < nlocal; ++i)
    if ((mask[i] & groupbit) && radius[i] > rmax * (1.0 + 1e-12))
      fail("a grain of bounding radius " + std::to_string(radius[i]) +
           " is larger than the mesh neighbour lists allow: (neighbour cutoff " +
           std::to_string(neighbor->cutneighmax) + " - skin " + std::to_string(neighbor->skin) +
           ") / 2 = " + std::to_string(rmax) +
           "; the pair style's cutoff must cover the largest grain (a granular pair style)");
}

void MeshWallTriangles::readTriangle(int m, int i) {
  TriMesh* mesh = meshes_[m]->triMesh();
  np::WallTriangle& t = triangles_[m][i];
  for (int k = 0; k < 3; ++k) {
    double x[3];
    mesh->node(i, k, x);
    t.node[k] = vec(x);
    t.edgeActive[k] = mesh->edgeActive(i, k);
    t.cornerActive[k] = mesh->cornerActive(i, k);
  }
  t.normal = np::triangleNormal(t.node, 0.0).value_or(Vec3::UnitZ());
}

void MeshWallTriangles::sidePlanes(int m, int i) {
  // the bisector with the neighbour across each shared edge
  const Across& across = across_[m][i];
  std::array<std::optional<Vec3>, 3> neighbour;
  for (int k = 0; k < 3; ++k)
    if (across.local[k] >= 0) neighbour[k] = triangles_[m][across.local[k]].normal;
  triangles_[m][i].ownsEdge = across.owns;
  np::setSidePlanes(triangles_[m][i], neighbour);
}

void MeshWallTriangles::buildTriangles(int m, bool topology) {
  TriMesh* mesh = meshes_[m]->triMesh();
  const int nall = mesh->sizeLocal() + mesh->sizeGhost();
  triangles_[m].resize(nall);
  for (int i = 0; i < nall; ++i) readTriangle(m, i);
  auto& across = across_[m];
  if (topology || across.size() != triangles_[m].size()) {
    across.assign(nall, Across{});
    for (int i = 0; i < nall; ++i)
      for (int j = 0; j < mesh->nNeighs(i); ++j) {
        const int id = mesh->neighFaces(i, j);
        const int local = mesh->map(id, 0);
        int ie = -1, je = -1;
        if (local < 0 || !mesh->shareEdge(i, local, ie, je)) continue;
        across[i].local[ie] = local;
        across[i].owns[ie] = mesh->id(i) < id;
      }
  }
  for (int i = 0; i < nall; ++i) sidePlanes(m, i);
}

void MeshWallTriangles::markInUse() {
  read_.assign(meshes_.size(), {});
  sided_.assign(meshes_.size(), {});
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    if (!moves_[m]) continue;  // a mesh that does not move is read at listings only
    std::vector<char> sided(triangles_[m].size(), 0), read(triangles_[m].size(), 0);
    for (const Candidate& c : candidates_)
      if (c.mesh == static_cast<int>(m)) sided[c.tri] = read[c.tri] = 1;
    for (std::size_t i = 0; i < sided.size(); ++i)
      if (sided[i])
        for (int k : across_[m][i].local)
          if (k >= 0) read[k] = 1;
    for (std::size_t i = 0; i < sided.size(); ++i) {
      if (read[i]) read_[m].push_back(static_cast<int>(i));
      if (sided[i]) sided_[m].push_back(static_cast<int>(i));
    }
  }
}

void MeshWallTriangles::refreshInUse(int m) {
  for (int i : read_[m]) readTriangle(m, i);
  for (int i : sided_[m]) sidePlanes(m, i);
}

bool MeshWallTriangles::update(int nlocal, bool rebuilt, const MayMeet& mayMeet) {
  across_.resize(meshes_.size());
  velocity_.assign(meshes_.size(), nullptr);
  // fix neighlist/mesh rebuilds its lists only with the neighbour lists: so do the candidates
  const bool relist = rebuilt || first_.size() != static_cast<std::size_t>(nlocal) + 1;
  moves_.resize(meshes_.size());
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    TriMesh* mesh = meshes_[m]->triMesh();
    const std::size_t nall = mesh->sizeLocal() + mesh->sizeGhost();
    moves_[m] = mesh->isMoving() || mesh->isDeforming();
    // the candidates' triangles only between listings: no other triangle is read
    if (relist || triangles_[m].size() != nall)
      buildTriangles(static_cast<int>(m), rebuilt);
    else if (moves_[m])
      refreshInUse(static_cast<int>(m));
    auto* v = mesh->prop().getElementProperty<MultiVectorContainer<double, 3, 3>>("v");
    if (v) velocity_[m] = v->begin();
  }
  if (!relist) return false;
  ++listing_;
  kept_.clear();
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    // until the next build an atom moves by at most skin/2, and so does each node of a moving
    // mesh (LIGGGHTS's triggers; stock's mesh lists use the same margins)
    const bool fixed = !moves_[m];
    const double slack = (fixed ? 0.5 : 1.0) * neighbor->skin;
    FixNeighlistMesh* list = meshes_[m]->meshNeighlist();
    const int nall = static_cast<int>(triangles_[m].size());
    for (int t = 0; t < nall; ++t)
      for (int i : list->get_contact_list(t))
        if (i < nlocal && mayMeet(i, triangles_[m][t], slack, fixed))
          kept_.emplace_back(i, Candidate{static_cast<int>(m), t});
  }
  // per atom (counting sort), in the order of the triangles' global keys: the same sums on any
  // number of ranks
  first_.assign(nlocal + 1, 0);
  for (const auto& p : kept_) ++first_[p.first + 1];
  for (int i = 0; i < nlocal; ++i) first_[i + 1] += first_[i];
  candidates_.resize(first_[nlocal]);
  fill_.assign(first_.begin(), first_.end() - 1);
  for (const auto& p : kept_) candidates_[fill_[p.first]++] = p.second;
  for (int i = 0; i < nlocal; ++i)
    std::sort(candidates_.begin() + first_[i], candidates_.begin() + first_[i + 1],
              [this](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
  markInUse();
  return true;
}

Vec3 MeshWallTriangles::velocityAt(const Candidate& c, const Vec3& x) const {
  double*** vel = velocity_[c.mesh];
  if (!vel) return Vec3::Zero();
  const np::WallTriangle& t = triangle(c);
  // barycentric coordinates of x's projection on the triangle's plane
  const Vec3 e1 = t.node[1] - t.node[0], e2 = t.node[2] - t.node[0], d = x - t.node[0];
  const double a = e1.dot(e1), b = e1.dot(e2), cc = e2.dot(e2), p = d.dot(e1), q = d.dot(e2);
  const double det = a * cc - b * b;
  const double l1 = (cc * p - b * q) / det, l2 = (a * q - b * p) / det, l0 = 1.0 - l1 - l2;
  return l0 * vec(vel[c.tri][0]) + l1 * vec(vel[c.tri][1]) + l2 * vec(vel[c.tri][2]);
}

void MeshWallTriangles::addToMesh(int i, const Candidate& c, const Vec3& force,
                                  const Vec3& lever) const {
  const Vec3 point = vec(atom->x[i]) + lever;
  Vec3 f = force, arm = lever, v = velocityAt(c, point);  // copies: the modules write on them
  meshes_[c.mesh]->add_particle_contribution(i, f.data(), arm.data(), c.tri, v.data());
}
