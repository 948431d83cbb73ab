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
    float thickness_range;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

static inline __attribute__((always_inline))
float3 stylc_safe_normalize(thread const float3& v, thread const float3& fallback)
{
    float len2 = dot(v, v);
    float3 _194;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _194 = v * rsqrt(len2);
    }
    else
    {
        _194 = fallback;
    }
    return _194;
}

static inline __attribute__((always_inline))
float3 stylc_view_vector(thread const int2& px, thread const int2& size, thread const float& depth, thread const float4& view)
{
    float2 ndc = float2((((float(px.x) + 0.5) / float(size.x)) * 2.0) - 1.0, float(STYLC_ROWS_DOWN) * (1.0 - (((float(px.y) + 0.5) / float(size.y)) * 2.0)));
    float3 p = float3((ndc * view.xy) * depth, -depth);
    float3 _310;
    if (view.z > 0.5)
    {
        _310 = float3(0.0, 0.0, 1.0);
    }
    else
    {
        float3 param = -p;
        float3 param_1 = float3(0.0, 0.0, 1.0);
        _310 = stylc_safe_normalize(param, param_1);
    }
    return _310;
}

static inline __attribute__((always_inline))
float stylc_thickness(thread const float& depth, thread const float& back_depth, thread const float& range)
{
    if (!(back_depth > 0.0))
    {
        return 0.0;
    }
    float t = abs(depth - back_depth) / fast::max(range, 9.9999999747524270787835121154785e-07);
    float _253;
    if (t >= 0.0)
    {
        _253 = fast::min(t, 1.0);
    }
    else
    {
        _253 = 0.0;
    }
    return _253;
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
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _118;
    if (a < 0.0)
    {
        _118 = 3.1415927410125732421875 - r;
    }
    else
    {
        _118 = r;
    }
    return _118;
}

static inline __attribute__((always_inline))
float stylc_diffuse(thread const float3& n, thread const float3& l)
{
    float param = dot(n, l);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_blend_multiply(thread const float3& cb, thread const float3& cs)
{
    return cb * cs;
}

static inline __attribute__((always_inline))
float stylc_specular(thread const float3& n, thread const float3& l, thread const float3& v)
{
    float3 s = l + v;
    float len2 = dot(s, s);
    float3 _217;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _217 = s * rsqrt(len2);
    }
    else
    {
        _217 = float3(0.0);
    }
    float3 h = _217;
    float param = dot(n, h);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_blend_add(thread const float3& cb, thread const float3& cs)
{
    return fast::min(cb + cs, float3(1.0));
}

fragment main0_out main0(constant StyleUniforms& u [[buffer(0)]], texture2d<float> g_normal [[texture(1)]], texture2d<float> g_depth [[texture(2)]], texture2d<float> g_back_depth [[texture(3)]], texture2d<float> stylc_atlas [[texture(4)]], sampler g_normalSmplr [[sampler(1)]], sampler g_depthSmplr [[sampler(2)]], sampler g_back_depthSmplr [[sampler(3)]], sampler stylc_atlasSmplr [[sampler(4)]], float4 gl_FragCoord [[position]])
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
    float back_depth = g_back_depth.read(uint2(px), 0).x;
    int2 param_2 = px;
    int2 param_3 = size;
    float param_4 = depth;
    float4 param_5 = u.view;
    float3 v = stylc_view_vector(param_2, param_3, param_4, param_5);
    float4 stack = float4(0.0);
    float param_6 = depth;
    float param_7 = back_depth;
    float param_8 = u.thickness_range;
    float p0 = stylc_thickness(param_6, param_7, param_8);
    int param_9 = 0;
    int param_10 = 256;
    float param_11 = p0;
    float4 c0 = stylc_map_linear(param_9, param_10, param_11, stylc_atlas, stylc_atlasSmplr);
    stack = float4(c0.xyz, 1.0);
    float3 param_12 = n;
    float3 param_13 = u.light_key.xyz;
    float p1 = stylc_diffuse(param_12, param_13);
    int param_14 = 1;
    int param_15 = 256;
    float param_16 = p1;
    float p2 = stylc_map_linear(param_14, param_15, param_16, stylc_atlas, stylc_atlasSmplr).x;
    float4 c1 = float4(float3(p2), 1.0);
    float4 _432 = stack;
    float3 param_17 = fast::clamp(stack.xyz, float3(0.0), float3(1.0));
    float3 param_18 = c1.xyz;
    float3 _450 = mix(_432.xyz, stylc_blend_multiply(param_17, param_18), float3(fast::clamp(c1.w * 0.699999988079071044921875, 0.0, 1.0)));
    stack.x = _450.x;
    stack.y = _450.y;
    stack.z = _450.z;
    float3 param_19 = n;
    float3 param_20 = u.light_key.xyz;
    float3 param_21 = v;
    float p3 = stylc_specular(param_19, param_20, param_21);
    int param_22 = 2;
    int param_23 = 256;
    float param_24 = p3;
    float p4 = stylc_map_linear(param_22, param_23, param_24, stylc_atlas, stylc_atlasSmplr).x;
    int param_25 = 3;
    int param_26 = 256;
    float param_27 = p4;
    float4 c2 = stylc_map_linear(param_25, param_26, param_27, stylc_atlas, stylc_atlasSmplr);
    float4 _481 = stack;
    float3 param_28 = fast::clamp(stack.xyz, float3(0.0), float3(1.0));
    float3 param_29 = c2.xyz;
    float3 _499 = mix(_481.xyz, stylc_blend_add(param_28, param_29), float3(fast::clamp(c2.w * 0.800000011920928955078125, 0.0, 1.0)));
    stack.x = _499.x;
    stack.y = _499.y;
    stack.z = _499.z;
    out.out_color = float4(fast::clamp(stack.xyz, float3(0.0), float3(1.0)), 1.0);
    return out;
}

