// The long run of the random style generator (`make fuzz-styles`, scripts/fuzz-styles.sh):
// checks STYLES generated styles from SEED as the ctest sample does (compile, render with the
// validation layer, finite pixels, CPU reference) and optionally metamorphic pairs, prints the
// failures with their seeds, and writes the run's figures into a Markdown report.
//
//   stylegen_run --print SEED                 the style of SEED (and its scene, as a comment)
//   stylegen_run --check FILE [--mesh M] [--orbit AZ,EL]   one style file, the same checks
//   stylegen_run [--styles N] [--seed S] [--pairs N] [--size PX] [--max-seconds T] [--report FILE]
// --max-seconds stops early (the report then counts the styles actually tried).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "known_bugs.h"
#include "rewrites.h"
#include "sample.h"
#include "style_check.h"

namespace {

using namespace stylegen;

struct Args {
  std::optional<uint64_t> print;
  std::optional<std::string> check_file;
  Scene scene{"builtin:knot", 30, 20};
  uint64_t styles = 5000, seed = 100000, pairs = 0, max_seconds = 0;
  uint32_t size = 40;
  std::string report;
  std::string command;
};

[[noreturn]] void usage(const std::string& error) {
  std::fprintf(stderr,
               "stylegen_run: %s\nusage: stylegen_run --print SEED\n"
               "       stylegen_run --check FILE [--mesh MESH] [--orbit AZ,EL] [--size PX]\n"
               "       stylegen_run [--styles N] [--seed S] [--pairs N] [--size PX] [--max-seconds T] [--report FILE.md]\n",
               error.c_str());
  std::exit(2);
}

uint64_t number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (!*text || *end) usage("bad number for " + flag + ": '" + text + "'");
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 0; i < argc; ++i) a.command += (i ? " " : "") + std::string(argv[i]);
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(f + " needs a value");
      return argv[++i];
    };
    if (f == "--print") a.print = number(f, value());
    else if (f == "--check") a.check_file = value();
    else if (f == "--mesh") a.scene.mesh = value();
    else if (f == "--orbit") {
      if (std::sscanf(value(), "%f,%f", &a.scene.azimuth_deg, &a.scene.elevation_deg) != 2) usage("--orbit takes AZ,EL");
    } else if (f == "--styles") a.styles = number(f, value());
    else if (f == "--seed") a.seed = number(f, value());
    else if (f == "--pairs") a.pairs = number(f, value());
    else if (f == "--size") a.size = static_cast<uint32_t>(number(f, value()));
    else if (f == "--report") a.report = value();
    else if (f == "--max-seconds") a.max_seconds = number(f, value());
    else usage("unknown argument '" + f + "'");
  }
  if (a.size < 8 || a.size > 1024) usage("--size is 8..1024");
  return a;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) usage("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string machine_description(const stylrun::Context& ctx) {
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  const char* lp = std::getenv("LP_NUM_THREADS");
  return cpu + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " CPUs online, LP_NUM_THREADS=" +
         (lp ? lp : "unset") + "; " + ctx.driver_description() + "; validation layer on, synchronization validation " +
         (ctx.synchronization_validation_enabled() ? "on" : "off");
}

struct Failure {
  uint64_t seed;
  std::string kind;  // "style" or "pair"
  std::string stage;
};

