// Which way image rows go on the target (docs/targets.md): 1 where row 0 is the top of the image
// and gl_FragCoord's origin the top-left corner (Vulkan, Direct3D, Metal), -1 where row 0 is the
// bottom (OpenGL, OpenGL ES, WebGL). A specialization constant, so that each back end sets its
// own default over the one SPIR-V (an engine may override it, constant_id 0). Every stencil and
// screen direction is written for rows that go down and turned by it where it meets pixels:
// curvature's neighbours, LIC's tangent field and the view vector's reconstruction. View-space
// +y is up on every target.
layout(constant_id = 0) const int STYLC_ROWS_DOWN = 1;
