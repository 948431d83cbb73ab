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
    float4 object;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

static inline __attribute__((always_inline))
float3 stylc_safe_normalize(thread const float3& v, thread const float3& fallback)
{
    float len2 = dot(v, v);
    float3 _196;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _196 = v * rsqrt(len2);
    }
    else
    {
        _196 = fallback;
    }
    return _196;
}

static inline __attribute__((always_inline))
float3 stylc_view_vector(thread const int2& px, thread const int2& size, thread const float& depth, thread const float4& view)
{
    float2 ndc = float2((((float(px.x) + 0.5) / float(size.x)) * 2.0) - 1.0, float(STYLC_ROWS_DOWN) * (1.0 - (((float(px.y) + 0.5) / float(size.y)) * 2.0)));
    float3 p = float3((ndc * view.xy) * depth, -depth);
    float3 _346;
    if (view.z > 0.5)
    {
        _346 = float3(0.0, 0.0, 1.0);
    }
    else
    {
        float3 param = -p;
        float3 param_1 = float3(0.0, 0.0, 1.0);
        _346 = stylc_safe_normalize(param, param_1);
    }
    return _346;
}

static inline __attribute__((always_inline))
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _248;
    if (a < 0.0)
    {
        _248 = 3.1415927410125732421875 - r;
    }
    else
    {
        _248 = r;
    }
    return _248;
}

static inline __attribute__((always_inline))
float stylc_silhouette(thread const float3& n, thread const float3& v)
{
    float param = fast::max(dot(n, v), 0.0);
    return 1.0 - ((2.0 * stylc_acos(param)) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float stylc_offset(thread const float& p, thread const float& d, thread const float& scale)
{
    return fast::clamp(p + (scale * (d - 0.5)), 0.0, 1.0);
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
float4 stylc_source_over(thread const float4& stack, thread const float3& cs, thread float& as, thread const float3& mixed)
{
    as = fast::clamp(as, 0.0, 1.0);
    return float4((mixed * as) + (stack.xyz * (1.0 - as)), as + (stack.w * (1.0 - as)));
}

static inline __attribute__((always_inline))
float stylc_specular(thread const float3& n, thread const float3& l, thread const float3& v)
{
    float3 s = l + v;
    float len2 = dot(s, s);
    float3 _283;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _283 = s * rsqrt(len2);
    }
    else
    {
        _283 = float3(0.0);
    }
    float3 h = _283;
    float param = dot(n, h);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_backdrop(thread const float4& stack)
{
    float3 _102;
    if (stack.w > 0.0)
    {
        _102 = fast::clamp(stack.xyz / float3(stack.w), float3(0.0), float3(1.0));
    }
    else
    {
        _102 = float3(0.0);
    }
    return _102;
}

static inline __attribute__((always_inline))
float4 stylc_output(thread const float4& stack)
{
    float4 param = stack;
    return float4(stylc_backdrop(param), fast::clamp(stack.w, 0.0, 1.0));
}

fragment main0_out main0(constant StyleUniforms& u [[buffer(0)]], texture2d<float> g_normal [[texture(1)]], texture2d<float> g_depth [[texture(2)]], texture2d<float> stylc_atlas [[texture(3)]], texture2d<float> g_lic0 [[texture(4)]], sampler g_normalSmplr [[sampler(1)]], sampler g_depthSmplr [[sampler(2)]], sampler stylc_atlasSmplr [[sampler(3)]], sampler g_lic0Smplr [[sampler(4)]], float4 gl_FragCoord [[position]])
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
    float3 param_7 = v;
    float p0 = stylc_silhouette(param_6, param_7);
    float p1 = g_lic0.read(uint2(px), 0).x;
    float param_8 = p0;
    float param_9 = p1;
    float param_10 = 0.5;
    float p2 = stylc_offset(param_8, param_9, param_10);
    int param_11 = 0;
    int param_12 = 256;
    float param_13 = p2;
    float4 c0 = stylc_map_linear(param_11, param_12, param_13, stylc_atlas, stylc_atlasSmplr);
    float4 param_14 = stack;
    float3 param_15 = c0.xyz;
    float param_16 = c0.w * 1.0;
    float3 param_17 = c0.xyz;
    float4 _453 = stylc_source_over(param_14, param_15, param_16, param_17);
    stack = _453;
    float3 param_18 = n;
    float3 param_19 = u.light_key.xyz;
    float3 param_20 = v;
    float p3 = stylc_specular(param_18, param_19, param_20);
    float param_21 = p3;
    float param_22 = p1;
    float param_23 = 0.25;
    float p4 = stylc_offset(param_21, param_22, param_23);
    int param_24 = 1;
    int param_25 = 256;
    float param_26 = p4;
    float p5 = stylc_map_linear(param_24, param_25, param_26, stylc_atlas, stylc_atlasSmplr).x;
    int param_27 = 2;
    int param_28 = 256;
    float param_29 = p5;
    float4 c1 = stylc_map_linear(param_27, param_28, param_29, stylc_atlas, stylc_atlasSmplr);
    float4 param_30 = stack;
    float3 param_31 = c1.xyz;
    float param_32 = c1.w * 1.0;
    float3 param_33 = c1.xyz;
    float4 _498 = stylc_source_over(param_30, param_31, param_32, param_33);
    stack = _498;
    float4 param_34 = stack;
    out.out_color = stylc_output(param_34);
    return out;
}

