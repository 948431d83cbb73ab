// verify() on broken modules: each invariant of stylc/ir.h, broken on purpose, is reported.
#include <gtest/gtest.h>

#include <functional>

#include "test_util.h"

namespace stylc::test {
namespace {

const std::string kGood =
    "style 'v'\n"
    "light key direction 0 0 1 intensity 1\n"
    "param curvature_scale 1\n"
    "map ramp value linear resolution 16 stops 0 0, 1 1\n"
    "map warm color linear resolution 16 stops 0 (0, 0, 0, 1), 1 (1, 1, 1, 1)\n"
    "noise grain gradient frequency 4 octaves 1 lacunarity 2 gain 0.5 amplitude 1 regularity 0.5 seed 0\n"
    "noise strokes gradient frequency 4 octaves 1 lacunarity 2 gain 0.5 amplitude 1 regularity 0.5 seed 0 "
    "lic gradient rotate 0 length 8 steps 8\n"
    "%0 = diffuse key\n"
    "%1 = map %0, ramp\n"
    "%2 = noise grain\n"
    "%3 = offset %1, %2, scale 0.5\n"
    "%4 = lic %0, strokes\n"
    "%5 = multiply %3, %4\n"
    "layer 'l': %5 color_map warm blend normal opacity 1\n";

std::string broken(const std::function<void(ir::Module&)>& mutate) {
  ir::Module m = parse_ir(kGood);
  mutate(m);
  return ir::verify(m);
}

TEST(Verify, TheBaseModuleIsValid) { EXPECT_EQ(ir::verify(parse_ir(kGood)), ""); }

TEST(Verify, OperandsPrecedeTheirUsers) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[1].args[0] = 1; }), "%1: operand %1 does not precede its user");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[5].args[1] = 9; }), "%5: operand %9 does not precede its user");
}

TEST(Verify, ConstantsAreInTheUnitInterval) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[0] = ir::Node{ir::Op::Const, {}, 1.5, -1, {}}; }),
            "%0: constant outside [0, 1]");
}

TEST(Verify, ArityFollowsTheOpTable) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[1].args.push_back(0); }), "%1: map with 2 operands");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[5].args.clear(); }), "%5: multiply with 0 operands");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[3].args.pop_back(); }), "%3: offset with 1 operands");
}

TEST(Verify, ReferencesHaveTheirKindAndRange) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[0].ref = 1; }), "%0: reference out of range");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[1].ref = -1; }), "%1: reference out of range");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[5].ref = 0; }), "%5: multiply with a reference");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[1].ref = 1; }), "%1: map of a color map");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[4].ref = 0; }), "%4: lic of a noise without lic");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[2].ref = 1; }), "%2: plain read of a noise with lic");
}

TEST(Verify, AnOffsetPerturbsByANoise) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[3].args[1] = 0; }), "%3: offset of a non-noise");
}

TEST(Verify, LayersReferenceNodesAndColorMaps) {
  EXPECT_EQ(broken([](ir::Module& m) { m.layers[0].behavior = 6; }), "layer 'l': behavior out of range");
  EXPECT_EQ(broken([](ir::Module& m) { m.layers[0].color_map = 2; }), "layer 'l': color map out of range");
  EXPECT_EQ(broken([](ir::Module& m) { m.layers[0].color_map = 0; }), "layer 'l': color map 'ramp' is a value map");
  EXPECT_EQ(broken([](ir::Module& m) { m.layers[0].opacity = 2; }), "layer 'l': opacity outside [0, 1]");
}

TEST(Verify, PayloadsParamsAndLicGuidesFollowTheTable) {
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[0].value = 0.5; }), "%0: diffuse with a value");
  EXPECT_EQ(broken([](ir::Module& m) { m.nodes[4].args.clear(); }),
            "%4: lic with a guide that does not match its field (gradient: one, tangent: none)");
  EXPECT_EQ(broken([](ir::Module& m) {
              m.params.clear();
              m.nodes[0] = ir::Node{ir::Op::Curvature, {}, 0, -1, {}};
            }),
            "%0: curvature reads param 'curvature_scale', which the module does not declare");
}

TEST(Verify, MapsHaveStopsOrAnImageAndAResolution) {
  EXPECT_EQ(broken([](ir::Module& m) { m.maps[0].stops.clear(); }), "map 'ramp': no stops and no image");
  EXPECT_EQ(broken([](ir::Module& m) { m.maps[1].resolution = 0; }), "map 'warm': resolution 0 outside [1, 16384]");
}

TEST(Verify, NamesAreUniquePerKind) {
  EXPECT_EQ(broken([](ir::Module& m) { m.noises[1].name = "grain"; }), "noise 'grain' declared twice");
  EXPECT_EQ(broken([](ir::Module& m) { m.lights.push_back(m.lights[0]); }), "light 'key' declared twice");
}

}  // namespace
}  // namespace stylc::test
