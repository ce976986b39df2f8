// Every simulated FP instruction is bit-exact IEEE binary32 with round to
// nearest even (docs/isa.md "Floating point"), run through the simulator's
// whole execution path: one program per instruction (ProgramBuilder -> ELF ->
// loader -> decoder -> interpreter) loops over 10^6 operand triples in global
// memory. The references are written independently of simulator/sim/FloatOps:
// + - * / sqrt and reciprocal in double rounded once to float (double has
// more than 2 x 24 + 2 bits, so that is correctly rounded), 1/sqrt checked
// exactly with integer arithmetic, the fused multiply-adds from an exact
// double product and an exact two-sum, conversions through double, and the
// NaN, minNum/maxNum and sign rules as isa.md states them. The approximate
// instructions (frcpa frsqrta fdiva) get their special operands checked
// exactly and their error against the correctly rounded result as an ulp
// histogram (docs/accuracy.md "Floating point exactness"; with
// TRAX_ULP_HISTOGRAM_CSV=file the histograms are also written as CSV for
// scripts/ulp_histogram.py). TRAX_STRESS_SCALE scales the input counts.
#include "../stress/StressScale.h"
#include "TestUtil.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;

constexpr uint32_t CanonicalNaNBits = 0x7fc00000u;
constexpr uint32_t SignBit = 0x80000000u;

float asF(uint32_t b) { return std::bit_cast<float>(b); }
uint32_t bitsOf(float f) { return std::bit_cast<uint32_t>(f); }
bool isNaN(uint32_t b) { return (b & 0x7fffffffu) > 0x7f800000u; }
// A result as isa.md wants it: every NaN is the canonical one.
uint32_t resultOfDouble(double d) {
  return d != d ? CanonicalNaNBits : bitsOf(static_cast<float>(d));
}

std::set<Op> &checked() {
  static std::set<Op> s;
  return s;
}

struct Operands {
  uint32_t a = 0, b = 0, c = 0;
};

// Runs `op` once per operand triple on a one-thread chip; the results in order.
std::vector<uint32_t> simulate(Op op, const std::vector<Operands> &inputs) {
  checked().insert(op);
  const uint32_t count = static_cast<uint32_t>(inputs.size());
  MemoryImage image;
  addFrameBuffer(image, 1, 1, 1);
  uint32_t in = image.allocate("operands", 3 * count);
  uint32_t out = image.allocate("results", count);
  for (uint32_t k = 0; k < count; ++k) {
    image.set(in + 3 * k, inputs[k].a);
    image.set(in + 3 * k + 1, inputs[k].b);
    image.set(in + 3 * k + 2, inputs[k].c);
  }
  ChipConfig chip = test::smallChip();
  chip.globalWords = image.size() + 1024;
  chip.fma = isa::info(op).feature != isa::Feature{};
  finishImage(image, chip.globalWords);

  ProgramBuilder p;
  p.li(s(0), in);
  p.li(s(1), out);
  p.li(s(2), count);
  auto loop = p.newLabel();
  p.bind(loop);
  p.i(Op::LDG, a0, s(0), 0);
  p.i(Op::LDG, a1, s(0), 1);
  p.i(Op::LDG, a2, s(0), 2);
  const isa::InsnInfo &info = isa::info(op);
  if (info.format == isa::Format::R4)
    p.r4(op, a3, a0, a1, a2);
  else if (info.fields & isa::FieldRs2)
    p.r(op, a3, a0, a1);
  else
    p.r(op, a3, a0);
  p.store(Op::STG, a3, s(1), 0);
  p.i(Op::ADDI, s(0), s(0), 3);
  p.i(Op::ADDI, s(1), s(1), 1);
  p.i(Op::ADDI, s(2), s(2), -1);
  p.branch(Op::BNE, s(2), zero, loop);
  p.halt();
  Program program = p.program("fp-exactness.elf");
  Machine machine(program, chip, image);
  RunResult run = machine.run([](std::string_view) {});
  EXPECT_FALSE(run.fault) << run.fault->message;
  std::vector<uint32_t> results(count);
  for (uint32_t k = 0; k < count; ++k)
    results[k] = machine.readGlobal(out + k);
  return results;
}

