// The std::sort instantiations libc++'s <algorithm> declares extern (its
// compiled library would define them); included by cxxabi.cpp (TRaX) and
// host_libcxx.cpp (--host). No double ones: TRaX code cannot sort doubles.
// libc++'s own definition of the declared template (src/algorithm.cpp there):
// its introsort with the transparent less (the declared comparator type is a
// tag without a call operator), bitset partitioning for arithmetic types.
namespace std {
inline namespace __1 {
template <class _Comp, class _RandomAccessIterator>
void __sort(_RandomAccessIterator __first, _RandomAccessIterator __last,
            _Comp) {
  auto __depth_limit = 2 * std::__log2i(__last - __first);
  __less<> __comp;
  std::__introsort<_ClassicAlgPolicy, __less<> &, _RandomAccessIterator,
                   __use_branchless_sort<__less<>, _RandomAccessIterator>::value>(
      __first, __last, __comp, __depth_limit);
}
} // namespace __1
} // namespace std

#define TRAX_SORT(T)                                                           \
  template void std::__sort<std::__less<T> &, T *>(T *, T *,                   \
                                                   std::__less<T> &);
TRAX_SORT(char)
TRAX_SORT(signed char)
TRAX_SORT(unsigned char)
TRAX_SORT(short)
TRAX_SORT(unsigned short)
TRAX_SORT(int)
TRAX_SORT(unsigned)
TRAX_SORT(long)
TRAX_SORT(unsigned long)
TRAX_SORT(long long)
TRAX_SORT(unsigned long long)
TRAX_SORT(float)
#undef TRAX_SORT
