#pragma clang diagnostic ignored "-Wmissing-prototypes"

#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

template<typename T>
[[clang::optnone]] T spvFMul(T l, T r)
{
    return fma(l, r, T(0));
}

template<typename T, int Cols, int Rows>
[[clang::optnone]] vec<T, Cols> spvFMulVectorMatrix(vec<T, Rows> v, matrix<T, Cols, Rows> m)
{
    vec<T, Cols> res = vec<T, Cols>(0);
    for (uint i = Rows; i > 0; --i)
    {
        vec<T, Cols> tmp(0);
        for (uint j = 0; j < Cols; ++j)
        {
            tmp[j] = m[j][i - 1];
        }
        res = fma(tmp, vec<T, Cols>(v[i - 1]), res);
    }
    return res;
}

template<typename T, int Cols, int Rows>
[[clang::optnone]] vec<T, Rows> spvFMulMatrixVector(matrix<T, Cols, Rows> m, vec<T, Cols> v)
{
    vec<T, Rows> res = vec<T, Rows>(0);
    for (uint i = Cols; i > 0; --i)
    {
        res = fma(m[i - 1], vec<T, Rows>(v[i - 1]), res);
    }
    return res;
}

template<typename T, int LCols, int LRows, int RCols, int RRows>
[[clang::optnone]] matrix<T, RCols, LRows> spvFMulMatrixMatrix(matrix<T, LCols, LRows> l, matrix<T, RCols, RRows> r)
{
    matrix<T, RCols, LRows> res;
    for (uint i = 0; i < RCols; i++)
    {
        vec<T, RCols> tmp(0);
        for (uint j = 0; j < LCols; j++)
        {
            tmp = fma(vec<T, RCols>(r[i][j]), l[j], tmp);
        }
        res[i] = tmp;
    }
    return res;
}

template<typename T>
[[clang::optnone]] T spvFAdd(T l, T r)
{
    return fma(T(1), l, r);
}

template<typename T>
[[clang::optnone]] T spvFSub(T l, T r)
{
    return fma(T(-1), r, l);
}

struct StyleUniforms
{
    float4 light_key;
    float4 object;
};

struct main0_out
{
    float4 stylc_pre_0 [[color(0)]];
};

static inline __attribute__((always_inline))
float3 stylc_safe_normalize(thread const float3& v, thread const float3& fallback)
{
    float len2 = dot(v, v);
    float3 _860;
    if (len2 > 9.9999996826552253889678874634872e-21)
    {
        _860 = v * rsqrt(len2);
    }
    else
    {
        _860 = fallback;
    }
    return _860;
}

static inline __attribute__((always_inline))
float stylc_acos(thread const float& a)
{
    float x = fast::min(abs(a), 1.0);
    float r = sqrt(1.0 - x) * (1.5707962512969970703125 + (x * ((-0.21459989249706268310546875) + (x * (0.088999263942241668701171875 + (x * ((-0.0503127835690975189208984375) + (x * (0.03133547306060791015625 + (x * ((-0.01780898682773113250732421875) + (x * (0.0072454507462680339813232421875 + (x * (-0.001441480708308517932891845703125)))))))))))))));
    float _140;
    if (a < 0.0)
    {
        _140 = 3.1415927410125732421875 - r;
    }
    else
    {
        _140 = r;
    }
    return _140;
}

static inline __attribute__((always_inline))
float stylc_diffuse(thread const float3& n, thread const float3& l)
{
    float param = dot(n, l);
    return 1.0 - (stylc_acos(param) * 0.3183098733425140380859375);
}

static inline __attribute__((always_inline))
float3 stylc_noise_clamp_position(thread const float3& p)
{
    float3 outside = select(select(float3(0.0), float3(-1152921504606846976.0), p < float3(0.0)), float3(1152921504606846976.0), p > float3(0.0));
    return select(outside, p, abs(p) <= float3(1152921504606846976.0));
}

static inline __attribute__((always_inline))
float stylc_noise_clamp_frequency(thread const float& f)
{
    float _286;
    if (abs(f) <= 18446744073709551616.0)
    {
        _286 = f;
    }
    else
    {
        float _293;
        if (f > 0.0)
        {
            _293 = 18446744073709551616.0;
        }
        else
        {
            _293 = (f < 0.0) ? (-18446744073709551616.0) : 0.0;
        }
        _286 = _293;
    }
    return _286;
}

static inline __attribute__((always_inline))
float stylc_noise_subpixel_weight(thread const float& f, thread const float& footprint)
{
    float _740;
    if (footprint > 0.0)
    {
        _740 = fast::clamp(2.0 - (4.0 * (f * footprint)), 0.0, 1.0);
    }
    else
    {
        _740 = 1.0;
    }
    return _740;
}

static inline __attribute__((always_inline))
uint3 stylc_noise_wrap(thread const float3& v)
{
    float3 r = spvFSub(v, trunc(v * 2.3283064365386962890625e-10) * 4294967296.0);
    r = spvFSub(r, float3(r >= float3(2147483648.0)) * 4294967296.0);
    r = spvFAdd(r, float3(r < float3(-2147483648.0)) * 4294967296.0);
    return uint3(int3(r));
}

