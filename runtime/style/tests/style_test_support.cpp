#include "style_test_support.h"

#include <sys/wait.h>

#include <cstdio>

#include <algorithm>
#include <filesystem>

#include "stylrun/gpu_mesh.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_smoothing.h"

namespace stylrun::test {

namespace {
stylc::CompileResult compile_with(stylc::CompileOptions o) {
  o.target = "spirv";
  o.output_path = "/nonexistent/out.spv";
  stylc::CompileResult r = stylc::compile(o);
  EXPECT_TRUE(r.ok) << r.diagnostics_text;
  return r;
}
}  // namespace

stylc::CompileResult compile_file(const std::string& path, stylc::ShadingMode mode) {
  stylc::CompileOptions o;
  o.style_path = path;
  o.mode = mode;
  return compile_with(o);
}

stylc::CompileResult compile_file(const std::string& path, const std::vector<std::string>& quality) {
  stylc::CompileOptions o;
  o.style_path = path;
  o.quality.settings = quality;
  return compile_with(o);
}

stylc::CompileResult compile_text(const std::string& yaml) {
  stylc::CompileOptions o;
  o.style_path = "test.yaml";
  o.style_text = yaml;
  return compile_with(o);
}

Rendered render(stylc::CompileResult compiled, const std::string& mesh_name, uint32_t size, const ViewSettings& view,
                RowOrder rows, GBufferPrecision precision) {
  return render(std::move(compiled), mesh_name, VkExtent2D{size, size}, view, rows, precision);
}

Rendered render(stylc::CompileResult compiled, const std::string& mesh_name, VkExtent2D size, const ViewSettings& view,
                RowOrder rows, GBufferPrecision precision) {
  Rendered r;
  r.compiled = std::move(compiled);
  r.plan = std::make_unique<StylePlan>(plan_from(r.compiled));
  r.renderer = std::make_unique<StyleRenderer>(gpu(), *r.plan, size, rows, precision);
  Mesh mesh = load_mesh(mesh_name);
  apply_surface_scale(mesh, r.plan->surface_scale);
  GpuMesh gpu_mesh(gpu(), mesh);
  ViewSettings v = view;
  if (view.orbit.azimuth_deg == 0 && view.orbit.elevation_deg == 0 && !view.orbit.distance) {
    v.orbit.azimuth_deg = 30;
    v.orbit.elevation_deg = 20;
  }
  r.frame = r.renderer->render(gpu_mesh, bounding_sphere(mesh), v);
  r.color = r.renderer->color();
  return r;
}

Result run(const std::string& args, const std::string& env) {
  Result r;
  FILE* p = popen((env + " " + STYLRUN_BINARY + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

std::vector<std::string> example_styles() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(STYLC_SOURCE_DIR) + "/styles"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string style_test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace stylrun::test
