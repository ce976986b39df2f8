#include "RayCastProgram.h"

#include "trax/slots.h"

namespace trax::timing::bench {

using isa::Op;
using sim::ProgramBuilder;

namespace {

// Registers (no calling convention is needed beyond ra and sp: one leaf
// subroutine).
constexpr unsigned RA = 1, SP = 2, ZERO = 0;
constexpr unsigned Pixel = 4, X = 5, Y = 6;
constexpr unsigned T0 = 12;                   // t0..t23 = 12..35: temporaries
constexpr unsigned O0 = 36, O1 = 37, O2 = 38; // ray origin
constexpr unsigned StackBase = 39;
constexpr unsigned D0 = 40, D1 = 41, D2 = 42; // ray direction
constexpr unsigned I0 = 43, I1 = 44, I2 = 45; // 1 / direction
constexpr unsigned TBest = 46, Hit = 47, Stack = 48, Node = 49;
constexpr unsigned Width = 50, Pixels = 51, Fb = 52, Scene = 53, Mats = 54;
constexpr unsigned InvW = 55, InvH = 56, Half = 57, Big = 58, Eps = 59,
                   One = 60, Cam = 61;
constexpr unsigned Light = 62, Shade = 63;

unsigned t(unsigned k) { return T0 + k; }

// Closest hit of the ray (O, D) with t in (Eps, TBest): TBest and Hit (the
// triangle's word address, 0 for none). Clobbers t0..t23, I0..I2, Stack, Node.
void emitTraverse(ProgramBuilder &p, ProgramBuilder::Label entry) {
  p.bind(entry);
  p.mv(Hit, ZERO);
  p.r(Op::FRCP, I0, D0);
  p.r(Op::FRCP, I1, D1);
  p.r(Op::FRCP, I2, D2);
  p.mv(Stack, StackBase);
  p.mv(Node, ZERO);
  auto visit = p.newLabel(), pop = p.newLabel(), done = p.newLabel(),
       leaf = p.newLabel();
  p.bind(visit);
  // Node address = Scene + 8 * Node.
  p.i(Op::SLLI, t(0), Node, 3);
  p.r(Op::ADD, t(0), t(0), Scene);
  for (unsigned a = 0; a < 3; ++a) {
    const unsigned o = O0 + a, inv = I0 + a;
    p.i(Op::LDG, t(1), t(0), static_cast<int32_t>(a));     // min
    p.i(Op::LDG, t(2), t(0), static_cast<int32_t>(a + 3)); // max
    p.r(Op::FSUB, t(1), t(1), o);
    p.r(Op::FSUB, t(2), t(2), o);
    p.r(Op::FMUL, t(1), t(1), inv);
    p.r(Op::FMUL, t(2), t(2), inv);
    p.r(Op::FMIN, t(3 + 2 * a), t(1), t(2)); // near of this slab
    p.r(Op::FMAX, t(4 + 2 * a), t(1), t(2)); // far
  }
  p.r(Op::FMAX, t(9), t(3), t(5));
  p.r(Op::FMAX, t(9), t(9), t(7));
  p.r(Op::FMAX, t(9), t(9), ZERO); // entry, not behind the origin (0.0f is r0)
  p.r(Op::FMIN, t(10), t(4), t(6));
  p.r(Op::FMIN, t(10), t(10), t(8));
  p.r(Op::FMIN, t(10), t(10), TBest);
  p.r(Op::FLT, t(11), t(10), t(9));
  p.branch(Op::BNE, t(11), ZERO, pop); // missed the box
  p.i(Op::LDG, t(12), t(0), 6);        // num_children
  p.i(Op::LDG, t(13), t(0), 7);        // start_child
  p.branch(Op::BGE, t(12), ZERO, leaf);
  // Interior: visit the left child now, the right one later.
  p.i(Op::ADDI, t(14), t(13), 1);
  p.store(Op::SW, t(14), Stack, 0);
  p.i(Op::ADDI, Stack, Stack, 4);
  p.mv(Node, t(13));
  p.jal(ZERO, visit);

  p.bind(leaf); // t12 triangles from word address t13
  auto triangle = p.newLabel(), nextTriangle = p.newLabel();
  p.bind(triangle);
  for (unsigned k = 0; k < 9; ++k)
    p.i(Op::LDG, t(k), t(13), static_cast<int32_t>(k)); // p0 p1 p2
  // e1 = p1 - p0 (t3..t5), e2 = p2 - p0 (t6..t8)
  for (unsigned a = 0; a < 3; ++a) {
    p.r(Op::FSUB, t(3 + a), t(3 + a), t(a));
    p.r(Op::FSUB, t(6 + a), t(6 + a), t(a));
  }
  // pvec = D x e2 (t9..t11)
  auto cross = [&](unsigned r, unsigned a0, unsigned a1, unsigned a2,
                   unsigned b0, unsigned b1, unsigned b2, unsigned tmp) {
    p.r(Op::FMUL, r, a1, b2);
    p.r(Op::FMUL, tmp, a2, b1);
    p.r(Op::FSUB, r, r, tmp);
    p.r(Op::FMUL, r + 1, a2, b0);
    p.r(Op::FMUL, tmp, a0, b2);
    p.r(Op::FSUB, r + 1, r + 1, tmp);
    p.r(Op::FMUL, r + 2, a0, b1);
    p.r(Op::FMUL, tmp, a1, b0);
    p.r(Op::FSUB, r + 2, r + 2, tmp);
  };
  auto dot = [&](unsigned r, unsigned a, unsigned b, unsigned tmp) {
    p.r(Op::FMUL, r, a, b);
    p.r(Op::FMUL, tmp, a + 1, b + 1);
    p.r(Op::FADD, r, r, tmp);
    p.r(Op::FMUL, tmp, a + 2, b + 2);
    p.r(Op::FADD, r, r, tmp);
  };
  cross(t(9), D0, D1, D2, t(6), t(7), t(8), t(15));
  dot(t(16), t(3), t(9), t(15)); // det
  p.r(Op::FABS, t(15), t(16));
  p.r(Op::FLT, t(15), t(15), Eps);
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  p.r(Op::FRCP, t(16), t(16)); // 1 / det
  // tvec = O - p0 (t0..t2)
  p.r(Op::FSUB, t(0), O0, t(0));
  p.r(Op::FSUB, t(1), O1, t(1));
  p.r(Op::FSUB, t(2), O2, t(2));
  dot(t(17), t(0), t(9), t(15)); // u
  p.r(Op::FMUL, t(17), t(17), t(16));
  p.r(Op::FLT, t(15), t(17), ZERO);
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  p.r(Op::FLT, t(15), One, t(17));
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  cross(t(9), t(0), t(1), t(2), t(3), t(4), t(5),
        t(15));                // qvec = tvec x e1 (t9..t11)
  dot(t(18), D0, t(9), t(15)); // v
  p.r(Op::FMUL, t(18), t(18), t(16));
  p.r(Op::FLT, t(15), t(18), ZERO);
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  p.r(Op::FADD, t(19), t(17), t(18));
  p.r(Op::FLT, t(15), One, t(19));
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  dot(t(20), t(6), t(9), t(15)); // t
  p.r(Op::FMUL, t(20), t(20), t(16));
  p.r(Op::FLE, t(15), t(20), Eps);
  p.branch(Op::BNE, t(15), ZERO, nextTriangle);
  p.r(Op::FLT, t(15), t(20), TBest);
  p.branch(Op::BEQ, t(15), ZERO, nextTriangle);
  p.mv(TBest, t(20));
  p.mv(Hit, t(13));
  p.bind(nextTriangle);
  p.i(Op::ADDI, t(13), t(13), 11);
  p.i(Op::ADDI, t(12), t(12), -1);
  p.branch(Op::BNE, t(12), ZERO, triangle);

  p.bind(pop);
  p.branch(Op::BEQ, Stack, StackBase, done);
  p.i(Op::ADDI, Stack, Stack, -4);
  p.i(Op::LW, Node, Stack, 0);
  p.jal(ZERO, visit);
  p.bind(done);
  p.i(Op::JALR, ZERO, RA, 0);
}

} // namespace

ProgramBuilder rayCastProgram() {
  ProgramBuilder p;
  auto traverse = p.newLabel(), next = p.newLabel(), finish = p.newLabel();
  auto start = p.newLabel();
  p.setEntry(start);
  emitTraverse(p, traverse);

  p.bind(start);
  p.i(Op::ADDI, StackBase, SP, -1024);
  p.i(Op::LDG, Width, ZERO, TRAX_XRES);
  p.i(Op::LDG, t(0), ZERO, TRAX_YRES);
  p.r(Op::MUL, Pixels, Width, t(0));
  p.i(Op::LDG, Fb, ZERO, TRAX_START_FB);
  p.i(Op::LDG, Scene, ZERO, TRAX_START_SCENE);
  p.i(Op::LDG, Mats, ZERO, TRAX_START_MATLS);
  p.i(Op::LDG, Cam, ZERO, TRAX_START_CAMERA);
  p.i(Op::LDG, Light, ZERO, TRAX_START_LIGHT);
  p.i(Op::LDG, InvW, ZERO, TRAX_INV_XRES);
  p.i(Op::LDG, InvH, ZERO, TRAX_INV_YRES);
  p.lf(Half, 0.5f);
  p.lf(Big, 1e30f);
  p.lf(Eps, 1e-4f);
  p.lf(One, 1.0f);

  p.bind(next);
  p.r(Op::GINC, Pixel, ZERO);
  p.branch(Op::BGE, Pixel, Pixels, finish);
  p.r(Op::REMU, X, Pixel, Width);
  p.r(Op::DIVU, Y, Pixel, Width);
  p.r(Op::FCVT_S_WU, t(0), X);
  p.r(Op::FCVT_S_WU, t(1), Y);
  p.r(Op::FADD, t(0), t(0), Half);
  p.r(Op::FADD, t(1), t(1), Half);
  p.r(Op::FMUL, t(0), t(0), InvW);
  p.r(Op::FMUL, t(1), t(1), InvH);
  // D = corner + fx across + fy up - eye; O = eye.
  for (unsigned a = 0; a < 3; ++a) {
    const int32_t k = static_cast<int32_t>(a);
    p.i(Op::LDG, O0 + a, Cam, k);
    p.i(Op::LDG, t(2), Cam, 3 + k);
    p.i(Op::LDG, t(3), Cam, 6 + k);
    p.i(Op::LDG, t(4), Cam, 9 + k);
    p.r(Op::FMUL, t(3), t(3), t(0));
    p.r(Op::FMUL, t(4), t(4), t(1));
    p.r(Op::FADD, t(2), t(2), t(3));
    p.r(Op::FADD, t(2), t(2), t(4));
    p.r(Op::FSUB, D0 + a, t(2), O0 + a);
  }
  p.mv(TBest, Big);
  p.jal(RA, traverse);
  auto store = p.newLabel();
  p.mv(Shade, ZERO); // black where nothing is hit
  p.mv(t(21), ZERO);
  p.mv(t(22), ZERO);
  p.mv(t(23), ZERO);
  p.branch(Op::BEQ, Hit, ZERO, store);
  // Material Kd of the hit triangle (word 10: material id; Kd at words 4..6 of
  // 25).
  p.i(Op::LDG, t(0), Hit, 10);
  p.li(t(1), 25);
  p.r(Op::MUL, t(0), t(0), t(1));
  p.r(Op::ADD, t(0), t(0), Mats);
  p.i(Op::LDG, t(21), t(0), 4);
  p.i(Op::LDG, t(22), t(0), 5);
  p.i(Op::LDG, t(23), t(0), 6);
  p.store(Op::SW, t(21), StackBase, -16); // kept over the shadow ray
  p.store(Op::SW, t(22), StackBase, -12);
  p.store(Op::SW, t(23), StackBase, -8);
  // Shadow ray from the hit point to the light: O += t D, D = light - O, t in
  // (eps, 1).
  for (unsigned a = 0; a < 3; ++a) {
    p.r(Op::FMUL, t(0), D0 + a, TBest);
    p.r(Op::FADD, O0 + a, O0 + a, t(0));
    p.i(Op::LDG, t(1), Light, static_cast<int32_t>(a));
    p.r(Op::FSUB, D0 + a, t(1), O0 + a);
  }
  p.mv(TBest, One);
  p.jal(RA, traverse);
  p.i(Op::LW, t(21), StackBase, -16);
  p.i(Op::LW, t(22), StackBase, -12);
  p.i(Op::LW, t(23), StackBase, -8);
  p.lf(Shade, 0.25f);
  auto lit = p.newLabel();
  p.branch(Op::BEQ, Hit, ZERO, lit);
  p.r(Op::FMUL, t(21), t(21), Shade);
  p.r(Op::FMUL, t(22), t(22), Shade);
  p.r(Op::FMUL, t(23), t(23), Shade);
  p.bind(lit);
  p.bind(store);
  p.li(t(0), 3);
  p.r(Op::MUL, t(0), Pixel, t(0));
  p.r(Op::ADD, t(0), t(0), Fb);
  p.store(Op::STG, t(21), t(0), 0);
  p.store(Op::STG, t(22), t(0), 1);
  p.store(Op::STG, t(23), t(0), 2);
  p.jal(ZERO, next);
  p.bind(finish);
  p.halt();
  return p;
}

} // namespace trax::timing::bench
