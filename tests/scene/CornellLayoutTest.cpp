// Builds the Cornell box image and checks every part against values this test
// works out on its own from the .obj/.mtl/.view/.light files and simtrax's
// loader rules.
#include "SceneTestUtil.h"
#include "trax/scene/SceneMemory.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

using namespace trax;
using namespace trax::scene;
using namespace trax::scene::testing;

namespace {

const std::filesystem::path kCornell = TRAX_CORNELL_DIR;

struct ExpectedMaterial {
  std::string name;
  int illum = 0;
  float ka[3] = {0, 0, 0}, kd[3] = {0, 0, 0}, ks[3] = {0, 0, 0};
};

void set3(float *to, float r, float g, float b) {
  to[0] = r;
  to[1] = g;
  to[2] = b;
}

std::vector<ExpectedMaterial> readMtl(const std::filesystem::path &file) {
  std::vector<ExpectedMaterial> materials;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    char name[256];
    float r, g, b;
    int illum;
    if (std::sscanf(line.c_str(), " newmtl %255s", name) == 1)
      materials.push_back({name});
    else if (std::sscanf(line.c_str(), " Ka %f %f %f", &r, &g, &b) == 3)
      set3(materials.back().ka, r, g, b);
    else if (std::sscanf(line.c_str(), " Kd %f %f %f", &r, &g, &b) == 3)
      set3(materials.back().kd, r, g, b);
    else if (std::sscanf(line.c_str(), " Ks %f %f %f", &r, &g, &b) == 3)
      set3(materials.back().ks, r, g, b);
    else if (std::sscanf(line.c_str(), " illum %d", &illum) == 1)
      materials.back().illum = illum;
  }
  return materials;
}

struct ExpectedTriangle {
  glm::vec3 p[3], t[3];
  int material;
};

// simtrax's OBJ rules: quads split (0 1 2) (0 2 3), material 0 before any
// usemtl.
std::vector<ExpectedTriangle>
readObj(const std::filesystem::path &file,
        const std::vector<ExpectedMaterial> &materials) {
  std::vector<glm::vec3> v, vt;
  std::vector<ExpectedTriangle> tris;
  int material = 0;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v" || key == "vt") {
      glm::vec3 value(0.0f);
      words >> value.x >> value.y >> value.z;
      (key == "v" ? v : vt).push_back(value);
    } else if (key == "usemtl") {
      std::string name;
      words >> name;
      material = 0;
      while (material < int(materials.size()) &&
             materials[material].name != name)
        ++material;
    } else if (key == "f") {
      std::vector<std::pair<int, int>> corners;
      for (std::string corner; words >> corner;) {
        int pi = 0, ti = 0;
        std::sscanf(corner.c_str(), "%d/%d", &pi, &ti);
        corners.push_back({pi - 1, ti - 1});
      }
      for (size_t i = 1; i + 1 < corners.size(); ++i) {
        ExpectedTriangle tri;
        size_t idx[3] = {0, i, i + 1};
        for (int k = 0; k < 3; ++k) {
          tri.p[k] = v[corners[idx[k]].first];
          tri.t[k] = vt[corners[idx[k]].second];
        }
        tri.material = material;
        tris.push_back(tri);
      }
    }
  }
  return tris;
}

class CornellLayout : public ::testing::Test {
protected:
  void SetUp() override {
    if (!std::filesystem::exists(kCornell / "CornellBox.obj"))
      GTEST_SKIP() << "no Cornell box at " << kCornell;
    options.model = kCornell / "CornellBox.obj";
    options.viewFile = kCornell / "cornell.view";
    options.lightFile = kCornell / "cornell.light";
    options.width = 32;
    options.height = 24;
    options.numTMs = 4;
    options.memoryWords = 1 << 22;
    stats = buildSceneMemory(options, image);
    materials = readMtl(kCornell / "CornellBox.mtl");
    triangles = readObj(kCornell / "CornellBox.obj", materials);
  }

  uint32_t slot(int s) const { return image.slot(s); }

  SceneOptions options;
  MemoryImage image;
  SceneStats stats;
  std::vector<ExpectedMaterial> materials;
  std::vector<ExpectedTriangle> triangles;
};

