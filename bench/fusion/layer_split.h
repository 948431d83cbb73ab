#pragma once
// One pass per layer, as RR-9225's own implementation composites (sec. 10.3): the style text
// with every layer but one disabled (so stylc itself writes each layer's shader, with only
// what that layer needs), and that shader made to start from the composite so far instead
// of transparent black.
#include <string>
#include <vector>

namespace stylbench {

// The layer names of a style text, bottom to top; throws when a layer is disabled (positions
// then would not match what the fused shader runs).
std::vector<std::string> layer_names(const std::string& style_text);

// The style text with only layer `keep` (by position among all layers) enabled. Throws
// std::runtime_error when the text is not a style with that many layers.
std::string single_layer_style(const std::string& style_text, size_t keep);

// The blend mode of layer `index` (by position among all layers): "normal" when unset.
std::string layer_blend(const std::string& style_text, size_t index);

// A one-layer stylc style-pass shader whose stack starts from the straight-alpha RGBA image
// at `binding` (the previous layer's composite), premultiplied as the stack is kept, and
// whose layer blends over it with `blend`. stylc writes the bottom layer of a stack as if
// over nothing (its blend reduces to normal there), so the layer's source-over call gets
// the general blend term back, with blend functions written as stylc's templates write them.
// Throws when the shader does not have the lines this rewrites (the templates changed).
std::string start_from_previous(const std::string& glsl, unsigned binding, const std::string& blend);

}  // namespace stylbench
