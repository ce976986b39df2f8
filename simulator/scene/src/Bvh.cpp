#include "trax/scene/Bvh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <glm/common.hpp>
#include <memory>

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
  // Children always follow their parent, so a backward sweep sees children
  // first.
  std::vector<double> cost(nodes.size());
  for (size_t i = nodes.size(); i-- > 0;) {
    const BvhNode &n = nodes[i];
    if (n.isLeaf()) {
      cost[i] = n.count * double(intersectionCost);
      continue;
    }
    double area = n.bounds.area();
    const BvhNode &l = nodes[n.first], &r = nodes[n.first + 1];
    cost[i] =
        traversalCost + (area > 0 ? (l.bounds.area() * cost[n.first] +
                                     r.bounds.area() * cost[n.first + 1]) /
                                        area
                                  : cost[n.first] + cost[n.first + 1]);
  }
  return cost[0];
}

namespace {

constexpr uint32_t kParallelBinning =
    1u << 16; // ranges this large bin in parallel
constexpr uint32_t kParallelSubtrees =
    1u << 12; // and build their children in parallel
constexpr int kMaxBins = 32;

// A box without default member initialisers, so that arrays of them cost
// nothing until used (the builder touches only the bins it needs).
struct RawBox {
  float lo[3], hi[3];
  void reset() {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<float>::max();
      hi[k] = -std::numeric_limits<float>::max();
    }
  }
  void extend(const RawBox &b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  float area() const {
    if (lo[0] > hi[0])
      return 0;
    float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return 2.f * (dx * dy + dx * dz + dy * dz);
  }
  Aabb aabb() const {
    Aabb a;
    a.min = {lo[0], lo[1], lo[2]};
    a.max = {hi[0], hi[1], hi[2]};
    return a;
  }
};

// The builder moves primitives themselves (not indices) so that every pass
// reads memory in order.
struct Prim {
  RawBox box;
  float centre[3];
  uint32_t id;
};

// A node of the tree while it is built; indices are in allocation order, which
// depends on thread timing, so the tree is renumbered depth-first afterwards.
struct BuildNode {
  RawBox bounds;
  uint32_t begin, end; // range of prims
  uint32_t children[2];
  bool leaf;
};

struct Bins {
  RawBox bounds[3][kMaxBins];
  uint32_t counts[3][kMaxBins];
  void reset(int n) {
    for (int axis = 0; axis < 3; ++axis)
      for (int i = 0; i < n; ++i) {
        bounds[axis][i].reset();
        counts[axis][i] = 0;
      }
  }
};

class Builder {
public:
  Builder(std::span<const Aabb> boxes, const BvhBuildOptions &options)
      : options_(options), bins_(std::clamp(options.bins, 2, kMaxBins)),
        prims_(boxes.size()),
        nodes_(std::make_unique_for_overwrite<BuildNode[]>(
            std::max<size_t>(1, 2 * boxes.size()))) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, boxes.size(), 1 << 14),
                      [&](const tbb::blocked_range<size_t> &r) {
                        for (size_t i = r.begin(); i < r.end(); ++i) {
                          Prim &p = prims_[i];
                          for (int k = 0; k < 3; ++k) {
                            p.box.lo[k] = boxes[i].min[k];
                            p.box.hi[k] = boxes[i].max[k];
                            p.centre[k] =
                                (boxes[i].min[k] + boxes[i].max[k]) * 0.5f;
                          }
                          p.id = static_cast<uint32_t>(i);
                        }
                      });
  }

  Bvh build() {
    Bvh bvh;
    if (prims_.empty())
      return bvh;
    uint32_t root = allocate();
    BuildNode &node = nodes_[root];
    node.bounds = rangeBounds(0, static_cast<uint32_t>(prims_.size()));
    node.begin = 0;
    node.end = static_cast<uint32_t>(prims_.size());
    node.leaf = true;
    buildNode(root);
    bvh.nodes.resize(next_.load());
    bvh.order.reserve(prims_.size());
    uint32_t nextFree = 1;
    flatten(root, 0, nextFree, bvh);
    bvh.nodes.resize(nextFree);
    return bvh;
  }