// Written to a temporary file beside the report and renamed: never a half-written report.
void write_report(const Args& a, const std::string& machine, uint64_t tried, uint64_t reference_checked,
                  uint64_t pairs_tried, const std::map<std::string, uint64_t>& known_bugs,
                  const std::vector<Failure>& failures, double seconds) {
  std::ostringstream md;
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "# Generated styles: the last long run\n\n"
     << "The grammar-based random style generator of `tests/stylegen/` (issue #5, section 4) writes a\n"
     << "valid style from each seed, using every feature of docs/style-format.md (of the quality\n"
     << "knobs, those the reference follows: not `curvature_mapping: rational` or `acos: builtin`,\n"
     << "whose error docs/accuracy-vs-time.md measures). Each style must\n"
     << "compile (the SPIR-V of every pass is validated), render on lavapipe with zero messages from\n"
     << "the Vulkan validation layer (synchronization validation on), give finite pixels only, and\n"
     << "match the double-precision CPU reference within 2/255, layer by layer and in the final image\n"
     << "(`stylrun::validate`, with its step-bias rule). Styles using `acos: approx` below degree 3\n"
     << "trade accuracy by design and skip only the reference comparison. Metamorphic pairs (a style\n"
     << "and a rewrite that must not change its image: commuted multiply/screen, identity value maps,\n"
     << "`invert(invert(a))`, opacity split across two layers) must render the same image.\n\n"
     << "`make test` runs a fixed sample (tests/stylegen/sample.h: " << kSampleSize << " styles, " << kPairCount
     << " pairs); this page\n"
     << "is written by `make fuzz-styles` (`scripts/fuzz-styles.sh`, `STYLES=N SEED=S PAIRS=P`).\n"
     << "Reproduce one style with `stylegen_run --print SEED`.\n\n"
     << "| | |\n|---|---|\n"
     << "| date | " << date << " |\n"
     << "| machine | " << machine << " |\n"
     << "| command | `" << a.command << "` |\n"
     << "| image size | " << a.size << "x" << a.size << " |\n"
     << "| stopped early | " << (a.max_seconds && (tried < a.styles || pairs_tried < a.pairs) ? "yes, at --max-seconds " + std::to_string(a.max_seconds) : std::string("no")) << " |\n"
     << "| styles tried | " << tried << " (seeds " << a.seed << " to " << a.seed + tried - 1 << ") |\n"
     << "| compared with the reference | " << reference_checked << " |\n"
     << "| metamorphic pairs tried | " << pairs_tried << " |\n"
     << "| failures | " << failures.size() << " |\n";
  for (const auto& [bug, n] : known_bugs) md << "| skipped: known stylc bug | " << n << " (" << bug << ") |\n";
  md
     << "| wall time | " << std::lround(seconds) << " s (" << (tried + pairs_tried ? seconds * 1000 / static_cast<double>(tried + pairs_tried) : 0)
     << " ms per style or pair) |\n";
  if (!failures.empty()) {
    md << "\n## Failures\n\n| seed | what | stage |\n|---|---|---|\n";
    for (const Failure& f : failures) md << "| " << f.seed << " | " << f.kind << " | " << f.stage << " |\n";
  }
  const std::filesystem::path path(a.report), tmp(a.report + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << md.str();
    if (!out) {
      std::fprintf(stderr, "stylegen_run: cannot write %s\n", tmp.c_str());
      return;
    }
  }
  std::filesystem::rename(tmp, path);
}