// --- inputs: random bit patterns and the IEEE edge classes ---

class Inputs {
public:
  explicit Inputs(unsigned seed) : rng_(seed) {}

  uint32_t bits() { return static_cast<uint32_t>(rng_()); }
  uint32_t below(uint32_t n) { return bits() % n; }
  uint32_t sign() { return bits() & SignBit; }

  // One of the edge classes, with a random sign.
  uint32_t edge() {
    uint32_t mantissa = bits() & 0x7fffffu;
    switch (below(16)) {
    case 0:
      return sign(); // +-0
    case 1:
      return sign() | (mantissa ? mantissa : 1); // denormal
    case 2:
      return sign() | 1u; // smallest denormal
    case 3:
      return sign() | 0x7fffffu; // largest denormal
    case 4:
      return sign() | 0x00800000u; // smallest normal
    case 5:
      return sign() | 0x7f7fffffu; // largest finite
    case 6:
      return sign() | (253u + below(2)) << 23 | mantissa; // near overflow
    case 7:
      return sign() | (1u + below(3)) << 23 | mantissa; // near underflow
    case 8:
      return sign() | 0x7f800000u; // infinity
    case 9:
      return CanonicalNaNBits;
    case 10: // NaN with a payload, quiet or signalling, either sign
      return sign() | 0x7f800000u | (mantissa ? mantissa : 1);
    case 11:
      return sign() | 0x3f800000u; // +-1
    case 12: // an integer-valued float (conversions, ties)
      return bitsOf(
          static_cast<float>(static_cast<int32_t>(bits()) >> below(31)));
    case 13: // near the int32 / uint32 conversion limits
      return sign() | (157u + below(3)) << 23 | (below(4) ? 0 : mantissa);
    case 14: // x.5 values (conversion truncation)
      return bitsOf(static_cast<float>(static_cast<int32_t>(bits() >> 9)) +
                    0.5f);
    default:
      return bits();
    }
  }

  uint32_t any() { return below(2) ? bits() : edge(); }

  // An operand close to `a`: a few ulps off, negated, or scaled by a power of
  // two (cancellation, ties and alignment shifts in + - and fused ops).
  uint32_t near(uint32_t a) {
    switch (below(4)) {
    case 0:
      return a + below(5) - 2;
    case 1:
      return (a ^ SignBit) + below(5) - 2;
    case 2: { // exponent moved by up to 30
      int e =
          static_cast<int>((a >> 23) & 0xff) + static_cast<int>(below(61)) - 30;
      return e <= 0 || e >= 255 ? a : (a & ~0x7f800000u) | uint32_t(e) << 23;
    }
    default:
      return (a & 0xff800000u) | (bits() & 0x7fffffu);
    }
  }

  std::vector<Operands> triples(int count) {
    std::vector<Operands> v(count);
    for (int k = 0; k < count; ++k) {
      Operands &o = v[k];
      switch (k % 4) {
      case 0:
        o = {bits(), bits(), bits()};
        break;
      case 1:
        o = {edge(), edge(), edge()};
        break;
      case 2:
        o.a = any();
        o.b = near(o.a);
        o.c = below(2) ? near(o.a) : any();
        break;
      default:
        o = {any(), any(), any()};
        // a * b close to -c: cancellation in the fused ops
        float prod = asF(o.a) * asF(o.b);
        if (std::isfinite(prod) && below(2))
          o.c = near(bitsOf(-prod));
      }
    }
    return v;
  }

private:
  std::mt19937_64 rng_;
};

int inputCount() { return stress::scaled(1000000, 1000); }

