// Malformed scene files give an error naming the file and line, never a crash.
#include "SceneTestUtil.h"
#include "trax/scene/ObjLoader.h"
#include "trax/scene/SceneError.h"
#include "trax/scene/ViewFile.h"

#include <gtest/gtest.h>

#include <random>

using namespace trax::scene;
using namespace trax::scene::testing;

namespace {

// Runs `load` and returns the error message ("" when it did not throw).
template <typename F> std::string errorOf(F load) {
  try {
    load();
  } catch (const SceneError &e) {
    return e.what();
  }
  return "";
}

std::string objError(const TempDir &dir, const std::string &obj) {
  auto file = dir.write("model.obj", obj);
  return errorOf([&] { loadObj(file); });
}

const char *kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(BadSceneFiles, ValidModelLoads) {
  TempDir dir;
  auto file = dir.write("model.obj",
                        std::string(kQuad) +
                            "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\n");
  Model model = loadObj(file);
  EXPECT_EQ(model.triangles.size(), 2u);
  EXPECT_TRUE(model.hasNormals);
  EXPECT_EQ(model.triangles[1].positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(model.triangles[0].normals[0], glm::vec3(0, 0, 1));
}

TEST(BadSceneFiles, UnknownKeyword) {
  TempDir dir;
  std::string e = objError(dir, std::string(kQuad) + "vq 1 2 3\n");
  EXPECT_NE(e.find("model.obj:5: unknown keyword 'vq'"), std::string::npos)
      << e;
}

TEST(BadSceneFiles, BadNumbers) {
  TempDir dir;
  std::string e = objError(dir, "v 0 0 0\nv 1 x 0\n");
  EXPECT_NE(e.find("model.obj:2: 'x' is not a number"), std::string::npos) << e;
  e = objError(dir, "v 0 0 0\nv 1 nan 0\n");
  EXPECT_NE(e.find("model.obj:2: 'nan' is not a finite number"),
            std::string::npos)
      << e;
  e = objError(dir, "v 0 0 inf\n");
  EXPECT_NE(e.find("model.obj:1:"), std::string::npos) << e;
  e = objError(dir, "v 0 0 1e999\n");
  EXPECT_NE(e.find("model.obj:1:"), std::string::npos) << e;
  e = objError(dir, "v 0 0\n");
  EXPECT_NE(e.find("model.obj:1: 'v' takes 3 to 4 numbers, found 2"),
            std::string::npos)
      << e;
}

TEST(BadSceneFiles, FaceIndicesOutOfRange) {
  TempDir dir;
  std::string e = objError(dir, std::string(kQuad) + "f 1 2 5\n");
  EXPECT_NE(e.find("model.obj:5: vertex index 5 is out of range"),
            std::string::npos)
      << e;
  e = objError(dir, std::string(kQuad) + "f 1 2 0\n");
  EXPECT_NE(e.find("model.obj:5:"), std::string::npos) << e;
  e = objError(dir, std::string(kQuad) + "f -5 1 2\n");
  EXPECT_NE(e.find("model.obj:5:"), std::string::npos) << e;
  e = objError(dir, std::string(kQuad) + "f 1/1 2/1 3/1\n");
  EXPECT_NE(e.find("model.obj:5: texture coordinate index 1 is out of range"),
            std::string::npos)
      << e;
  e = objError(dir, std::string(kQuad) + "f 1//2 2//2 3//2\n");
  EXPECT_NE(e.find("model.obj:5: normal index 2"), std::string::npos) << e;
  e = objError(dir, std::string(kQuad) + "f 1 2\n");
  EXPECT_NE(e.find("model.obj:5: a face needs at least 3 vertices"),
            std::string::npos)
      << e;
  e = objError(dir, std::string(kQuad) + "f 1 2 3abc\n");
  EXPECT_NE(e.find("model.obj:5: bad vertex index '3abc'"), std::string::npos)
      << e;
  // Negative (relative) indices are fine when in range.
  EXPECT_EQ(objError(dir, std::string(kQuad) + "f -1 -2 -3\n"), "");
}

TEST(BadSceneFiles, MissingFiles) {
  TempDir dir;
  std::string e = errorOf([&] { loadObj(dir.path() / "absent.obj"); });
  EXPECT_NE(e.find("absent.obj: cannot open file"), std::string::npos) << e;
  e = objError(dir, "mtllib nothere.mtl\n");
  EXPECT_NE(e.find("model.obj:1: material file"), std::string::npos) << e;
  dir.write("m.mtl", "newmtl a\nmap_Kd missing.png\n");
  e = objError(dir, "mtllib m.mtl\n");
  EXPECT_NE(e.find("m.mtl:2: texture file"), std::string::npos) << e;
  e = errorOf([&] { readViewFile(dir.path() / "absent.view"); });
  EXPECT_NE(e.find("absent.view: cannot open file"), std::string::npos) << e;
}

TEST(BadSceneFiles, BadMaterialFiles) {
  TempDir dir;
  dir.write("m.mtl", "newmtl a\nKd 1 1\n");
  std::string e = objError(dir, "mtllib m.mtl\n");
  EXPECT_NE(e.find("m.mtl:2: 'Kd' takes 3 numbers, found 2"), std::string::npos)
      << e;
  dir.write("m.mtl", "newmtl a\nKd 1 1 1\nshininess 4\n");
  e = objError(dir, "mtllib m.mtl\n");
  EXPECT_NE(e.find("m.mtl:3: unknown keyword 'shininess'"), std::string::npos)
      << e;
  dir.write("m.mtl", "Kd 1 1 1\n");
  e = objError(dir, "mtllib m.mtl\n");
  EXPECT_NE(e.find("m.mtl:1: 'Kd' before any 'newmtl'"), std::string::npos)
      << e;
  dir.write("m.mtl", "newmtl a\nillum 2.5\n");
  e = objError(dir, "mtllib m.mtl\n");
  EXPECT_NE(e.find("m.mtl:2: 'illum' takes an integer"), std::string::npos)
      << e;
}

TEST(BadSceneFiles, EmptyModel) {
  TempDir dir;
  std::string e = objError(dir, "# nothing\n");
  EXPECT_NE(e.find("model.obj: the model has no faces"), std::string::npos)
      << e;
}

TEST(BadSceneFiles, BadViewAndLightFiles) {
  TempDir dir;
  auto view = dir.write("v.view", "0 0 0  0 0 -1  0 1 0  0  -1 1 -1 1\n");
  std::string e = errorOf([&] { readViewFile(view); });
  EXPECT_NE(e.find("v.view:1: expected 15 numbers, found 14"),
            std::string::npos)
      << e;
  view = dir.write("v.view", "0 0 0\n0 0 -1\n0 1 0 0 -1 1 -1 1 2 7\n");
  e = errorOf([&] { readViewFile(view); });
  EXPECT_NE(e.find("v.view:3: more than the 15 numbers"), std::string::npos)
      << e;
  view = dir.write("v.view", "0 0 0\n0 0 zero\n");
  e = errorOf([&] { readViewFile(view); });
  EXPECT_NE(e.find("v.view:2: 'zero' is not a number"), std::string::npos) << e;
  view = dir.write("v.view", "0 0 0  0 0 0  0 1 0  0  -1 1 -1 1 2\n");
  e = errorOf([&] { readViewFile(view); });
  EXPECT_NE(e.find("gaze"), std::string::npos) << e;
  view = dir.write("v.view", "0 0 0  0 1 0  0 2 0  0  -1 1 -1 1 2\n");
  e = errorOf([&] { readViewFile(view); });
  EXPECT_NE(e.find("parallel"), std::string::npos) << e;
  auto light = dir.write("l.light", "1 2\n");
  e = errorOf([&] { readLightFile(light); });
  EXPECT_NE(e.find("l.light:1: expected 3 numbers, found 2"), std::string::npos)
      << e;
  light = dir.write("l.light", "1 2 -inf\n");
  e = errorOf([&] { readLightFile(light); });
  EXPECT_NE(e.find("l.light:1: '-inf' is not a finite number"),
            std::string::npos)
      << e;
}

TEST(BadSceneFiles, BinaryGarbageIsRejected) {
  TempDir dir;
  std::string garbage;
  for (int i = 0; i < 4096; ++i)
    garbage.push_back(static_cast<char>((i * 7919) % 256));
  EXPECT_NE(objError(dir, garbage), "");
  auto view = dir.write("g.view", garbage);
  EXPECT_NE(errorOf([&] { readViewFile(view); }), "");
}

} // namespace

namespace {

// Random byte edits of a valid model: each either loads or throws SceneError
// with a file:line message, never anything else.
TEST(BadSceneFiles, MutatedModelsNeverCrash) {
  TempDir dir;
  std::string base =
      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\n"
      "vn 0 0 1\nusemtl a\nf 1/1/1 2/2/1 3/1/1 4/2/1\nf -1 -2 -3\n";
  dir.write("m.mtl", "newmtl a\nKa 0.1 0.2 0.3\nKd 1 1 1\nKs 0 0 0\nillum 2\n");
  const std::string alphabet = "0123456789 -./#\nvfe+x\\\t";
  std::mt19937 rng(42);
  int loaded = 0, rejected = 0;
  for (int round = 0; round < 200; ++round) {
    std::string text = base;
    int edits = 1 + round % 4;
    for (int e = 0; e < edits; ++e) {
      size_t at = rng() % text.size();
      switch (rng() % 3) {
      case 0:
        text[at] = alphabet[rng() % alphabet.size()];
        break;
      case 1:
        text.erase(at, 1);
        break;
      default:
        text.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    auto file = dir.write("model.obj", text);
    try {
      Model model = loadObj(file);
      ++loaded;
      EXPECT_FALSE(model.triangles.empty());
    } catch (const SceneError &e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find("model.obj"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, 0);
}

} // namespace
