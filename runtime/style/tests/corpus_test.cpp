// The conformance corpus as a driver developer uses it: entries written by --write-corpus replay
// on lavapipe and pass; an entry whose inputs no longer produce its expected image fails its row
// (and the run) while the others still pass; an entry that names a file outside its folder is
// refused; an entry is written once, completely or not at all, and only for a frame that covers
// pixels.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <functional>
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

// The CRC-32 entry.json records for a file, as --write-corpus computes it.
std::string crc_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08lx",
                crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
  return hex;
}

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
  EXPECT_EQ(woven["stylc_corpus"], 2);
  EXPECT_EQ(woven["checksums"]["expected.exr"], crc_of(dir / "woven" / "expected.exr"));
  EXPECT_EQ(woven["checksums"].size(), 13u);  // every file of the entry but entry.json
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
  // Recorded as the entry's own, so that the replay itself must find the difference.
  nlohmann::json toon = read_json(dir / "toon" / "entry.json");
  toon["checksums"]["uniforms.bin"] = crc_of(dir / "toon" / "uniforms.bin");
  write_json(dir / "toon" / "entry.json", toon);
  r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(row_of(r.out, "toon").find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(row_of(r.out, "woven").find(" pass"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 entries pass"), std::string::npos) << r.out;
  // One entry on its own.
  EXPECT_EQ(run("--check-corpus " + (dir / "woven").string()).status, 0);
}

// A style reading shadow(L) is refused before anything is written: an entry holds no shadow map.
TEST(Corpus, AShadowStyleIsRefusedAndWritesNothing) {
  TempDir dir;
  const Result r = run("styles/toon-shadow.yaml --mesh builtin:knot --size 32x32 --write-corpus " + (dir / "s").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("style 'toon-shadow' reads shadow(L), whose shadow map a corpus entry does not hold yet"),
            std::string::npos) << r.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0);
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
  entry["stylc_corpus"] = 1;  // written before entries had checksums
  write_json(dir / "toon" / "entry.json", entry);
  r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("\"stylc_corpus\" must be 2"), std::string::npos) << r.out;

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

// A FIFO where the corpus reads a file blocked --check-corpus forever (its open waits for a
// writer): every file of an entry that is not a regular file fails its row at once.
TEST(Corpus, FilesThatAreNotRegularFailTheirRowInsteadOfHanging) {
  TempDir dir;
  ASSERT_EQ(run("styles/toon.yaml --mesh builtin:knot --size 16x16 --write-corpus " + (dir / "good").string()).status, 0);
  for (const char* name : {"json", "uniforms", "gbuffer"}) fs::copy(dir / "good", dir / name);
  fs::remove(dir / "json" / "entry.json");
  ASSERT_EQ(mkfifo((dir / "json" / "entry.json").c_str(), 0600), 0);
  fs::remove(dir / "uniforms" / "uniforms.bin");
  ASSERT_EQ(mkfifo((dir / "uniforms" / "uniforms.bin").c_str(), 0600), 0);
  fs::remove(dir / "gbuffer" / "gbuffer_normal.exr");
  ASSERT_EQ(mkfifo((dir / "gbuffer" / "gbuffer_normal.exr").c_str(), 0600), 0);
  // Bounded: without the check the first row never ends (exit 124 from timeout).
  const Result r = run("--check-corpus " + dir.path().string(), "timeout 60");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(row_of(r.out, "json").find("FAIL (entry.json: not a regular file)"), std::string::npos) << r.out;
  EXPECT_NE(row_of(r.out, "uniforms").find("FAIL (uniforms.bin: not a regular file)"), std::string::npos) << r.out;
  EXPECT_NE(row_of(r.out, "gbuffer").find("not a regular file"), std::string::npos) << r.out;
  EXPECT_NE(row_of(r.out, "good").find(" pass"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 4 entries pass"), std::string::npos) << r.out;
}

// Entries that contradict themselves were replayed as if they held (issue #26): a tolerance that
// passes anything, another style's expected image, a style name or size that is not the entry's.
TEST(Corpus, EntriesContradictingThemselvesFailTheirRow) {
  TempDir dir;
  for (const char* style : {"toon", "cel"})
    ASSERT_EQ(run(std::string("styles/") + style + ".yaml --mesh builtin:knot --size 16x16 --write-corpus " + (dir / style).string()).status, 0);
  const nlohmann::json good = read_json(dir / "toon" / "entry.json");
  const auto replay = [&](const char* what, const std::function<void(nlohmann::json&)>& edit, const std::string& expect) {
    nlohmann::json j = good;
    edit(j);
    write_json(dir / "toon" / "entry.json", j);
    const Result r = run("--check-corpus " + (dir / "toon").string());
    EXPECT_EQ(r.status, 1) << what << "\n" << r.out;
    EXPECT_NE(row_of(r.out, "toon").find("FAIL (" + expect), std::string::npos) << what << "\n" << r.out;
  };
  replay("tolerance 1e308", [](nlohmann::json& j) { j["tolerance"] = 1e308; },
         "entry.json: \"tolerance\" must be a number from 0 to 0.062745 (16/255), got 1e+308");
  replay("a renamed style", [](nlohmann::json& j) { j["style"] = "cel"; },
         "entry.json: \"style\" is \"cel\", but its manifest is of style \"toon\"");
  replay("another size", [](nlohmann::json& j) { j["size"] = {32, 32}; }, "entry.json: \"size\" is [32,32], but its G-buffer is 16x16");
  replay("no checksums", [](nlohmann::json& j) { j.erase("checksums"); }, "entry.json: \"checksums\" (file: CRC-32) is missing");
  // cel's expected image in toon's entry: a file the entry was not written with.
  fs::copy_file(dir / "cel" / "expected.exr", dir / "toon" / "expected.exr", fs::copy_options::overwrite_existing);
  replay("another style's expected image", [](nlohmann::json&) {}, "expected.exr: its CRC-32 is " + crc_of(dir / "cel" / "expected.exr"));
  fs::copy_file(dir / "cel" / "cel.spv", dir / "toon" / "cel.spv");
  replay("a file added", [](nlohmann::json&) {}, "cel.spv: not in entry.json's \"checksums\"");
  // The refusal at the source: --write-corpus takes no tolerance that passes anything.
  const Result w = run("styles/toon.yaml --size 16x16 --tolerance 1 --write-corpus " + (dir / "loose").string());
  EXPECT_EQ(w.status, 2) << w.out;
  EXPECT_NE(w.out.find("an entry's --tolerance is at most 16/255"), std::string::npos) << w.out;
  EXPECT_FALSE(fs::exists(dir / "loose"));
}

// The two generated styles (tests/stylegen seeds 200089 and 200206) that `make corpus` refused:
// a value map's output on a colour map's hard step or one-texel paint, where the +-1e-4 allowance
// must be carried through the value map's slope into the colour lookup. Written and replayed
// here as the corpus script does (the knot, the generator's view, 128x128).
TEST(Corpus, ChainedHardStepsOfGeneratedStylesAreWrittenAndPass) {
  TempDir dir;
  for (const auto& [seed, camera] : {std::pair{"200089", "168,34"}, std::pair{"200206", "3,-50"}}) {
    const std::string style = std::string(STYLC_SOURCE_DIR) + "/runtime/style/tests/styles/stylegen-" + seed + ".yaml";
    const Result v = run(style + " --mesh builtin:knot --camera " + camera + " --size 128x128 --validate");
    EXPECT_EQ(v.status, 0) << seed << "\n" << v.out;
    EXPECT_NE(v.out.find("tolerance 0.007843 (2.00/255): passed"), std::string::npos) << seed << "\n" << v.out;
    const Result w = run(style + " --mesh builtin:knot --camera " + camera + " --size 128x128 --write-corpus " +
                         (dir / seed).string());
    EXPECT_EQ(w.status, 0) << seed << "\n" << w.out;
  }
  const Result r = run("--check-corpus " + dir.path().string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 of 2 entries pass"), std::string::npos) << r.out;
}

}  // namespace stylrun::test