// Runs `op` on the inputs and counts the results that differ from `reference`;
// prints the first few.
template <class Reference>
void expectExact(Op op, const std::vector<Operands> &inputs,
                 Reference reference) {
  std::vector<uint32_t> got = simulate(op, inputs);
  long wrong = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    const Operands &o = inputs[k];
    uint32_t want = reference(o.a, o.b, o.c);
    if (got[k] != want && ++wrong <= 5)
      ADD_FAILURE() << isa::info(op).mnemonic << std::hex << " 0x" << o.a
                    << " 0x" << o.b << " 0x" << o.c << ": simulated 0x"
                    << got[k] << ", expected 0x" << want;
  }
  std::printf("%-10s %zu inputs, %ld wrong\n", isa::info(op).mnemonic,
              inputs.size(), wrong);
  EXPECT_EQ(wrong, 0) << isa::info(op).mnemonic;
}

TEST(FloatExactness, AddSubtractMultiply) {
  auto inputs = Inputs(1).triples(inputCount());
  expectExact(Op::FADD, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return resultOfDouble(double(asF(a)) + double(asF(b)));
  });
  expectExact(Op::FSUB, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return resultOfDouble(double(asF(a)) - double(asF(b)));
  });
  expectExact(Op::FMUL, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return resultOfDouble(double(asF(a)) * double(asF(b)));
  });
}

TEST(FloatExactness, DivideSqrtReciprocal) {
  auto inputs = Inputs(2).triples(inputCount());
  expectExact(Op::FDIV, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return resultOfDouble(double(asF(a)) / double(asF(b)));
  });
  expectExact(Op::FSQRT, inputs, [](uint32_t a, uint32_t, uint32_t) {
    return resultOfDouble(std::sqrt(double(asF(a))));
  });
  expectExact(Op::FRCP, inputs, [](uint32_t a, uint32_t, uint32_t) {
    return resultOfDouble(1.0 / double(asF(a)));
  });
}

// x = X 2^ex exactly, X an integer below 2^24; x positive and finite.
void integerParts(uint32_t bits, unsigned __int128 &x, int &ex) {
  uint32_t e = (bits >> 23) & 0xff, m = bits & 0x7fffff;
  x = e ? (m | 0x800000u) : m;
  ex = e ? static_cast<int>(e) - 150 : -149;
}

// sign(M^2 X 2^s - 1) for the integer M^2 X below 2^127.
int compareWithOne(unsigned __int128 m2x, int s) {
  if (s >= 0)
    return 1; // m2x >= 1
  if (-s >= 127)
    return -1;
  unsigned __int128 one = static_cast<unsigned __int128>(1) << -s;
  return m2x < one ? -1 : (m2x > one ? 1 : 0);
}

// Is y the correctly rounded 1/sqrt(x) (x > 0 finite, y a positive normal)?
// Exactly: the midpoints mLo < 1/sqrt(x) < mHi around y, i.e. mLo^2 x < 1 <
// mHi^2 x, in integers.
bool isRoundedRsqrt(uint32_t xBits, uint32_t yBits) {
  if ((yBits >> 23) == 0 || (yBits >> 23) >= 0xff)
    return false;
  unsigned __int128 x, y;
  int ex, ey;
  integerParts(xBits, x, ex);
  integerParts(yBits, y, ey);
  // mHi = (2y + 1) 2^(ey-1); mLo = (2y - 1) 2^(ey-1), or (4y - 1) 2^(ey-2)
  // when y is a power of two (the float below has half the spacing).
  unsigned __int128 hi = 2 * y + 1;
  bool power = (yBits & 0x7fffff) == 0;
  unsigned __int128 lo = power ? 4 * y - 1 : 2 * y - 1;
  int loScale = power ? ey - 2 : ey - 1;
  return compareWithOne(lo * lo * x, 2 * loScale + ex) < 0 &&
         compareWithOne(hi * hi * x, 2 * (ey - 1) + ex) > 0;
}

