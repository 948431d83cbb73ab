// The surface smoothing's price (docs/accuracy-vs-time.md, "Surface scale"): for each mesh and
// scale, the exact solve's time, then conjugate gradients stopped after k iterations, their
// angle to the exact normals (mean and worst, degrees) and time; the defaults' iterations; and
// what the smoothing adds to a mesh's load (load_mesh, the mean curvature at 0 and at the scale).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "smoothing_reference.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_curvature.h"
#include "stylrun/mesh_smoothing.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Error {
  double mean = 0, worst = 0;
};

Error angles(const std::vector<stylc::independent::Vec3>& exact, const std::vector<glm::vec3>& got) {
  Error e;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double d = (exact[i][0] * got[i].x + exact[i][1] * got[i].y + exact[i][2] * got[i].z) / glm::length(got[i]);
    const double a = std::acos(std::clamp(d, -1.0, 1.0)) * 180 / 3.14159265358979;
    e.mean += a / static_cast<double>(exact.size());
    e.worst = std::max(e.worst, a);
  }
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path dir = STYLRUN_TEST_MESH_DIR;
  std::vector<std::string> meshes = {"builtin:knot", (dir / "suzanne.obj").string(), (dir / "spot.obj").string(),
                                     (dir / "teapot.obj").string(), (dir / "stanford-bunny.obj").string()};
  if (argc > 1) meshes.assign(argv + 1, argv + argc);
  std::printf("| mesh | vertices | load (ms) | curvature (ms) | scale | exact solve (ms) | default: iterations, ms, mean / worst deg |");
  std::printf(" k=5 | k=10 | k=20 | k=40 | k=80 |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : meshes) {
    auto t0 = Clock::now();
    const stylrun::Mesh mesh = stylrun::load_mesh(name);
    const double load = ms_since(t0);
    t0 = Clock::now();
    (void)stylrun::mean_curvature(mesh, 0);
    const double curvature = ms_since(t0);
    std::vector<stylc::independent::Vec3> positions;
    for (const glm::vec3& p : mesh.positions) positions.push_back({p.x, p.y, p.z});
    for (double s : {0.02, 0.05, 0.1, 0.2}) {
      t0 = Clock::now();
      const auto exact = stylc::independent::reference_smoothed_normals(positions, mesh.indices, s);
      const double exact_ms = ms_since(t0);
      stylrun::SmoothingReport report;
      t0 = Clock::now();
      const Error def = angles(exact, stylrun::smoothed_normals(mesh, s, {}, &report));
      const double def_ms = ms_since(t0);
      std::printf("| %s | %zu | %.0f | %.0f | %.2f | %.0f | %d, %.0f, %.3f / %.2f |", fs::path(name).filename().c_str(),
                  mesh.vertex_count(), load, curvature, s, exact_ms, report.iterations, def_ms, def.mean, def.worst);
      for (int k : {5, 10, 20, 40, 80}) {
        stylrun::SmoothingOptions o;
        o.tolerance = 1e-14;
        o.max_iterations = k;
        t0 = Clock::now();
        const Error e = angles(exact, stylrun::smoothed_normals(mesh, s, o));
        std::printf(" %.3f / %.2f (%.0f ms) |", e.mean, e.worst, ms_since(t0));
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return 0;
}
