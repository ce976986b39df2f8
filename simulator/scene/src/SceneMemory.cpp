#include "trax/scene/SceneMemory.h"

#include "trax/scene/ObjLoader.h"
#include "trax/scene/SceneError.h"
#include "trax/scene/Tables.h"
#include "trax/scene/ViewFile.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <string>

namespace trax::scene {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Which parts the program can reach, from the header slots it reads.
struct Needs {
  bool nodes, triangles, texCoords, normals, materials, costs, subtreeSizes,
      rotatedFlags;
  bool zBuffer, camera, background, light, permutation, hammersley;

  explicit Needs(const std::optional<uint64_t> &mask) {
    auto reads = [&](int slot) { return !mask || ((*mask >> slot) & 1); };
    costs = reads(kSlotStartCosts);
    subtreeSizes = reads(kSlotStartSubtreeSizes);
    rotatedFlags = reads(kSlotStartRotatedFlags);
    nodes = reads(TRAX_START_SCENE) || reads(TRAX_NUM_NODES) || costs ||
            subtreeSizes || rotatedFlags || reads(kSlotStartParentPointers);
    texCoords = reads(TRAX_START_TEX_COORDS);
    normals = reads(kSlotStartVertexNormals);
    triangles = nodes || reads(TRAX_START_TRIANGLES) ||
                reads(TRAX_NUM_TRIANGLES) || texCoords || normals;
    materials = reads(TRAX_START_MATLS) || reads(TRAX_NUM_MATLS);
    zBuffer = reads(TRAX_START_ZBUFFER);
    camera = reads(TRAX_START_CAMERA);
    background = reads(TRAX_START_BG);
    light = reads(TRAX_START_LIGHT);
    permutation = reads(TRAX_START_PERMUTE);
    hammersley = reads(TRAX_START_HAMMERSLEY);
  }
  bool model() const { return triangles || materials; }
};

class LayoutWriter {
public:
  LayoutWriter(const SceneOptions &options, MemoryImage &image)
      : options_(options), image_(image), needs_(options.slotsRead) {}

  SceneStats write() {
    checkFilesGiven();
    writeHeaderValues();
    uint32_t frame = allocate("frame buffer", pixels() * 3);
    image_.setSlot(TRAX_START_FB, frame);
    return writeParts();
  }

  // Everything after the frame buffer, which the caller has allocated already.
  SceneStats addParts() {
    checkFilesGiven();
    if (image_.slot(TRAX_START_FB) == 0 || image_.parts().empty())
      throw SceneError(
          "internal: addSceneParts needs the frame buffer allocated first");
    writeHeaderValues();
    return writeParts();
  }

private:
  SceneStats writeParts() {
    writeZBuffer();
    if (options_.model && needs_.model())
      writeModel();
    else
      skipModel(options_.model ? "not read by the program" : "no --model");
    writeCamera();
    writeBackgroundAndLight();
    writeTables();
    finish();
    return stats_;
  }

  // Every part goes through here, so that a scene too large for global memory
  // (or for 32-bit addresses) is reported before anything huge is allocated.
  uint32_t allocate(const std::string &name, uint64_t words) {
    uint64_t end = uint64_t(image_.size()) + words;
    if (end > options_.memoryWords || end > 0xffffffffull)
      throw SceneError("the scene needs more than " +
                       std::to_string(options_.memoryWords) +
                       " words of global memory (at '" + name + "', " +
                       std::to_string(words) + " words from address " +
                       std::to_string(image_.size()) + ")");
    return image_.allocate(name, static_cast<uint32_t>(words));
  }

  uint64_t pixels() const { return uint64_t(options_.width) * options_.height; }

  // A program that reads a part needs the file it comes from; without a slot
  // mask the part is simply left out.
  void checkFilesGiven() const {
    if (options_.width <= 0 || options_.height <= 0)
      throw SceneError("the image size must be positive, got " +
                       std::to_string(options_.width) + " x " +
                       std::to_string(options_.height));
    if (!options_.slotsRead)
      return;
    if (needs_.model() && !options_.model)
      throw SceneError(
          "the program reads the scene (BVH, triangles or materials) but no "
          "--model was given");
    if (needs_.camera && !options_.viewFile)
      throw SceneError(
          "the program reads START_CAMERA but no --view-file was given");
  }