TEST(FloatExactness, ReciprocalSquareRootExactlyRounded) {
  auto inputs = Inputs(3).triples(inputCount());
  std::vector<uint32_t> got = simulate(Op::FRSQRT, inputs);
  long wrong = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    uint32_t x = inputs[k].a, y = got[k];
    bool ok;
    if (isNaN(x) || (x & SignBit && x != SignBit))
      ok = y == CanonicalNaNBits; // NaN and negative inputs
    else if ((x & 0x7fffffffu) == 0)
      ok = y == ((x & SignBit) | 0x7f800000u); // 1/sqrt(+-0) = +-inf
    else if (x == 0x7f800000u)
      ok = y == 0; // 1/sqrt(inf) = +0
    else
      ok = isRoundedRsqrt(x, y);
    if (!ok && ++wrong <= 5)
      ADD_FAILURE() << std::hex << "frsqrt 0x" << x << " gave 0x" << y;
  }
  std::printf("%-10s %zu inputs, %ld wrong\n", "frsqrt", inputs.size(), wrong);
  EXPECT_EQ(wrong, 0);
}

// isa.md: minNum/maxNum (a NaN operand yields the other one, two NaNs the
// canonical NaN, -0 < +0), written from the spec.
uint32_t minNumRef(uint32_t a, uint32_t b, bool max) {
  if (isNaN(a) && isNaN(b))
    return CanonicalNaNBits;
  if (isNaN(a))
    return b;
  if (isNaN(b))
    return a;
  double x = asF(a), y = asF(b);
  if (x == y && x == 0) // +0 and -0: min is -0, max +0
    return max ? (a & b) : (a | b);
  return (x < y) != max ? a : b;
}

TEST(FloatExactness, MinMaxSignAndCompare) {
  auto inputs = Inputs(4).triples(inputCount());
  expectExact(Op::FMIN, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return minNumRef(a, b, false);
  });
  expectExact(Op::FMAX, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return minNumRef(a, b, true);
  });
  // Sign operations touch only the sign bit, NaN payloads included.
  expectExact(Op::FSGNJ, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return (a & ~SignBit) | (b & SignBit);
  });
  expectExact(Op::FABS, inputs,
              [](uint32_t a, uint32_t, uint32_t) { return a & ~SignBit; });
  expectExact(Op::FNEG, inputs,
              [](uint32_t a, uint32_t, uint32_t) { return a ^ SignBit; });
  // Compares: 0 with a NaN; -0 == +0.
  expectExact(Op::FEQ, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return uint32_t(double(asF(a)) == double(asF(b)));
  });
  expectExact(Op::FLT, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return uint32_t(double(asF(a)) < double(asF(b)));
  });
  expectExact(Op::FLE, inputs, [](uint32_t a, uint32_t b, uint32_t) {
    return uint32_t(double(asF(a)) <= double(asF(b)));
  });
}

TEST(FloatExactness, Conversions) {
  auto inputs = Inputs(5).triples(inputCount());
  // int -> float: exact in double, then one rounding.
  expectExact(Op::FCVT_S_W, inputs, [](uint32_t a, uint32_t, uint32_t) {
    return bitsOf(static_cast<float>(double(static_cast<int32_t>(a))));
  });
  expectExact(Op::FCVT_S_WU, inputs, [](uint32_t a, uint32_t, uint32_t) {
    return bitsOf(static_cast<float>(double(a)));
  });
  // float -> int: truncate toward zero, saturate, NaN gives 0.
  expectExact(Op::FCVT_W_S, inputs, [](uint32_t a, uint32_t, uint32_t) {
    if (isNaN(a))
      return 0u;
    double t = std::trunc(double(asF(a)));
    if (t >= 2147483648.0)
      return 0x7fffffffu;
    if (t < -2147483648.0)
      return 0x80000000u;
    return static_cast<uint32_t>(static_cast<int32_t>(t));
  });
  expectExact(Op::FCVT_WU_S, inputs, [](uint32_t a, uint32_t, uint32_t) {
    if (isNaN(a))
      return 0u;
    double t = std::trunc(double(asF(a)));
    if (t <= 0)
      return 0u;
    if (t >= 4294967296.0)
      return 0xffffffffu;
    return static_cast<uint32_t>(t);
  });
}

