// map_Kd textures: loaded with OpenImageIO, stored once each after the
// materials in simtrax's format (height, width, channels, texels bottom row
// first).
#include "SceneTestUtil.h"
#include "trax/scene/SceneMemory.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

using namespace trax;
using namespace trax::scene;
using namespace trax::scene::testing;

namespace {

void writePng(const std::filesystem::path &file, int width, int height,
              int channels, const std::vector<uint8_t> &topDown) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(file.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, topDown.data()));
  out->close();
}

TEST(Texture, StoredAfterMaterialsBottomRowFirst) {
  TempDir dir;
  // 2 x 2 RGB, top row red green, bottom row blue white.
  writePng(dir.path() / "tex.png", 2, 2, 3,
           {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
  dir.write("m.mtl",
            "newmtl a\nKd 1 1 1\nmap_Kd -s 2 3 1 -o 0.5 0.25 0 tex.png\n"
            "newmtl b\nmap_Ka tex.png\nmap_Kd tex.png\n");
  auto obj =
      dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
                         "usemtl b\nf 1/1 2/1 3/1\nusemtl nosuch\nf 1 2 3\n");
  SceneOptions options;
  options.model = obj;
  options.width = options.height = 4;
  MemoryImage image;
  SceneStats stats = buildSceneMemory(options, image);
  EXPECT_EQ(stats.textures, 1u);
  uint32_t matls = image.slot(TRAX_START_MATLS);
  ASSERT_EQ(image.slot(TRAX_NUM_MATLS), 3u);
  uint32_t texture = matls + 3 * 25;
  // Material a: Kd map with its scale and offset.
  EXPECT_EQ(intAt(image, matls + 10), -1);
  EXPECT_EQ(image.get(matls + 15), texture);
  EXPECT_EQ(image.getFloat(matls + 16), 2.f);
  EXPECT_EQ(image.getFloat(matls + 17), 3.f);
  EXPECT_EQ(image.getFloat(matls + 18), 0.5f);
  EXPECT_EQ(image.getFloat(matls + 19), 0.25f);
  // Material b shares the same image for Ka and Kd.
  EXPECT_EQ(image.get(matls + 25 + 10), texture);
  EXPECT_EQ(image.get(matls + 25 + 15), texture);
  EXPECT_EQ(intAt(image, matls + 25 + 20), -1);
  EXPECT_EQ(image.get(texture), 2u);     // height
  EXPECT_EQ(image.get(texture + 1), 2u); // width
  EXPECT_EQ(image.get(texture + 2), 3u); // channels
  const uint32_t bottomFirst[12] = {0,   0, 255, 255, 255, 255,
                                    255, 0, 0,   0,   255, 0};
  for (int i = 0; i < 12; ++i)
    EXPECT_EQ(image.get(texture + 3 + i), bottomFirst[i]) << i;
  // Triangles: material b (index 1), then the unknown name gets the grey (index
  // 2).
  uint32_t tris = image.slot(TRAX_START_TRIANGLES);
  std::vector<uint32_t> ids = {image.get(tris + 10), image.get(tris + 11 + 10)};
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<uint32_t>{1, 2}));
  // The BVH follows the texture with simtrax's gap and alignment.
  uint32_t afterGap = texture + 3 + 12 + 1;
  EXPECT_EQ(image.slot(TRAX_START_SCENE), afterGap + (8 - afterGap % 8));
}

TEST(Texture, UnreadableImageIsAnError) {
  TempDir dir;
  dir.write("bad.png", "this is not a png");
  dir.write("m.mtl", "newmtl a\nmap_Kd bad.png\n");
  auto obj =
      dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  SceneOptions options;
  options.model = obj;
  MemoryImage image;
  try {
    buildSceneMemory(options, image);
    FAIL() << "expected an error";
  } catch (const std::exception &e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos)
        << e.what();
  }
}

} // namespace
