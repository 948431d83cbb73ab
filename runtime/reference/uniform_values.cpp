#include "uniform_values.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "stylc/shadow.h"

namespace stylrun {

size_t UniformValues::param_slot(std::string_view name) {
  if (auto i = stylc::find_param_index(name)) return *i;
  throw std::invalid_argument("unknown param '" + std::string(name) + "': stylc/params.h has no such row");
}

UniformValues default_uniforms(const stylc::Style& style, const std::array<float, 9>& m, float tan_half_fov_y,
                               float aspect) {
  UniformValues u;
  for (const stylc::Light& l : style.lights) {
    const auto& d = l.direction;
    std::array<double, 3> v{m[0] * d[0] + m[1] * d[1] + m[2] * d[2], m[3] * d[0] + m[4] * d[1] + m[5] * d[2],
                            m[6] * d[0] + m[7] * d[1] + m[8] * d[2]};
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    u.lights.push_back({static_cast<float>(v[0] / len), static_cast<float>(v[1] / len), static_cast<float>(v[2] / len),
                        static_cast<float>(l.intensity)});
  }
  // Shadow maps fitted to the `object` sphere's default, the unit sphere at the origin.
  for (const stylc::Light& l : style.lights) {
    const stylc::ShadowMatrix s = stylc::shadow_matrix(l.direction, {0, 0, 0}, 1);
    std::array<float, 16> f{};
    for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(s[i]);
    u.shadow_matrices.push_back(f);
  }
  u.view = {tan_half_fov_y * aspect, tan_half_fov_y, 0, 0};
  for (size_t i = 0; i < stylc::kParamCount; ++i) u.params[i] = static_cast<float>(style.params.at(i).value);
  return u;
}

std::vector<uint8_t> pack_uniforms(const stylc::ResourcePlan& plan, const UniformValues& values) {
  if (!plan.uniforms) return {};
  const stylc::UniformBlock& block = *plan.uniforms;
  std::vector<uint8_t> bytes(block.layout.size, 0);
  for (size_t i = 0; i < block.layout.members.size(); ++i) {
    const stylc::BlockMember& m = block.layout.members[i];
    const stylc::UniformSemantic& s = block.semantics[i];
    float v[4] = {0, 0, 0, 0};
    switch (s.kind) {
      case stylc::UniformSemantic::Kind::Light:
        std::memcpy(v, values.lights.at(s.light).data(), sizeof v);
        break;
      case stylc::UniformSemantic::Kind::View: std::memcpy(v, values.view.data(), sizeof v); break;
      case stylc::UniformSemantic::Kind::Viewport: std::memcpy(v, values.viewport.data(), sizeof v); break;
      case stylc::UniformSemantic::Kind::Object: std::memcpy(v, values.object.data(), sizeof v); break;
      case stylc::UniformSemantic::Kind::Param:
        v[0] = values.param(s.param);
        break;
      case stylc::UniformSemantic::Kind::ShadowMatrix:
        std::memcpy(bytes.data() + m.offset, values.shadow_matrices.at(s.light).data(), 64);
        continue;
    }
    std::memcpy(bytes.data() + m.offset, v, static_cast<size_t>(m.size));
  }
  return bytes;
}

}  // namespace stylrun
