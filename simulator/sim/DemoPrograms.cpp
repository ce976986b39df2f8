#include "trax/sim/DemoPrograms.h"

#include "trax/slots.h"

#include <bit>
#include <cmath>

namespace trax::sim {

using isa::Op;
using namespace reg;

ProgramBuilder mandelbrotProgram(uint32_t maxIterations) {
  ProgramBuilder b;
  const unsigned W = s(0), H = s(1), FB = s(2), N = s(3), IW = s(4), IH = s(5),
                 SX = s(6), OX = s(7), SY = s(8), OY = s(9), FOUR = s(10),
                 MAXI = s(11), TWO = s(12), INVMAX = s(13);
  b.i(Op::LDG, W, zero, TRAX_XRES);
  b.i(Op::LDG, H, zero, TRAX_YRES);
  b.i(Op::LDG, FB, zero, TRAX_START_FB);
  b.r(Op::MUL, N, W, H);
  b.i(Op::LDG, IW, zero, TRAX_INV_XRES);
  b.i(Op::LDG, IH, zero, TRAX_INV_YRES);
  b.lf(SX, 3.0f);
  b.lf(OX, -2.0f);
  b.lf(SY, 2.4f);
  b.lf(OY, -1.2f);
  b.lf(FOUR, 4.0f);
  b.li(MAXI, maxIterations);
  b.lf(TWO, 2.0f);
  b.lf(INVMAX, 1.0f / static_cast<float>(maxIterations));
  auto pixel = b.newLabel(), iterate = b.newLabel(), escaped = b.newLabel(),
       done = b.newLabel();
  b.bind(pixel);
  b.r(Op::GINC, t(0), zero);
  b.branch(Op::BGE, t(0), N, done);
  b.r(Op::DIVU, t(1), t(0), W); // y
  b.r(Op::REMU, t(2), t(0), W); // x
  b.r(Op::FCVT_S_W, t(3), t(2));
  b.r(Op::FCVT_S_W, t(4), t(1));
  b.r(Op::FMUL, t(3), t(3), IW);
  b.r(Op::FMUL, t(4), t(4), IH);
  b.r(Op::FMUL, t(3), t(3), SX);
  b.r(Op::FADD, t(3), t(3), OX); // cx
  b.r(Op::FMUL, t(4), t(4), SY);
  b.r(Op::FADD, t(4), t(4), OY); // cy
  b.mv(t(5), zero);              // zr
  b.mv(t(6), zero);              // zi
  b.mv(t(7), zero);              // n
  b.bind(iterate);
  b.r(Op::FMUL, t(8), t(5), t(5));
  b.r(Op::FMUL, t(9), t(6), t(6));
  b.r(Op::FADD, t(10), t(8), t(9));
  b.r(Op::FLT, t(11), FOUR, t(10));
  b.branch(Op::BNE, t(11), zero, escaped);
  b.r(Op::FMUL, t(12), t(5), t(6));
  b.r(Op::FSUB, t(13), t(8), t(9));
  b.r(Op::FADD, t(5), t(13), t(3));
  b.r(Op::FMUL, t(12), t(12), TWO);
  b.r(Op::FADD, t(6), t(12), t(4));
  b.i(Op::ADDI, t(7), t(7), 1);
  b.branch(Op::BLT, t(7), MAXI, iterate);
  b.bind(escaped);
  b.r(Op::FCVT_S_W, t(14), t(7));
  b.r(Op::FMUL, t(14), t(14), INVMAX);
  b.i(Op::SLLI, t(15), t(0), 1);
  b.r(Op::ADD, t(15), t(15), t(0));
  b.r(Op::ADD, t(15), t(15), FB);
  b.store(Op::STG, t(14), t(15), 0);
  b.r(Op::FMUL, t(16), t(14), t(14));
  b.store(Op::STG, t(16), t(15), 1);
  b.r(Op::FSQRT, t(17), t(14));
  b.store(Op::STG, t(17), t(15), 2);
  b.jal(zero, pixel);
  b.bind(done);
  b.halt();
  return b;
}

NativeMandelbrot mandelbrotNative(uint32_t width, uint32_t height,
                                  uint32_t maxIterations, uint32_t threads) {
  NativeMandelbrot r;
  r.rgb.assign(size_t(width) * height * 3, 0.0f);
  const float iw = 1.0f / static_cast<float>(width),
              ih = 1.0f / static_cast<float>(height);
  const float invMax = 1.0f / static_cast<float>(maxIterations);
  auto li = [](float f) {
    return ProgramBuilder::liLength(std::bit_cast<uint32_t>(f));
  };
  // Per thread: the set-up (6 words, then the constants), and the final ginc,
  // bge, halt.
  uint64_t setup = 6 + li(3.0f) + li(-2.0f) + li(2.4f) + li(-1.2f) + li(4.0f) +
                   ProgramBuilder::liLength(maxIterations) + li(2.0f) +
                   li(1.0f / static_cast<float>(maxIterations));
  uint64_t count = threads * (setup + 3);
  const uint32_t n = width * height;
  for (uint32_t p = 0; p < n; ++p) {
    uint32_t x = p % width, y = p / width;
    // volatile-free but in the same order as the simulated program
    float cx = static_cast<float>(static_cast<int32_t>(x)) * iw * 3.0f + -2.0f;
    float cy = static_cast<float>(static_cast<int32_t>(y)) * ih * 2.4f + -1.2f;
    float zr = 0, zi = 0;
    uint32_t k = 0;
    uint64_t ins = 15;
    for (;;) {
      float zr2 = zr * zr, zi2 = zi * zi;
      ins += 5;
      if (4.0f < zr2 + zi2)
        break;
      float t = zr * zi;
      zr = (zr2 - zi2) + cx;
      zi = t * 2.0f + cy;
      ++k;
      ins += 7;
      if (!(static_cast<int32_t>(k) < static_cast<int32_t>(maxIterations)))
        break;
    }
    float v = static_cast<float>(static_cast<int32_t>(k)) * invMax;
    float *o = &r.rgb[size_t(p) * 3];
    o[0] = v;
    o[1] = v * v;
    o[2] = std::sqrt(v);
    count += ins + 11;
  }
  r.simulatedInstructions = count;
  return r;
}

} // namespace trax::sim