  void writeHeaderValues() {
    image_.setSlot(0, 0);
    image_.setSlot(TRAX_XRES, static_cast<uint32_t>(options_.width));
    image_.setSlotFloat(TRAX_INV_XRES,
                        1.f / static_cast<float>(options_.width));
    image_.setSlotFloat(TRAX_F_XRES, static_cast<float>(options_.width));
    image_.setSlot(TRAX_YRES, static_cast<uint32_t>(options_.height));
    image_.setSlotFloat(TRAX_INV_YRES,
                        1.f / static_cast<float>(options_.height));
    image_.setSlotFloat(TRAX_F_YRES, static_cast<float>(options_.height));
    image_.setSlot(TRAX_MEM_SIZE,
                   static_cast<uint32_t>(options_.memoryWords - 1));
    image_.setSlot(TRAX_RAY_DEPTH, static_cast<uint32_t>(options_.rayDepth));
    image_.setSlot(TRAX_NUM_SAMPLES,
                   static_cast<uint32_t>(options_.numSamples));
    image_.setSlotFloat(TRAX_EPSILON, options_.epsilon);
    int threads = std::max(options_.numThreads, 1);
    image_.setSlot(kSlotRotationLog2,
                   static_cast<uint32_t>(static_cast<int>(
                       std::log2(static_cast<float>(threads)))));
    image_.setSlot(kSlotRotationThreads, static_cast<uint32_t>(threads));
    image_.setSlot(kSlotStartAltBvh, static_cast<uint32_t>(-1));
    image_.setSlot(kSlotStartSubtreeIds, static_cast<uint32_t>(-1));
    image_.setSlot(kSlotNumSubtrees, 0);
    image_.setSlot(kSlotNumInteriorSubtrees, 0);
    image_.setSlot(TRAX_NUM_TMS, static_cast<uint32_t>(options_.numTMs));
  }

  void writeZBuffer() {
    if (!needs_.zBuffer) {
      image_.skip("z-buffer (START_ZBUFFER not read)");
      return;
    }
    uint32_t start = allocate("z-buffer", pixels());
    for (uint32_t i = 0; i < pixels(); ++i)
      image_.setFloat(start + i, 1000000.f);
    image_.setSlot(TRAX_START_ZBUFFER, start);
  }

  void skipModel(const std::string &why) {
    for (const char *part :
         {"materials", "BVH nodes", "triangles", "texture coordinates",
          "vertex normals", "BVH SAH costs", "BVH subtree sizes",
          "BVH rotated flags"})
      image_.skip(std::string(part) + " (" + why + ")");
  }

  void pad(uint32_t words) {
    if (words > 0)
      allocate("(padding)", words);
  }

  void writeModel() {
    auto start = Clock::now();
    ObjLoadOptions loadOptions;
    loadOptions.loadTextures = needs_.materials;
    Model model = loadObj(*options_.model, loadOptions);
    stats_.modelParsed = true;
    stats_.parseSeconds = secondsSince(start);
    stats_.triangles = model.triangles.size();
    stats_.materials = model.materials.size() + 1;

    if (needs_.materials)
      writeMaterials(model);
    else
      image_.skip("materials (START_MATLS not read)");

    // simtrax leaves one word after the materials, then aligns the nodes so
    // that the root starts on an 8-word boundary strictly after that word (8 -
    // pos % 8, i.e. 1..8 words).
    pad(1);
    pad(8 - image_.size() % 8);

    Bvh bvh;
    if (needs_.nodes) {
      auto bvhStart = Clock::now();
      std::vector<Aabb> boxes(model.triangles.size());
      for (size_t i = 0; i < boxes.size(); ++i)
        for (const glm::vec3 &p : model.triangles[i].positions)
          boxes[i].extend(p);
      bvh = buildBvh(boxes, options_.bvh);
      stats_.bvhSeconds = secondsSince(bvhStart);
    } else {
      bvh.order.resize(model.triangles.size());
      for (size_t i = 0; i < bvh.order.size(); ++i)
        bvh.order[i] = static_cast<uint32_t>(i);
    }
    stats_.nodes = bvh.nodes.size();
    // Grow the image once for the big parts instead of copying it part by part.
    uint64_t perTriangle = kTriangleWords +
                           (needs_.texCoords ? kCornerAttributeWords : 0) +
                           (needs_.normals ? kCornerAttributeWords : 0);
    image_.words().reserve(
        std::min<uint64_t>(options_.memoryWords,
                           image_.size() + bvh.nodes.size() * (kNodeWords + 3) +
                               model.triangles.size() * perTriangle + 4096));

    uint32_t nodes = 0;
    if (needs_.nodes)
      nodes = allocate("BVH nodes", bvh.nodes.size() * kNodeWords);
    else
      image_.skip("BVH nodes (START_SCENE not read)");
    uint32_t triangles =
        allocate("triangles", model.triangles.size() * kTriangleWords);
    if (needs_.nodes)
      writeNodes(bvh, nodes, triangles);
    writeTriangles(model, bvh, triangles);
    image_.setSlot(TRAX_START_SCENE, nodes);
    image_.setSlot(TRAX_NUM_NODES, static_cast<uint32_t>(bvh.nodes.size()));
    image_.setSlot(
        kSlotStartParentPointers,
        nodes ? nodes + static_cast<uint32_t>(bvh.nodes.size() * kNodeWords)
              : 0);
    image_.setSlot(TRAX_START_TRIANGLES, triangles);
    image_.setSlot(TRAX_NUM_TRIANGLES,
                   static_cast<uint32_t>(model.triangles.size()));

    writeCornerAttributes(model, bvh, needs_.texCoords, "texture coordinates",
                          TRAX_START_TEX_COORDS, &Triangle::texCoords);
    writeCornerAttributes(model, bvh, needs_.normals, "vertex normals",
                          kSlotStartVertexNormals, &Triangle::normals);
    writeNodeTables(bvh);
  }

