// Building only the parts a program reads (the .trax.slots mask).
#include "SceneTestUtil.h"
#include "trax/scene/SceneError.h"
#include "trax/scene/SceneMemory.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace trax;
using namespace trax::scene;
using namespace trax::scene::testing;

namespace {

const std::filesystem::path kCornell = TRAX_CORNELL_DIR;

uint64_t bits(std::initializer_list<int> slots) {
  uint64_t mask = 0;
  for (int s : slots)
    mask |= uint64_t(1) << s;
  return mask;
}

SceneOptions cornell() {
  SceneOptions options;
  options.model = kCornell / "CornellBox.obj";
  options.viewFile = kCornell / "cornell.view";
  options.lightFile = kCornell / "cornell.light";
  options.width = options.height = 16;
  return options;
}

TEST(SlotMask, FrameBufferOnlyProgramParsesNoModel) {
  SceneOptions options = cornell();
  options.model = "/nonexistent/model.obj"; // proves the model is never opened
  options.viewFile = "/nonexistent/view.view";
  options.slotsRead = bits({TRAX_XRES, TRAX_YRES, TRAX_START_FB});
  MemoryImage image;
  SceneStats stats = buildSceneMemory(options, image);
  EXPECT_FALSE(stats.modelParsed);
  EXPECT_EQ(image.slot(TRAX_START_FB), uint32_t(TRAX_HEADER_WORDS));
  EXPECT_EQ(image.slot(TRAX_END_MEMORY),
            uint32_t(TRAX_HEADER_WORDS) + 16 * 16 * 3);
  EXPECT_EQ(image.slot(TRAX_START_SCENE), 0u);
  EXPECT_EQ(image.slot(TRAX_START_ZBUFFER), 0u);
  std::ostringstream out;
  explainLayout(image, out);
  EXPECT_NE(out.str().find("skipped"), std::string::npos);
  EXPECT_NE(out.str().find("Hammersley table (START_HAMMERSLEY not read)"),
            std::string::npos);
}

TEST(SlotMask, TrianglesWithoutBvhKeepFileOrder) {
  if (!std::filesystem::exists(kCornell / "CornellBox.obj"))
    GTEST_SKIP();
  SceneOptions options = cornell();
  options.slotsRead =
      bits({TRAX_START_FB, TRAX_START_TRIANGLES, TRAX_NUM_TRIANGLES});
  MemoryImage image;
  SceneStats stats = buildSceneMemory(options, image);
  EXPECT_TRUE(stats.modelParsed);
  EXPECT_EQ(stats.nodes, 0u);
  EXPECT_EQ(image.slot(TRAX_START_SCENE), 0u);
  EXPECT_EQ(image.slot(TRAX_NUM_TRIANGLES), 32u);
  uint32_t tris = image.slot(TRAX_START_TRIANGLES);
  // The first face of CornellBox.obj is "f 1/1 2/2 4/4": (0 0 0) (552.8 0 0)
  // (549.6 559.2 0).
  EXPECT_EQ(vec3At(image, tris), glm::vec3(0, 0, 0));
  EXPECT_EQ(vec3At(image, tris + 3), glm::vec3(552.8f, 0, 0));
  EXPECT_EQ(vec3At(image, tris + 6), glm::vec3(549.6f, 559.2f, 0));
  EXPECT_EQ(image.slot(TRAX_START_TEX_COORDS), 0u);
  EXPECT_EQ(image.slot(TRAX_START_MATLS), 0u);
  EXPECT_EQ(image.slot(TRAX_END_MEMORY), tris + 11 * 32);
}

TEST(SlotMask, FullMaskEqualsAbsentMask) {
  if (!std::filesystem::exists(kCornell / "CornellBox.obj"))
    GTEST_SKIP();
  SceneOptions options = cornell();
  MemoryImage all;
  buildSceneMemory(options, all);
  options.slotsRead = ~uint64_t(0);
  MemoryImage masked;
  buildSceneMemory(options, masked);
  EXPECT_EQ(all.words(), masked.words());
}

TEST(SlotMask, ReadingAPartWithoutItsFileIsAnError) {
  SceneOptions options;
  options.slotsRead = bits({TRAX_START_FB, TRAX_START_CAMERA});
  MemoryImage image;
  try {
    buildSceneMemory(options, image);
    FAIL() << "expected an error";
  } catch (const SceneError &e) {
    EXPECT_NE(std::string(e.what()).find("--view-file"), std::string::npos)
        << e.what();
  }
  options.slotsRead = bits({TRAX_START_SCENE});
  MemoryImage image2;
  EXPECT_THROW(buildSceneMemory(options, image2), SceneError);
}

TEST(SlotMask, NoFilesAndNoMaskBuildsTheRest) {
  SceneOptions options; // e.g. a mandelbrot run without --model
  MemoryImage image;
  SceneStats stats = buildSceneMemory(options, image);
  EXPECT_FALSE(stats.modelParsed);
  EXPECT_EQ(image.slot(TRAX_START_CAMERA), 0u);
  uint32_t light = image.slot(TRAX_START_LIGHT);
  ASSERT_NE(light, 0u);
  EXPECT_EQ(vec3At(image, light), glm::vec3(7.97f, 1.4f, -1.74f))
      << "simtrax's default";
  EXPECT_NE(image.slot(TRAX_START_HAMMERSLEY), 0u);
}

TEST(SlotMask, SceneLargerThanMemoryIsAnError) {
  SceneOptions options;
  options.memoryWords = 1000;
  MemoryImage image;
  try {
    buildSceneMemory(options, image);
    FAIL() << "expected an error";
  } catch (const SceneError &e) {
    EXPECT_NE(std::string(e.what()).find("more than 1000 words"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'frame buffer'"), std::string::npos)
        << e.what();
  }
  // Room for the frame buffer but not for the tables after it.
  options.memoryWords = TRAX_HEADER_WORDS + 128 * 128 * 4 + 600;
  MemoryImage image2;
  EXPECT_THROW(buildSceneMemory(options, image2), SceneError);
}

TEST(SlotMask, BackgroundOptionIsStored) {
  SceneOptions options;
  options.background = {0.25f, 0.5f, 0.75f};
  MemoryImage image;
  buildSceneMemory(options, image);
  EXPECT_EQ(vec3At(image, image.slot(TRAX_START_BG)),
            glm::vec3(0.25f, 0.5f, 0.75f));
}

} // namespace
