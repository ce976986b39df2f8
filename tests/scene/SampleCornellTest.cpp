// samples/cornell: the Cornell box typed in from the published measurements
// loads, and a camera ray through the image centre hits the front of the tall
// block.
#include "SceneTestUtil.h"
#include "trax/scene/BvhTraversal.h"
#include "trax/scene/ObjLoader.h"
#include "trax/scene/SceneMemory.h"
#include "trax/scene/ViewFile.h"

#include <gtest/gtest.h>

using namespace trax;
using namespace trax::scene;
using namespace trax::scene::testing;

namespace {

const std::filesystem::path kSample = TRAX_SAMPLE_CORNELL_DIR;

TEST(SampleCornell, LoadsWithItsMaterials) {
  Model model = loadObj(kSample / "cornell.obj");
  ASSERT_EQ(model.triangles.size(),
            32u); // light, 5 walls, 5 + 5 block faces, as quads
  ASSERT_EQ(model.materials.size(), 4u);
  EXPECT_EQ(model.materials[0].name, "white");
  EXPECT_EQ(model.materials[1].kd, glm::vec3(0.63f, 0.065f, 0.05f));
  EXPECT_EQ(model.triangles[0].material, 3)
      << "the light comes first and uses 'light'";
  EXPECT_EQ(model.triangles[8].material, 2) << "right wall: green";
}

TEST(SampleCornell, CentreRayHitsTheTallBlock) {
  Model model = loadObj(kSample / "cornell.obj");
  std::vector<TrianglePoints> tris;
  for (const Triangle &t : model.triangles)
    tris.push_back(t.positions);
  View view = readViewFile(kSample / "cornell.view");
  RayHit hit = closestHitBruteForce(tris, view.eye, view.gaze, 0.f, 1e30f);
  ASSERT_GE(hit.triangle, 0);
  float z = view.eye.z + hit.t * view.gaze.z;
  EXPECT_GT(z, 247.f);
  EXPECT_LT(z, 296.f);
  EXPECT_GE(hit.triangle, 22) << "a tall-block face";
}

TEST(SampleCornell, CameraWords) {
  View view = readViewFile(kSample / "cornell.view");
  auto words = cameraWords(view, 1000.f);
  // u = unit(up x -gaze) = -x: the image's right is the box's -x side.
  EXPECT_FLOAT_EQ(words[3], 278.f + 0.357143f);
  EXPECT_FLOAT_EQ(words[4], 273.f - 0.357143f);
  EXPECT_FLOAT_EQ(words[5], -799.f);
  EXPECT_FLOAT_EQ(words[6], -2 * 0.357143f);
  EXPECT_FLOAT_EQ(words[10], 2 * 0.357143f);
}

TEST(SampleCornell, FullImageFitsTheDefaultMemory) {
  SceneOptions options;
  options.model = kSample / "cornell.obj";
  options.viewFile = kSample / "cornell.view";
  options.lightFile = kSample / "cornell.light";
  MemoryImage image;
  SceneStats stats = buildSceneMemory(options, image);
  EXPECT_EQ(stats.triangles, 32u);
  EXPECT_EQ(vec3At(image, image.slot(TRAX_START_LIGHT)),
            glm::vec3(278.f, 548.f, 279.5f));
}

} // namespace
