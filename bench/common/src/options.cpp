#include "bench/options.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace bench {
namespace {
[[noreturn]] void usage_error(const std::string& usage, const std::string& message) {
  std::fprintf(stderr, "error: %s\n%s", message.c_str(), usage.c_str());
  std::exit(2);
}

int positive(const std::string& usage, const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || n < 0 || n > 1000000) usage_error(usage, flag + " takes a non-negative integer, got '" + v + "'");
  return static_cast<int>(n);
}
}  // namespace

Options parse_options(int argc, char** argv, const std::string& usage) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(usage.c_str(), stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) usage_error(usage, "unknown option or missing value: " + a);
    const std::string v = argv[++i];
    if (a == "--styles") o.styles = v;
    else if (a == "--repeats") o.repeats = std::max(1, positive(usage, a, v));
    else if (a == "--warmup") o.warmup = positive(usage, a, v);
    else if (a == "--mesh") o.mesh = v;
    else if (a == "--out") o.out = v;
    else if (a == "--size") {
      const auto x = v.find('x');
      if (x == std::string::npos) usage_error(usage, "--size takes WxH, e.g. 1920x1080");
      o.width = static_cast<uint32_t>(positive(usage, a, v.substr(0, x)));
      o.height = static_cast<uint32_t>(positive(usage, a, v.substr(x + 1)));
      if (o.width == 0 || o.height == 0 || o.width > 8192 || o.height > 8192)
        usage_error(usage, "--size must be between 1x1 and 8192x8192");
    } else {
      usage_error(usage, "unknown option " + a);
    }
  }
  return o;
}

}  // namespace bench
