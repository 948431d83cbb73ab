// Degenerate meshes through the real G-buffer pass: a height field with zero-area triangles
// (repeated indices, collinear and coincident corners), sliver triangles, every vertex duplicated,
// zero and NaN vertex normals and normals that cancel across a triangle; and a floor seen exactly
// edge-on (the eye in its plane) beside a sphere. Both as an engine might upload them (raw) and as
// stylrun loads them (finish_mesh). A style using every parametrization gives finite pixels
// everywhere, and every layer and the image match the reference.
#include <cmath>
#include <limits>
#include <numbers>

#include "style_test_support.h"
#include "stylrun/gpu_mesh.h"
#include "stylrun/mesh.h"

namespace stylrun::test {
namespace {

constexpr uint32_t kSize = 48;

const char* kStyle = R"yaml(stylc: 1
lights: { key: { direction: [0.5, 0.6, 0.7] } }
params: { curvature_scale: 0.2, thickness_range: 0.5 }
maps:
  warm: { stops: [[0, "#301808"], [1, "#ffd8a0"]] }
  rim: { stops: [[0, "#ffffffff"], [0.4, "#ffffff00"]] }
  toon: { stops: [[0, 0.2], [0.5, 0.2], [0.5, 0.9], [1, 0.9]] }
layers:
  - { behavior: "map(diffuse, toon)", color_map: warm }
  - { behavior: "specular", blend: screen, opacity: 0.6 }
  - { behavior: "silhouette", blend: normal, color_map: rim }
  - { behavior: "curvature", blend: overlay, opacity: 0.5 }
  - { behavior: "thickness", blend: multiply, opacity: 0.3 }
)yaml";

float height(float x, float y) { return 0.25f * std::sin(2 * x) * std::cos(2 * y); }

void add_vertex(Mesh& m, glm::vec3 p, glm::vec3 n, glm::vec4 t = {1, 0, 0, 1}) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.tangents.push_back(t);
}

// A 16 x 16 height field over [-1, 1]^2 facing +Z, each quad with vertices of its own (every
// position duplicated up to four times), plus degenerate and sliver triangles just in front.
Mesh degenerate_mesh(bool raw) {
  Mesh m;
  constexpr int kN = 16;
  auto point = [](int i, int j) {
    const float x = -1 + 2.0f * i / kN, y = -1 + 2.0f * j / kN;
    return glm::vec3(x, y, height(x, y));
  };
  auto normal = [](glm::vec3 p) {
    const float dx = 0.5f * std::cos(2 * p.x) * std::cos(2 * p.y), dy = -0.5f * std::sin(2 * p.x) * std::sin(2 * p.y);
    return glm::normalize(glm::vec3(-dx, -dy, 1));
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const uint32_t base = static_cast<uint32_t>(m.positions.size());
      const glm::vec3 corners[4] = {point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)};
      for (int k = 0; k < 4; ++k) {
        glm::vec3 n = normal(corners[k]);
        // Raw uploads also carry broken vertex normals: zero on one quad, NaN on another, and on
        // a third, normals that cancel to zero inside the triangle.
        if (raw && i == 5 && j == 9) n = glm::vec3(0);
        if (raw && i == 10 && j == 4 && k == 2) n = glm::vec3(nan);
        if (raw && i == 8 && j == 8) n = k % 2 ? glm::vec3(0, 0, 1) : glm::vec3(0, 0, -1);
        add_vertex(m, corners[k], n);
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  const uint32_t grid_vertices = static_cast<uint32_t>(m.positions.size());
  // Zero-area triangles: repeated indices.
  for (uint32_t k = 0; k < 8; ++k) {
    const uint32_t a = k * 37 % grid_vertices, b = (k * 53 + 11) % grid_vertices;
    m.indices.insert(m.indices.end(), {a, a, b, a, b, b});
  }
  // Collinear and coincident corners, just in front of the surface.
  for (int k = 0; k < 6; ++k) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    const float x = -0.8f + 0.3f * k, y = 0.5f - 0.2f * k, z = height(x, y) + 0.05f;
    const glm::vec3 n(0, 0, 1);
    add_vertex(m, {x, y, z}, n);
    add_vertex(m, {x + 0.2f, y + 0.1f, z}, n);
    add_vertex(m, {x + 0.4f, y + 0.2f, z}, n);  // on the line through the first two
    add_vertex(m, {x, y, z}, n);                // coincident with the first, index of its own
    add_vertex(m, {x, y, z}, n);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 3, base + 4});
  }
  // Slivers: 0.6 long, 1e-3 wide, a few pixels' worth of fragments each; their normals tilt
  // apart so the interpolated normal swings across the sliver.
  for (int k = 0; k < 8; ++k) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    const float a = static_cast<float>(k) * std::numbers::pi_v<float> / 8;
    const glm::vec3 d(std::cos(a), std::sin(a), 0), side(-std::sin(a), std::cos(a), 0);
    const glm::vec3 c(-0.2f + 0.05f * k, -0.3f + 0.07f * k, 0.35f);
    add_vertex(m, c - 0.3f * d, glm::normalize(glm::vec3(0.9f, 0, 0.4f)));
    add_vertex(m, c + 0.3f * d, glm::normalize(glm::vec3(-0.9f, 0, 0.4f)));
    add_vertex(m, c + 1e-3f * side, glm::vec3(0, 0, 1));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  if (!raw) {
    finish_mesh(m, "degenerate test mesh");
  }
  return m;
}

