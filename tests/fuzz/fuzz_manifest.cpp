// libFuzzer target on manifest parsing (stylrun --manifest): the input bytes are a manifest,
// written into FUZZ_MANIFEST_DIR, where scripts/fuzz.sh has compiled every example style (so the
// shaders and atlases a manifest names are there to be loaded, validated and reflected). Each
// unit must give a plan or a stylrun::Error; no Vulkan object is made (load_plan checks the
// manifest against its shaders before anything is created, which is the point).
#include <cstdlib>

#include "fuzz_file_input.h"
#include "stylrun/error.h"
#include "stylrun/style_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path dir = [] {
    const char* d = std::getenv("FUZZ_MANIFEST_DIR");
    if (!d) stylc::fuzz::broken("setup", "FUZZ_MANIFEST_DIR is not set (scripts/fuzz.sh sets it)");
    return std::filesystem::path(d);
  }();
  const std::filesystem::path path = dir / ("unit-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const stylrun::StylePlan plan = stylrun::load_plan(path);
    if (plan.passes.empty()) stylc::fuzz::broken("load_plan", "gave a plan without passes");
  } catch (const stylrun::Error&) {
  } catch (const std::exception& e) {
    stylc::fuzz::broken("an exception that is not stylrun::Error", e.what());
  }
  return 0;
}
