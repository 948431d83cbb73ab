// stylfit: infers a style from painted examples (RR-9225 sec. 10.4).
// Exit status: 0 success, 1 input errors, 2 usage errors. Outputs are written atomically, and
// only once everything has succeeded.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "stylc/compiler.h"
#include "stylc/output.h"
#include "stylfit/fit.h"
#include "stylrun/error.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kHelp = R"(usage: stylfit --mesh M --sample VIEW.json=PAINTING.png [--sample ...] -o STYLE.yaml
               [--report REPORT.md] [--max-layers N] [--progress]

Infers a style whose render reproduces the paintings: each sample is a view (the view.json that
`stylrun --debug-views DIR` writes into DIR, or `--export-view FILE`) and a painting of that view,
PNG or EXR, at the size the view was rendered; its alpha is the painted mask, so sparse strokes
work. The style's lights are named as in the samples.

  --mesh M            the mesh the views show (a file, or builtin:NAME as stylrun takes it)
  --sample V=P        a view and its painting; at most 8
  -o STYLE.yaml       the style written
  --report FILE.md    what was fitted, held-out errors, near-ties, regions no style expresses
  --max-layers N      at most N layers (1..4, default 4)
  --progress          the stage and the candidates tried, on standard error (the default when
                      it is a terminal)
  --help, --version
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string mesh, output, report;
  std::vector<std::pair<std::string, std::string>> samples;
  int max_layers = 4;
  bool help = false, version = false, progress = false;
};

// VIEW.json=PAINTING, split after ".json" when there is one, so that a '=' in a folder name works;
// npos when it is not of that form.
size_t sample_split(const std::string& v) {
  size_t eq = v.find(".json=");
  eq = eq != std::string::npos ? eq + 5 : v.find('=');
  return eq == 0 || eq == std::string::npos || eq + 1 >= v.size() ? std::string::npos : eq;
}

Options parse(int argc, char** argv) {
  Options o;
  CLI::App app("stylfit", "stylfit");
  app.set_help_flag();  // kHelp instead: its layout is the documented one
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last one given wins
  app.add_flag("-h,--help", o.help);
  app.add_flag("--version", o.version);
  app.add_flag("--progress", o.progress);
  app.add_option("--mesh", o.mesh);
  app.add_option("-o,--output", o.output);
  app.add_option("--report", o.report);
  app.add_option("--max-layers", o.max_layers)->check(CLI::Validator(
      [](std::string& v) { return v.size() == 1 && v[0] >= '1' && v[0] <= '4' ? "" : "takes 1 to 4, not '" + v + "'"; }, "1..4"));
  std::vector<std::string> samples;
  app.add_option("--sample", samples)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false)  // one value each: --sample V=P --sample V=P
      ->check(CLI::Validator(
          [](std::string& v) { return sample_split(v) != std::string::npos ? "" : "takes VIEW.json=PAINTING.png, not '" + v + "'"; },
          "VIEW.json=PAINTING"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& v : samples) o.samples.emplace_back(v.substr(0, sample_split(v)), v.substr(sample_split(v) + 1));
  if (o.help || o.version) return o;
  if (o.mesh.empty()) throw UsageError("--mesh is required");
  if (o.samples.empty()) throw UsageError("give at least one --sample VIEW.json=PAINTING.png");
  if (o.output.empty()) throw UsageError("-o STYLE.yaml is required");
  return o;
}

// The outputs as stylc checks and writes its own (docs/limits.md, "Outputs (stylc)"): none may be
// an input or the other output, or an existing folder, device or FIFO, and they are written to
// temporaries and renamed into place together.
void add_outputs(stylc::OutputSet& set, const Options& o, const std::string& style, const std::string& report) {
  set.protect(o.mesh);
  for (const auto& [view, painting] : o.samples) {
    set.protect(view);
    set.protect(painting);
    set.protect((fs::path(view).parent_path() / "gbuffer_normal.png").string());  // read to check the size
  }
  set.add_text(o.output, style);
  if (!o.report.empty()) set.add_text(o.report, report);
}

// Checked before anything is read, so that a run that could not write its outputs fails at once.
bool check_outputs(const Options& o, std::string& error) {
  stylc::OutputSet set;
  add_outputs(set, o, "", "");
  return set.check(error);
}

