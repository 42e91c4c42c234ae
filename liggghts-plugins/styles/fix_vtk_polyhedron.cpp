#include "fix_vtk_polyhedron.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_polyhedron_shapes.h"
#include "force.h"
#include "idem/rigid/rigid_body.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// Per particle sent to rank 0: tag, type, template, diameter, x(3), v(3), quaternion(4).
constexpr int kRecord = 14;
}  // namespace

FixVtkPolyhedron::FixVtkPolyhedron(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 5)
    error->all(FLERR, "fix vtk/polyhedron: expected 'fix ID group vtk/polyhedron N PREFIX' "
                      "(writes PREFIX_<step>.vtk every N steps)");
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1) error->all(FLERR, "fix vtk/polyhedron: N must be >= 1");
  prefix_ = arg[4];
}

int FixVtkPolyhedron::setmask() { return END_OF_STEP; }

void FixVtkPolyhedron::init() {
  shapes_ = FixPolyhedronShapes::find(modify, error, "fix vtk/polyhedron");
}

void FixVtkPolyhedron::setup(int) { write(); }

void FixVtkPolyhedron::end_of_step() {
  if (update->ntimestep % nevery == 0) write();
}

void FixVtkPolyhedron::write() {
  if (lastWritten_ == update->ntimestep) return;
  lastWritten_ = update->ntimestep;
  // Gather the few numbers per particle that define its geometry; rank 0 builds the faces.
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double* q = shapes_->quaternion(i);
    const double rec[kRecord] = {static_cast<double>(atom->tag[i]), static_cast<double>(atom->type[i]),
                                 static_cast<double>(shapes_->templateOf(i)), shapes_->equivalentDiameter(i),
                                 atom->x[i][0], atom->x[i][1], atom->x[i][2],
                                 atom->v[i][0], atom->v[i][1], atom->v[i][2], q[0], q[1], q[2], q[3]};
    mine.insert(mine.end(), rec, rec + kRecord);
  }
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 1; p < comm->nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
    all.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, world);
  if (comm->me != 0) return;

  const int n = static_cast<int>(all.size() / kRecord);
  // Order by atom tag: the file is the same whatever the decomposition.
  std::vector<int> byTag(n);
  for (int k = 0; k < n; ++k) byTag[k] = k;
  std::sort(byTag.begin(), byTag.end(), [&](int a, int b) { return all[a * kRecord] < all[b * kRecord]; });
  {
    std::vector<double> sorted(all.size());
    for (int k = 0; k < n; ++k)
      std::copy_n(&all[byTag[k] * kRecord], kRecord, &sorted[k * kRecord]);
    all.swap(sorted);
  }
  std::vector<idem::rigid::Vec3> points;
  std::vector<std::vector<int>> polygons;
  std::vector<int> cellParticle;  // record index of each cell
  for (int k = 0; k < n; ++k) {
    const double* r = &all[k * kRecord];
    const int t = static_cast<int>(r[2]);
    const idem::rigid::Vec3 x(r[4], r[5], r[6]);
    if (t < 0) {  // a sphere: a vertex cell at its centre
      polygons.push_back({static_cast<int>(points.size())});
      points.push_back(x);
      cellParticle.push_back(k);
      continue;
    }
    const auto& shape = shapes_->unitShape(t);
    const Eigen::Matrix3d rot = idem::rigid::Quat(r[10], r[11], r[12], r[13]).toRotationMatrix();
    const int base = static_cast<int>(points.size());
    for (const auto& v : shape.vertices()) points.push_back(x + rot * (r[3] * v));
    for (const auto& face : shape.faces()) {
      std::vector<int> poly;
      for (int idx : face) poly.push_back(base + idx);
      polygons.push_back(poly);
      cellParticle.push_back(k);
    }
  }
  const std::string path = prefix_ + "_" + std::to_string(update->ntimestep) + ".vtk";
  FILE* f = fopen(path.c_str(), "w");
  if (!f) {
    const std::string msg = "fix vtk/polyhedron: cannot write " + path;
    error->one(FLERR, msg.c_str());
  }
  fprintf(f, "# vtk DataFile Version 3.0\niDEM polyhedra step " BIGINT_FORMAT "\nASCII\nDATASET POLYDATA\n",
          update->ntimestep);
  fprintf(f, "POINTS %zu double\n", points.size());
  for (const auto& p : points) fprintf(f, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  size_t vertsSize = 0, polysSize = 0, nVerts = 0, nPolys = 0;
  for (const auto& poly : polygons) {
    if (poly.size() == 1) { ++nVerts; vertsSize += 2; } else { ++nPolys; polysSize += poly.size() + 1; }
  }
  // VTK orders cells: VERTICES first, then POLYGONS; the cell data follow that order.
  std::vector<int> order;
  if (nVerts) {
    fprintf(f, "VERTICES %zu %zu\n", nVerts, vertsSize);
    for (size_t c = 0; c < polygons.size(); ++c)
      if (polygons[c].size() == 1) { fprintf(f, "1 %d\n", polygons[c][0]); order.push_back(static_cast<int>(c)); }
  }
  if (nPolys) {
    fprintf(f, "POLYGONS %zu %zu\n", nPolys, polysSize);
    for (size_t c = 0; c < polygons.size(); ++c) {
      if (polygons[c].size() == 1) continue;
      fprintf(f, "%zu", polygons[c].size());
      for (int idx : polygons[c]) fprintf(f, " %d", idx);
      fprintf(f, "\n");
      order.push_back(static_cast<int>(c));
    }
  }
  fprintf(f, "CELL_DATA %zu\n", order.size());
  const char* names[] = {"id", "type", "template"};
  for (int col = 0; col < 3; ++col) {
    fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", names[col]);
    for (int c : order) fprintf(f, "%d\n", static_cast<int>(all[cellParticle[c] * kRecord + col]));
  }
  fprintf(f, "SCALARS equivalentDiameter double 1\nLOOKUP_TABLE default\n");
  for (int c : order) fprintf(f, "%.9g\n", all[cellParticle[c] * kRecord + 3]);
  fprintf(f, "VECTORS velocity double\n");
  for (int c : order) {
    const double* r = &all[cellParticle[c] * kRecord];
    fprintf(f, "%.9g %.9g %.9g\n", r[7], r[8], r[9]);
  }
  if (fclose(f) != 0) {
    const std::string msg = "fix vtk/polyhedron: error writing " + path;
    error->one(FLERR, msg.c_str());
  }
}