  void writeMaterials(const Model &model) {
    std::vector<Material> materials = model.materials;
    Material grey; // simtrax's default for faces whose usemtl names no known
                   // material
    grey.ka = grey.kd = grey.ks = glm::vec3(static_cast<float>(0.78));
    materials.push_back(grey);
    uint32_t start = allocate("materials", materials.size() * kMaterialWords);
    image_.setSlot(TRAX_START_MATLS, start);
    image_.setSlot(TRAX_NUM_MATLS, static_cast<uint32_t>(materials.size()));

    // Texture images follow all the materials, each once, in order of first
    // use.
    std::vector<uint32_t> textureAddress(model.textures.size(), 0);
    for (const Material &m : materials)
      for (const TextureMap &map : m.maps)
        if (map.texture >= 0 && textureAddress[map.texture] == 0)
          textureAddress[map.texture] =
              writeTexture(model.textures[map.texture]);
    stats_.textures = model.textures.size();

    for (size_t i = 0; i < materials.size(); ++i) {
      const Material &m = materials[i];
      uint32_t at = start + static_cast<uint32_t>(i * kMaterialWords);
      image_.set(at++, static_cast<uint32_t>(m.illum));
      for (const glm::vec3 &colour : {m.ka, m.kd, m.ks})
        for (int c = 0; c < 3; ++c)
          image_.setFloat(at++, colour[c]);
      for (const TextureMap &map : m.maps) {
        image_.set(at++, map.texture >= 0 ? textureAddress[map.texture]
                                          : static_cast<uint32_t>(-1));
        for (float f : {map.scaleU, map.scaleV, map.offsetU, map.offsetV})
          image_.setFloat(at++, f);
      }
    }
  }

  // height, width, channels, then each texel's channels in the order simtrax's
  // reversed TGA bytes give: R G B for colour, A R G B with alpha; one word per
  // 8-bit channel.
  uint32_t writeTexture(const Texture &texture) {
    uint64_t texels = uint64_t(texture.width) * texture.height;
    uint32_t start =
        allocate("texture " + texture.name, 3 + texels * texture.channels);
    image_.set(start, static_cast<uint32_t>(texture.height));
    image_.set(start + 1, static_cast<uint32_t>(texture.width));
    image_.set(start + 2, static_cast<uint32_t>(texture.channels));
    uint32_t at = start + 3;
    for (uint64_t i = 0; i < texels; ++i) {
      const uint8_t *texel = texture.texels.data() + i * texture.channels;
      if (texture.channels == 4)
        image_.set(at++, texel[3]);
      for (int c = 0; c < std::min(texture.channels, 3); ++c)
        image_.set(at++, texel[c]);
    }
    return start;
  }

