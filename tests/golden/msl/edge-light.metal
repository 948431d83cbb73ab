#pragma clang diagnostic ignored "-Wmissing-prototypes"

#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

constant int STYLC_ROWS_DOWN_tmp [[function_constant(0)]];
constant int STYLC_ROWS_DOWN = is_function_constant_defined(STYLC_ROWS_DOWN_tmp) ? STYLC_ROWS_DOWN_tmp : 1;

struct StyleUniforms
{
    float4 light_key;
    float4 view;
    float curvature_scale;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

static inline __attribute__((always_inline))
float3 stylc_safe_normalize(thread const float3& v, thread const float3& fallback)
{
    float len2 = dot(v, v);
    float3 _117;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _117 = v * rsqrt(len2);
    }
    else
    {
        _117 = fallback;
    }
    return _117;
}

static inline __attribute__((always_inline))
float3 stylc_view_vector(thread const int2& px, thread const int2& size, thread const float& depth, thread const float4& view)
{
    float2 ndc = float2((((float(px.x) + 0.5) / float(size.x)) * 2.0) - 1.0, float(STYLC_ROWS_DOWN) * (1.0 - (((float(px.y) + 0.5) / float(size.y)) * 2.0)));
    float3 p = float3((ndc * view.xy) * depth, -depth);
    float3 _507;
    if (view.z > 0.5)
    {
        _507 = float3(0.0, 0.0, 1.0);
    }
    else
    {
        float3 param = -p;
        float3 param_1 = float3(0.0, 0.0, 1.0);
        _507 = stylc_safe_normalize(param, param_1);
    }
    return _507;
}

static inline __attribute__((always_inline))
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _391;
    if (a < 0.0)
    {
        _391 = 3.1415927410125732421875 - r;
    }
    else
    {
        _391 = r;
    }
    return _391;
}

