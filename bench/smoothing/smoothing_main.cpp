// The surface smoothing's price (docs/accuracy-vs-time.md, "Surface scale"), written as the
// fragment smoothing.md for scripts/measure-accuracy.sh: per mesh and scale, the exact solve's
// time, stylrun's conjugate gradients with the default stopping rule and stopped after k
// iterations (the angle to the exact normals, mean and worst, degrees); what it adds to a load;
// and the bunny against a copy simplified to a quarter of its triangles at the same scale.
// --out DIR writes DIR/smoothing.md (else stdout); --size, --repeats and --styles, which every
// bench program takes, do not apply; other arguments are meshes.
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "smoothing_reference.h"
#include "stylrun/mesh.h"
#include "stylrun/mesh_curvature.h"
#include "stylrun/mesh_smoothing.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double degrees(glm::dvec3 a, glm::dvec3 b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / 3.14159265358979;
}

// Mean / worst angle of stylrun's normals to the exact ones.
std::string angles(const std::vector<stylc::independent::Vec3>& exact, const std::vector<glm::vec3>& got) {
  double mean = 0, worst = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double a = degrees(glm::dvec3(exact[i][0], exact[i][1], exact[i][2]), glm::dvec3(got[i]));
    mean += a / static_cast<double>(exact.size());
    worst = std::max(worst, a);
  }
  return fixed(mean, 3) + " / " + fixed(worst, 2);
}

void price(const std::string& name, std::ostream& table, std::ostream& loads) {
  auto t0 = Clock::now();
  const stylrun::Mesh mesh = stylrun::load_mesh(name);
  const double load = ms_since(t0);
  t0 = Clock::now();
  (void)stylrun::mean_curvature(mesh, 0);
  const double curvature = ms_since(t0);
  std::vector<stylc::independent::Vec3> positions;
  for (const glm::vec3& p : mesh.positions) positions.push_back({p.x, p.y, p.z});
  const std::string label = fs::path(name).stem().string() + " (" + std::to_string(mesh.vertex_count()) + ")";
  loads << "| " << label << " | " << fixed(load, 0) << " | " << fixed(curvature, 0);
  for (double s : {0.02, 0.05, 0.1, 0.2}) {
    t0 = Clock::now();
    const auto exact = stylc::independent::reference_smoothed_normals(positions, mesh.indices, s);
    const double exact_ms = ms_since(t0);
    stylrun::SmoothingReport report;
    t0 = Clock::now();
    const std::vector<glm::vec3> fast = stylrun::smoothed_normals(mesh, s, {}, &report);
    const double fast_ms = ms_since(t0);
    loads << " | " << fixed(fast_ms, 0);
    table << "| " << label << " | " << s << " | " << fixed(exact_ms, 0) << " | " << report.iterations << ", "
          << fixed(fast_ms, 0) << ", " << angles(exact, fast) << " |";
    for (int k : {10, 20, 40, 80}) {
      stylrun::SmoothingOptions o;
      o.tolerance = 1e-14;
      o.max_iterations = k;
      table << " " << angles(exact, stylrun::smoothed_normals(mesh, s, o)) << " |";
    }
    table << "\n";
  }
  loads << " |\n";
}

