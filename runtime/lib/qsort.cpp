// qsort for TRaX code and --host builds alike: the order it leaves equal
// elements in is part of the result (a BVH built by sorting primitives with
// ties differs otherwise), so both builds run this one rather than the host C
// library's. An insertion sort below 12 elements, else a median-of-three
// quicksort that recurses into the smaller part (stack depth log2 n: the TRaX
// stack is a small local store) and swaps bytewise (no heap, no temporary).
#include "CFunction.h"

using size_t = __SIZE_TYPE__;
using Compare = int (*)(const void *, const void *);

namespace {

void swapBytes(char *a, char *b, size_t size) {
  if (a == b)
    return;
  for (size_t i = 0; i < size; ++i) {
    char t = a[i];
    a[i] = b[i];
    b[i] = t;
  }
}

void insertionSort(char *first, size_t count, size_t size, Compare compare) {
  for (size_t i = 1; i < count; ++i)
    for (char *p = first + i * size;
         p > first && compare(p - size, p) > 0; p -= size)
      swapBytes(p - size, p, size);
}

} // namespace

TRAX_C_FUNCTION(void, qsort,
                (void *base, size_t count, size_t size, Compare compare)) {
  char *first = static_cast<char *>(base);
  while (count >= 12) {
    char *last = first + (count - 1) * size;
    char *middle = first + (count / 2) * size;
    // Median of three to the front, as the pivot.
    if (compare(middle, first) < 0)
      swapBytes(middle, first, size);
    if (compare(last, middle) < 0) {
      swapBytes(last, middle, size);
      if (compare(middle, first) < 0)
        swapBytes(middle, first, size);
    }
    swapBytes(first, middle, size);
    // Hoare partition around *first.
    char *i = first, *j = last + size;
    for (;;) {
      do
        i += size;
      while (i <= last && compare(i, first) < 0);
      do
        j -= size;
      while (compare(j, first) > 0);
      if (i >= j)
        break;
      swapBytes(i, j, size);
    }
    swapBytes(first, j, size);
    size_t left = static_cast<size_t>(j - first) / size;
    size_t right = count - left - 1;
    if (left < right) {
      trax_c_qsort(first, left, size, compare);
      first = j + size;
      count = right;
    } else {
      trax_c_qsort(j + size, right, size, compare);
      count = left;
    }
  }
  insertionSort(first, count, size, compare);
}