static inline __attribute__((always_inline))
float stylc_diffuse(thread const float3& n, thread const float3& l)
{
    float param = dot(n, l);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float4 stylc_map_linear(thread const int& row, thread const int& res, thread const float& x, texture2d<float> stylc_atlas, sampler stylc_atlasSmplr)
{
    float t = fast::clamp(x, 0.0, 1.0) * float(res - 1);
    float f = floor(t);
    int a = clamp(int(f), 0, res - 1);
    int b = min((a + 1), (res - 1));
    return mix(stylc_atlas.read(uint2(int2(a, row)), 0), stylc_atlas.read(uint2(int2(b, row)), 0), float4(fast::clamp(t - f, 0.0, 1.0)));
}

static inline __attribute__((always_inline))
float stylc_silhouette(thread const float3& n, thread const float3& v)
{
    float param = fast::max(dot(n, v), 0.0);
    return 1.0 - ((2.0 * stylc_acos(param)) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_curvature_neighbour(thread const int2& px, thread const int2& size, thread const int2& offset, thread const float3& n, thread const float& depth, thread bool& ok, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    int2 q = px + int2(offset.x, offset.y * STYLC_ROWS_DOWN);
    ok = false;
    bool _148 = any(q < int2(0));
    bool _156;
    if (!_148)
    {
        _156 = any(q >= size);
    }
    else
    {
        _156 = _148;
    }
    if (_156)
    {
        return n;
    }
    float4 nq = g_normal.read(uint2(q), 0);
    float zq = g_depth.read(uint2(q), 0).x;
    bool _181 = nq.w > 0.5;
    bool _192;
    if (_181)
    {
        _192 = abs(zq - depth) <= (0.0500000007450580596923828125 * depth);
    }
    else
    {
        _192 = _181;
    }
    ok = _192;
    float3 param = nq.xyz;
    float3 param_1 = n;
    return stylc_safe_normalize(param, param_1);
}

static inline __attribute__((always_inline))
float stylc_curvature_difference(thread const float& a, thread const bool& ua, thread const float& b, thread const bool& ub, thread const float& c)
{
    if (ua && ub)
    {
        return 0.5 * (a - b);
    }
    if (ua)
    {
        return a - c;
    }
    if (ub)
    {
        return c - b;
    }
    return 0.0;
}

static inline __attribute__((always_inline))
float2 stylc_curvature_derivatives(thread const int2& px, thread const int2& size, thread const float3& n, thread const float& depth, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    int2 param = px;
    int2 param_1 = size;
    int2 param_2 = int2(1, 0);
    float3 param_3 = n;
    float param_4 = depth;
    bool param_5;
    float3 _242 = stylc_curvature_neighbour(param, param_1, param_2, param_3, param_4, param_5, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    bool ue = param_5;
    float3 e = _242;
    int2 param_6 = px;
    int2 param_7 = size;
    int2 param_8 = int2(-1, 0);
    float3 param_9 = n;
    float param_10 = depth;
    bool param_11;
    float3 _258 = stylc_curvature_neighbour(param_6, param_7, param_8, param_9, param_10, param_11, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    bool uw = param_11;
    float3 west = _258;
    int2 param_12 = px;
    int2 param_13 = size;
    int2 param_14 = int2(0, -1);
    float3 param_15 = n;
    float param_16 = depth;
    bool param_17;
    float3 _273 = stylc_curvature_neighbour(param_12, param_13, param_14, param_15, param_16, param_17, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    bool un = param_17;
    float3 north = _273;
    int2 param_18 = px;
    int2 param_19 = size;
    int2 param_20 = int2(0, 1);
    float3 param_21 = n;
    float param_22 = depth;
    bool param_23;
    float3 _288 = stylc_curvature_neighbour(param_18, param_19, param_20, param_21, param_22, param_23, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    bool us = param_23;
    float3 south = _288;
    float param_24 = e.x;
    bool param_25 = ue;
    float param_26 = west.x;
    bool param_27 = uw;
    float param_28 = n.x;
    float param_29 = north.y;
    bool param_30 = un;
    float param_31 = south.y;
    bool param_32 = us;
    float param_33 = n.y;
    return float2(stylc_curvature_difference(param_24, param_25, param_26, param_27, param_28), stylc_curvature_difference(param_29, param_30, param_31, param_32, param_33));
}

static inline __attribute__((always_inline))
float stylc_curvature_map(thread const float& y)
{
    return 1.0 / (1.0 + exp(fast::clamp((-2.0) * y, -80.0, 80.0)));
}

static inline __attribute__((always_inline))
float stylc_curvature(thread const int2& px, thread const int2& size, thread const float3& n, thread const float& depth, thread const float& scale, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    int2 param = px;
    int2 param_1 = size;
    float3 param_2 = n;
    float param_3 = depth;
    float2 d = stylc_curvature_derivatives(param, param_1, param_2, param_3, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    float kappa = ((0.5 * (d.x + d.y)) / 1.0) * float(size.y);
    float param_4 = scale * kappa;
    return stylc_curvature_map(param_4);
}

static inline __attribute__((always_inline))
float3 stylc_blend_screen(thread const float3& cb, thread const float3& cs)
{
    return (cb + cs) - (cb * cs);
}

fragment main0_out main0(constant StyleUniforms& u [[buffer(0)]], texture2d<float> g_normal [[texture(1)]], texture2d<float> g_depth [[texture(2)]], texture2d<float> stylc_atlas [[texture(3)]], sampler g_normalSmplr [[sampler(1)]], sampler g_depthSmplr [[sampler(2)]], sampler stylc_atlasSmplr [[sampler(3)]], float4 gl_FragCoord [[position]])
{
    main0_out out = {};
    int2 px = int2(gl_FragCoord.xy);
    int2 size = int2(g_normal.get_width(), g_normal.get_height());
    float4 normal_px = g_normal.read(uint2(px), 0);
    if (!(normal_px.w > 0.5))
    {
        out.out_color = float4(0.0);
        return out;
    }
    float3 param = normal_px.xyz;
    float3 param_1 = float3(0.0, 0.0, 1.0);
    float3 n = stylc_safe_normalize(param, param_1);
    float depth = g_depth.read(uint2(px), 0).x;
    int2 param_2 = px;
    int2 param_3 = size;
    float param_4 = depth;
    float4 param_5 = u.view;
    float3 v = stylc_view_vector(param_2, param_3, param_4, param_5);
    float4 stack = float4(0.0);
    float3 param_6 = n;
    float3 param_7 = u.light_key.xyz;
    float p0 = stylc_diffuse(param_6, param_7);
    int param_8 = 0;
    int param_9 = 256;
    float param_10 = p0;
    float4 c0 = stylc_map_linear(param_8, param_9, param_10, stylc_atlas, stylc_atlasSmplr);
    stack = float4(c0.xyz, 1.0);
    float3 param_11 = n;
    float3 param_12 = v;
    float p1 = stylc_silhouette(param_11, param_12);
    int param_13 = 1;
    int param_14 = 256;
    float param_15 = p1;
    float p2 = stylc_map_linear(param_13, param_14, param_15, stylc_atlas, stylc_atlasSmplr).x;
    int2 param_16 = px;
    int2 param_17 = size;
    float3 param_18 = n;
    float param_19 = depth;
    float param_20 = u.curvature_scale;
    float p3 = stylc_curvature(param_16, param_17, param_18, param_19, param_20, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    int param_21 = 2;
    int param_22 = 256;
    float param_23 = p3;
    float p4 = stylc_map_linear(param_21, param_22, param_23, stylc_atlas, stylc_atlasSmplr).x;
    float p5 = 1.0 - ((1.0 - p2) * (1.0 - p4));
    int param_24 = 3;
    int param_25 = 256;
    float param_26 = p0;
    float p6 = stylc_map_linear(param_24, param_25, param_26, stylc_atlas, stylc_atlasSmplr).x;
    float p7 = p5 * p6;
    int param_27 = 4;
    int param_28 = 256;
    float param_29 = p7;
    float4 c1 = stylc_map_linear(param_27, param_28, param_29, stylc_atlas, stylc_atlasSmplr);
    float4 _655 = stack;
    float3 param_30 = fast::clamp(stack.xyz, float3(0.0), float3(1.0));
    float3 param_31 = c1.xyz;
    float3 _672 = mix(_655.xyz, stylc_blend_screen(param_30, param_31), float3(fast::clamp(c1.w * 1.0, 0.0, 1.0)));
    stack.x = _672.x;
    stack.y = _672.y;
    stack.z = _672.z;
    out.out_color = float4(fast::clamp(stack.xyz, float3(0.0), float3(1.0)), 1.0);
    return out;
}