  // The large parts are written through a raw pointer, in parallel over
  // disjoint ranges (so the result does not depend on the threads).
  template <typename Body> void forEach(size_t count, const Body &body) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 4096),
                      [&](const tbb::blocked_range<size_t> &r) {
                        for (size_t i = r.begin(); i < r.end(); ++i)
                          body(i);
                      });
  }
  static uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

  void writeNodes(const Bvh &bvh, uint32_t start, uint32_t triangles) {
    uint32_t *words = image_.words().data() + start;
    forEach(bvh.nodes.size(), [&](size_t i) {
      const BvhNode &node = bvh.nodes[i];
      uint32_t *w = words + i * kNodeWords;
      for (int c = 0; c < 3; ++c) {
        w[c] = bits(node.bounds.min[c]);
        // simtrax widens every box so that none is flat
        w[3 + c] = bits(node.bounds.max[c] + 0.001f);
      }
      w[6] = static_cast<uint32_t>(node.count);
      w[7] =
          node.isLeaf() ? triangles + node.first * kTriangleWords : node.first;
    });
  }

  // Triangles in leaf order; the object id is the position in that order, as
  // simtrax renumbers it.
  void writeTriangles(const Model &model, const Bvh &bvh, uint32_t start) {
    uint32_t *words = image_.words().data() + start;
    forEach(bvh.order.size(), [&](size_t i) {
      const Triangle &tri = model.triangles[bvh.order[i]];
      uint32_t *w = words + i * kTriangleWords;
      for (const glm::vec3 &p : tri.positions)
        for (int c = 0; c < 3; ++c)
          *w++ = bits(p[c]);
      *w++ = static_cast<uint32_t>(i);
      *w = static_cast<uint32_t>(tri.material);
    });
  }

  void writeCornerAttributes(const Model &model, const Bvh &bvh, bool needed,
                             const std::string &name, int slot,
                             std::array<glm::vec3, 3> Triangle::*attribute) {
    if (!needed) {
      image_.skip(name + " (not read)");
      image_.setSlot(slot, 0);
      return;
    }
    uint32_t start = allocate(name, bvh.order.size() * kCornerAttributeWords);
    image_.setSlot(slot, start);
    uint32_t *words = image_.words().data() + start;
    forEach(bvh.order.size(), [&](size_t i) {
      uint32_t *w = words + i * kCornerAttributeWords;
      for (const glm::vec3 &v : model.triangles[bvh.order[i]].*attribute)
        for (int c = 0; c < 3; ++c)
          *w++ = bits(v[c]);
    });
  }

  // Per-node tables simtrax appends for its tree-rotation experiments.
  void writeNodeTables(const Bvh &bvh) {
    uint32_t count = static_cast<uint32_t>(bvh.nodes.size());
    bool haveNodes = needs_.nodes && count > 0;
    if (haveNodes && needs_.costs) {
      uint32_t start = allocate("BVH SAH costs", count);
      for (uint32_t i = 0; i < count; ++i)
        image_.setFloat(start + i,
                        bvh.nodes[i].isLeaf()
                            ? bvh.nodes[i].count * options_.bvh.intersectionCost
                            : 0.0f);
      image_.setSlot(kSlotStartCosts, start);
    } else {
      image_.skip("BVH SAH costs (not read)");
    }
    if (haveNodes && needs_.subtreeSizes) {
      std::vector<uint32_t> size(count, 1);
      for (uint32_t i = count; i-- > 0;) // children always follow their parent
        if (!bvh.nodes[i].isLeaf())
          size[i] = 1 + size[bvh.nodes[i].first] + size[bvh.nodes[i].first + 1];
      uint32_t start = allocate("BVH subtree sizes", count);
      for (uint32_t i = 0; i < count; ++i)
        image_.set(start + i, size[i]);
      image_.setSlot(kSlotStartSubtreeSizes, start);
    } else {
      image_.skip("BVH subtree sizes (not read)");
    }
    if (haveNodes && needs_.rotatedFlags)
      image_.setSlot(kSlotStartRotatedFlags,
                     allocate("BVH rotated flags", count));
    else
      image_.skip("BVH rotated flags (not read)");
  }

  void writeCamera() {
    if (!needs_.camera || !options_.viewFile) {
      image_.skip(
          std::string("camera (") +
          (options_.viewFile ? "START_CAMERA not read" : "no --view-file") +
          ")");
      return;
    }
    View view = readViewFile(*options_.viewFile);
    pad(1); // simtrax starts the camera one word after the scene data
    uint32_t start = allocate("camera", kCameraWords);
    std::array<float, kCameraWords> words =
        cameraWords(view, options_.farValue);
    for (int i = 0; i < kCameraWords; ++i)
      image_.setFloat(start + i, words[i]);
    image_.setSlot(TRAX_START_CAMERA, start);
  }

  void writeBackgroundAndLight() {
    if (needs_.background) {
      pad(1); // and the background one word after the camera
      uint32_t start = allocate("background colour", 3);
      for (int c = 0; c < 3; ++c)
        image_.setFloat(start + c, options_.background[c]);
      image_.setSlot(TRAX_START_BG, start);
    } else {
      image_.skip("background colour (START_BG not read)");
    }
    if (needs_.light) {
      glm::vec3 light = options_.lightFile ? readLightFile(*options_.lightFile)
                                           : options_.defaultLight;
      uint32_t start = allocate("light position", 3);
      for (int c = 0; c < 3; ++c)
        image_.setFloat(start + c, light[c]);
      image_.setSlot(TRAX_START_LIGHT, start);
    } else {
      image_.skip("light position (START_LIGHT not read)");
    }
  }

  void writeTables() {
    if (needs_.permutation) {
      uint32_t start = allocate("permutation table", 512);
      const auto &table = perlinPermutation();
      for (int i = 0; i < 256; ++i) {
        image_.set(start + i, static_cast<uint32_t>(table[i]));
        image_.set(start + 256 + i, static_cast<uint32_t>(table[i]));
      }
      image_.setSlot(TRAX_START_PERMUTE, start);
    } else {
      image_.skip("permutation table (START_PERMUTE not read)");
    }
    if (needs_.hammersley) {
      uint32_t start = allocate("Hammersley table", 512);
      const auto &table = hammersleyTable();
      for (int i = 0; i < 512; ++i)
        image_.setFloat(start + i, table[i]);
      image_.setSlot(TRAX_START_HAMMERSLEY, start);
    } else {
      image_.skip("Hammersley table (START_HAMMERSLEY not read)");
    }
  }

  void finish() {
    uint32_t end = image_.size();
    image_.setSlot(TRAX_END_MEMORY, end);
    // simtrax seeds a free-memory queue: head and tail pointers just past
    // END_MEMORY.
    uint32_t queue = allocate("free-memory queue head and tail", 2);
    image_.set(queue, end + 2);
    image_.set(queue + 1, end + 2);
  }

  const SceneOptions &options_;
  MemoryImage &image_;
  Needs needs_;
  SceneStats stats_;
};

} // namespace

