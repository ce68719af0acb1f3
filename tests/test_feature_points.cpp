#include "fdp/feature_points.h"

#include <gtest/gtest.h>

#include <set>

using namespace facestyler;

TEST(FeaturePoints, CatalogueHas84FacePointsOf76PlacedAnd8Derived) {
  size_t placed = 0, derived = 0;
  std::set<std::string> names;
  for (const FdpInfo& f : faceFdps()) {
    (f.source == FdpSource::Placed ? placed : derived)++;
    EXPECT_TRUE(names.insert(toString(f.id)).second) << toString(f.id);
    EXPECT_GE(f.id.group, 2);
    EXPECT_LE(f.id.group, 11);
    EXPECT_FALSE(f.description.empty());
    if (f.source == FdpSource::Derived)
      EXPECT_TRUE(f.id.group == 6 || (f.id.group == 9 && f.id.index >= 8 && f.id.index <= 11)) << toString(f.id);
  }
  EXPECT_EQ(faceFdps().size(), 84u);
  EXPECT_EQ(placed, 76u);
  EXPECT_EQ(derived, 8u);
  EXPECT_EQ(faceFdps()[fdpIndex({9, 3})].description, "Nose tip");
  EXPECT_EQ(faceFdps()[fdpIndex({2, 1})].description, "Bottom of the chin");
}

TEST(FeaturePoints, HairSlicesKeepTheThesisStrips) {
  EXPECT_EQ(hairPoints().size(), 101u);
  const std::vector<std::vector<int>> expected = {
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20},
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20},
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20},
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 13, 14, 15, 16, 17, 18, 19, 20},
      {1, 2, 3, 5, 6, 8, 9, 11, 13, 14, 16, 17, 19, 20},
      {1, 2, 5, 8, 11, 14, 17, 20},
      {1}};
  for (int slice = 20; slice <= 26; ++slice) {
    const auto strips = hairStrips(slice);
    EXPECT_EQ(std::vector<int>(strips.begin(), strips.end()), expected[size_t(slice - 20)]) << "slice " << slice;
  }
  EXPECT_FALSE(hairPointIndex({23, 10}).has_value());
  EXPECT_FALSE(hairPointIndex({26, 2}).has_value());
  EXPECT_EQ(hairPointIndex({26, 1}), 100u);
}

TEST(FeaturePoints, ParsesAndFormatsIds) {
  EXPECT_EQ(parseFdpId("9.3"), (FdpId{9, 3}));
  EXPECT_EQ(parseFdpId("24.20"), (FdpId{24, 20}));
  EXPECT_FALSE(parseFdpId("9.16"));
  EXPECT_FALSE(parseFdpId("24.4"));  // a gap in slice 24
  EXPECT_FALSE(parseFdpId("9."));
  EXPECT_FALSE(parseFdpId("x.3"));
  EXPECT_FALSE(parseFdpId("9.3.1"));
  EXPECT_EQ(toString({10, 10}), "10.10");
}

TEST(FeaturePoints, MirrorPairsAreInvolutions) {
  for (const FdpInfo& f : faceFdps()) EXPECT_EQ(mirrorFdp(mirrorFdp(f.id)), f.id) << toString(f.id);
  EXPECT_EQ(mirrorFdp({3, 5}), (FdpId{3, 6}));
  EXPECT_EQ(mirrorFdp({3, 7}), (FdpId{3, 12}));
  EXPECT_EQ(mirrorFdp({9, 3}), (FdpId{9, 3}));
}
