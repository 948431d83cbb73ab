// RR-9225 sec. 6: p' = clamp(p + scale (d - 0.5), 0, 1).
float stylc_offset(float p, float d, float scale) {
  return clamp(p + scale * (d - 0.5), 0.0, 1.0);
}
