// GLM and the extensions course code uses (gtc/constants, gtc/matrix_transform, gtc/type_ptr,
// gtx/norm, gtc/random) compile with no flags and compute the same on trax-sim and --host.
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax --tms 1 --tps 2 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 2 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/random.hpp>
#include <glm/gtx/norm.hpp>

#include "trax.hpp"

void trax_main() {
  if (GetThreadID() != 0)
    return;
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  m = glm::rotate(m, glm::pi<float>() / 2, glm::vec3(0, 0, 1));
  glm::mat4 p = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f);
  glm::vec4 v = p * m * glm::vec4(1, 0, 0, 1);
  const float *raw = glm::value_ptr(m);
  printf("%f %f %f\n", v.x, v.y, v.z);
  // CHECK: 1.810660 7.242640 -3.206206
  printf("%f %f %f\n", glm::length2(glm::vec3(1, 2, 2)), raw[12], glm::two_pi<float>());
  // CHECK-NEXT: 9.000000 1.000000 6.283185
  float r = glm::linearRand(0.0f, 1.0f);
  printf("in range %d\n", r >= 0.0f && r <= 1.0f);
  // CHECK-NEXT: in range 1
}