SceneStats buildSceneMemory(const SceneOptions &options, MemoryImage &image) {
  auto start = Clock::now();
  SceneStats stats = LayoutWriter(options, image).write();
  stats.layoutSeconds =
      secondsSince(start) - stats.parseSeconds - stats.bvhSeconds;
  return stats;
}

SceneStats addSceneParts(const SceneOptions &options, MemoryImage &image) {
  auto start = Clock::now();
  SceneStats stats = LayoutWriter(options, image).addParts();
  stats.layoutSeconds =
      secondsSince(start) - stats.parseSeconds - stats.bvhSeconds;
  return stats;
}

void explainLayout(const MemoryImage &image, std::ostream &out) {
  out << std::left << std::setw(48) << "part" << std::setw(9) << "status"
      << std::right << std::setw(12) << "address" << std::setw(12) << "words"
      << "\n";
  out << std::left << std::setw(48) << "header" << std::setw(9) << "built"
      << std::right << std::setw(12) << 0 << std::setw(12) << TRAX_HEADER_WORDS
      << "\n";
  for (const MemoryPart &part : image.parts()) {
    out << std::left << std::setw(48) << part.name << std::setw(9)
        << (part.built ? "built" : "skipped") << std::right;
    if (part.built)
      out << std::setw(12) << part.start << std::setw(12) << part.words;
    else
      out << std::setw(12) << "-" << std::setw(12) << 0;
    out << "\n";
  }
  out << "END_MEMORY " << image.slot(TRAX_END_MEMORY) << " words ("
      << (uint64_t(image.slot(TRAX_END_MEMORY)) * 4 + 1023) / 1024 << " KiB)\n";
}

} // namespace trax::scene
