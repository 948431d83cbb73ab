// requires: screen_rows
// A half-resolution flood pairs the rows of an image `height` tall from its top row down, on
// every target (so every target's floods are Vulkan's): where rows go up and the height is odd,
// texel row t holds rows 2t - 1 and 2t.
int stylc_half_row_shift(int height) { return STYLC_ROWS_DOWN < 0 && height % 2 == 1 ? 1 : 0; }
