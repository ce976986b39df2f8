// Typed access to TRaX global memory: trax::global<T> is a word address that
// reads and writes whole values of T (a trivially copyable type made of 32-bit
// words), e.g.
//   trax::global<float> fb(GetFrameBuffer());  fb[3 * i] = 0.5f;
//   trax::global<trax::Vector> light(GetLight());  trax::Vector l =
//   light.load();
#pragma once

#include "trax/intrinsics.hpp"

namespace trax {

template <class T> class global {
  static_assert(
      sizeof(T) % 4 == 0 && __is_trivially_copyable(T),
      "global<T>: T must be trivially copyable and a whole number of words");
  static constexpr int words = sizeof(T) / 4;
  struct Words {
    unsigned w[words];
  };

public:
  constexpr explicit global(int wordAddress) : address_(wordAddress) {}
  constexpr int address() const { return address_; }

  T load(int index = 0) const {
    Words w;
    for (int i = 0; i < words; ++i)
      w.w[i] = static_cast<unsigned>(loadi(address_ + index * words + i));
    return __builtin_bit_cast(T, w);
  }
  void store(const T &value, int index = 0) const {
    Words w = __builtin_bit_cast(Words, value);
    for (int i = 0; i < words; ++i)
      storei(static_cast<int>(w.w[i]), address_ + index * words + i);
  }

  // global[i] reads or assigns element i.
  class Reference {
  public:
    constexpr Reference(const global &g, int i) : g_(g), i_(i) {}
    operator T() const { return g_.load(i_); }
    const Reference &operator=(const T &v) const {
      g_.store(v, i_);
      return *this;
    }

  private:
    global g_;
    int i_;
  };
  constexpr Reference operator[](int index) const {
    return Reference(*this, index);
  }
  constexpr global operator+(int elements) const {
    return global(address_ + elements * words);
  }

private:
  int address_;
};

} // namespace trax
