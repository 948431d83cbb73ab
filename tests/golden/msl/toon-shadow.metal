#pragma clang diagnostic ignored "-Wmissing-prototypes"

#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct StyleUniforms
{
    float4 light_key;
    float4x4 shadow_key;
};

struct main0_out
{
    float4 out_color [[color(0)]];
};

static inline __attribute__((always_inline))
float3 stylc_safe_normalize(thread const float3& v, thread const float3& fallback)
{
    float len2 = dot(v, v);
    float3 _165;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _165 = v * rsqrt(len2);
    }
    else
    {
        _165 = fallback;
    }
    return _165;
}

static inline __attribute__((always_inline))
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _91;
    if (a < 0.0)
    {
        _91 = 3.1415927410125732421875 - r;
    }
    else
    {
        _91 = r;
    }
    return _91;
}

static inline __attribute__((always_inline))
float stylc_diffuse(thread const float3& n, thread const float3& l)
{
    float param = dot(n, l);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float stylc_shadow(texture2d<float> map, sampler mapSmplr, thread const float4x4& m, thread const float3& position, thread const float3& n, thread const float3& l, thread const int& radius, thread const float& bias0)
{
    float c = dot(n, l);
    if (!(c > 9.9999997473787516355514526367188e-05))
    {
        return 0.0;
    }
    float4 q = m * float4(position, 1.0);
    int size = int2(map.get_width(), map.get_height()).x;
    float res = float(size);
    float2 uv = (q.xy * 0.5) + float2(0.5);
    int2 t = clamp(int2(floor(uv * res)), int2(0), int2(size - 1));
    float slope = fast::min(sqrt(fast::max(1.0 - (c * c), 0.0)) / c, 64.0);
    float h = (1.0 - q.z) + ((bias0 + ((1.41421353816986083984375 * float(radius + 1)) * slope)) / res);
    float lit = 0.0;
    int _259 = -radius;
    for (int j = _259; j <= radius; j++)
    {
        int _270 = -radius;
        for (int i = _270; i <= radius; i++)
        {
            lit += float(map.read(uint2(clamp(t + int2(i, j), int2(0), int2(size - 1))), 0).x <= h);
        }
    }
    return lit / float(((2 * radius) + 1) * ((2 * radius) + 1));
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

fragment main0_out main0(constant StyleUniforms& u [[buffer(0)]], texture2d<float> g_normal [[texture(1)]], texture2d<float> g_position [[texture(2)]], texture2d<float> stylc_atlas [[texture(3)]], texture2d<float> g_shadow0 [[texture(4)]], sampler g_normalSmplr [[sampler(1)]], sampler g_positionSmplr [[sampler(2)]], sampler stylc_atlasSmplr [[sampler(3)]], sampler g_shadow0Smplr [[sampler(4)]], float4 gl_FragCoord [[position]])
{
    main0_out out = {};
    int2 px = int2(gl_FragCoord.xy);
    float4 normal_px = g_normal.read(uint2(px), 0);
    if (!(normal_px.w > 0.5))
    {
        out.out_color = float4(0.0);
        return out;
    }
    float3 param = normal_px.xyz;
    float3 param_1 = float3(0.0, 0.0, 1.0);
    float3 n = stylc_safe_normalize(param, param_1);
    float3 position = g_position.read(uint2(px), 0).xyz;
    float4 stack = float4(0.0);
    float3 param_2 = n;
    float3 param_3 = u.light_key.xyz;
    float p0 = stylc_diffuse(param_2, param_3);
    float4x4 param_4 = u.shadow_key;
    float3 param_5 = position;
    float3 param_6 = n;
    float3 param_7 = u.light_key.xyz;
    int param_8 = 1;
    float param_9 = 1.0;
    float p1 = stylc_shadow(g_shadow0, g_shadow0Smplr, param_4, param_5, param_6, param_7, param_8, param_9);
    float p3 = 1.0 - ((1.0 - p1) * 0.5);
    float p4 = p0 * p3;
    int param_10 = 0;
    int param_11 = 256;
    float param_12 = p4;
    float4 c0 = stylc_map_linear(param_10, param_11, param_12, stylc_atlas, stylc_atlasSmplr);
    stack = float4(c0.xyz, 1.0);
    out.out_color = float4(fast::clamp(stack.xyz, float3(0.0), float3(1.0)), 1.0);
    return out;
}