private:
  uint32_t allocate() { return next_.fetch_add(1); }

  RawBox rangeBounds(uint32_t begin, uint32_t end) const {
    auto body = [&](const tbb::blocked_range<uint32_t> &r, RawBox box) {
      for (uint32_t i = r.begin(); i < r.end(); ++i)
        box.extend(prims_[i].box);
      return box;
    };
    RawBox empty;
    empty.reset();
    return tbb::parallel_reduce(
        tbb::blocked_range<uint32_t>(begin, end, 1u << 14), empty, body,
        [](RawBox a, const RawBox &b) {
          a.extend(b);
          return a;
        });
  }

  RawBox centreBounds(uint32_t begin, uint32_t end) const {
    auto body = [&](const tbb::blocked_range<uint32_t> &r, RawBox box) {
      for (uint32_t i = r.begin(); i < r.end(); ++i)
        for (int k = 0; k < 3; ++k) {
          box.lo[k] = std::min(box.lo[k], prims_[i].centre[k]);
          box.hi[k] = std::max(box.hi[k], prims_[i].centre[k]);
        }
      return box;
    };
    RawBox empty;
    empty.reset();
    if (end - begin >= kParallelBinning)
      return tbb::parallel_reduce(
          tbb::blocked_range<uint32_t>(begin, end, 1u << 14), empty, body,
          [](RawBox a, const RawBox &b) {
            a.extend(b);
            return a;
          });
    return body(tbb::blocked_range<uint32_t>(begin, end), empty);
  }

  static int binOf(float c, float lo, float scale, int bins) {
    return std::clamp(static_cast<int>((c - lo) * scale), 0, bins - 1);
  }

  // Min/max and counts are exact, so merging partial bins in any order gives
  // the same bins.
  void fillBins(uint32_t begin, uint32_t end, const RawBox &centres,
                const float scale[3], int nodeBins, Bins &out) const {
    auto body = [&](uint32_t from, uint32_t to, Bins &bins) {
      for (uint32_t i = from; i < to; ++i) {
        const Prim &p = prims_[i];
        for (int axis = 0; axis < 3; ++axis) {
          int b =
              binOf(p.centre[axis], centres.lo[axis], scale[axis], nodeBins);
          bins.bounds[axis][b].extend(p.box);
          ++bins.counts[axis][b];
        }
      }
    };
    out.reset(nodeBins);
    if (end - begin < kParallelBinning) {
      body(begin, end, out);
      return;
    }
    struct Partial {
      const Builder *self;
      const decltype(body) *fill;
      std::unique_ptr<Bins> bins;
      Partial(const Builder *s, const decltype(body) *f)
          : self(s), fill(f), bins(new Bins) {
        bins->reset(s->bins_); // large ranges use every bin
      }
      Partial(Partial &other, tbb::split) : Partial(other.self, other.fill) {}
      void operator()(const tbb::blocked_range<uint32_t> &r) {
        (*fill)(r.begin(), r.end(), *bins);
      }
      void join(const Partial &o) {
        for (int axis = 0; axis < 3; ++axis)
          for (int i = 0; i < self->bins_; ++i) {
            bins->bounds[axis][i].extend(o.bins->bounds[axis][i]);
            bins->counts[axis][i] += o.bins->counts[axis][i];
          }
      }
    } partial(this, &body);
    tbb::parallel_reduce(tbb::blocked_range<uint32_t>(begin, end, 1u << 14),
                         partial);
    out = *partial.bins;
  }

  struct Split {
    int axis = -1, bin = 0, bins = 0;
    float cost = 0;
    RawBox left, right;
  };

  Split findSplit(const BuildNode &node, const RawBox &centres) const {
    // Small nodes need no more bins than primitives (at least 4): most nodes
    // are small, and resetting and sweeping unused bins was most of their cost.
    int nodeBins =
        std::min(bins_, std::max(4, static_cast<int>(node.end - node.begin)));
    float scale[3];
    for (int axis = 0; axis < 3; ++axis) {
      float extent = centres.hi[axis] - centres.lo[axis];
      scale[axis] = extent > 0 ? nodeBins / extent : 0.f;
    }
    Bins bins;
    fillBins(node.begin, node.end, centres, scale, nodeBins, bins);
    Split best;
    float area = node.bounds.area();
    for (int axis = 0; axis < 3; ++axis) {
      if (!(centres.hi[axis] - centres.lo[axis] > 0))
        continue;
      float rightArea[kMaxBins];
      uint32_t rightCount[kMaxBins];
      RawBox rightBox[kMaxBins];
      RawBox box;
      box.reset();
      uint32_t count = 0;
      for (int i = nodeBins - 1; i > 0; --i) {
        box.extend(bins.bounds[axis][i]);
        count += bins.counts[axis][i];
        rightBox[i] = box;
        rightArea[i] = box.area();
        rightCount[i] = count;
      }
      box.reset();
      count = 0;
      for (int i = 1; i < nodeBins; ++i) { // split between bins i-1 and i
        box.extend(bins.bounds[axis][i - 1]);
        count += bins.counts[axis][i - 1];
        if (count == 0 || rightCount[i] == 0)
          continue;
        float cost = options_.traversalCost +
                     options_.intersectionCost *
                         (count * box.area() + rightCount[i] * rightArea[i]) /
                         (area > 0 ? area : 1.f);
        if (best.axis < 0 || cost < best.cost)
          best = {axis, i, nodeBins, cost, box, rightBox[i]};
      }
    }
    return best;
  }

  void buildNode(uint32_t index) {
    BuildNode &node = nodes_[index];
    uint32_t count = node.end - node.begin;
    if (count <= 1)
      return;
    RawBox centres = centreBounds(node.begin, node.end);
    Split split = findSplit(node, centres);
    bool worthIt =
        split.axis >= 0 && split.cost < count * options_.intersectionCost;
    if (!worthIt && count <= static_cast<uint32_t>(options_.maxLeafSize))
      return;

    uint32_t middle;
    RawBox leftBounds, rightBounds;
    if (split.axis >= 0) {
      int axis = split.axis, bin = split.bin, bins = split.bins;
      float lo = centres.lo[axis];
      float scale = bins / (centres.hi[axis] - centres.lo[axis]);
      middle = static_cast<uint32_t>(
          std::partition(prims_.begin() + node.begin, prims_.begin() + node.end,
                         [&](const Prim &p) {
                           return binOf(p.centre[axis], lo, scale, bins) < bin;
                         }) -
          prims_.begin());
      leftBounds = split.left;
      rightBounds = split.right;
    } else {
      // All centres coincide: split the range in half, in a fixed order.
      middle = node.begin + count / 2;
      std::sort(prims_.begin() + node.begin, prims_.begin() + node.end,
                [](const Prim &a, const Prim &b) { return a.id < b.id; });
      leftBounds = rangeBounds(node.begin, middle);
      rightBounds = rangeBounds(middle, node.end);
    }

    uint32_t left = allocate(), right = allocate();
    nodes_[left] = {leftBounds, node.begin, middle, {0, 0}, true};
    nodes_[right] = {rightBounds, middle, node.end, {0, 0}, true};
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

  // simtrax's numbering: a node's two children take the next free pair, then
  // the left subtree is numbered completely before the right one.
  void flatten(uint32_t buildIndex, uint32_t index, uint32_t &nextFree,
               Bvh &bvh) const {
    const BuildNode &node = nodes_[buildIndex];
    BvhNode &out = bvh.nodes[index];
    out.bounds = node.bounds.aabb();
    if (node.leaf) {
      out.count = static_cast<int32_t>(node.end - node.begin);
      out.first = static_cast<uint32_t>(bvh.order.size());
      for (uint32_t i = node.begin; i < node.end; ++i)
        bvh.order.push_back(prims_[i].id);
      return;
    }
    uint32_t left = nextFree;
    nextFree += 2;
    out.count = -1;
    out.first = left;
    flatten(node.children[0], left, nextFree, bvh);
    flatten(node.children[1], left + 1, nextFree, bvh);
  }

  BvhBuildOptions options_;
  int bins_;
  std::vector<Prim> prims_;
  std::unique_ptr<BuildNode[]> nodes_;
  std::atomic<uint32_t> next_{0};
};

} // namespace

Bvh buildBvh(std::span<const Aabb> bounds, const BvhBuildOptions &options) {
  return Builder(bounds, options).build();
}

} // namespace trax::scene
