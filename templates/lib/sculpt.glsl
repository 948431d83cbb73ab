// requires: contour
// Sculptural light: 0 on a contour, 1 on a centre line, the ratio of the two distances (each
// capped at the reach) in between.
float stylc_sculpt(float dc, float dm, float reach) {
  if (!(dc > 0.0)) return 0.0;
  dc = min(dc, reach);
  dm = min(dm, reach);
  return dc / (dc + dm);
}
