#include "page_fit.h"

#include <filesystem>

#include "stylfit/fit.h"
#include "stylfit/sample.h"
#include "stylfit/scene.h"

namespace stylrun::live {

PageFit::PageFit(std::string mesh) : mesh_(std::move(mesh)) {}
PageFit::~PageFit() = default;

EditAnswer PageFit::fit(const std::string& style_path, const std::string& base, const FrameUniforms& frame,
                        const std::string& rgba8, uint32_t width, uint32_t height) {
  std::lock_guard<std::mutex> lock(mutex_);
  stylfit::Sample sample;
  sample.view = stylfit::view_from_frame(frame);
  sample.view.file = "the page's view";
  sample.painting_file = "the page's strokes";
  sample.painting = FloatImage(width, height, 4);
  for (size_t i = 0; i < rgba8.size(); ++i) sample.painting.pixels[i] = static_cast<unsigned char>(rgba8[i]) / 255.0f;
  stylfit::FitResult result;
  try {
    if (!scene_) scene_ = std::make_unique<stylfit::Scene>(mesh_);
    result = stylfit::fit_style(*scene_, {sample});
  } catch (const stylfit::InputError& e) {
    return {400, nlohmann::json{{"error", e.what()}}};
  }
  const std::string stem = std::filesystem::path(style_path).stem().string();
  const std::string text = stylfit::style_text(result, {sample}, stem);
  EditAnswer written = replace_style_file(style_path, base, text);
  if (written.status != 200) return written;
  nlohmann::json layers = nlohmann::json::array();
  for (size_t j = 0; j < result.selection.layers.size(); ++j) layers.push_back(result.behavior(j));
  written.body["layers"] = layers;
  written.body["report"] = stylfit::report_text(result, {sample}, mesh_, std::filesystem::path(style_path).filename().string());
  return written;
}

}  // namespace stylrun::live