TEST_F(CornellLayout, HeaderValues) {
  EXPECT_EQ(image.get(0), 0u);
  EXPECT_EQ(slot(TRAX_XRES), 32u);
  EXPECT_EQ(image.getFloat(TRAX_INV_XRES), 1.f / 32);
  EXPECT_EQ(image.getFloat(TRAX_F_XRES), 32.f);
  EXPECT_EQ(slot(TRAX_YRES), 24u);
  EXPECT_EQ(image.getFloat(TRAX_INV_YRES), 1.f / 24);
  EXPECT_EQ(image.getFloat(TRAX_F_YRES), 24.f);
  EXPECT_EQ(slot(TRAX_MEM_SIZE), (1u << 22) - 1);
  EXPECT_EQ(slot(TRAX_RAY_DEPTH), 1u);
  EXPECT_EQ(slot(TRAX_NUM_SAMPLES), 1u);
  EXPECT_EQ(image.getFloat(TRAX_EPSILON), 1e-4f);
  EXPECT_EQ(slot(TRAX_NUM_TMS), 4u);
  EXPECT_EQ(slot(TRAX_NUM_TRIANGLES), 32u);
  EXPECT_EQ(slot(TRAX_NUM_MATLS), 5u); // four from the .mtl and simtrax's grey
  EXPECT_EQ(stats.triangles, 32u);
}

TEST_F(CornellLayout, FrameBufferZBufferAndMaterialsFollowTheHeader) {
  uint32_t pixels = 32 * 24;
  EXPECT_EQ(slot(TRAX_START_FB), uint32_t(TRAX_HEADER_WORDS));
  EXPECT_EQ(slot(TRAX_START_ZBUFFER), slot(TRAX_START_FB) + 3 * pixels);
  for (uint32_t i = 0; i < 3 * pixels; ++i)
    ASSERT_EQ(image.get(slot(TRAX_START_FB) + i), 0u);
  for (uint32_t i = 0; i < pixels; ++i)
    ASSERT_EQ(image.getFloat(slot(TRAX_START_ZBUFFER) + i), 1000000.f);
  EXPECT_EQ(slot(TRAX_START_MATLS), slot(TRAX_START_ZBUFFER) + pixels);
}

TEST_F(CornellLayout, MaterialWords) {
  ASSERT_EQ(materials.size(), 4u);
  materials.push_back({"grey",
                       0,
                       {0.78f, 0.78f, 0.78f},
                       {0.78f, 0.78f, 0.78f},
                       {0.78f, 0.78f, 0.78f}});
  for (size_t m = 0; m < materials.size(); ++m) {
    uint32_t at = slot(TRAX_START_MATLS) + 25 * uint32_t(m);
    const ExpectedMaterial &e = materials[m];
    EXPECT_EQ(intAt(image, at), e.illum) << e.name;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(image.getFloat(at + 1 + c), e.ka[c]) << e.name;
      EXPECT_EQ(image.getFloat(at + 4 + c), e.kd[c]) << e.name;
      EXPECT_EQ(image.getFloat(at + 7 + c), e.ks[c]) << e.name;
    }
    for (int map = 0; map < 3; ++map) {
      EXPECT_EQ(intAt(image, at + 10 + 5 * map), -1)
          << e.name << " has no textures";
      for (int k = 1; k < 5; ++k)
        EXPECT_EQ(image.getFloat(at + 10 + 5 * map + k), 0.f);
    }
  }
}

TEST_F(CornellLayout, BvhRootIsAlignedAfterTheMaterials) {
  uint32_t materialsEnd = slot(TRAX_START_MATLS) + 25 * 5;
  uint32_t afterGap = materialsEnd + 1; // simtrax's start_scene++
  uint32_t root = slot(TRAX_START_SCENE);
  EXPECT_EQ(root, afterGap + (8 - afterGap % 8));
  EXPECT_EQ(root % 8, 0u);
  EXPECT_EQ(slot(TRAX_START_TRIANGLES), root + 8 * slot(TRAX_NUM_NODES));
  EXPECT_EQ(slot(TRAX_START_TEX_COORDS), slot(TRAX_START_TRIANGLES) + 11 * 32);
  EXPECT_EQ(slot(kSlotStartVertexNormals),
            slot(TRAX_START_TEX_COORDS) + 9 * 32);
  uint32_t nodes = slot(TRAX_NUM_NODES);
  EXPECT_EQ(slot(kSlotStartCosts), slot(kSlotStartVertexNormals) + 9 * 32);
  EXPECT_EQ(slot(kSlotStartSubtreeSizes), slot(kSlotStartCosts) + nodes);
  EXPECT_EQ(slot(kSlotStartRotatedFlags), slot(kSlotStartSubtreeSizes) + nodes);
  EXPECT_EQ(slot(TRAX_START_CAMERA), slot(kSlotStartRotatedFlags) + nodes + 1);
}

