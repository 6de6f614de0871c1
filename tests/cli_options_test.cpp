// `hexgap mesh`'s arguments to the library's options (tools/cli/mesh_args.h):
// the defaults are the documented ones, every out-of-range value is refused
// with a message naming its argument, and sizes parse as units or percent.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/cli/mesh_args.h"

namespace hexgap::cli {
namespace {

TEST(MeshOptionsFromArguments, DefaultsAreTheDocumentedOnes) {
  auto o = mesh_options(MeshArgs{});
  ASSERT_TRUE(o.ok()) << o.error_message();
  const MeshOptions& m = o.value();
  EXPECT_EQ(m.fill, MeshOptions::Fill::Recombine);
  EXPECT_EQ(m.push_min_scaled_jacobian, 0.7);
  EXPECT_TRUE(m.ff_nonlinear);
  EXPECT_TRUE(m.glue_seams);
  EXPECT_EQ(m.feature_angle_degrees, 60);
  EXPECT_EQ(m.hausdorff, -1);  // the pipeline's default: 0.1% of the diagonal
  EXPECT_FALSE(m.conforming);
  EXPECT_EQ(m.limits.seconds, 600);
  EXPECT_EQ(m.limits.memory_bytes, std::size_t{8} << 30);
}

TEST(MeshOptionsFromArguments, BadValuesNameTheirArgument) {
  struct Case {
    void (*set)(MeshArgs&);
    const char* argument;
  };
  const Case cases[] = {
      {[](MeshArgs& a) { a.ff = "cubic"; }, "--ff"},
      {[](MeshArgs& a) { a.seams = "sew"; }, "--seams"},
      {[](MeshArgs& a) { a.fill = "pyramids"; }, "--fill"},
      {[](MeshArgs& a) { a.feature_angle = 180; }, "--feature-angle"},
      {[](MeshArgs& a) { a.patch_angle = 90; }, "--patch-angle"},
      {[](MeshArgs& a) { a.patch_inset = 0.5; }, "--patch-inset"},
      {[](MeshArgs& a) { a.quad_max_fold = 0; }, "--quad-max-fold"},
      {[](MeshArgs& a) { a.quad_min_angle = 90; }, "--quad-min-angle"},
      {[](MeshArgs& a) { a.hex_min_dihedral = -1; }, "--hex-min-dihedral"},
      {[](MeshArgs& a) { a.push = "1.5"; }, "--push"},
      {[](MeshArgs& a) { a.push = "0.7x"; }, "--push"},
      {[](MeshArgs& a) { a.feature_angle = std::nan(""); }, "--feature-angle"},
  };
  for (const Case& c : cases) {
    MeshArgs a;
    c.set(a);
    auto o = mesh_options(a);
    ASSERT_FALSE(o.ok()) << c.argument;
    EXPECT_EQ(o.error_message().rfind(c.argument, 0), 0u) << o.error_message();
  }
}

TEST(MeshOptionsFromArguments, ValuesReachTheOptions) {
  MeshArgs a;
  a.push = "off";
  a.fill = "tetgen";
  a.seams = "cut";
  a.conforming = true;
  a.tetgen_seconds = 5;
  a.tetgen_seconds_given = true;
  auto o = mesh_options(a);
  ASSERT_TRUE(o.ok()) << o.error_message();
  EXPECT_TRUE(std::isnan(o.value().push_min_scaled_jacobian));
  EXPECT_EQ(o.value().fill, MeshOptions::Fill::Tetgen);
  EXPECT_FALSE(o.value().glue_seams);
  EXPECT_TRUE(o.value().conforming);
  EXPECT_EQ(o.value().void_fill_seconds, 5);
}

TEST(MeshOptionsFromArguments, SizesInUnitsOrPercentOfTheDiagonal) {
  double h = -1;
  EXPECT_TRUE(parse_size("", 10, h));
  EXPECT_EQ(h, 0);
  EXPECT_TRUE(parse_size("0.25", 10, h));
  EXPECT_EQ(h, 0.25);
  EXPECT_TRUE(parse_size("2%", 10, h));
  EXPECT_DOUBLE_EQ(h, 0.2);
  for (const char* bad : {"-1", "0", "2%%", "abc", "1e999", "nan", "3 %"}) EXPECT_FALSE(parse_size(bad, 10, h)) << bad;
}

TEST(MeshOptionsFromArguments, NamedParameterizations) {
  MeshOptions::ParamSource s;
  EXPECT_TRUE(named_param_source("", s));
  EXPECT_EQ(s, MeshOptions::ParamSource::Auto);
  EXPECT_TRUE(named_param_source("cubecover", s));
  EXPECT_EQ(s, MeshOptions::ParamSource::FrameField);
  EXPECT_FALSE(named_param_source("map.uvw.txt", s));  // a file
}

}  // namespace
}  // namespace hexgap::cli