// a * b + c rounded once, without the host's fma: the double product of two
// floats is exact, the two-sum s + e = p + c is exact, and rounding s to float
// differs from rounding s + e only when s is a midpoint between two floats
// (then e, if not zero, breaks the tie).
uint32_t fusedRef(float a, float b, float c) {
  double p = double(a) * double(b);
  double s = p + double(c);
  if (!std::isfinite(p) || !std::isfinite(c) || s != s)
    return resultOfDouble(s); // inf, NaN: no rounding question
  double bv = s - p;
  double e = (p - (s - bv)) + (double(c) - bv);
  float r = static_cast<float>(s);
  if (e == 0)
    return bitsOf(r);
  // The float on s's other side, and the midpoint between the two.
  double toward = double(r) < s ? HUGE_VAL : -HUGE_VAL;
  if (double(r) == s)
    return bitsOf(r); // s is a float: s + e rounds to it
  float other = std::nextafter(r, static_cast<float>(toward));
  double mid;
  if (std::isinf(r) || std::isinf(other)) // between the largest float and inf
    mid = std::copysign(double(std::numeric_limits<float>::max()) + 0x1p103, s);
  else
    mid = (double(r) + double(other)) / 2;
  if (s != mid)
    return bitsOf(r);
  // A tie in s: the exact value lies on e's side of it.
  float below = std::fmin(r, other), above = std::fmax(r, other);
  return bitsOf(e > 0 ? above : below);
}

TEST(FloatExactness, FusedMultiplyAdd) {
  auto inputs = Inputs(6).triples(inputCount());
  expectExact(Op::FMADD, inputs, [](uint32_t a, uint32_t b, uint32_t c) {
    return fusedRef(asF(a), asF(b), asF(c));
  });
  expectExact(Op::FMSUB, inputs, [](uint32_t a, uint32_t b, uint32_t c) {
    return fusedRef(asF(a), asF(b), -asF(c));
  });
  expectExact(Op::FNMADD, inputs, [](uint32_t a, uint32_t b, uint32_t c) {
    return fusedRef(-asF(a), asF(b), -asF(c));
  });
  expectExact(Op::FNMSUB, inputs, [](uint32_t a, uint32_t b, uint32_t c) {
    return fusedRef(-asF(a), asF(b), asF(c));
  });
}

// --- the approximate mode: ulp histograms ---

// Floats in one monotonic integer order (-0 next to +0), so that the distance
// is the number of floats between two values.
int64_t ordered(uint32_t b) {
  return b & SignBit ? -int64_t(b & 0x7fffffffu) : int64_t(b);
}

// Bucket k holds errors in (2^(k-1), 2^k] ulps, bucket 0 the exact results.
constexpr int buckets = 10; // 0, 1, 2, 3-4, 5-8, ..., 129-256 and beyond
int bucketOf(int64_t ulps) {
  int k = 0;
  while (k < buckets - 1 && (int64_t(1) << k) < ulps)
    ++k;
  return ulps == 0 ? 0 : k + 1 > buckets - 1 ? buckets - 1 : k + 1;
}
const char *bucketNames[buckets] = {"0",    "1",     "2",     "3-4",    "5-8",
                                    "9-16", "17-32", "33-64", "65-128", ">128"};

struct Histogram {
  std::string name;
  long counts[buckets] = {};
  long total = 0;
  int64_t worst = 0;
  void add(int64_t ulps) {
    ++counts[bucketOf(ulps)];
    ++total;
    worst = std::max(worst, ulps);
  }
};

void printAndRecord(const Histogram &h) {
  std::printf("%s: %ld results, max %lld ulp;", h.name.c_str(), h.total,
              static_cast<long long>(h.worst));
  for (int k = 0; k < buckets; ++k)
    std::printf(" %s:%ld", bucketNames[k], h.counts[k]);
  std::printf("\n");
  if (const char *csv = std::getenv("TRAX_ULP_HISTOGRAM_CSV")) {
    std::ofstream out(csv, std::ios::app);
    for (int k = 0; k < buckets; ++k)
      out << '"' << h.name << "\"," << bucketNames[k] << ',' << h.counts[k]
          << '\n';
  }
}

