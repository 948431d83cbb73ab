// requires: contour
// `outside`: 0 on the object, the distance beyond the silhouette over the layer's extend.
float stylc_outside(float d, float extend) { return min(d / extend, 1.0); }
