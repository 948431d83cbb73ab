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
    float3 _267;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _267 = v * rsqrt(len2);
    }
    else
    {
        _267 = fallback;
    }
    return _267;
}

static inline __attribute__((always_inline))
float3 stylc_view_vector(thread const int2& px, thread const int2& size, thread const float& depth, thread const float4& view)
{
    float2 ndc = float2((((float(px.x) + 0.5) / float(size.x)) * 2.0) - 1.0, float(STYLC_ROWS_DOWN) * (1.0 - (((float(px.y) + 0.5) / float(size.y)) * 2.0)));
    float3 p = float3((ndc * view.xy) * depth, -depth);
    float3 _381;
    if (view.z > 0.5)
    {
        _381 = float3(0.0, 0.0, 1.0);
    }
    else
    {
        float3 param = -p;
        float3 param_1 = float3(0.0, 0.0, 1.0);
        _381 = stylc_safe_normalize(param, param_1);
    }
    return _381;
}

static inline __attribute__((always_inline))
float stylc_thickness(thread const float& depth, thread const float& back_depth, thread const float& range)
{
    if (!(back_depth > 0.0))
    {
        return 0.0;
    }
    float t = abs(depth - back_depth) / fast::max(range, 9.9999999747524270787835121154785e-07);
    float _325;
    if (t >= 0.0)
    {
        _325 = fast::min(t, 1.0);
    }
    else
    {
        _325 = 0.0;
    }
    return _325;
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
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _191;
    if (a < 0.0)
    {
        _191 = 3.1415927410125732421875 - r;
    }
    else
    {
        _191 = r;
    }
    return _191;
}

static inline __attribute__((always_inline))
float stylc_diffuse(thread const float3& n, thread const float3& l)
{
    float param = dot(n, l);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_backdrop(thread const float4& stack)
{
    float3 _122;
    if (stack.w > 0.0)
    {
        _122 = fast::clamp(stack.xyz / float3(stack.w), float3(0.0), float3(1.0));
    }
    else
    {
        _122 = float3(0.0);
    }
    return _122;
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
    float3 _290;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _290 = s * rsqrt(len2);
    }
    else
    {
        _290 = float3(0.0);
    }
    float3 h = _290;
    float param = dot(n, h);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_blend_add(thread const float3& cb, thread const float3& cs)
{
    return fast::min(cb + cs, float3(1.0));
}

static inline __attribute__((always_inline))
float4 stylc_output(thread const float4& stack)
{
    float4 param = stack;
    return float4(stylc_backdrop(param), fast::clamp(stack.w, 0.0, 1.0));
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
    float4 param_12 = stack;
    float3 param_13 = c0.xyz;
    float param_14 = c0.w * 1.0;
    float3 param_15 = c0.xyz;
    float4 _486 = stylc_source_over(param_12, param_13, param_14, param_15);
    stack = _486;
    float3 param_16 = n;
    float3 param_17 = u.light_key.xyz;
    float p1 = stylc_diffuse(param_16, param_17);
    int param_18 = 1;
    int param_19 = 256;
    float param_20 = p1;
    float p2 = stylc_map_linear(param_18, param_19, param_20, stylc_atlas, stylc_atlasSmplr).x;
    float4 c1 = float4(float3(p2), 1.0);
    float4 param_21 = stack;
    float3 param_22 = stylc_backdrop(param_21);
    float3 param_23 = c1.xyz;
    float4 param_24 = stack;
    float3 param_25 = c1.xyz;
    float param_26 = c1.w * 0.699999988079071044921875;
    float3 param_27 = mix(c1.xyz, stylc_blend_multiply(param_22, param_23), float3(stack.w));
    float4 _534 = stylc_source_over(param_24, param_25, param_26, param_27);
    stack = _534;
    float3 param_28 = n;
    float3 param_29 = u.light_key.xyz;
    float3 param_30 = v;
    float p3 = stylc_specular(param_28, param_29, param_30);
    int param_31 = 2;
    int param_32 = 256;
    float param_33 = p3;
    float p4 = stylc_map_linear(param_31, param_32, param_33, stylc_atlas, stylc_atlasSmplr).x;
    int param_34 = 3;
    int param_35 = 256;
    float param_36 = p4;
    float4 c2 = stylc_map_linear(param_34, param_35, param_36, stylc_atlas, stylc_atlasSmplr);
    float4 param_37 = stack;
    float3 param_38 = stylc_backdrop(param_37);
    float3 param_39 = c2.xyz;
    float4 param_40 = stack;
    float3 param_41 = c2.xyz;
    float param_42 = c2.w * 0.800000011920928955078125;
    float3 param_43 = mix(c2.xyz, stylc_blend_add(param_38, param_39), float3(stack.w));
    float4 _584 = stylc_source_over(param_40, param_41, param_42, param_43);
    stack = _584;
    float4 param_44 = stack;
    out.out_color = stylc_output(param_44);
    return out;
}