// What the fit is doing, on standard error: one line rewritten in place on a terminal, else a
// line per stage (and its end), so that a log stays short.
class ProgressLine {
 public:
  explicit ProgressLine(bool on) : on_(on), tty_(isatty(STDERR_FILENO)) {}
  bool on() const { return on_; }
  void show(const std::string& stage, size_t done, size_t total) {
    const auto now = std::chrono::steady_clock::now();
    const bool changed = stage != stage_;
    if (tty_) {
      if (!changed && done != total && now - last_ < std::chrono::milliseconds(100)) return;
      std::cerr << "\r\033[Kstylfit: " << stage << " " << done << "/" << total << std::flush;
      open_ = true;
    } else if (changed) {
      const double s = std::chrono::duration<double>(now - start_).count();
      std::cerr << "stylfit: " << stage << " (" << total << "), at " << std::fixed << std::setprecision(1) << s << " s\n"
                << std::defaultfloat;
    }
    stage_ = stage;
    last_ = now;
  }
  void done() {
    if (open_) std::cerr << "\r\033[K" << std::flush;
    open_ = false;
  }
  ~ProgressLine() { done(); }

 private:
  bool on_, tty_, open_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point last_, start_ = std::chrono::steady_clock::now();
};

int run(const Options& o) {
  // Counted before any is read: each costs a G-buffer and every candidate's values.
  if (o.samples.size() > stylfit::kMaxSamples)
    throw stylfit::InputError("stylfit: error: " + std::to_string(o.samples.size()) + " samples, more than the limit of " +
                              std::to_string(stylfit::kMaxSamples));
  std::vector<stylfit::Sample> samples;
  for (const auto& [view, painting] : o.samples) samples.push_back(stylfit::load_sample(view, painting));
  stylfit::check_samples(samples);
  const stylfit::Scene scene(o.mesh);
  stylfit::FitOptions fo;
  fo.select.max_layers = o.max_layers;
  ProgressLine progress(o.progress || isatty(STDERR_FILENO));
  if (progress.on()) fo.select.progress = [&](const std::string& stage, size_t done, size_t total) { progress.show(stage, done, total); };
  const stylfit::FitResult fit = stylfit::fit_style(scene, samples, fo);
  progress.done();
  const std::string style = stylfit::style_text(fit, samples, fs::path(o.output).stem().string());
  // The style must compile as written, or it is stylfit's bug, never the user's file.
  stylfit::compile_text(style, stylfit::printable_path(o.output));
  stylc::OutputSet out;
  add_outputs(out, o, style, o.report.empty() ? "" : stylfit::report_text(fit, samples, o.mesh, o.output));
  if (std::string error; !out.commit(error)) throw stylfit::InputError("stylfit: error: " + error);
  for (size_t j = 0; j < fit.selection.layers.size(); ++j)
    std::cout << "layer " << j + 1 << ": " << fit.behavior(j) << " (" << (j ? stylfit::blend_name(fit.selection.layers[j].blend) : "base")
              << ", "
              << (fit.selection.layers[j].map.banded              ? "banded"
                  : fit.selection.layers[j].map.edge_width > 0 ? "banded, ramped edges"
                                                                 : "smooth")
              << "), held-out RMSE "
              << fit.selection.layers[j].cv_rmse << "\n";
  for (const auto& f : fit.flags)
    std::cout << "stylfit: warning: " << samples[f.sample].painting_file << ": " << f.pixels
              << " painted pixels no style reproduces (a cast shadow?), see the report\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "stylfit: error: " << e.what() << "\nstylfit: note: run 'stylfit --help' for usage\n";
    return 2;
  }
  if (o.help) {
    std::cout << kHelp;
    return 0;
  }
  if (o.version) {
    std::cout << "stylfit " << stylc::version() << "\n";
    return 0;
  }
  if (std::string error; !check_outputs(o, error)) {
    std::cerr << "stylfit: error: " << error << "\n";
    return 2;
  }
  // Before the Vulkan driver starts its threads, which inherit the blocked signals.
  stylc::handle_termination_signals();
  try {
    return run(o);
  } catch (const stylfit::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const stylrun::Error& e) {
    std::cerr << "stylfit: error: " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "stylfit: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "stylfit: error: " << e.what() << "\n";
  }
  return 1;
}
