#include "trax/scene/Bvh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <glm/common.hpp>

namespace trax::scene {

void Aabb::extend(const glm::vec3 &p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}
void Aabb::extend(const Aabb &box) {
  min = glm::min(min, box.min);
  max = glm::max(max, box.max);
}
float Aabb::area() const {
  if (empty())
    return 0;
  glm::vec3 d = max - min;
  return 2.f * (d.x * d.y + d.x * d.z + d.y * d.z);
}

double Bvh::sahCost(float traversalCost, float intersectionCost) const {
  if (nodes.empty())
    return 0;
  // Children always follow their parent, so a backward sweep sees children first.
  std::vector<double> cost(nodes.size());
  for (size_t i = nodes.size(); i-- > 0;) {
    const BvhNode &n = nodes[i];
    if (n.isLeaf()) {
      cost[i] = n.count * double(intersectionCost);
      continue;
    }
    double area = n.bounds.area();
    const BvhNode &l = nodes[n.first], &r = nodes[n.first + 1];
    cost[i] = traversalCost + (area > 0 ? (l.bounds.area() * cost[n.first] +
                                           r.bounds.area() * cost[n.first + 1]) /
                                              area
                                        : cost[n.first] + cost[n.first + 1]);
  }
  return cost[0];
}

namespace {

constexpr uint32_t kParallelBinning = 1u << 16; // ranges this large bin in parallel
constexpr uint32_t kParallelSubtrees = 1u << 12; // and build their children in parallel
constexpr int kMaxBins = 64;

// A node of the tree while it is built; indices are in allocation order, which depends on
// thread timing, so the tree is renumbered depth-first afterwards.
struct BuildNode {
  Aabb bounds;
  uint32_t begin = 0, end = 0; // range of ids
  uint32_t children[2] = {0, 0};
  bool leaf = true;
};

struct Bins {
  std::array<std::array<Aabb, kMaxBins>, 3> bounds;
  std::array<std::array<uint32_t, kMaxBins>, 3> counts{};
};

class Builder {
public:
  Builder(std::span<const Aabb> boxes, const BvhBuildOptions &options)
      : boxes_(boxes), options_(options), bins_(std::clamp(options.bins, 2, kMaxBins)),
        ids_(boxes.size()), nodes_(2 * boxes.size()) {
    centres_.resize(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
      ids_[i] = static_cast<uint32_t>(i);
      centres_[i] = boxes[i].centre();
    }
  }

  Bvh build() {
    Bvh bvh;
    if (boxes_.empty())
      return bvh;
    Aabb bounds = rangeBounds(0, static_cast<uint32_t>(ids_.size()));
    uint32_t root = allocate();
    nodes_[root].bounds = bounds;
    nodes_[root].begin = 0;
    nodes_[root].end = static_cast<uint32_t>(ids_.size());
    buildNode(root);
    bvh.nodes.resize(next_.load());
    bvh.order.reserve(ids_.size());
    uint32_t nextFree = 1;
    flatten(root, 0, nextFree, bvh);
    bvh.nodes.resize(nextFree);
    return bvh;
  }

private:
  uint32_t allocate() { return next_.fetch_add(1); }

  Aabb rangeBounds(uint32_t begin, uint32_t end) const {
    Aabb box;
    for (uint32_t i = begin; i < end; ++i)
      box.extend(boxes_[ids_[i]]);
    return box;
  }

  Aabb centreBounds(uint32_t begin, uint32_t end) const {
    auto body = [&](const tbb::blocked_range<uint32_t> &r, Aabb box) {
      for (uint32_t i = r.begin(); i < r.end(); ++i)
        box.extend(centres_[ids_[i]]);
      return box;
    };
    auto join = [](Aabb a, const Aabb &b) {
      a.extend(b);
      return a;
    };
    if (end - begin >= kParallelBinning)
      return tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14), Aabb{},
                                  body, join);
    return body(tbb::blocked_range<uint32_t>(begin, end), Aabb{});
  }

  int binOf(float c, float lo, float scale) const {
    return std::clamp(static_cast<int>((c - lo) * scale), 0, bins_ - 1);
  }