TEST_F(CornellLayout, TrianglesMatchTheObjFile) {
  ASSERT_EQ(triangles.size(), 32u);
  std::vector<bool> used(triangles.size(), false);
  uint32_t start = slot(TRAX_START_TRIANGLES),
           tex = slot(TRAX_START_TEX_COORDS),
           normals = slot(kSlotStartVertexNormals);
  for (uint32_t i = 0; i < 32; ++i) {
    uint32_t at = start + 11 * i;
    EXPECT_EQ(intAt(image, at + 9), int32_t(i)) << "object id is the position";
    bool found = false;
    for (size_t k = 0; k < triangles.size() && !found; ++k) {
      const ExpectedTriangle &e = triangles[k];
      if (used[k] || vec3At(image, at) != e.p[0] ||
          vec3At(image, at + 3) != e.p[1] || vec3At(image, at + 6) != e.p[2])
        continue;
      found = used[k] = true;
      EXPECT_EQ(intAt(image, at + 10), e.material);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(vec3At(image, tex + 9 * i + 3 * c), e.t[c]);
        EXPECT_EQ(vec3At(image, normals + 9 * i + 3 * c), glm::vec3(0.0f));
      }
    }
    EXPECT_TRUE(found) << "triangle " << i << " is not in the .obj file";
  }
}

TEST_F(CornellLayout, BvhInvariants) {
  uint32_t root = slot(TRAX_START_SCENE), count = slot(TRAX_NUM_NODES),
           tris = slot(TRAX_START_TRIANGLES);
  ASSERT_GT(count, 0u);
  std::vector<int> reachedTriangle(32, 0), reachedNode(count, 0);
  std::vector<uint32_t> stack = {0};
  while (!stack.empty()) {
    uint32_t n = stack.back();
    stack.pop_back();
    ASSERT_LT(n, count);
    ++reachedNode[n];
    uint32_t at = root + 8 * n;
    glm::vec3 lo = vec3At(image, at), hi = vec3At(image, at + 3);
    int32_t children = intAt(image, at + 6);
    uint32_t first = image.get(at + 7);
    if (children < 0) {
      ASSERT_EQ(children, -1);
      ASSERT_EQ(first % 2, 1u) << "left children have odd indices";
      for (uint32_t c : {first, first + 1}) {
        glm::vec3 clo = vec3At(image, root + 8 * c),
                  chi = vec3At(image, root + 8 * c + 3);
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(lo[k], clo[k]);
          EXPECT_GE(hi[k], chi[k]);
        }
        stack.push_back(c);
      }
    } else {
      ASSERT_GT(children, 0);
      ASSERT_EQ((first - tris) % 11, 0u);
      uint32_t firstTri = (first - tris) / 11;
      ASSERT_LE(firstTri + children, 32u);
      for (int32_t t = 0; t < children; ++t) {
        ++reachedTriangle[firstTri + t];
        for (int v = 0; v < 3; ++v) {
          glm::vec3 p = vec3At(image, first + 11 * t + 3 * v);
          for (int k = 0; k < 3; ++k) {
            EXPECT_LE(lo[k], p[k]);
            EXPECT_GE(hi[k], p[k] + 0.001f) << "simtrax widens max by 0.001";
          }
        }
      }
    }
  }
  for (int r : reachedTriangle)
    EXPECT_EQ(r, 1);
  for (int r : reachedNode)
    EXPECT_EQ(r, 1);
}

