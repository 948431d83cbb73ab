// requires: screen_rows
// Half-resolution images (the distance floods, LIC's field and filter) pair the rows of an image
// `height` tall from its top row down on every target, so that every target computes Vulkan's
// images: where rows go up and the height is odd, texel row t holds rows 2t - 1 and 2t.
int stylc_half_row_shift(int height) { return STYLC_ROWS_DOWN < 0 && height % 2 == 1 ? 1 : 0; }

// The pixel a half-resolution texel samples: its block's top-left one (pixel 2t where rows go down).
ivec2 stylc_half_sample(ivec2 t, int height) {
  return STYLC_ROWS_DOWN > 0 ? 2 * t : ivec2(2 * t.x, 2 * t.y + 1 - stylc_half_row_shift(height));
}

// The half-resolution texel whose block holds pixel px.
ivec2 stylc_half_texel(ivec2 px, int height) { return ivec2(px.x, px.y + stylc_half_row_shift(height)) / 2; }
