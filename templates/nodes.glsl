// Expression templates, one per IR operation and per compositing step: `@name: template`.
// {{a}}, {{b}} ... are operands, {{light}} the light's uniform ({{matrix}}, {{map}} its shadow's), {{row}}/{{res}} the atlas row and
// width of a map, {{value}} the constant or scale, {{noise}} the noise's function.
@const: {{value}}
@diffuse: stylc_diffuse(n, {{light}}.xyz)
@specular: stylc_specular(n, {{light}}.xyz, v)
@silhouette: stylc_silhouette(n, v)
@curvature: stylc_curvature(px, size, n, depth, u.curvature_scale)
@thickness: stylc_thickness(depth, back_depth, u.thickness_range)
@contour: stylc_contour(contour_d, u.contour_width)
@outside: stylc_outside(outside_d, {{value}})
@sculpt: stylc_sculpt(contour_d, centre_d, {{reach}})
@shadow: stylc_shadow({{map}}, {{matrix}}, position, n, {{light}}.xyz, {{radius}}, {{bias}})
@noise_gradient: stylc_noise_gradient({{p}}, {{frequency}}, {{octaves}}, {{lacunarity}}, {{gain}}, {{amplitude}}, {{seed}}, {{footprint}})
@noise_zoom: stylc_noise_zoom(noise_p, noise_h, {{frequency}}, {{octaves}}, {{gain}}, {{amplitude}}, {{seed}})
@noise_cellular: stylc_noise_cellular({{p}}, {{frequency}}, {{regularity}}, {{amplitude}}, {{seed}})
@invert: 1.0 - {{a}}
@map_linear: stylc_map_linear({{row}}, {{res}}, {{a}}).r
@map_nearest: stylc_map_nearest({{row}}, {{res}}, {{a}}).r
@offset: stylc_offset({{a}}, {{b}}, {{value}})
@lic_read: texelFetch({{image}}, px, 0).r
@lic_read_half: stylc_lic_upsample({{image}}, px, depth, {{height}})
@color_linear: stylc_map_linear({{row}}, {{res}}, {{a}})
@color_nearest: stylc_map_nearest({{row}}, {{res}}, {{a}})
@color_grey: vec4(vec3({{a}}), 1.0)
@layer_normal: stack = stylc_source_over(stack, {{color}}.rgb, {{color}}.a * {{opacity}}, {{color}}.rgb);
@layer_blend: stack = stylc_source_over(stack, {{color}}.rgb, {{color}}.a * {{opacity}}, mix({{color}}.rgb, stylc_blend_{{mode}}({{cb}}, {{cs}}), stack.a));
// Over an opaque base (the first layer covers the pixel: opacity 1, every texel of its colour
// map opaque, or grey) the stack's alpha stays 1: source-over is then a mix of straight colours,
// and neither the backdrop nor the output divides by alpha.
@layer_opaque_base: stack = vec4({{color}}.rgb, 1.0);
@layer_normal_opaque: stack.rgb = mix(stack.rgb, {{color}}.rgb, clamp({{color}}.a * {{opacity}}, 0.0, 1.0));
@layer_blend_opaque: stack.rgb = mix(stack.rgb, stylc_blend_{{mode}}({{cb}}, {{cs}}), clamp({{color}}.a * {{opacity}}, 0.0, 1.0));
@output: stylc_output(stack)
@output_opaque: vec4(clamp(stack.rgb, 0.0, 1.0), 1.0)
// G-buffer reads at the top of main(), each emitted only when a live node needs it.
@input_size: ivec2 size = textureSize(g_normal, 0);
@input_normal: vec4 normal_px = texelFetch(g_normal, px, 0);
@input_coverage: if (!(normal_px.a > 0.5)) { {{clear}} return; }
// The distance passes' floods (templates/lib/contour.glsl), read before the G-buffer: beyond the
// silhouette, within the widest extend, the pixel takes its nearest contour pixel's G-buffer.
@input_contour: vec4 contour_seed = {{contour_read}}; float contour_d = stylc_seed_distance(contour_seed, px, size, {{reach}});
@input_centre: float centre_d = stylc_seed_distance({{centre_read}}, px, size, {{reach}});
@input_extend: float outside_d = 0.0; if (!(normal_px.a > 0.5) && contour_d <= {{extend}}) { outside_d = contour_d; contour_d = 0.0; px = ivec2(contour_seed.xy); normal_px = texelFetch(g_normal, px, 0); }
// A forward material's image height (for distances in pixels at 1080 lines) is a uniform.
@forward_size: ivec2 size = ivec2(u.viewport.xy);
@input_n: vec3 n = stylc_safe_normalize(normal_px.xyz, vec3(0.0, 0.0, 1.0));
@input_depth: float depth = texelFetch(g_depth, px, 0).r;
@input_back_depth: float back_depth = texelFetch(g_back_depth, px, 0).r;
@input_position: vec3 position = texelFetch(g_position, px, 0).xyz;
@input_footprint: float footprint = stylc_noise_footprint(px, size, position);
// Noise space: object (the bounding sphere's, u.object = centre, 1 / radius) or model.
@input_noise_p: vec3 noise_p = (position - u.object.xyz) * u.object.w;
// Noise space: screen: the view's height in object units at this pixel's depth.
@input_noise_view_height: float noise_h = stylc_noise_view_height(depth, u.view, u.object.w);
@input_v: vec3 v = stylc_view_vector(px, size, depth, u.view);
// Debug views (stylrun --debug-views, per-layer validation): one value as opaque grey.
@debug_view: out_color = vec4(vec3({{a}}), 1.0); return;
// quality.curvature_estimator: derivatives; {{height}} is the image height in pixels.
@curvature_derivatives: stylc_curvature_quad_map(curvature_dn, {{height}}, u.curvature_scale)
@input_curvature_dn: vec2 curvature_dn = stylc_curvature_quad({{n}});
// Forward material: its own fragment's values from the StylcSurface (templates/material.glsl).
@forward_n: vec3 n = stylc_safe_normalize(s.view_normal, vec3(0.0, 0.0, 1.0));
@forward_depth: float depth = -s.view_position.z;
@forward_position: vec3 position = s.model_position;
@forward_footprint: float footprint = stylc_noise_footprint_quad(position);
@forward_v: vec3 v = u.view.z > 0.5 ? vec3(0.0, 0.0, 1.0) : stylc_safe_normalize(-s.view_position, vec3(0.0, 0.0, 1.0));
// Forward prepasses (templates/surface_pass.glsl): one G-buffer channel each, from the varyings.
@surface_normal: out_normal = vec4(stylc_safe_normalize(stylc_normal, vec3(0.0, 0.0, 1.0)), 1.0);
@surface_depth: out_depth = -stylc_view_position.z;
@surface_back_depth: out_back_depth = -stylc_view_position.z;
@surface_position: out_position = vec4(stylc_model_position, 1.0);
@surface_tangent: out_tangent = vec4(stylc_safe_normalize(stylc_tangent.xyz, vec3(1.0, 0.0, 0.0)), 1.0);
// quality.curvature_estimator: mesh: the G-buffer's (or the vertex stage's) mean curvature.
@curvature_mesh: stylc_curvature_mesh(mean_curvature, depth, u.view, u.curvature_scale)
@input_mean_curvature: float mean_curvature = texelFetch(g_mean_curvature, px, 0).r;
@forward_mean_curvature: float mean_curvature = s.mean_curvature;
@surface_mean_curvature: out_mean_curvature = stylc_mean_curvature;