// A unit floor quad in the plane y = 0, facing +Y, and a sphere of radius 0.5 through it, both
// centred on the origin, so that the auto-framed camera at elevation 0 has its eye in the floor's
// plane: the floor is exactly edge-on.
Mesh edge_on_mesh(bool with_sphere) {
  Mesh m;
  for (int k = 0; k < 4; ++k) add_vertex(m, {k & 1 ? 1.0f : -1.0f, 0.0f, k & 2 ? -1.0f : 1.0f}, {0, 1, 0});
  m.indices = {0, 1, 3, 0, 3, 2};
  if (with_sphere) {
    constexpr int kU = 32, kV = 16;
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (int j = 0; j <= kV; ++j)
      for (int i = 0; i <= kU; ++i) {
        const float az = 2 * std::numbers::pi_v<float> * i / kU, el = std::numbers::pi_v<float> * (static_cast<float>(j) / kV - 0.5f);
        const glm::vec3 n(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
        add_vertex(m, 0.5f * n, n, {std::cos(az), 0, -std::sin(az), 1});
      }
    for (int j = 0; j < kV; ++j)
      for (int i = 0; i < kU; ++i) {
        const uint32_t a = base + j * (kU + 1) + i, b = a + 1, c = a + kU + 2, d = a + kU + 1;
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
      }
  }
  finish_mesh(m, "edge-on test mesh");
  return m;
}

struct MeshFrame {
  stylc::CompileResult compiled;
  std::unique_ptr<StylePlan> plan;
  std::unique_ptr<StyleRenderer> renderer;
  FrameUniforms frame;
  FloatImage color;
};

MeshFrame render_mesh(const Mesh& mesh, const ViewSettings& view) {
  MeshFrame f;
  f.compiled = compile_text(kStyle);
  f.plan = std::make_unique<StylePlan>(plan_from(f.compiled));
  f.renderer = std::make_unique<StyleRenderer>(gpu(), *f.plan, VkExtent2D{kSize, kSize});
  GpuMesh gpu_mesh(gpu(), mesh);
  f.frame = f.renderer->render(gpu_mesh, bounding_sphere(mesh), view);
  f.color = f.renderer->color();
  return f;
}

// Every G-buffer and output value finite; returns the covered pixel count.
size_t expect_finite(const MeshFrame& f) {
  for (float v : f.color.pixels) EXPECT_TRUE(std::isfinite(v));
  const GBufferImages g = read_gbuffer(f.renderer->gbuffer());
  for (const auto* channel : {&g.normal, &g.depth, &g.back_depth})
    for (float v : *channel) EXPECT_TRUE(std::isfinite(v)) << "the G-buffer pass wrote a non-finite value";
  size_t covered = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) covered += g.covered(x, y);
  return covered;
}

}  // namespace

class HardCasesMesh : public GpuTest {};

TEST_F(HardCasesMesh, ZeroAreaSliverAndDuplicatedTrianglesStayFiniteAndMatchTheReference) {
  for (const bool raw : {true, false}) {
    SCOPED_TRACE(raw ? "raw upload" : "finished by finish_mesh");
    const Mesh mesh = degenerate_mesh(raw);
    if (!raw) EXPECT_LT(mesh.triangle_count(), degenerate_mesh(true).triangle_count()) << "finish_mesh drops the zero-area ones";
    ViewSettings view;
    view.orbit.azimuth_deg = 10;
    view.orbit.elevation_deg = 15;
    MeshFrame f = render_mesh(mesh, view);
    EXPECT_GT(expect_finite(f), kSize * kSize / 4);
    ValidationReport report = validate(*f.renderer, f.compiled, f.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
  }
}

TEST_F(HardCasesMesh, AFloorSeenExactlyEdgeOnStaysFiniteAndMatchesTheReference) {
  ViewSettings edge_on;  // azimuth 0, elevation 0: the eye at (0, 0, d), in the plane y = 0
  edge_on.orbit.distance = 4;
  {
    SCOPED_TRACE("floor and sphere");
    const Mesh mesh = edge_on_mesh(true);
    ASSERT_EQ(bounding_sphere(mesh).center.y, 0.0f);
    MeshFrame f = render_mesh(mesh, edge_on);
    EXPECT_GT(expect_finite(f), 100u);
    ValidationReport report = validate(*f.renderer, f.compiled, f.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
  }
  {
    SCOPED_TRACE("the floor alone");
    MeshFrame f = render_mesh(edge_on_mesh(false), edge_on);
    // A zero-area projection: at most a line of pixels, all finite, the rest transparent.
    EXPECT_LE(expect_finite(f), kSize);
    ValidationReport report = validate(*f.renderer, f.compiled, f.frame, 2.0 / 255.0);
    EXPECT_TRUE(report.passed()) << report.text();
  }
}

}  // namespace stylrun::test