// Finite inputs whose correctly rounded result is a normal float, where the
// documented bounds apply; random bit patterns, all exponents.
std::vector<Operands> approximateInputs(unsigned seed, bool twoOperands,
                                        int count) {
  Inputs in(seed);
  std::vector<Operands> v;
  v.reserve(count);
  while (static_cast<int>(v.size()) < count) {
    Operands o{in.bits(), in.bits(), 0};
    if (!twoOperands)
      o.b = 0x3f800000u;
    if (!std::isfinite(asF(o.a)) || !std::isfinite(asF(o.b)))
      continue;
    v.push_back(o);
  }
  return v;
}

// The error histogram of `op` against `exact`: `classify` picks the histogram
// each input's error goes to (null: not counted).
template <class Exact, class Classify>
void histogram(Op op, const std::vector<Operands> &inputs, Exact exact,
               Classify classify) {
  std::vector<uint32_t> got = simulate(op, inputs);
  for (size_t k = 0; k < inputs.size(); ++k) {
    uint32_t want = exact(inputs[k].a, inputs[k].b);
    Histogram *h = classify(inputs[k].a, inputs[k].b, want);
    if (!h || isNaN(want))
      continue;
    int64_t ulps = std::llabs(ordered(got[k]) - ordered(want));
    if (isNaN(got[k]))
      ulps = std::numeric_limits<int64_t>::max() / 2;
    h->add(ulps);
  }
}

bool normalBits(uint32_t b) {
  uint32_t e = (b >> 23) & 0xff;
  return e != 0 && e != 0xff;
}

TEST(FloatExactness, ApproximateModeSpecialOperands) {
  // isa.md "Approximate mode": NaN -> canonical NaN; frcpa(+-0) = +-inf,
  // frcpa(+-inf) = +-0; frsqrta(x < 0) = NaN, frsqrta(+-0) = +-inf,
  // frsqrta(+inf) = +0.
  const std::vector<Operands> rcpIn = {
      {0},           {SignBit},          {0x7f800000u},
      {0xff800000u}, {CanonicalNaNBits}, {0xffa12345u},
      {0x80000001u}};
  const uint32_t rcpWant[] = {0x7f800000u, 0xff800000u,      0,
                              SignBit,     CanonicalNaNBits, CanonicalNaNBits,
                              0xff800000u}; // 1 / -denormal overflows
  auto rcp = simulate(Op::FRCPA, rcpIn);
  for (size_t k = 0; k < rcpIn.size(); ++k)
    EXPECT_EQ(rcp[k], rcpWant[k]) << std::hex << "frcpa 0x" << rcpIn[k].a;
  const std::vector<Operands> rsqIn = {
      {0},           {SignBit},          {0x7f800000u},
      {0xff800000u}, {CanonicalNaNBits}, {0xffa12345u},
      {0xbf800000u}, {0x80000001u}};
  const uint32_t rsqWant[] = {
      0x7f800000u,      0xff800000u,      0,
      CanonicalNaNBits, CanonicalNaNBits, CanonicalNaNBits,
      CanonicalNaNBits, CanonicalNaNBits};
  auto rsq = simulate(Op::FRSQRTA, rsqIn);
  for (size_t k = 0; k < rsqIn.size(); ++k)
    EXPECT_EQ(rsq[k], rsqWant[k]) << std::hex << "frsqrta 0x" << rsqIn[k].a;
  // fdiva: a NaN operand gives the canonical NaN.
  auto div = simulate(Op::FDIVA,
                      {{0xffa12345u, 0x3f800000u}, {0x3f800000u, 0x7fc00001u}});
  EXPECT_EQ(div[0], CanonicalNaNBits);
  EXPECT_EQ(div[1], CanonicalNaNBits);
}

