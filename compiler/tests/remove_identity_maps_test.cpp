#include "transform_test_util.h"

namespace stylc::test {

TEST(RemoveIdentityMaps, IdentityLookupsDisappearOthersStay) {
  PassFixture f(style_with("map(silhouette, ident) * map(silhouette, toon)"));
  EXPECT_EQ(f.before(),
            "%0 = silhouette\n"
            "%1 = map %0, ident\n"
            "%2 = silhouette\n"
            "%3 = map %2, toon\n"
            "%4 = multiply %1, %3\n"
            "layer 'layer1': %4 color_map grey blend normal opacity 1\n");
  EXPECT_EQ(f.show(remove_identity_maps(f.lowered.module, f.ctx)),
            "%0 = silhouette\n"
            "%1 = silhouette\n"
            "%2 = map %1, toon\n"
            "%3 = multiply %0, %2\n"
            "layer 'layer1': %3 color_map grey blend normal opacity 1\n");
}

TEST(RemoveIdentityMaps, ValueMapKeyIsTheSameAsMapCall) {
  PassFixture f(style_with("silhouette", "    value_map: ident\n"));
  EXPECT_EQ(f.show(remove_identity_maps(f.lowered.module, f.ctx)),
            "%0 = silhouette\n"
            "layer 'layer1': %0 color_map grey blend normal opacity 1\n");
}

}  // namespace stylc::test
