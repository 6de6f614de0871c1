// `hexgap mesh`'s arguments to the library's options (tools/cli/mesh_args.h):
// the defaults are the documented ones and the library's own, every
// out-of-range value is refused with a message naming its argument, and
// sizes parse as units or percent. The events of a run in words
// (tools/cli/event_text.h): every kind a run emits has its sentence.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/check.h"
#include "tests/test_util.h"
#include "tools/cli/event_text.h"
#include "tools/cli/mesh_args.h"

namespace hexgap::cli {
namespace {

TEST(MeshOptionsFromArguments, DefaultsAreTheDocumentedOnes) {
  auto o = mesh_options(MeshArgs{});
  ASSERT_TRUE(o.ok()) << o.error_message();
  const MeshOptions& m = o.value();
  EXPECT_EQ(m.fill, MeshOptions::Fill::Recombine);
  EXPECT_EQ(m.push_min_scaled_jacobian, 0.7);
  EXPECT_EQ(m.ff_solve, MeshOptions::FieldSolve::Lbfgs);
  EXPECT_TRUE(m.glue_seams);
  EXPECT_EQ(m.feature_angle_degrees, 60);
  EXPECT_EQ(m.hausdorff, -1);  // the pipeline's default: default_hausdorff (a quarter of the hex edge)
  EXPECT_FALSE(m.conforming);
  EXPECT_EQ(m.limits.seconds, 600);
  EXPECT_EQ(m.limits.memory_bytes, std::size_t{8} << 30);
}

// A library caller who sets nothing gets what `hexgap mesh IN -o OUT` does.
TEST(MeshOptionsFromArguments, TheLibrarysDefaultsAreTheCommandLines) {
  MeshArgs args;
  auto o = mesh_options(args);
  ASSERT_TRUE(o.ok()) << o.error_message();
  MeshOptions cli = o.value();
  ASSERT_TRUE(named_param_source(args.param, cli.param_source));
  const MeshOptions lib;
  EXPECT_EQ(cli.param_source, lib.param_source);
  EXPECT_EQ(cli.fill, lib.fill);
  EXPECT_EQ(cli.push_min_scaled_jacobian, lib.push_min_scaled_jacobian);
  EXPECT_EQ(cli.push_margin, lib.push_margin);
  EXPECT_EQ(cli.hausdorff, lib.hausdorff);
  EXPECT_EQ(cli.conforming, lib.conforming);
  EXPECT_EQ(cli.optimise_void, lib.optimise_void);
  EXPECT_EQ(cli.ff_solve, lib.ff_solve);
  EXPECT_EQ(cli.glue_seams, lib.glue_seams);
  EXPECT_EQ(cli.feature_angle_degrees, lib.feature_angle_degrees);
  EXPECT_EQ(cli.ff_free_spread_degrees, lib.ff_free_spread_degrees);
  EXPECT_EQ(cli.patch_angle_degrees, lib.patch_angle_degrees);
  EXPECT_EQ(cli.patch_inset, lib.patch_inset);
  EXPECT_EQ(cli.patch_completion_degrees, lib.patch_completion_degrees);
  EXPECT_EQ(cli.quad_filter.max_fold_degrees, lib.quad_filter.max_fold_degrees);
  EXPECT_EQ(cli.quad_filter.min_corner_degrees, lib.quad_filter.min_corner_degrees);
  EXPECT_EQ(cli.hex_min_dihedral, lib.hex_min_dihedral);
  EXPECT_EQ(cli.limits.seconds, lib.limits.seconds);
  EXPECT_EQ(cli.limits.memory_bytes, lib.limits.memory_bytes);
  EXPECT_EQ(cli.void_fill_seconds, lib.void_fill_seconds);
  EXPECT_EQ(cli.tet_size, lib.tet_size);
  EXPECT_EQ(cli.hex_size, lib.hex_size);
}

TEST(EventText, SentencesCarryTheEventsNumbersAndReasons) {
  const Event steiner(EventKind::SteinerRetry, {{"steiner_points", 3}, {"hexes_dropped", 12}});
  EXPECT_EQ(event_sentence(steiner),
            "TetGen put 3 Steiner point(s) on the void's boundary; the 12 hexes around them were given back to the "
            "void and it was filled again");
  const Event failed(EventKind::BaselineKept, {}, {"the parameterization yields no valid hex inside the boundary"});
  EXPECT_EQ(event_sentence(failed),
            "the parameterization yields no valid hex inside the boundary: the output is the tetrahedral baseline, 0% "
            "of the volume in hexes");
  const Event choice(EventKind::AutoChoice,
                     {{"hex_volume_share", 0.5},
                      {"boundary_quad_area_share", 0.25},
                      {"hex_volume_share", 0.9},
                      {"boundary_quad_area_share", 0}},
                     {"a", "b", "b"});
  EXPECT_EQ(event_sentence(choice),
            "--param auto, share of the volume in hexes (of the boundary's area in quads): a 50.0% (25.0%), b 90.0% "
            "(0.0%); kept the b one");
  const nlohmann::json j = event_json(choice);
  EXPECT_EQ(j["kind"], "auto_choice");
  EXPECT_EQ(j["hex_volume_share"], nlohmann::json::array({0.5, 0.9}));
  EXPECT_EQ(j["texts"], nlohmann::json::array({"a", "b", "b"}));
  // A number the event does not have is hexgap's own error, never a silent 0.
  EXPECT_THROW(steiner.number("corners"), InternalError);
}

// Every event a real run emits has words of its own (not the bare kind name)
// and names only the numbers it has: the box with the identity map, through
// the defaults (recombined fill, push) and the plain path.
TEST(EventText, EveryEventOfARunHasItsSentence) {
  const TetMesh m = test::box_tets(4);
  const Parameterization p = test::parameterization_of(m, [](Vec3 x) { return UVW{x.x, x.y, x.z}; });
  for (const bool defaults : {true, false}) {
    MeshOptions o;
    if (!defaults) o.fill = MeshOptions::Fill::Tetgen;
    auto run = mesh_tet_mesh(m, "box", o, &p, nullptr);
    ASSERT_TRUE(run.ok()) << run.error_message();
    ASSERT_FALSE(run.value().events.empty());
    for (const Event& e : run.value().events) {
      const std::string s = event_sentence(e);
      EXPECT_NE(s, event_kind_name(e.kind));
      EXPECT_EQ(s.find('\n'), std::string::npos) << s;
    }
  }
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
      {[](MeshArgs& a) { a.ff_free_spread = -1; }, "--ff-free-spread"},
      {[](MeshArgs& a) { a.patch_inset = 0.5; }, "--patch-inset"},
      {[](MeshArgs& a) { a.patch_completion = 90; }, "--patch-completion"},
      {[](MeshArgs& a) { a.patch_completion = std::nan(""); }, "--patch-completion"},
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
