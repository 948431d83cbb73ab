#include "bench/options.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace bench {

Options parse_command_line(int argc, char** argv) {
  Options o;
  CLI::App app("", argc > 0 ? argv[0] : "bench");
  app.set_help_flag();  // each program's own usage text instead
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string size;
  app.add_flag("-h,--help", o.help);
  app.add_option("--styles", o.styles);
  app.add_option("--repeats", o.repeats)->check(CLI::Range(0, 1000000));
  app.add_option("--warmup", o.warmup)->check(CLI::Range(0, 1000000));
  app.add_option("--mesh", o.mesh);
  app.add_option("--out", o.out);
  app.add_option("--size", size);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  o.repeats = std::max(1, o.repeats);
  if (!size.empty()) {
    const auto part = [](const std::string& s, uint32_t& v) {
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      return !s.empty() && ec == std::errc() && end == s.data() + s.size();
    };
    const size_t x = size.find('x');
    if (x == std::string::npos || !part(size.substr(0, x), o.width) || !part(size.substr(x + 1), o.height))
      throw UsageError("--size takes WxH, e.g. 1920x1080");
    if (o.width == 0 || o.height == 0 || o.width > 8192 || o.height > 8192) throw UsageError("--size must be between 1x1 and 8192x8192");
  }
  return o;
}

Options parse_options(int argc, char** argv, const std::string& usage) {
  try {
    const Options o = parse_command_line(argc, argv);
    if (o.help) {
      std::fputs(usage.c_str(), stdout);
      std::exit(0);
    }
    return o;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n%s", e.what(), usage.c_str());
    std::exit(2);
  }
}

int run_program(const char* program, int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace bench
