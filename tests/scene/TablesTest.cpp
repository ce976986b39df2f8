// The constant tables against values spelled in simtrax's sources.
#include "trax/scene/Tables.h"

#include <gtest/gtest.h>

#include <set>

using namespace trax::scene;

TEST(Tables, PermutationIsPerlinsReferenceTable) {
  const auto &p = perlinPermutation();
  EXPECT_EQ(p[0], 151);
  EXPECT_EQ(p[1], 160);
  EXPECT_EQ(p[36], 0);
  EXPECT_EQ(p[100], 1);
  EXPECT_EQ(p[254], 156);
  EXPECT_EQ(p[255], 180);
  std::set<int> values(p.begin(), p.end());
  EXPECT_EQ(values.size(), 256u);
  EXPECT_EQ(*values.begin(), 0);
  EXPECT_EQ(*values.rbegin(), 255);
}

TEST(Tables, HammersleyMatchesSimtraxLiterals) {
  const auto &h = hammersleyTable();
  // Rows 0, 1, 7, 13 and 63 of simtrax's Hammersley.h.
  const float row0[8] = {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};
  const float row1[8] = {0.015625f, 0.5f,      0.333333f, 0.6f,
                         0.285714f, 0.636364f, 0.307692f, 0.529412f};
  const float row7[8] = {0.109375f,  0.875f,    0.555556f,  0.52f,
                         0.0408163f, 0.727273f, 0.0769231f, 0.882353f};
  const float row13[8] = {0.203125f, 0.6875f,   0.481481f,  0.28f,
                          0.897959f, 0.421488f, 0.0236686f, 0.176471f};
  const float row63[8] = {0.984375f, 0.984375f, 0.0617284f, 0.296f,
                          0.107872f, 0.586777f, 0.656805f,  0.868512f};
  for (int d = 0; d < 8; ++d) {
    EXPECT_EQ(h[0 * 8 + d], row0[d]) << d;
    EXPECT_EQ(h[1 * 8 + d], row1[d]) << d;
    EXPECT_EQ(h[7 * 8 + d], row7[d]) << d;
    EXPECT_EQ(h[13 * 8 + d], row13[d]) << d;
    EXPECT_EQ(h[63 * 8 + d], row63[d]) << d;
  }
  for (float f : h) {
    EXPECT_GE(f, 0.f);
    EXPECT_LT(f, 1.f);
  }
}