// A pair fails when the two images differ on pixels whose reference is stable (see the
// metamorphic ctest for why those pixels and this tolerance).
std::optional<std::string> check_pair(StyleChecker& checker, uint64_t seed) {
  const StyleModel a = generate(seed);
  const RewrittenStyle b = rewrite(a, seed);
  const Scene scene = generate_scene(seed);
  CheckResult fa, fb;
  auto ra = checker.render(to_yaml(a), scene, fa);
  if (!ra) return "original: " + fa.stage + ": " + fa.message;
  auto rb = checker.render(to_yaml(b.style), scene, fb);
  if (!rb) return "rewritten: " + fb.stage + ": " + fb.message;
  const std::vector<bool> unstable = unstable_pixels(*ra, 2.0 / 255.0);
  double worst = 0;
  for (size_t i = 0; i < ra->color.pixels.size(); ++i) {
    if (unstable[i / 4]) continue;
    const double d = std::abs(static_cast<double>(ra->color.pixels[i]) - rb->color.pixels[i]);
    if (!(d <= worst)) worst = d;
  }
  if (worst <= 1e-3) return std::nullopt;
  std::string msg = "images differ by " + std::to_string(worst) + " after:\n";
  for (const std::string& s : b.applied) msg += "  " + s + "\n";
  return msg + "--- original ---\n" + to_yaml(a) + "--- rewritten ---\n" + to_yaml(b.style);
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  if (a.print) {
    const Scene s = generate_scene(*a.print);
    std::printf("# stylegen seed %llu: check with --mesh %s --orbit %g,%g\n%s", static_cast<unsigned long long>(*a.print),
                s.mesh.c_str(), s.azimuth_deg, s.elevation_deg, to_yaml(generate(*a.print)).c_str());
    return 0;
  }
  stylrun::ContextOptions options;
  options.validation = true;
  stylrun::Context ctx(options);
  if (!ctx.validation_enabled()) usage("the Vulkan validation layer is not available");
  StyleChecker checker(ctx, {a.size});

  if (a.check_file) {
    const std::string yaml = read_file(*a.check_file);
    const CheckResult r = checker.check(yaml, a.scene, true, *a.check_file);
    std::printf("%s: %s%s%s\n", a.check_file->c_str(), r.ok ? "ok" : "FAILED at ", r.stage.c_str(),
                r.ok ? "" : ("\n" + r.message).c_str());
    return r.ok ? 0 : 1;
  }

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<Failure> failures;
  uint64_t tried = 0, pairs_tried = 0, reference_checked = 0;
  std::map<std::string, uint64_t> known_bugs;  // skipped styles and pairs, by bug
  // Pairs are interleaved with the first styles, so a run cut short by --max-seconds has both.
  for (uint64_t k = 0; k < std::max(a.styles, a.pairs); ++k) {
    if (a.max_seconds && elapsed() > static_cast<double>(a.max_seconds)) {
      std::fprintf(stderr, "stopping after %.0f s (--max-seconds)\n", elapsed());
      break;
    }
    const uint64_t seed = a.seed + k;
    const StyleModel style = generate(seed);
    if (k < a.styles) {
      ++tried;
      if (auto bug = known_bug(style)) {
        ++known_bugs[*bug];
      } else {
        const std::string yaml = to_yaml(style);
        const Scene scene = generate_scene(seed);
        const CheckResult r = checker.check(yaml, scene, reference_exact(style));
        reference_checked += r.reference_checked;
        if (!r.ok) {
          failures.push_back({seed, "style", r.stage});
          std::fprintf(stderr, "FAIL %s\n", describe_failure(seed, scene, yaml, r).c_str());
        }
      }
    }
    if (k < a.pairs) {
      ++pairs_tried;
      const RewrittenStyle rewritten = rewrite(style, seed);
      if (auto bug = known_bug(style) ? known_bug(style) : known_bug(rewritten.style)) {
        ++known_bugs[*bug];
      } else if (uses_distance(style)) {  // check_pair weighs pixels by the CPU reference
        ++known_bugs["pair with the distance passes, which the CPU reference cannot evaluate yet"];
      } else if (auto msg = check_pair(checker, seed)) {
        failures.push_back({seed, "pair", "images differ"});
        std::fprintf(stderr, "FAIL pair seed %llu: %s\n", static_cast<unsigned long long>(seed), msg->c_str());
      }
    }
    if ((k + 1) % 100 == 0)
      std::fprintf(stderr, "%llu styles, %llu pairs, %zu failures, %.0f s\n", static_cast<unsigned long long>(tried),
                   static_cast<unsigned long long>(pairs_tried), failures.size(), elapsed());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("styles tried: %llu (%llu against the reference), pairs tried: %llu, failures: %zu, wall time: %.0f s\n",
              static_cast<unsigned long long>(tried), static_cast<unsigned long long>(reference_checked),
              static_cast<unsigned long long>(pairs_tried), failures.size(), seconds);
  for (const auto& [bug, n] : known_bugs)
    std::printf("  skipped %llu (known stylc bug: %s)\n", static_cast<unsigned long long>(n), bug.c_str());
  for (const Failure& f : failures)
    std::printf("  failed: %s seed %llu (%s)\n", f.kind.c_str(), static_cast<unsigned long long>(f.seed), f.stage.c_str());
  if (!a.report.empty()) write_report(a, machine_description(ctx), tried, reference_checked, pairs_tried, known_bugs, failures, seconds);
  return failures.empty() ? 0 : 1;
}