static inline __attribute__((always_inline))
void stylc_noise_split(thread const float3& p, thread const float& f, thread uint3& cell, thread float3& frac)
{
    float3 hi = p * f;
    float3 cp = p * 4097.0;
    float3 ph = spvFSub(cp, spvFSub(cp, p));
    float3 pl = spvFSub(p, ph);
    float cf = spvFMul(4097.0, f);
    float fh = spvFSub(cf, spvFSub(cf, f));
    float fl = spvFSub(f, fh);
    float3 lo = spvFSub(pl * fl, spvFSub(spvFSub(spvFSub(hi, ph * fh), pl * fh), ph * fl));
    float3 ih = floor(hi);
    float3 il = floor(lo);
    float3 t = spvFAdd(spvFSub(hi, ih), spvFSub(lo, il));
    bool3 carry = t >= float3(1.0);
    float3 param = ih;
    float3 param_1 = il;
    cell = (stylc_noise_wrap(param) + stylc_noise_wrap(param_1)) + uint3(carry);
    frac = t - float3(carry);
}

static inline __attribute__((always_inline))
uint stylc_noise_octave_key(thread const uint& seed, thread const int& octave)
{
    return seed + (uint(octave) * 2654435769u);
}

static inline __attribute__((always_inline))
uint4 stylc_pcg4d(thread uint4& v)
{
    v = (v * uint4(1664525u)) + uint4(1013904223u);
    v.x += (v.y * v.w);
    v.y += (v.z * v.x);
    v.z += (v.x * v.y);
    v.w += (v.y * v.z);
    v ^= (v >> uint4(16u));
    v.x += (v.y * v.w);
    v.y += (v.z * v.x);
    v.z += (v.x * v.y);
    v.w += (v.y * v.z);
    return v;
}

static inline __attribute__((always_inline))
float stylc_noise_grad(thread const uint& h, thread const float3& t)
{
    uint b = h >> 28u;
    float _448;
    if (b < 8u)
    {
        _448 = t.x;
    }
    else
    {
        _448 = t.y;
    }
    float u = _448;
    float _461;
    if (b < 4u)
    {
        _461 = t.y;
    }
    else
    {
        float _474;
        if ((b == 12u) || (b == 14u))
        {
            _474 = t.x;
        }
        else
        {
            _474 = t.z;
        }
        _461 = _474;
    }
    float v = _461;
    float _487;
    if ((b & 1u) == 0u)
    {
        _487 = u;
    }
    else
    {
        _487 = -u;
    }
    float _498;
    if ((b & 2u) == 0u)
    {
        _498 = v;
    }
    else
    {
        _498 = -v;
    }
    return _487 + _498;
}

static inline __attribute__((always_inline))
float stylc_noise_corner(thread const uint3& c, thread const uint3& o, thread const uint& key, thread const float3& t)
{
    uint4 param = uint4(c + o, key);
    uint4 _518 = stylc_pcg4d(param);
    uint param_1 = _518.x;
    float3 param_2 = t;
    return stylc_noise_grad(param_1, param_2);
}

static inline __attribute__((always_inline))
float stylc_noise_perlin(thread const uint3& c, thread const float3& t, thread const uint& key)
{
    float3 s = t - float3(1.0);
    uint3 param = c;
    uint3 param_1 = uint3(0u);
    uint param_2 = key;
    float3 param_3 = float3(t.x, t.y, t.z);
    float n000 = stylc_noise_corner(param, param_1, param_2, param_3);
    uint3 param_4 = c;
    uint3 param_5 = uint3(1u, 0u, 0u);
    uint param_6 = key;
    float3 param_7 = float3(s.x, t.y, t.z);
    float n100 = stylc_noise_corner(param_4, param_5, param_6, param_7);
    uint3 param_8 = c;
    uint3 param_9 = uint3(0u, 1u, 0u);
    uint param_10 = key;
    float3 param_11 = float3(t.x, s.y, t.z);
    float n010 = stylc_noise_corner(param_8, param_9, param_10, param_11);
    uint3 param_12 = c;
    uint3 param_13 = uint3(1u, 1u, 0u);
    uint param_14 = key;
    float3 param_15 = float3(s.x, s.y, t.z);
    float n110 = stylc_noise_corner(param_12, param_13, param_14, param_15);
    uint3 param_16 = c;
    uint3 param_17 = uint3(0u, 0u, 1u);
    uint param_18 = key;
    float3 param_19 = float3(t.x, t.y, s.z);
    float n001 = stylc_noise_corner(param_16, param_17, param_18, param_19);
    uint3 param_20 = c;
    uint3 param_21 = uint3(1u, 0u, 1u);
    uint param_22 = key;
    float3 param_23 = float3(s.x, t.y, s.z);
    float n101 = stylc_noise_corner(param_20, param_21, param_22, param_23);
    uint3 param_24 = c;
    uint3 param_25 = uint3(0u, 1u, 1u);
    uint param_26 = key;
    float3 param_27 = float3(t.x, s.y, s.z);
    float n011 = stylc_noise_corner(param_24, param_25, param_26, param_27);
    uint3 param_28 = c;
    uint3 param_29 = uint3(1u);
    uint param_30 = key;
    float3 param_31 = float3(s.x, s.y, s.z);
    float n111 = stylc_noise_corner(param_28, param_29, param_30, param_31);
    float3 w = ((t * t) * t) * ((t * ((t * 6.0) - float3(15.0))) + float3(10.0));
    float nx00 = n000 + (w.x * (n100 - n000));
    float nx10 = n010 + (w.x * (n110 - n010));
    float nx01 = n001 + (w.x * (n101 - n001));
    float nx11 = n011 + (w.x * (n111 - n011));
    float nxy0 = nx00 + (w.y * (nx10 - nx00));
    float nxy1 = nx01 + (w.y * (nx11 - nx01));
    return nxy0 + (w.z * (nxy1 - nxy0));
}