// The bunny and meshopt_simplify's quarter of it, which keeps a subset of its vertices in place:
// the angle between their smoothed normals at the kept vertices.
void tessellation(const std::string& name, std::ostream& out) {
  const stylrun::Mesh fine = stylrun::load_mesh(name);
  stylrun::Mesh coarse = fine;
  coarse.indices.resize(meshopt_simplify(coarse.indices.data(), fine.indices.data(), fine.indices.size(),
                                         &fine.positions[0].x, fine.vertex_count(), sizeof(glm::vec3),
                                         fine.indices.size() / 4, 0.01f));
  std::vector<bool> kept(fine.vertex_count(), false);
  for (uint32_t i : coarse.indices) kept[i] = true;
  out << "| scale | mean ° | 99th percentile ° | worst ° |\n|---|---|---|---|\n";
  for (double s : {0.0, 0.02, 0.05, 0.1}) {
    // Scale 0: each mesh's own smooth normals, the copy's recomputed from its faces.
    stylrun::Mesh own = coarse;
    stylrun::compute_smooth_normals(own);
    const std::vector<glm::vec3> a = s > 0 ? stylrun::smoothed_normals(fine, s) : fine.normals;
    const std::vector<glm::vec3> b = s > 0 ? stylrun::smoothed_normals(coarse, s) : own.normals;
    std::vector<double> e;
    for (size_t i = 0; i < kept.size(); ++i)
      if (kept[i]) e.push_back(degrees(glm::dvec3(a[i]), glm::dvec3(b[i])));
    std::sort(e.begin(), e.end());
    double mean = 0;
    for (double x : e) mean += x / static_cast<double>(e.size());
    out << "| " << (s > 0 ? fixed(s, 2) : std::string("0 (own normals)")) << " | " << fixed(mean, 2) << " | "
        << fixed(e[e.size() * 99 / 100], 1) << " | " << fixed(e.back(), 1) << " |\n";
  }
  out << "\n(" << coarse.triangle_count() << " of " << fine.triangle_count() << " triangles, "
      << std::count(kept.begin(), kept.end(), true) << " kept vertices.)\n";
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = STYLRUN_TEST_MESH_DIR;
  std::vector<std::string> meshes;
  std::string out_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if ((a == "--size" || a == "--repeats" || a == "--styles") && i + 1 < argc) ++i;
    else meshes.push_back(a);
  }
  if (meshes.empty()) {
    meshes = {"builtin:knot"};
    for (const char* m : {"suzanne.obj", "spot.obj", "teapot.obj", "stanford-bunny.obj"})
      if (fs::exists(dir / m)) meshes.push_back((dir / m).string());
  }
  std::ostringstream table, loads;
  for (const std::string& m : meshes) price(m, table, loads);
  std::ostringstream doc;
  doc << "## Surface scale\n\n"
      << "`quality.surface_scale` (docs/style-format.md, \"Surface scale\") costs nothing per frame: the shaders\n"
      << "are the same. Its price is paid once, where the mesh is loaded: stylrun solves `(M + t·L)·N = M·N₀`\n"
      << "by conjugate gradients (Eigen's, Jacobi-preconditioned, from `N₀`, to a relative residual of 1e-4, at\n"
      << "most 400 iterations). `stylc_bench_smoothing` (bench/smoothing) compares it with the exact solve of the\n"
      << "independent reference (tests/independent/smoothing_reference.h, a sparse Cholesky factorisation):\n"
      << "the angle between the normals, mean / worst in degrees, with stylrun's stopping rule and stopped\n"
      << "after 10 to 80 iterations, and the time in ms (the whole smoothing: weld, assembly, solve). 1/255 of\n"
      << "`diffuse` is 0.7°.\n\n"
      << "| mesh (vertices) | scale | exact solve ms | stylrun: iterations, ms, mean / worst ° | 10 iterations | 20 | "
         "40 | 80 |\n"
      << "|---|---|---|---|---|---|---|---|\n"
      << table.str() << "\n"
      << "What the smoothing adds to a load (ms): the mesh's load, its mean curvature (as every upload\n"
      << "computes it), and the smoothing at each scale (the mean curvature at a scale costs two more solves,\n"
      << "of one column, where the style reads it).\n\n"
      << "| mesh (vertices) | load | mean curvature | smoothing at 0.02 | 0.05 | 0.1 | 0.2 "
         "|\n|---|---|---|---|---|---|---|\n"
      << loads.str() << "\n";
  if (fs::exists(dir / "stanford-bunny.obj")) {
    doc << "Tessellation: the bunny against a copy simplified to a quarter of its triangles (meshoptimizer's\n"
        << "`meshopt_simplify`, which keeps a subset of the vertices in place), both smoothed at the same\n"
        << "scale; the angle between their normals at the vertices the copy keeps\n"
        << "(`runtime.MeshSmoothing.TheBunnyAndASimplifiedCopyAgreeAtTheSameScale` asserts the mean and the\n"
        << "99th percentile). The worst are a few vertices by the bunny's holes, whose rims the simplifier moves.\n\n";
    tessellation((dir / "stanford-bunny.obj").string(), doc);
    doc << "\n";
  }
  if (out_dir.empty()) std::cout << doc.str();
  else std::ofstream(fs::path(out_dir) / "smoothing.md") << doc.str();
  return 0;
}
