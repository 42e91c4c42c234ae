// The shapes file (idem/shape/shapes_file.h): what fix couple/foam writes, idemFoam reads back
// bit for bit; names with blanks; the errors name the template and the file.
#include <gtest/gtest.h>

#include <sstream>

#include "idem/shape/generators.h"
#include "idem/shape/projected_area.h"
#include "idem/shape/shapes_file.h"

namespace idem::shape {
namespace {

std::vector<ShapeTemplateFaces> twoTemplates() {
  const ConvexPolyhedron cube = regularSolid(RegularSolid::Cube, 1.0);
  const ConvexPolyhedron grain = randomSpheroidPolyhedron(25, 1.5, 7);
  return {{"unit cube", faceAreaVectors(cube.scaledToEquivalentDiameter(1.0))},
          {"", faceAreaVectors(grain.scaledToEquivalentDiameter(1.0))}};
}

TEST(ShapesFile, WritesAndReadsBackEveryBit) {
  const std::vector<ShapeTemplateFaces> written = twoTemplates();
  std::stringstream file;
  writeShapesFile(file, written);
  const std::vector<ShapeTemplateFaces> read = readShapesFile(file, "memory");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].name, "unit_cube");
  EXPECT_EQ(read[1].name, "unnamed");
  for (std::size_t t = 0; t < 2; ++t) {
    ASSERT_EQ(read[t].faceAreaVectors.size(), written[t].faceAreaVectors.size());
    for (std::size_t f = 0; f < read[t].faceAreaVectors.size(); ++f)
      EXPECT_EQ(read[t].faceAreaVectors[f], written[t].faceAreaVectors[f]);  // 17 digits
  }
  EXPECT_EQ(file.str().rfind("iDEM-shapes 1\ntemplates 2\ntemplate 0 unit_cube 6\n", 0), 0u);
}

TEST(ShapesFile, FaceAreaVectorsAreNormalsTimesAreas) {
  const ConvexPolyhedron grain = randomSpheroidPolyhedron(25, 0.7, 3);
  const std::vector<Vec3> a = faceAreaVectors(grain);
  ASSERT_EQ(a.size(), grain.faceAreas().size());
  Vec3 closed = Vec3::Zero();
  for (std::size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f], grain.faceNormals()[f] * grain.faceAreas()[f]);
    closed += a[f];
  }
  EXPECT_LT(closed.norm(), 1e-14 * grain.surfaceArea());  // a closed surface
  EXPECT_NEAR(meanProjectedArea(a), grain.surfaceArea() / 4, 1e-14 * grain.surfaceArea());
}

TEST(ShapesFile, ErrorsNameTheTemplateAndTheFile) {
  std::stringstream notShapes("solid cube\n");
  EXPECT_THROW(readShapesFile(notShapes, "a.stl"), ShapesFileError);
  std::stringstream wrongVersion("iDEM-shapes 2\ntemplates 0\n");
  EXPECT_THROW(readShapesFile(wrongVersion, "x"), ShapesFileError);
  std::stringstream truncated("iDEM-shapes 1\ntemplates 1\ntemplate 0 cube 6\n1 0 0\n");
  try {
    readShapesFile(truncated, "cut.idem");
    FAIL() << "no error";
  } catch (const ShapesFileError& e) {
    EXPECT_EQ(std::string(e.what()), "truncated template 0 in cut.idem");
  }
  std::stringstream twoFaces("iDEM-shapes 1\ntemplates 1\ntemplate 0 flat 2\n0 0 1\n0 0 -1\n");
  EXPECT_THROW(readShapesFile(twoFaces, "x"), ShapesFileError);
  std::stringstream none("iDEM-shapes 1\ntemplates 0\n");
  EXPECT_TRUE(readShapesFile(none, "x").empty());
  EXPECT_THROW(readShapesFile("/nonexistent/shapes.idem"), ShapesFileError);
}

}  // namespace
}  // namespace idem::shape
