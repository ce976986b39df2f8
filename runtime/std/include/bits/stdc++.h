// GCC's internal everything-header, found here so that trax-cc can refuse it at
// the user's #include line with a reason (compiler/driver/RefusedHeaders.cpp)
// instead of "file not found". Nothing in it is ever used.
#error "<bits/stdc++.h> is GCC's internal header: include the headers you use"