// A traversal of the words in memory, as a TRaX program would do it, against
// brute force.
TEST_F(CornellLayout, TraversalOfTheImageEqualsBruteForce) {
  uint32_t root = slot(TRAX_START_SCENE), tris = slot(TRAX_START_TRIANGLES);
  auto hitTriangle = [&](uint32_t at, glm::vec3 o, glm::vec3 d, float &t) {
    glm::vec3 p0 = vec3At(image, at), e1 = vec3At(image, at + 3) - p0,
              e2 = vec3At(image, at + 6) - p0;
    glm::vec3 pv = glm::cross(d, e2);
    float det = glm::dot(e1, pv);
    if (det == 0)
      return false;
    glm::vec3 s = o - p0;
    float u = glm::dot(s, pv) / det;
    glm::vec3 q = glm::cross(s, e1);
    float v = glm::dot(d, q) / det;
    t = glm::dot(e2, q) / det;
    return u >= 0 && v >= 0 && u + v <= 1 && t > 1e-3f;
  };
  auto boxHit = [&](uint32_t at, glm::vec3 o, glm::vec3 inv, float tMax) {
    float t0 = 0, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
      float a = (image.getFloat(at + k) - o[k]) * inv[k];
      float b = (image.getFloat(at + 3 + k) - o[k]) * inv[k];
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(0.f, 550.f), dir(-1.f, 1.f);
  int hits = 0;
  for (int r = 0; r < 2000; ++r) {
    glm::vec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
    if (glm::dot(d, d) < 1e-4f)
      continue;
    glm::vec3 inv = 1.0f / d;
    float bestBrute = 1e30f;
    int64_t brute = -1;
    for (uint32_t i = 0; i < 32; ++i) {
      float t;
      if (hitTriangle(tris + 11 * i, o, d, t) && t < bestBrute)
        bestBrute = t, brute = i;
    }
    float best = 1e30f;
    int64_t found = -1;
    std::vector<uint32_t> stack = {0};
    while (!stack.empty()) {
      uint32_t at = root + 8 * stack.back();
      stack.pop_back();
      if (!boxHit(at, o, inv, best))
        continue;
      int32_t children = intAt(image, at + 6);
      uint32_t first = image.get(at + 7);
      if (children < 0) {
        stack.push_back(first);
        stack.push_back(first + 1);
        continue;
      }
      for (int32_t k = 0; k < children; ++k) {
        float t;
        uint32_t tri = first + 11 * k;
        if (hitTriangle(tri, o, d, t) && t < best)
          best = t, found = (tri - tris) / 11;
      }
    }
    ASSERT_EQ(found, brute) << "ray " << r;
    if (found >= 0) {
      ++hits;
      EXPECT_EQ(best, bestBrute);
    }
  }
  EXPECT_GT(hits, 1000); // rays start inside the box, so most hit something
}

TEST_F(CornellLayout, CameraWords) {
  // cornell.view: eye 278 -549 274, gaze +y, up +z, aperture 0, window
  // [-1,1]^2, distance 2.
  uint32_t c = slot(TRAX_START_CAMERA);
  const float expected[34] = {
      278,  -549, 274,  // eye
      277,  -547, 273,  // lower-left corner
      2,    0,    0,    // across
      0,    0,    2,    // up
      0,    1,    0,    // unit gaze
      0.5f, 0,    0,    // u = unit u / distance
      0,    0,    0.5f, // v = unit v / distance / aspect
      1,    0,    0,    // unit u
      0,    0,    1,    // unit v
      0,    -1,   1,    -1, 1, 2, 1000};
  for (int i = 0; i < 34; ++i)
    EXPECT_EQ(image.getFloat(c + i), expected[i]) << "camera word " << i;
}

TEST_F(CornellLayout, BackgroundLightAndTables) {
  uint32_t bg = slot(TRAX_START_BG);
  EXPECT_EQ(bg, slot(TRAX_START_CAMERA) + 35);
  EXPECT_EQ(vec3At(image, bg), glm::vec3(1.0f));
  uint32_t light = slot(TRAX_START_LIGHT);
  EXPECT_EQ(light, bg + 3);
  EXPECT_EQ(vec3At(image, light), glm::vec3(278.0f, 279.5f, 540.0f));
  uint32_t perm = slot(TRAX_START_PERMUTE);
  EXPECT_EQ(perm, light + 3);
  EXPECT_EQ(intAt(image, perm), 151);
  EXPECT_EQ(intAt(image, perm + 256), 151);
  EXPECT_EQ(intAt(image, perm + 511), 180);
  uint32_t ham = slot(TRAX_START_HAMMERSLEY);
  EXPECT_EQ(ham, perm + 512);
  EXPECT_EQ(image.getFloat(ham + 8), 0.015625f);
  EXPECT_EQ(image.getFloat(ham + 9), 0.5f);
  uint32_t end = slot(TRAX_END_MEMORY);
  EXPECT_EQ(end, ham + 512);
  EXPECT_EQ(image.get(end), end + 2);
  EXPECT_EQ(image.get(end + 1), end + 2);
  EXPECT_EQ(image.size(), end + 2);
}

TEST_F(CornellLayout, ExplainLayoutListsEveryPart) {
  std::ostringstream out;
  explainLayout(image, out);
  std::string text = out.str();
  for (const char *part :
       {"frame buffer", "z-buffer", "materials", "BVH nodes", "triangles",
        "camera", "light position", "Hammersley table"})
    EXPECT_NE(text.find(part), std::string::npos) << part;
  EXPECT_EQ(text.find("skipped"), std::string::npos) << text;
}

} // namespace