static inline __attribute__((always_inline))
float stylc_noise_amplitude(thread const float& n, thread const float& amplitude)
{
    float _423;
    if (amplitude >= 0.0)
    {
        _423 = fast::min(amplitude, 16.0);
    }
    else
    {
        _423 = 0.0;
    }
    float a = _423;
    return fast::clamp(0.5 + (a * (n - 0.5)), 0.0, 1.0);
}

static inline __attribute__((always_inline))
float stylc_noise_gradient(thread const float3& p, thread const float& frequency, thread const int& octaves, thread const float& lacunarity, thread const float& gain, thread const float& amplitude, thread const uint& seed, thread const float& footprint)
{
    float3 param = p;
    float3 q = stylc_noise_clamp_position(param);
    int count = clamp(octaves, 1, 16);
    float _767;
    if (gain >= 0.0)
    {
        _767 = fast::min(gain, 1.0);
    }
    else
    {
        _767 = 0.0;
    }
    float g = _767;
    float param_1 = frequency;
    float f = stylc_noise_clamp_frequency(param_1);
    float sum = 0.0;
    float norm = 0.0;
    float a = 1.0;
    uint3 param_6;
    float3 param_7;
    for (int k = 0; k < count; k++)
    {
        float param_2 = f;
        float param_3 = footprint;
        float w = stylc_noise_subpixel_weight(param_2, param_3);
        if (w > 0.0)
        {
            float3 param_4 = q;
            float param_5 = f;
            stylc_noise_split(param_4, param_5, param_6, param_7);
            uint3 cell = param_6;
            float3 t = param_7;
            uint param_8 = seed;
            int param_9 = k;
            uint3 param_10 = cell;
            float3 param_11 = t;
            uint param_12 = stylc_noise_octave_key(param_8, param_9);
            sum += ((a * w) * stylc_noise_perlin(param_10, param_11, param_12));
        }
        norm += a;
        a *= g;
        float param_13 = f * lacunarity;
        f = stylc_noise_clamp_frequency(param_13);
    }
    float param_14 = 0.5 + (0.5 * (sum / norm));
    float param_15 = amplitude;
    return stylc_noise_amplitude(param_14, param_15);
}

fragment main0_out main0(constant StyleUniforms& u [[buffer(0)]], texture2d<float> g_normal [[texture(1)]], texture2d<float> g_depth [[texture(2)]], texture2d<float> g_position [[texture(3)]], sampler g_normalSmplr [[sampler(1)]], sampler g_depthSmplr [[sampler(2)]], sampler g_positionSmplr [[sampler(3)]], float4 gl_FragCoord [[position]])
{
    main0_out out = {};
    int2 px = int2(gl_FragCoord.xy);
    float4 normal_px = g_normal.read(uint2(px), 0);
    if (!(normal_px.w > 0.5))
    {
        out.stylc_pre_0 = float4(as_type<float>(2143289344u), 0.0, 0.0, 0.0);
        return out;
    }
    float3 param = normal_px.xyz;
    float3 param_1 = float3(0.0, 0.0, 1.0);
    float3 n = stylc_safe_normalize(param, param_1);
    float depth = g_depth.read(uint2(px), 0).x;
    float3 position = g_position.read(uint2(px), 0).xyz;
    float3 noise_p = (position - u.object.xyz) * u.object.w;
    float3 param_2 = n;
    float3 param_3 = u.light_key.xyz;
    float p0 = stylc_diffuse(param_2, param_3);
    float3 param_4 = noise_p;
    float param_5 = 78.0;
    int param_6 = 1;
    float param_7 = 2.0;
    float param_8 = 0.5;
    float param_9 = 1.60000002384185791015625;
    uint param_10 = 1u;
    float param_11 = 0.0;
    float3 param_12 = noise_p;
    float param_13 = 78.0;
    int param_14 = 1;
    float param_15 = 2.0;
    float param_16 = 0.5;
    float param_17 = 1.60000002384185791015625;
    uint param_18 = 2u;
    float param_19 = 0.0;
    out.stylc_pre_0 = float4(depth, stylc_noise_gradient(param_4, param_5, param_6, param_7, param_8, param_9, param_10, param_11), p0, stylc_noise_gradient(param_12, param_13, param_14, param_15, param_16, param_17, param_18, param_19));
    return out;
}

