// Ray-tracing kernels for the code-quality comparison (bench/codegen/compare.py): the
// inner loops of a TRaX ray tracer, written as a C ray tracer would write them.
// Global memory (the scene) is address space 1 with pointers holding 4 x the word
// address, as trax.hpp's loadf() makes them.

#define GLOBAL __attribute__((address_space(1)))
typedef GLOBAL float gfloat;
typedef GLOBAL int gint;

static inline float loadf(int base, int off) {
  return *(gfloat *)((unsigned)(base + off) * 4u);
}
static inline int loadi(int base, int off) {
  return *(gint *)((unsigned)(base + off) * 4u);
}
static inline float fminf_(float a, float b) { return a < b ? a : b; }
static inline float fmaxf_(float a, float b) { return a > b ? a : b; }

typedef struct { float ox, oy, oz, dx, dy, dz, ix, iy, iz; } Ray;

// Slab test against the box stored at word address `box` (min xyz, max xyz).
// Returns the entry distance, or -1 on a miss.
float ray_box(const Ray *r, int box, float tmax) {
  float t0x = (loadf(box, 0) - r->ox) * r->ix;
  float t1x = (loadf(box, 3) - r->ox) * r->ix;
  float t0y = (loadf(box, 1) - r->oy) * r->iy;
  float t1y = (loadf(box, 4) - r->oy) * r->iy;
  float t0z = (loadf(box, 2) - r->oz) * r->iz;
  float t1z = (loadf(box, 5) - r->oz) * r->iz;
  float tnear = fmaxf_(fmaxf_(fminf_(t0x, t1x), fminf_(t0y, t1y)), fminf_(t0z, t1z));
  float tfar = fminf_(fminf_(fmaxf_(t0x, t1x), fmaxf_(t0y, t1y)), fmaxf_(t0z, t1z));
  if (tnear > tfar || tfar < 0.0f || tnear > tmax)
    return -1.0f;
  return tnear;
}

// Moller-Trumbore against triangle `tri` (v0, edge1, edge2: 9 words); updates the
// closest hit (t, u, v) and returns 1 when this triangle is closer.
int ray_triangle(const Ray *r, int tri, float *t, float *u, float *v) {
  float v0x = loadf(tri, 0), v0y = loadf(tri, 1), v0z = loadf(tri, 2);
  float e1x = loadf(tri, 3), e1y = loadf(tri, 4), e1z = loadf(tri, 5);
  float e2x = loadf(tri, 6), e2y = loadf(tri, 7), e2z = loadf(tri, 8);
  float px = r->dy * e2z - r->dz * e2y;
  float py = r->dz * e2x - r->dx * e2z;
  float pz = r->dx * e2y - r->dy * e2x;
  float det = e1x * px + e1y * py + e1z * pz;
  if (det > -1e-7f && det < 1e-7f)
    return 0;
  float inv = 1.0f / det;
  float sx = r->ox - v0x, sy = r->oy - v0y, sz = r->oz - v0z;
  float bu = (sx * px + sy * py + sz * pz) * inv;
  if (bu < 0.0f || bu > 1.0f)
    return 0;
  float qx = sy * e1z - sz * e1y;
  float qy = sz * e1x - sx * e1z;
  float qz = sx * e1y - sy * e1x;
  float bv = (r->dx * qx + r->dy * qy + r->dz * qz) * inv;
  if (bv < 0.0f || bu + bv > 1.0f)
    return 0;
  float tt = (e2x * qx + e2y * qy + e2z * qz) * inv;
  if (tt < 1e-4f || tt >= *t)
    return 0;
  *t = tt;
  *u = bu;
  *v = bv;
  return 1;
}

// Closest hit over `count` triangles from word address `first` (the loop a leaf of the
// BVH runs); returns the index of the closest triangle or -1.
int closest_triangle(const Ray *r, int first, int count, float *t) {
  int best = -1;
  float u, v;
  for (int i = 0; i < count; ++i)
    if (ray_triangle(r, first + 11 * i, t, &u, &v))
      best = i;
  return best;
}

// BVH traversal with a local stack: nodes are 8 words (box, then child/leaf info).
int traverse(const Ray *r, int root, float *t) {
  int stack[32];
  int sp = 0, best = -1;
  stack[sp++] = root;
  while (sp > 0) {
    int node = stack[--sp];
    if (ray_box(r, node, *t) < 0.0f)
      continue;
    int info = loadi(node, 6), count = loadi(node, 7);
    if (count > 0) {
      int hit = closest_triangle(r, info, count, t);
      if (hit >= 0)
        best = info + 11 * hit;
    } else {
      stack[sp++] = info;
      stack[sp++] = info + 8;
    }
  }
  return best;
}

// The mandelbrot sample's pixel loop.
int mandelbrot(float cr, float ci, int limit) {
  float zr = 0.0f, zi = 0.0f;
  int n = 0;
  while (n < limit && zr * zr + zi * zi < 4.0f) {
    float t = zr * zr - zi * zi + cr;
    zi = 2.0f * zr * zi + ci;
    zr = t;
    ++n;
  }
  return n;
}

// Shading: Lambert with a shadow-ray test result, writing the frame buffer.
void shade(int fb, int pixel, float nx, float ny, float nz, float lx, float ly,
           float lz, int lit, int matl) {
  float d = nx * lx + ny * ly + nz * lz;
  if (d < 0.0f || !lit)
    d = 0.0f;
  float ar = loadf(matl, 0), ag = loadf(matl, 1), ab = loadf(matl, 2);
  float kr = loadf(matl, 3), kg = loadf(matl, 4), kb = loadf(matl, 5);
  *(gfloat *)((unsigned)(fb + 3 * pixel) * 4u) = ar + kr * d;
  *(gfloat *)((unsigned)(fb + 3 * pixel + 1) * 4u) = ag + kg * d;
  *(gfloat *)((unsigned)(fb + 3 * pixel + 2) * 4u) = ab + kb * d;
}
