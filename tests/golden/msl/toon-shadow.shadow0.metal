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
    float out_shadow [[color(0)]];
};

struct main0_in
{
    float3 stylc_model_position [[user(locn2)]];
};

fragment main0_out main0(main0_in in [[stage_in]], constant StyleUniforms& u [[buffer(0)]])
{
    main0_out out = {};
    out.out_shadow = 1.0 - (u.shadow_key * float4(in.stylc_model_position, 1.0)).z;
    return out;
}

