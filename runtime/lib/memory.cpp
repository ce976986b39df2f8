// memcpy, memset and memmove for the local store. The backend inlines small
// ones and calls these for the rest; -ffreestanding keeps the optimiser from
// turning these loops back into calls to themselves.
#include <stddef.h>
#include <stdint.h>

extern "C" {

void *memcpy(void *destination, const void *source, size_t count) {
  auto *d = static_cast<unsigned char *>(destination);
  const auto *s = static_cast<const unsigned char *>(source);
  // Word copies when both are word aligned (the local store requires natural
  // alignment).
  if (((reinterpret_cast<uintptr_t>(d) | reinterpret_cast<uintptr_t>(s)) & 3) ==
      0) {
    for (; count >= 4; count -= 4, d += 4, s += 4)
      *reinterpret_cast<uint32_t *>(d) = *reinterpret_cast<const uint32_t *>(s);
  }
  for (; count > 0; --count)
    *d++ = *s++;
  return destination;
}

void *memmove(void *destination, const void *source, size_t count) {
  auto *d = static_cast<unsigned char *>(destination);
  const auto *s = static_cast<const unsigned char *>(source);
  if (d <= s || d >= s + count)
    return memcpy(destination, source, count);
  while (count > 0) {
    --count;
    d[count] = s[count];
  }
  return destination;
}

void *memset(void *destination, int value, size_t count) {
  auto *d = static_cast<unsigned char *>(destination);
  auto byte = static_cast<unsigned char>(value);
  if ((reinterpret_cast<uintptr_t>(d) & 3) == 0) {
    uint32_t word = byte * 0x01010101u;
    for (; count >= 4; count -= 4, d += 4)
      *reinterpret_cast<uint32_t *>(d) = word;
  }
  for (; count > 0; --count)
    *d++ = byte;
  return destination;
}

} // extern "C"
