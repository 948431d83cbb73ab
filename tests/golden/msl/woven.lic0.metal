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
bool stylc_lic_same_surface(thread const int2& q, thread const float& zp, thread const float& jump, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    bool _98 = g_normal.read(uint2(q), 0).w > 0.5;
    bool _113;
    if (_98)
    {
        _113 = abs(g_depth.read(uint2(q), 0).x - zp) <= jump;
    }
    else
    {
        _113 = _98;
    }
    return _113;
}

static inline __attribute__((always_inline))
bool stylc_lic_usable_neighbour(thread const int2& q, thread const int2& size, thread const float& zp, thread const float& jump, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    bool _120 = all(q >= int2(0));
    bool _127;
    if (_120)
    {
        _127 = all(q < size);
    }
    else
    {
        _127 = _120;
    }
    bool _137;
    if (_127)
    {
        int2 param = q;
        float param_1 = zp;
        float param_2 = jump;
        _137 = stylc_lic_same_surface(param, param_1, param_2, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    }
    else
    {
        _137 = _127;
    }
    return _137;
}

static inline __attribute__((always_inline))
float stylc_lic_guide_derivative(thread const int2& px, thread const int2& size, thread const int2& dir, thread const int& channel, thread const float& zp, thread const float& jump, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr)
{
    int2 pa = px + dir;
    int2 pb = px - dir;
    int2 param = pa;
    int2 param_1 = size;
    float param_2 = zp;
    float param_3 = jump;
    bool ua = stylc_lic_usable_neighbour(param, param_1, param_2, param_3, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    int2 param_4 = pb;
    int2 param_5 = size;
    float param_6 = zp;
    float param_7 = jump;
    bool ub = stylc_lic_usable_neighbour(param_4, param_5, param_6, param_7, g_normal, g_normalSmplr, g_depth, g_depthSmplr);
    float c = stylc_lic_guide.read(uint2(px), 0)[channel];
    float _178;
    if (ua)
    {
        _178 = stylc_lic_guide.read(uint2(pa), 0)[channel];
    }
    else
    {
        _178 = 0.0;
    }
    float a = _178;
    float _192;
    if (ub)
    {
        _192 = stylc_lic_guide.read(uint2(pb), 0)[channel];
    }
    else
    {
        _192 = 0.0;
    }
    float b = _192;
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
bool stylc_lic_direction(thread const int2& px, thread const int2& size, thread const int& guide_channel, thread const int& field, thread const float3& tangent, thread const bool& rotate90, thread const int& stride, thread float2& d, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr)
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
        float zp = g_depth.read(uint2(px), 0).x;
        float jump = 0.0500000007450580596923828125 * zp;
        float per_pixel = (stride == 2) ? 0.5 : 1.0;
        int2 param = px;
        int2 param_1 = size;
        int2 param_2 = int2(stride, 0);
        int param_3 = guide_channel;
        float param_4 = zp;
        float param_5 = jump;
        g.x = stylc_lic_guide_derivative(param, param_1, param_2, param_3, param_4, param_5, g_normal, g_normalSmplr, g_depth, g_depthSmplr, stylc_lic_guide, stylc_lic_guideSmplr) * per_pixel;
        int2 param_6 = px;
        int2 param_7 = size;
        int2 param_8 = int2(0, stride);
        int param_9 = guide_channel;
        float param_10 = zp;
        float param_11 = jump;
        g.y = stylc_lic_guide_derivative(param_6, param_7, param_8, param_9, param_10, param_11, g_normal, g_normalSmplr, g_depth, g_depthSmplr, stylc_lic_guide, stylc_lic_guideSmplr) * per_pixel;
    }
    if (rotate90)
    {
        g = float2(-g.y, g.x);
    }
    bool _357 = any(isnan(g));
    bool _364;
    if (!_357)
    {
        _364 = any(isinf(g));
    }
    else
    {
        _364 = _357;
    }
    if (_364)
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
float stylc_lic_texel_on_surface(thread const int2& q, thread const int2& size, thread const float& zp, thread const float& jump, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr)
{
    int2 param = q;
    int2 param_1 = size;
    float param_2 = zp;
    float param_3 = jump;
    return float(stylc_lic_usable_neighbour(param, param_1, param_2, param_3, g_normal, g_normalSmplr, g_depth, g_depthSmplr));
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
float stylc_lic_convolve(thread const int2& px, thread const int2& size, thread const int& noise_channel, thread const float& centre, thread const float2& d, thread const float& half_length, thread const int& steps, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr, texture2d<float> stylc_lic_noise, sampler stylc_lic_noiseSmplr)
{
    float zp = g_depth.read(uint2(px), 0).x;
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
            bool _499 = qx > (-1.0);
            bool _507;
            if (_499)
            {
                _507 = qx < float(size.x);
            }
            else
            {
                _507 = _499;
            }
            bool _510 = _507 && (qy > (-1.0));
            bool _518;
            if (_510)
            {
                _518 = qy < float(size.y);
            }
            else
            {
                _518 = _510;
            }
            if (!_518)
            {
                break;
            }
            float fx = floor(qx);
            float fy = floor(qy);
            int2 q0 = int2(int(fx), int(fy));
            int2 q1 = q0 + int2(1);
            float ax = qx - fx;
            float ay = qy - fy;
            int2 param = q0;
            int2 param_1 = size;
            float param_2 = zp;
            float param_3 = jump;
            float w00 = stylc_lic_texel_on_surface(param, param_1, param_2, param_3, g_normal, g_normalSmplr, g_depth, g_depthSmplr) * ((1.0 - ax) * (1.0 - ay));
            int2 param_4 = int2(q1.x, q0.y);
            int2 param_5 = size;
            float param_6 = zp;
            float param_7 = jump;
            float w10 = stylc_lic_texel_on_surface(param_4, param_5, param_6, param_7, g_normal, g_normalSmplr, g_depth, g_depthSmplr) * (ax * (1.0 - ay));
            int2 param_8 = int2(q0.x, q1.y);
            int2 param_9 = size;
            float param_10 = zp;
            float param_11 = jump;
            float w01 = stylc_lic_texel_on_surface(param_8, param_9, param_10, param_11, g_normal, g_normalSmplr, g_depth, g_depthSmplr) * ((1.0 - ax) * ay);
            int2 param_12 = q1;
            int2 param_13 = size;
            float param_14 = zp;
            float param_15 = jump;
            float w11 = stylc_lic_texel_on_surface(param_12, param_13, param_14, param_15, g_normal, g_normalSmplr, g_depth, g_depthSmplr) * (ax * ay);
            float value = 0.0;
            if (w00 > 0.0)
            {
                value += (w00 * stylc_lic_noise.read(uint2(q0), 0)[noise_channel]);
            }
            if (w10 > 0.0)
            {
                value += (w10 * stylc_lic_noise.read(uint2(int2(q1.x, q0.y)), 0)[noise_channel]);
            }
            if (w01 > 0.0)
            {
                value += (w01 * stylc_lic_noise.read(uint2(int2(q0.x, q1.y)), 0)[noise_channel]);
            }
            if (w11 > 0.0)
            {
                value += (w11 * stylc_lic_noise.read(uint2(q1), 0)[noise_channel]);
            }
            float covered_part = ((w00 + w10) + w01) + w11;
            float param_16 = float(k) / float(s_count);
            float weight = stylc_lic_hann(param_16) * carried;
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
float stylc_lic(thread const int2& px, thread const int2& size, thread const int& noise_channel, thread const int& guide_channel, thread const int& field, thread const float3& tangent, thread const bool& rotate90, thread const float& half_length, thread const int& steps, texture2d<float> g_normal, sampler g_normalSmplr, texture2d<float> g_depth, sampler g_depthSmplr, texture2d<float> stylc_lic_guide, sampler stylc_lic_guideSmplr, texture2d<float> stylc_lic_noise, sampler stylc_lic_noiseSmplr)
{
    float centre = stylc_lic_noise.read(uint2(px), 0)[noise_channel];
    bool _736 = !(half_length > 0.0);
    bool _742;
    if (!_736)
    {
        _742 = isinf(half_length);
    }
    else
    {
        _742 = _736;
    }
    if (_742)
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
    bool _762 = stylc_lic_direction(param, param_1, param_2, param_3, param_4, param_5, param_6, param_7, g_normal, g_normalSmplr, g_depth, g_depthSmplr, stylc_lic_guide, stylc_lic_guideSmplr);
    float2 d = param_7;
    if (!_762)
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
    return stylc_lic_convolve(param_8, param_9, param_10, param_11, param_12, param_13, param_14, g_normal, g_normalSmplr, g_depth, g_depthSmplr, stylc_lic_noise, stylc_lic_noiseSmplr);
}

fragment main0_out main0(texture2d<float> stylc_lic_noise [[texture(0)]], texture2d<float> stylc_lic_guide [[texture(1)]], texture2d<float> g_normal [[texture(2)]], texture2d<float> g_depth [[texture(3)]], sampler stylc_lic_noiseSmplr [[sampler(0)]], sampler stylc_lic_guideSmplr [[sampler(1)]], sampler g_normalSmplr [[sampler(2)]], sampler g_depthSmplr [[sampler(3)]], float4 gl_FragCoord [[position]])
{
    main0_out out = {};
    int2 px = int2(gl_FragCoord.xy);
    int2 size = int2(g_normal.get_width(), g_normal.get_height());
    float half_length = (14.0 * float(size.y)) / 1080.0;
    int2 param = px;
    int2 param_1 = size;
    int param_2 = 0;
    int param_3 = 1;
    int param_4 = 0;
    float3 param_5 = float3(0.0);
    bool param_6 = false;
    float param_7 = half_length;
    int param_8 = 12;
    out.out_lic = float4(stylc_lic(param, param_1, param_2, param_3, param_4, param_5, param_6, param_7, param_8, g_normal, g_normalSmplr, g_depth, g_depthSmplr, stylc_lic_guide, stylc_lic_guideSmplr, stylc_lic_noise, stylc_lic_noiseSmplr), 0.0, 0.0, 1.0);
    return out;
}

