// A simtrax course assignment in the C style those courses used: typedef'd structs,
// plain functions taking structs by value and pointer, #define constants, the C headers
// (<stdio.h>, <math.h>, <stdlib.h>), printf, sqrt/sqrtf/fabs on floats, simtrax's global
// min/max on ints and floats, srand/rand for a random scene, the header helpers
// (GetXRes, GetFrameBuffer, ...) and storef into the frame buffer, pixels taken with
// atomicinc. It must render the same bytes and print the same text on trax-sim as with
// --host.
// RUN: trax-cc %s -o %t.trax
// RUN: trax-sim %t.trax -q --tms 2 --tps 4 --width 32 --height 24 -o %t.sim.ppm > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 2 --tps 4 --width 32 --height 24 -o %t.host.ppm > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// RUN: cmp %t.sim.ppm %t.host.ppm
// RUN: %python %S/Inputs/student_image_stats.py %t.sim.ppm 16,1 16,22 10,8 15,9 \
// RUN:   | FileCheck %s --check-prefix=IMAGE
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define NUM_SPHERES 5
#define EPSILON 0.001f
#define AMBIENT 0.15f

typedef struct {
  float x, y, z;
} Vec3;

typedef struct {
  Vec3 origin;
  Vec3 dir;
} Ray;

typedef struct {
  Vec3 center;
  float radius;
  Vec3 color;
} SphereT;

Vec3 vec3(float x, float y, float z) {
  Vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}
Vec3 add(Vec3 a, Vec3 b) { return vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
Vec3 sub(Vec3 a, Vec3 b) { return vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
Vec3 scale(Vec3 a, float s) { return vec3(a.x * s, a.y * s, a.z * s); }
Vec3 mul(Vec3 a, Vec3 b) { return vec3(a.x * b.x, a.y * b.y, a.z * b.z); }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float length(Vec3 a) { return sqrt(dot(a, a)); }
Vec3 normalize(Vec3 a) { return scale(a, 1.0f / sqrtf(dot(a, a))); }

float randf() { return (float)rand() / RAND_MAX; }

// Returns 1 and the distance in *t if the ray hits the sphere.
int hit_sphere(const SphereT *s, Ray r, float *t) {
  Vec3 oc = sub(r.origin, s->center);
  float b = dot(oc, r.dir);
  float c = dot(oc, oc) - s->radius * s->radius;
  float disc = b * b - c;
  if (disc < 0)
    return 0;
  float root = sqrt(disc);
  float t0 = -b - root;
  if (t0 < EPSILON)
    t0 = -b + root;
  if (t0 < EPSILON)
    return 0;
  *t = t0;
  return 1;
}

int closest_hit(SphereT spheres[], int n, Ray r, float *t) {
  int hit = -1;
  float best = FLOAT_MAX;
  for (int i = 0; i < n; i++) {
    float ti;
    if (hit_sphere(&spheres[i], r, &ti) && ti < best) {
      best = ti;
      hit = i;
    }
  }
  *t = best;
  return hit;
}

Vec3 shade(SphereT spheres[], int n, Ray r, Vec3 light) {
  float t;
  int id = closest_hit(spheres, n, r, &t);
  if (id < 0)
    return vec3(0.1f, 0.1f, 0.3f + 0.5f * fabs(r.dir.y));
  Vec3 p = add(r.origin, scale(r.dir, t));
  Vec3 normal = scale(sub(p, spheres[id].center), 1.0f / spheres[id].radius);
  Vec3 to_light = sub(light, p);
  float dist = length(to_light);
  Vec3 l = scale(to_light, 1.0f / dist);
  float ndotl = max(dot(normal, l), 0.0f);
  Ray shadow;
  shadow.origin = p;
  shadow.dir = l;
  float ts;
  if (closest_hit(spheres, n, shadow, &ts) >= 0 && ts < dist)
    ndotl = 0;
  return scale(spheres[id].color, AMBIENT + (1 - AMBIENT) * ndotl);
}

void trax_main() {
  int xres = GetXRes();
  int yres = GetYRes();
  int fb = GetFrameBuffer();
  SphereT spheres[NUM_SPHERES];

  // Every thread seeds alike, so every thread builds the same scene.
  srand(2024);
  spheres[0].center = vec3(0, -100.5f, -1);
  spheres[0].radius = 100;
  spheres[0].color = vec3(0.8f, 0.8f, 0.8f);
  for (int i = 1; i < NUM_SPHERES; i++) {
    spheres[i].center =
        vec3((rand() % 100) / 25.0f - 2.0f, randf() * 0.5f, -2.0f - randf());
    spheres[i].radius = 0.25f + randf() * 0.3f;
    spheres[i].color = vec3(randf(), randf(), randf());
  }
  Vec3 light = vec3(-2, 4, 2);

  if (GetThreadID() == 0 && GetCoreID() == 0) {
    printf("scene: %d spheres, image %dx%d\n", NUM_SPHERES, xres, yres);
    // CHECK: scene: 5 spheres, image 32x24
    for (int i = 1; i < NUM_SPHERES; i++)
      printf("sphere %d at (%.3f, %.3f, %.3f) r=%.3f\n", i, spheres[i].center.x,
             spheres[i].center.y, spheres[i].center.z, spheres[i].radius);
    // srand(2024) gives the same sequence on every build (a PCG32 in the runtime):
    // CHECK-NEXT: sphere 1 at (-0.240, 0.158, -2.901) r=0.514
    // CHECK-NEXT: sphere 2 at (-1.040, 0.286, -2.078) r=0.367
    // CHECK-NEXT: sphere 3 at (0.280, 0.098, -2.135) r=0.291
    // CHECK-NEXT: sphere 4 at (-1.520, 0.015, -2.287) r=0.371
    printf("min %d max %d fmin %.2f abs %d\n", min(16777217, 16777219),
           max(-4, 7), min(2.5f, 1.25f), abs(-9));
    // CHECK-NEXT: min 16777217 max 7 fmin 1.25 abs 9
  }

  float aspect = (float)xres / yres;
  for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
    int i = pix % xres;
    int j = pix / xres;
    float u = (2.0f * (i + 0.5f) / xres - 1.0f) * aspect;
    float v = 2.0f * (j + 0.5f) / yres - 1.0f;
    Ray r;
    r.origin = vec3(0, 0.3f, 1.5f);
    r.dir = normalize(vec3(u, v - 0.2f, -1.5f));
    Vec3 c = shade(spheres, NUM_SPHERES, r, light);
    storef(min(c.x, 1.0f), fb + pix * 3, 0);
    storef(min(c.y, 1.0f), fb + pix * 3, 1);
    storef(min(c.z, 1.0f), fb + pix * 3, 2);
  }
}
// Sky, the big ground sphere, a pale and a red sphere; shading gives many colours.
// IMAGE: size 32 24
// IMAGE-NEXT: distinct 165
// IMAGE-NEXT: pixel 16 1: 26 26 129
// IMAGE-NEXT: pixel 16 22: 181 181 181
// IMAGE-NEXT: pixel 10 8: 147 160 213
// IMAGE-NEXT: pixel 15 9: 147 24 68
