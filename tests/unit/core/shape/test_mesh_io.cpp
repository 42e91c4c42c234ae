// Shape file readers: each test writes its own small file into a temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "idem/shape/mesh_io.h"

namespace idem::shape {
namespace {

namespace fs = std::filesystem;

class ShapeMeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("idem_shape_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  std::string errorOf(const std::string& path) {
    try {
      readPolyhedron(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no exception)";
  }
  fs::path dir_;
};

const char* kCubeOff = R"(OFF
# unit cube, quads
8 6 12
0 0 0
1 0 0
0 1 0
1 1 0
0 0 1
1 0 1
0 1 1
1 1 1
4 0 2 3 1
4 4 5 7 6
4 0 1 5 4
4 2 6 7 3
4 0 4 6 2
4 1 3 7 5  0.5 0.5 0.5
)";

TEST_F(ShapeMeshIo, ReadsOffCube) {
  const ConvexPolyhedron p = readPolyhedron(write("cube.off", kCubeOff));
  EXPECT_NEAR(p.volume(), 1.0, 1e-14);
  EXPECT_EQ(p.faces().size(), 6u);
  const FaceList raw = readOff(dir_.string() + "/cube.off");
  EXPECT_EQ(raw.vertices.size(), 8u);
  EXPECT_EQ(raw.faces[5], (Face{1, 3, 7, 5}));
}

TEST_F(ShapeMeshIo, ReadsObjOctahedronWithSlashAndNegativeIndices) {
  const std::string obj = R"(# octahedron, edge sqrt(2)
o octa
v 1 0 0
v -1 0 0
v 0 1 0
v 0 -1 0
v 0 0 1
v 0 0 -1
vn 0 0 1
f 1/1/1 3/1/1 5/1/1
f 3//1 2//1 5//1
f 2 4 5
f 4 1 5
f 3 1 -1
f 2 3 -1
f 4 2 6
f -6 -3 -1
)";
  const ConvexPolyhedron p = readPolyhedron(write("octa.OBJ", obj));
  EXPECT_NEAR(p.volume(), 4.0 / 3.0, 1e-14);  // sqrt(2)/3 e^3 with e = sqrt(2)
  EXPECT_EQ(p.faces().size(), 8u);
}

TEST_F(ShapeMeshIo, ReadsAsciiStlTetrahedron) {
  const std::string stl = R"(solid tet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tet
)";
  const std::string path = write("tet.stl", stl);
  EXPECT_EQ(readStl(path).vertices.size(), 4u);  // welded
  EXPECT_NEAR(readPolyhedron(path).volume(), 1.0 / 6.0, 1e-7);
}

// Binary STL of a triangulated box, written byte by byte as the format prescribes.
std::string binaryStlBox(double a, double b, double c, bool truncate) {
  const int tri[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  std::string out(80, ' ');
  out.replace(0, 10, "solid box ");  // a binary header may start with "solid"
  const std::uint32_t n = 12;
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tri) {
    float rec[12] = {0};
    for (int k = 0; k < 3; ++k) {
      rec[3 + 3 * k] = static_cast<float>(t[k] & 1 ? a : 0);
      rec[4 + 3 * k] = static_cast<float>(t[k] & 2 ? b : 0);
      rec[5 + 3 * k] = static_cast<float>(t[k] & 4 ? c : 0);
    }
    out.append(reinterpret_cast<const char*>(rec), 48);
    out.append(2, '\0');
  }
  if (truncate) out.resize(out.size() - 10);
  return out;
}

TEST_F(ShapeMeshIo, ReadsBinaryStlBoxAndMergesItsTriangles) {
  const ConvexPolyhedron p = readPolyhedron(write("box.stl", binaryStlBox(0.5, 1.0, 2.0, false)));
  EXPECT_NEAR(p.volume(), 1.0, 1e-6);
  EXPECT_EQ(p.faces().size(), 6u);  // coplanar triangle pairs merged into rectangles
  EXPECT_EQ(p.vertices().size(), 8u);
}

TEST_F(ShapeMeshIo, ErrorsNameFileLineAndProblem) {
  std::string bad = kCubeOff;
  bad.replace(bad.find("1 1 0"), 5, "1 x 0");  // line 7
  const std::string offPath = write("bad.off", bad);
  const std::string e1 = errorOf(offPath);
  EXPECT_NE(e1.find(offPath + ":7: vertex: 'x' is not a number"), std::string::npos) << e1;

  const std::string objPath = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  const std::string e2 = errorOf(objPath);
  EXPECT_NE(e2.find(objPath + ":4: face: vertex index 4 refers to no vertex"), std::string::npos)
      << e2;

  const std::string stlPath =
      write("bad.stl",
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
            "vertex 0 1 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid\n");
  const std::string e3 = errorOf(stlPath);
  EXPECT_NE(e3.find(stlPath + ":2: facet has 4 vertices"), std::string::npos) << e3;

  const std::string truncated = write("cut.stl", binaryStlBox(1, 1, 1, true));
  EXPECT_NE(errorOf(truncated).find("neither binary STL"), std::string::npos);

  std::string dented = kCubeOff;
  dented.replace(dented.find("1 1 1\n"), 6, "0.6 0.6 0.6\n");
  const std::string dentPath = write("dent.off", dented);
  const std::string e4 = errorOf(dentPath);
  EXPECT_NE(e4.find(dentPath + ": ConvexPolyhedron: non-convex input"), std::string::npos) << e4;

  EXPECT_NE(errorOf(write("cube.ply", "ply\n")).find("accepted: .off, .obj, .stl"),
            std::string::npos);
  EXPECT_THROW(readPolyhedron((dir_ / "missing.off").string()), std::runtime_error);
  std::string shortOff = kCubeOff;
  shortOff.resize(shortOff.find("4 0 2 3 1"));
  EXPECT_NE(errorOf(write("short.off", shortOff)).find("file ends early"), std::string::npos);
}

}  // namespace
}  // namespace idem::shape
