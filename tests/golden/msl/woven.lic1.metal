#pragma clang diagnostic ignored "-Wmissing-prototypes"

#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

constant int STYLC_ROWS_DOWN_tmp [[function_constant(0)]];
constant int STYLC_ROWS_DOWN = is_function_constant_defined(STYLC_ROWS_DOWN_tmp) ? STYLC_ROWS_DOWN_tmp : 1;

struct main0_out
{
    float4 out_lic [[color(0)]];
};

static inline __attribute__((always_inline))
bool stylc_lic_in_image(thread const int2& q, thread const int2& size)
{
    bool _99 = all(q >= int2(0));
    bool _106;
    if (_99)
    {
        _106 = all(q < size);
    }
    else
    {
        _106 = _99;
    }
    return _106;
}

static inline __attribute__((always_inline))
bool stylc_lic_on_surface(thread const float& key, thread const float& zp, thread const float& jump)
{
    return abs(key - zp) <= jump;
}

static inline __attribute__((always_inline))
float stylc_lic_guide_derivative(thread const int2& px, thread const int2& size, thread const int2& dir, thread const int& channel, thread const float& zp, thread const float& jump, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr)
{
    int2 pa = px + dir;
    int2 pb = px - dir;
    int2 param = pa;
    int2 param_1 = size;
    float4 _125;
    if (stylc_lic_in_image(param, param_1))
    {
        _125 = stylc_lic_guide.read(uint2(pa), 0);
    }
    else
    {
        _125 = float4(as_type<float>(2143289344u));
    }
    float4 ta = _125;
    int2 param_2 = pb;
    int2 param_3 = size;
    float4 _148;
    if (stylc_lic_in_image(param_2, param_3))
    {
        _148 = stylc_lic_guide.read(uint2(pb), 0);
    }
    else
    {
        _148 = float4(as_type<float>(2143289344u));
    }
    float4 tb = _148;
    float param_4 = ta.x;
    float param_5 = zp;
    float param_6 = jump;
    bool ua = stylc_lic_on_surface(param_4, param_5, param_6);
    float param_7 = tb.x;
    float param_8 = zp;
    float param_9 = jump;
    bool ub = stylc_lic_on_surface(param_7, param_8, param_9);
    float c = stylc_lic_guide.read(uint2(px), 0)[channel];
    float _187;
    if (ua)
    {
        _187 = ta[channel];
    }
    else
    {
        _187 = 0.0;
    }
    float a = _187;
    float _198;
    if (ub)
    {
        _198 = tb[channel];
    }
    else
    {
        _198 = 0.0;
    }
    float b = _198;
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
bool stylc_lic_direction(thread const int2& px, thread const int2& size, thread const int& guide_channel, thread const int& field, thread const float3& tangent, thread const bool& rotate90, thread const int& stride, thread float2& d, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr, texture2d<float> g_normal, sampler g_normalSmplr)
{
    d = float2(0.0);
    if (!(g_normal.read(uint2(px), 0).w > 0.5))
    {
        return false;
    }
    float2 g = float2(0.0);
    if (field == 1)
    {
        g = float2(tangent.x, (-tangent.y) * float(STYLC_ROWS_DOWN));
    }
    else
    {
        float zp = stylc_lic_guide.read(uint2(px), 0).x;
        float jump = 0.0500000007450580596923828125 * zp;
        float per_pixel = (stride == 2) ? 0.5 : 1.0;
        int2 param = px;
        int2 param_1 = size;
        int2 param_2 = int2(stride, 0);
        int param_3 = guide_channel;
        float param_4 = zp;
        float param_5 = jump;
        g.x = stylc_lic_guide_derivative(param, param_1, param_2, param_3, param_4, param_5, stylc_lic_guide, stylc_lic_guideSmplr) * per_pixel;
        int2 param_6 = px;
        int2 param_7 = size;
        int2 param_8 = int2(0, stride);
        int param_9 = guide_channel;
        float param_10 = zp;
        float param_11 = jump;
        g.y = stylc_lic_guide_derivative(param_6, param_7, param_8, param_9, param_10, param_11, stylc_lic_guide, stylc_lic_guideSmplr) * per_pixel;
    }
    if (rotate90)
    {
        g = float2(-g.y, g.x);
    }
    bool _363 = any(isnan(g));
    bool _370;
    if (!_363)
    {
        _370 = any(isinf(g));
    }
    else
    {
        _370 = _363;
    }
    if (_370)
    {
        return false;
    }
    float m = fast::max(abs(g.x), abs(g.y));
    if (!(m > 0.0))
    {
        return false;
    }
    float sx = g.x / m;
    float sy = g.y / m;
    float l = sqrt((sx * sx) + (sy * sy));
    if (!((m * l) >= 9.9999997473787516355514526367188e-05))
    {
        return false;
    }
    d = float2(sx / l, sy / l);
    return true;
}

static inline __attribute__((always_inline))
void stylc_lic_tap(thread const int2& q, thread const int2& size, thread const int& noise_channel, thread const float& zp, thread const float& jump, thread const float& w, thread float& covered, thread float& value, texture2d<float> stylc_lic_noise, sampler stylc_lic_noiseSmplr)
{
    int2 param = q;
    int2 param_1 = size;
    if (!stylc_lic_in_image(param, param_1))
    {
        return;
    }
    float4 t = stylc_lic_noise.read(uint2(q), 0);
    float param_2 = t.x;
    float param_3 = zp;
    float param_4 = jump;
    if (!stylc_lic_on_surface(param_2, param_3, param_4))
    {
        return;
    }
    covered += w;
    value += (w * t[noise_channel]);
}

static inline __attribute__((always_inline))
float stylc_lic_hann(thread const float& u)
{
    float a = 1.57079637050628662109375 * u;
    float v = a * a;
    float c = 1.0 + (v * ((-0.5) + (v * (0.0416666679084300994873046875 + (v * ((-0.001388888922519981861114501953125) + (v * (2.4801587642286904156208038330078e-05 + (v * ((-2.7557319981497130356729030609131e-07) + (v * 2.0876755879584152353345416486263e-09)))))))))));
    return c * c;
}

static inline __attribute__((always_inline))
float stylc_lic_convolve(thread const int2& px, thread const int2& size, thread const int& noise_channel, thread const float& centre, thread const float2& d, thread const float& half_length, thread const int& steps, texture2d<float> stylc_lic_noise, sampler stylc_lic_noiseSmplr)
{
    float zp = stylc_lic_noise.read(uint2(px), 0).x;
    float jump = 0.0500000007450580596923828125 * zp;
    int s_count = clamp(steps, 1, 64);
    float _step = half_length / float(s_count);
    float sum_w = 1.0;
    float sum_wn = centre;
    for (int side = 1; side >= (-1); side -= 2)
    {
        float carried = 1.0;
        for (int k = 1; k <= s_count; k++)
        {
            float t = float(side * k) * _step;
            float qx = float(px.x) + (d.x * t);
            float qy = float(px.y) + (d.y * t);
            bool _530 = qx > (-1.0);
            bool _538;
            if (_530)
            {
                _538 = qx < float(size.x);
            }
            else
            {
                _538 = _530;
            }
            bool _541 = _538 && (qy > (-1.0));
            bool _549;
            if (_541)
            {
                _549 = qy < float(size.y);
            }
            else
            {
                _549 = _541;
            }
            if (!_549)
            {
                break;
            }
            float fx = floor(qx);
            float fy = floor(qy);
            int2 q0 = int2(int(fx), int(fy));
            int2 q1 = q0 + int2(1);
            float ax = qx - fx;
            float ay = qy - fy;
            float covered_part = 0.0;
            float value = 0.0;
            int2 param = q0;
            int2 param_1 = size;
            int param_2 = noise_channel;
            float param_3 = zp;
            float param_4 = jump;
            float param_5 = (1.0 - ax) * (1.0 - ay);
            float param_6 = covered_part;
            float param_7 = value;
            stylc_lic_tap(param, param_1, param_2, param_3, param_4, param_5, param_6, param_7, stylc_lic_noise, stylc_lic_noiseSmplr);
            covered_part = param_6;
            value = param_7;
            int2 param_8 = int2(q1.x, q0.y);
            int2 param_9 = size;
            int param_10 = noise_channel;
            float param_11 = zp;
            float param_12 = jump;
            float param_13 = ax * (1.0 - ay);
            float param_14 = covered_part;
            float param_15 = value;
            stylc_lic_tap(param_8, param_9, param_10, param_11, param_12, param_13, param_14, param_15, stylc_lic_noise, stylc_lic_noiseSmplr);
            covered_part = param_14;
            value = param_15;
            int2 param_16 = int2(q0.x, q1.y);
            int2 param_17 = size;
            int param_18 = noise_channel;
            float param_19 = zp;
            float param_20 = jump;
            float param_21 = (1.0 - ax) * ay;
            float param_22 = covered_part;
            float param_23 = value;
            stylc_lic_tap(param_16, param_17, param_18, param_19, param_20, param_21, param_22, param_23, stylc_lic_noise, stylc_lic_noiseSmplr);
            covered_part = param_22;
            value = param_23;
            int2 param_24 = q1;
            int2 param_25 = size;
            int param_26 = noise_channel;
            float param_27 = zp;
            float param_28 = jump;
            float param_29 = ax * ay;
            float param_30 = covered_part;
            float param_31 = value;
            stylc_lic_tap(param_24, param_25, param_26, param_27, param_28, param_29, param_30, param_31, stylc_lic_noise, stylc_lic_noiseSmplr);
            covered_part = param_30;
            value = param_31;
            float param_32 = float(k) / float(s_count);
            float weight = stylc_lic_hann(param_32) * carried;
            sum_w += (weight * covered_part);
            sum_wn += (weight * value);
            carried *= covered_part;
            if (!(carried > 0.0))
            {
                break;
            }
        }
    }
    return sum_wn / sum_w;
}

static inline __attribute__((always_inline))
float stylc_lic(thread const int2& px, thread const int2& size, thread const int& noise_channel, thread const int& guide_channel, thread const int& field, thread const float3& tangent, thread const bool& rotate90, thread const float& half_length, thread const int& steps, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> stylc_lic_noise, sampler stylc_lic_noiseSmplr)
{
    float centre = stylc_lic_noise.read(uint2(px), 0)[noise_channel];
    bool _723 = !(half_length > 0.0);
    bool _729;
    if (!_723)
    {
        _729 = isinf(half_length);
    }
    else
    {
        _729 = _723;
    }
    if (_729)
    {
        return centre;
    }
    int2 param = px;
    int2 param_1 = size;
    int param_2 = guide_channel;
    int param_3 = field;
    float3 param_4 = tangent;
    bool param_5 = rotate90;
    int param_6 = 1;
    float2 param_7;
    bool _749 = stylc_lic_direction(param, param_1, param_2, param_3, param_4, param_5, param_6, param_7, stylc_lic_guide, stylc_lic_guideSmplr, g_normal, g_normalSmplr);
    float2 d = param_7;
    if (!_749)
    {
        return centre;
    }
    int2 param_8 = px;
    int2 param_9 = size;
    int param_10 = noise_channel;
    float param_11 = centre;
    float2 param_12 = d;
    float param_13 = half_length;
    int param_14 = steps;
    return stylc_lic_convolve(param_8, param_9, param_10, param_11, param_12, param_13, param_14, stylc_lic_noise, stylc_lic_noiseSmplr);
}

fragment main0_out main0(texture2d<float> stylc_lic_noise [[texture(0)]], texture2d<float> stylc_lic_guide [[texture(1)]], texture2d<float> g_normal [[texture(2)]], sampler stylc_lic_noiseSmplr [[sampler(0)]], sampler stylc_lic_guideSmplr [[sampler(1)]], sampler g_normalSmplr [[sampler(2)]], float4 gl_FragCoord [[position]])
{
    main0_out out = {};
    int2 px = int2(gl_FragCoord.xy);
    int2 size = int2(g_normal.get_width(), g_normal.get_height());
    float half_length = (14.0 * float(size.y)) / 1080.0;
    int2 param = px;
    int2 param_1 = size;
    int param_2 = 3;
    int param_3 = 2;
    int param_4 = 0;
    float3 param_5 = float3(0.0);
    bool param_6 = true;
    float param_7 = half_length;
    int param_8 = 12;
    out.out_lic = float4(stylc_lic(param, param_1, param_2, param_3, param_4, param_5, param_6, param_7, param_8, stylc_lic_guide, stylc_lic_guideSmplr, g_normal, g_normalSmplr, stylc_lic_noise, stylc_lic_noiseSmplr), 0.0, 0.0, 1.0);
    return out;
}

