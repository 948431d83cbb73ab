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
    float3 _123;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _123 = v * rsqrt(len2);
    }
    else
    {
        _123 = fallback;
    }
    return _123;
}

static inline __attribute__((always_inline))
float3 stylc_view_vector(thread const int2& px, thread const int2& size, thread const float& depth, thread const float4& view)
{
    float2 ndc = float2((((float(px.x) + 0.5) / float(size.x)) * 2.0) - 1.0, float(STYLC_ROWS_DOWN) * (1.0 - (((float(px.y) + 0.5) / float(size.y)) * 2.0)));
    float3 p = float3((ndc * view.xy) * depth, -depth);
    float3 _275;
    if (view.z > 0.5)
    {
        _275 = float3(0.0, 0.0, 1.0);
    }
    else
    {
        float3 param = -p;
        float3 param_1 = float3(0.0, 0.0, 1.0);
        _275 = stylc_safe_normalize(param, param_1);
    }
    return _275;
}

static inline __attribute__((always_inline))
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _175;
    if (a < 0.0)
    {
        _175 = 3.1415927410125732421875 - r;
    }
    else
    {
        _175 = r;
    }
    return _175;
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
float stylc_specular(thread const float3& n, thread const float3& l, thread const float3& v)
{
    float3 s = l + v;
    float len2 = dot(s, s);
    float3 _210;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _210 = s * rsqrt(len2);
    }
    else
    {
        _210 = float3(0.0);
    }
    float3 h = _210;
    float param = dot(n, h);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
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
    stack = float4(c0.xyz, 1.0);
    float3 param_14 = n;
    float3 param_15 = u.light_key.xyz;
    float3 param_16 = v;
    float p3 = stylc_specular(param_14, param_15, param_16);
    float param_17 = p3;
    float param_18 = p1;
    float param_19 = 0.25;
    float p4 = stylc_offset(param_17, param_18, param_19);
    int param_20 = 1;
    int param_21 = 256;
    float param_22 = p4;
    float p5 = stylc_map_linear(param_20, param_21, param_22, stylc_atlas, stylc_atlasSmplr).x;
    int param_23 = 2;
    int param_24 = 256;
    float param_25 = p5;
    float4 c1 = stylc_map_linear(param_23, param_24, param_25, stylc_atlas, stylc_atlasSmplr);
    float4 _409 = stack;
    float3 _418 = mix(_409.xyz, c1.xyz, float3(fast::clamp(c1.w * 1.0, 0.0, 1.0)));
    stack.x = _418.x;
    stack.y = _418.y;
    stack.z = _418.z;
    out.out_color = float4(fast::clamp(stack.xyz, float3(0.0), float3(1.0)), 1.0);
    return out;
}

