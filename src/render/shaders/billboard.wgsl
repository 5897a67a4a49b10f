// Billboards: textured quads drawn unlit after the scene, alpha blended and depth-tested
// against it (see billboards.rs). Corners come in clip space from the CPU (four per quad,
// two triangles), so the shader only interpolates and samples.

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@group(0) @binding(0) var picture: texture_2d<f32>;
@group(0) @binding(1) var picture_sampler: sampler;

@vertex
fn vs_billboard(@location(0) clip: vec4<f32>, @location(1) uv: vec2<f32>) -> VsOut {
    var out: VsOut;
    out.clip = clip;
    out.uv = uv;
    return out;
}

@fragment
fn fs_billboard(in: VsOut) -> @location(0) vec4<f32> {
    // An sRGB texture: the sample is linear, as the sRGB target expects.
    return textureSample(picture, picture_sampler, in.uv);
}
