// The conformance corpus as a driver developer uses it: entries written by --write-corpus replay
// on lavapipe and pass; an entry whose inputs no longer produce its expected image fails its row
// (and the run) while the others still pass; an entry that names a file outside its folder is
// refused; an entry is written once, completely or not at all, and only for a frame that covers
// pixels.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "style_test_support.h"
#include "test_support.h"

namespace stylrun::test {
namespace fs = std::filesystem;
namespace {

std::string row_of(const std::string& table, const std::string& entry) {
  const size_t at = table.find("\n" + entry + " ");
  return at == std::string::npos ? "" : table.substr(at + 1, table.find('\n', at + 1) - at - 1);
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

void write_json(const fs::path& p, const nlohmann::json& j) { std::ofstream(p) << j.dump(2); }

}  // namespace

TEST(Corpus, EntriesWrittenOnLavapipeReplayThereAndATamperedOneFails) {
  TempDir dir;
  // toon: one pass; woven: the pre-pass, two LIC passes and the style pass.
  for (const char* style : {"toon", "woven"}) {
    const Result w = run(std::string("styles/") + style + ".yaml --mesh builtin:knot --size 64x64 --write-corpus " +
                         (dir / style).string());
    ASSERT_EQ(w.status, 0) << w.out;
  }
  const nlohmann::json woven = read_json(dir / "woven" / "entry.json");
  EXPECT_EQ(woven["stylc_corpus"], 1);
  EXPECT_EQ(woven["size"], nlohmann::json::array({64, 64}));
  for (const char* f : {"woven.json", "woven.spv", "woven.pre.spv", "woven.lic0.spv", "woven.lic1.spv", "woven.atlas.png",
                        "gbuffer_normal.exr", "gbuffer_depth.exr", "uniforms.bin", "expected.exr"})
    EXPECT_TRUE(fs::exists(dir / "woven" / f)) << f;

  Result r = run("--check-corpus " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(row_of(r.out, "toon").find(" pass"), std::string::npos) << r.out;
  const std::string woven_row = row_of(r.out, "woven");
  EXPECT_NE(woven_row.find(" 4 "), std::string::npos) << r.out;  // four passes replayed
  EXPECT_NE(woven_row.find(" pass"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 of 2 entries pass on llvmpipe"), std::string::npos) << r.out;

  // The light turned around in toon's uniform block: the replay no longer draws the expected
  // image. The first member is the light's view-space direction (docs/manifest.md).
  std::fstream block(dir / "toon" / "uniforms.bin", std::ios::in | std::ios::out | std::ios::binary);
  float d[3];
  block.read(reinterpret_cast<char*>(d), sizeof d);
  for (float& v : d) v = -v;
  block.seekp(0);
  block.write(reinterpret_cast<const char*>(d), sizeof d);
  block.close();
  r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(row_of(r.out, "toon").find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(row_of(r.out, "woven").find(" pass"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 entries pass"), std::string::npos) << r.out;
  // One entry on its own.
  EXPECT_EQ(run("--check-corpus " + (dir / "woven").string()).status, 0);
}

TEST(Corpus, AnEntryReadsOnlyItsOwnFolderAndIsWrittenOnce) {
  TempDir dir;
  ASSERT_EQ(run("styles/toon.yaml --mesh builtin:knot --size 32x32 --write-corpus " + (dir / "toon").string()).status, 0);
  // Written once: a second write into it is refused and changes nothing.
  const auto before = fs::last_write_time(dir / "toon" / "entry.json");
  Result r = run("styles/cel.yaml --mesh builtin:knot --size 32x32 --write-corpus " + (dir / "toon").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("exists"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(dir / "toon" / "entry.json"), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);  // no temporary left

  nlohmann::json entry = read_json(dir / "toon" / "entry.json");
  entry["uniforms"] = "../toon/uniforms.bin";
  write_json(dir / "toon" / "entry.json", entry);
  r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(row_of(r.out, "toon").find("must name a file in the entry's folder"), std::string::npos) << r.out;
  entry["uniforms"] = "uniforms.bin";
  entry["stylc_corpus"] = 2;
  write_json(dir / "toon" / "entry.json", entry);
  r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("\"stylc_corpus\" must be 1"), std::string::npos) << r.out;

  // A frame that compares nothing is no entry: the plane seen edge-on from behind covers no pixel.
  r = run("styles/toon.yaml --mesh builtin:plane --camera 165,15 --size 32x32 --write-corpus " + (dir / "empty").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("covers no pixel"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "empty"));

  EXPECT_EQ(run("--check-corpus " + (dir / "nothing").string()).status, 1);
  // A replay takes only --device; a corpus entry is one frame of a deferred STYLE.yaml.
  EXPECT_EQ(run("styles/toon.yaml --check-corpus " + dir.path().string()).status, 2);
  EXPECT_EQ(run("styles/toon.yaml --mode forward --write-corpus " + (dir / "f").string()).status, 2);
  EXPECT_FALSE(fs::exists(dir / "f"));
}

}  // namespace stylrun::test