TEST(FloatExactness, ApproximateModeUlpHistograms) {
  const int count = inputCount();
  auto one = approximateInputs(7, false, count);
  auto two = approximateInputs(8, true, count);
  Histogram rcp{"frcpa"}, rcpOut{"frcpa, result not normal"};
  Histogram rsq{"frsqrta"};
  Histogram div{"fdiva"};
  Histogram divHuge{"fdiva, |b| >= 2^126 (frcpa(b) denormal)"};
  Histogram divTiny{"fdiva, |b| < 2^-126 (frcpa(b) may be inf)"};
  Histogram divOut{"fdiva, quotient not normal"};
  histogram(
      Op::FRCPA, one,
      [](uint32_t a, uint32_t) { return resultOfDouble(1.0 / asF(a)); },
      [&](uint32_t, uint32_t, uint32_t want) {
        return normalBits(want) ? &rcp : &rcpOut;
      });
  // Every positive finite input: 1/sqrt is always normal.
  std::vector<Operands> positive = one;
  for (Operands &o : positive)
    o.a &= ~SignBit;
  histogram(
      Op::FRSQRTA, positive,
      [](uint32_t a, uint32_t) {
        // The correctly rounded result, decided exactly as for frsqrt.
        uint32_t y = resultOfDouble(1.0 / std::sqrt(double(asF(a))));
        for (uint32_t c : {y - 1, y, y + 1})
          if (isRoundedRsqrt(a, c))
            return c;
        ADD_FAILURE() << std::hex << "no rounded 1/sqrt for 0x" << a;
        return y;
      },
      [&](uint32_t a, uint32_t, uint32_t) { return a ? &rsq : nullptr; });
  // fdiva = a * frcpa(b): the bound holds while frcpa(b) is a normal float.
  histogram(
      Op::FDIVA, two,
      [](uint32_t a, uint32_t b) {
        return resultOfDouble(double(asF(a)) / double(asF(b)));
      },
      [&](uint32_t, uint32_t b, uint32_t want) {
        uint32_t e = (b >> 23) & 0xff;
        if (!normalBits(want))
          return &divOut;
        return e >= 253 ? &divHuge : e == 0 ? &divTiny : &div;
      });
  for (const Histogram *h :
       {&rcp, &rcpOut, &rsq, &div, &divHuge, &divTiny, &divOut})
    printAndRecord(*h);
  // docs/isa.md "Approximate mode": 64, 97 and 65 ulp.
  EXPECT_LE(rcp.worst, 64);
  EXPECT_LE(rsq.worst, 97);
  EXPECT_LE(div.worst, 65);
  EXPECT_GT(rcp.total, count / 2);
  EXPECT_GT(rsq.total, count / 2);
  EXPECT_GT(div.total, count / 4);
}

// Every FP instruction of the ISA table is checked by a test above.
TEST(FloatExactness, EveryFloatingPointInstructionIsChecked) {
  const std::set<Op> expected = {
      Op::FADD,     Op::FSUB,      Op::FMUL,    Op::FDIV,     Op::FDIVA,
      Op::FMIN,     Op::FMAX,      Op::FSGNJ,   Op::FEQ,      Op::FLT,
      Op::FLE,      Op::FABS,      Op::FNEG,    Op::FSQRT,    Op::FRCP,
      Op::FRSQRT,   Op::FRCPA,     Op::FRSQRTA, Op::FCVT_S_W, Op::FCVT_S_WU,
      Op::FCVT_W_S, Op::FCVT_WU_S, Op::FMADD,   Op::FMSUB,    Op::FNMADD,
      Op::FNMSUB};
  for (unsigned k = 0; k < isa::NumOps; ++k) {
    const char *m = isa::info(static_cast<Op>(k)).mnemonic;
    if (m[0] == 'f')
      EXPECT_TRUE(expected.count(static_cast<Op>(k))) << m << " is unchecked";
  }
}

} // namespace
} // namespace trax::sim