  // Min/max and counts are exact, so merging partial bins in any order gives the same bins.
  Bins fillBins(uint32_t begin, uint32_t end, const Aabb &centres,
                const glm::vec3 &scale) const {
    auto body = [&](const tbb::blocked_range<uint32_t> &r, Bins bins) {
      for (uint32_t i = r.begin(); i < r.end(); ++i) {
        uint32_t id = ids_[i];
        for (int axis = 0; axis < 3; ++axis) {
          int b = binOf(centres_[id][axis], centres.min[axis], scale[axis]);
          bins.bounds[axis][b].extend(boxes_[id]);
          ++bins.counts[axis][b];
        }
      }
      return bins;
    };
    auto join = [this](Bins a, const Bins &b) {
      for (int axis = 0; axis < 3; ++axis)
        for (int i = 0; i < bins_; ++i) {
          a.bounds[axis][i].extend(b.bounds[axis][i]);
          a.counts[axis][i] += b.counts[axis][i];
        }
      return a;
    };
    if (end - begin >= kParallelBinning)
      return tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14), Bins{},
                                  body, join);
    return body(tbb::blocked_range<uint32_t>(begin, end), Bins{});
  }

  struct Split {
    int axis = -1, bin = 0;
    float cost = 0;
    Aabb left, right;
  };

  Split findSplit(const BuildNode &node, const Aabb &centres) const {
    glm::vec3 extent = centres.max - centres.min, scale;
    for (int axis = 0; axis < 3; ++axis)
      scale[axis] = extent[axis] > 0 ? bins_ / extent[axis] : 0.f;
    Bins bins = fillBins(node.begin, node.end, centres, scale);
    Split best;
    float area = node.bounds.area();
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0))
        continue;
      std::array<float, kMaxBins> rightArea{};
      std::array<uint32_t, kMaxBins> rightCount{};
      std::array<Aabb, kMaxBins> rightBox;
      Aabb box;
      uint32_t count = 0;
      for (int i = bins_ - 1; i > 0; --i) {
        box.extend(bins.bounds[axis][i]);
        count += bins.counts[axis][i];
        rightBox[i] = box;
        rightArea[i] = box.area();
        rightCount[i] = count;
      }
      box = Aabb{};
      count = 0;
      for (int i = 1; i < bins_; ++i) { // split between bin i-1 and bin i
        box.extend(bins.bounds[axis][i - 1]);
        count += bins.counts[axis][i - 1];
        if (count == 0 || rightCount[i] == 0)
          continue;
        float cost = options_.traversalCost +
                     options_.intersectionCost *
                         (count * box.area() + rightCount[i] * rightArea[i]) /
                         (area > 0 ? area : 1.f);
        if (best.axis < 0 || cost < best.cost) {
          best = {axis, i, cost, box, rightBox[i]};
        }
      }
    }
    return best;
  }

  void buildNode(uint32_t index) {
    BuildNode &node = nodes_[index];
    uint32_t count = node.end - node.begin;
    if (count <= 1)
      return;
    Aabb centres = centreBounds(node.begin, node.end);
    Split split = findSplit(node, centres);
    bool worthIt = split.axis >= 0 && split.cost < count * options_.intersectionCost;
    if (!worthIt && count <= static_cast<uint32_t>(options_.maxLeafSize))
      return;

    uint32_t middle;
    Aabb leftBounds, rightBounds;
    if (split.axis >= 0) {
      glm::vec3 extent = centres.max - centres.min;
      float scale = bins_ / extent[split.axis];
      float lo = centres.min[split.axis];
      int axis = split.axis, bin = split.bin;
      middle = static_cast<uint32_t>(
          std::partition(ids_.begin() + node.begin, ids_.begin() + node.end,
                         [&](uint32_t id) { return binOf(centres_[id][axis], lo, scale) < bin; }) -
          ids_.begin());
      leftBounds = split.left;
      rightBounds = split.right;
    } else {
      // All centres coincide: split the range in half, in a fixed order.
      middle = node.begin + count / 2;
      std::sort(ids_.begin() + node.begin, ids_.begin() + node.end);
      leftBounds = rangeBounds(node.begin, middle);
      rightBounds = rangeBounds(middle, node.end);
    }

    uint32_t left = allocate(), right = allocate();
    nodes_[left].bounds = leftBounds;
    nodes_[left].begin = node.begin;
    nodes_[left].end = middle;
    nodes_[right].bounds = rightBounds;
    nodes_[right].begin = middle;
    nodes_[right].end = node.end;
    node.leaf = false;
    node.children[0] = left;
    node.children[1] = right;
    if (count >= kParallelSubtrees)
      tbb::parallel_invoke([&] { buildNode(left); }, [&] { buildNode(right); });
    else {
      buildNode(left);
      buildNode(right);
    }
  }

  // simtrax's numbering: a node's two children take the next free pair, then the left
  // subtree is numbered completely before the right one.
  void flatten(uint32_t buildIndex, uint32_t index, uint32_t &nextFree, Bvh &bvh) const {
    const BuildNode &node = nodes_[buildIndex];
    BvhNode &out = bvh.nodes[index];
    out.bounds = node.bounds;
    if (node.leaf) {
      out.count = static_cast<int32_t>(node.end - node.begin);
      out.first = static_cast<uint32_t>(bvh.order.size());
      bvh.order.insert(bvh.order.end(), ids_.begin() + node.begin, ids_.begin() + node.end);
      return;
    }
    uint32_t left = nextFree;
    nextFree += 2;
    out.count = -1;
    out.first = left;
    flatten(node.children[0], left, nextFree, bvh);
    flatten(node.children[1], left + 1, nextFree, bvh);
  }

  std::span<const Aabb> boxes_;
  BvhBuildOptions options_;
  int bins_;
  std::vector<glm::vec3> centres_;
  std::vector<uint32_t> ids_;
  std::vector<BuildNode> nodes_;
  std::atomic<uint32_t> next_{0};
};

} // namespace

Bvh buildBvh(std::span<const Aabb> bounds, const BvhBuildOptions &options) {
  return Builder(bounds, options).build();
}

} // namespace trax::scene
