// An engine compiling a style at run time, for hot reload: the compiler library in-process, no
// files written, the last good result kept while the style has errors, the diagnostics as data.
//
//   hot_reload STYLE.yaml            compile once, print what an engine would upload, exit
//   hot_reload STYLE.yaml --watch    recompile whenever the file changes (Ctrl-C to stop)
#include <stylc/compiler.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

// What an engine does with a compiled style: one pipeline per pass, the atlas as a texture, the
// uniform block filled from the manifest's semantics. Here it only says so.
void upload(const stylc::CompileResult& r) {
  std::cout << "compiled '" << r.module.name << "': " << r.passes.size() << " pass(es)";
  for (const stylc::PassArtifact& p : r.passes) std::cout << ", " << p.name << " (" << p.spirv.size() * 4 << " bytes of SPIR-V)";
  if (r.atlas) std::cout << ", atlas " << r.atlas->width << "x" << r.atlas->height;
  if (r.resources.uniforms) std::cout << ", uniform block of " << r.resources.uniforms->layout.size << " bytes";
  std::cout << "\n";
}

// Diagnostics are data: an editor can underline them, a console print them.
void report(const stylc::CompileResult& r) {
  for (const stylc::Diagnostic& d : r.diagnostics.all()) {
    std::cout << "diagnostic: line " << d.span.line << ", column " << d.span.column << ": " << d.message << "\n";
    for (const stylc::Diagnostic& n : d.notes) std::cout << "  note: " << n.message << "\n";
  }
}

// Returns whether the compile succeeded; a failed one leaves `good` as it was.
bool reload(const std::string& path, std::optional<stylc::CompileResult>& good) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  stylc::CompileOptions o;
  o.style_path = path;         // for messages and images relative to the style
  o.style_text = text.str();   // the engine may have the text from anywhere (an asset pack)
  o.target = "spirv";
  stylc::CompileResult r = stylc::compile(o);
  report(r);
  if (!r.ok) {
    std::cout << (good ? "keeping the last good version\n" : "no good version yet\n");
    return false;
  }
  upload(r);
  good = std::move(r);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: hot_reload STYLE.yaml [--watch]\n";
    return 2;
  }
  const std::string path = argv[1];
  const bool watch = argc > 2 && std::string(argv[2]) == "--watch";
  std::optional<stylc::CompileResult> good;
  const bool ok = reload(path, good);
  if (!watch) return ok ? 0 : 1;
  // Watch what the last good compile read: the style and every image it names (an edited image
  // map changes the atlas).
  auto stamps = [&] {
    std::vector<std::filesystem::file_time_type> out;
    std::error_code ec;
    out.push_back(std::filesystem::last_write_time(path, ec));
    if (good)
      for (const std::string& d : good->dependencies) out.push_back(std::filesystem::last_write_time(d, ec));
    return out;
  };
  auto last = stamps();
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto now = stamps();
    if (now == last) continue;
    reload(path, good);
    last = stamps();
  }
}
