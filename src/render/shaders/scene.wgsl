// mosculp preview renderer: background, floor, objects, shadow depth.
//
// World is Z-up metres. Colours are linear; the main target is sRGB, so the hardware encodes.
// Object and floor colours are tone-mapped here; the reflection pass keeps HDR linear colour
// for the floor to add before its own tone mapping.

struct Globals {
    light_vp: array<mat4x4<f32>, 3>,
    // xyz centre of the light, w intensity (0: off)
    light_pos: array<vec4<f32>, 3>,
    // xyz half-extent u of the panel, w 1 for an area light, 0 for a point light
    light_u: array<vec4<f32>, 3>,
    // xyz half-extent v, w squared distance from the light to the scene centre (falloff norm)
    light_v: array<vec4<f32>, 3>,
    // xyz scene centre, w bounding radius (m)
    centre: vec4<f32>,
    // xy footprint half extents around the centre, z floor fade width, w floor height (m)
    footprint: vec4<f32>,
    // x material index, y specularity, z opacity, w texture scale
    material: vec4<f32>,
    // x floor (0 none, 1 matte, 2 glossy), y shadows on, z background (0 studio,
    // 1 transparent), w shadow texel size in uv
    flags: vec4<f32>,
    // width, height, 1/width, 1/height (px)
    viewport: vec4<f32>,
};

struct Pass {
    view_proj: mat4x4<f32>,
    model: mat4x4<f32>,
    // xyz eye (mirrored in the reflection pass), w mode (0 main, 1 reflection, 2 shadow)
    eye: vec4<f32>,
    // xyz unit vector towards the camera, w 1 for orthographic
    view_dir: vec4<f32>,
};

@group(0) @binding(0) var<uniform> g: Globals;
@group(0) @binding(1) var<uniform> pass_u: Pass;
@group(1) @binding(0) var shadow_tex: texture_depth_2d_array;
@group(1) @binding(1) var shadow_smp: sampler_comparison;
@group(1) @binding(2) var refl_tex: texture_2d<f32>;
@group(1) @binding(3) var refl_smp: sampler;

const PI: f32 = 3.14159265;
const AMBIENT: f32 = 0.10;
const EXPOSURE: f32 = 0.7;
// Floor bounce per unit of light intensity (all three lights sum to 2.45).
const BOUNCE: f32 = 0.15;
// Area lights are sampled at AREA_SAMPLES x AREA_SAMPLES points.
const AREA_SAMPLES: i32 = 2;

// ---------------------------------------------------------------- noise

fn pcg3(v_in: vec3<u32>) -> vec3<u32> {
    var v = v_in * 1664525u + vec3<u32>(1013904223u);
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    v = v ^ (v >> vec3<u32>(16u));
    v.x += v.y * v.z;
    v.y += v.z * v.x;
    v.z += v.x * v.y;
    return v;
}

fn hash3(c: vec3<i32>) -> vec3<f32> {
    return vec3<f32>(pcg3(bitcast<vec3<u32>>(c))) * (1.0 / 4294967296.0);
}

fn hash1(c: vec3<i32>) -> f32 {
    return hash3(c).x;
}

// Value noise in [0, 1].
fn vnoise(p: vec3<f32>) -> f32 {
    let i = vec3<i32>(floor(p));
    let f = fract(p);
    let u = f * f * (3.0 - 2.0 * f);
    let a = mix(hash1(i), hash1(i + vec3<i32>(1, 0, 0)), u.x);
    let b = mix(hash1(i + vec3<i32>(0, 1, 0)), hash1(i + vec3<i32>(1, 1, 0)), u.x);
    let c = mix(hash1(i + vec3<i32>(0, 0, 1)), hash1(i + vec3<i32>(1, 0, 1)), u.x);
    let d = mix(hash1(i + vec3<i32>(0, 1, 1)), hash1(i + vec3<i32>(1, 1, 1)), u.x);
    return mix(mix(a, b, u.y), mix(c, d, u.y), u.z);
}

// Fractal sum of value noise, normalised to [0, 1].
fn fbm(p_in: vec3<f32>, octaves: i32) -> f32 {
    var p = p_in;
    var amp = 0.5;
    var sum = 0.0;
    var norm = 0.0;
    for (var k = 0; k < octaves; k++) {
        sum += amp * vnoise(p);
        norm += amp;
        amp *= 0.5;
        p = p * 2.03 + vec3<f32>(1.7, 9.2, 3.1);
    }
    return sum / norm;
}

// Distances to the nearest and second-nearest cell points of a jittered grid.
fn voronoi(p: vec3<f32>) -> vec2<f32> {
    let i = vec3<i32>(floor(p));
    let f = fract(p);
    var d1 = 8.0;
    var d2 = 8.0;
    for (var z = -1; z <= 1; z++) {
        for (var y = -1; y <= 1; y++) {
            for (var x = -1; x <= 1; x++) {
                let c = vec3<i32>(x, y, z);
                let r = vec3<f32>(c) + hash3(i + c) - f;
                let d = dot(r, r);
                if d < d1 {
                    d2 = d1;
                    d1 = d;
                } else if d < d2 {
                    d2 = d;
                }
            }
        }
    }
    return sqrt(vec2<f32>(d1, d2));
}

// Coordinates on the plane most facing the normal, and which axis that is.
fn planar(q: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let a = abs(n);
    if a.z >= a.x && a.z >= a.y {
        return vec3<f32>(q.x, q.y, 2.0);
    }
    if a.x >= a.y {
        return vec3<f32>(q.y, q.z, 0.0);
    }
    return vec3<f32>(q.x, q.z, 1.0);
}

// ---------------------------------------------------------------- materials

struct Surface {
    albedo: vec3<f32>,
    ks: f32,
    shininess: f32,
    metal: f32,
    normal: vec3<f32>,
};

fn luma(c: vec3<f32>) -> f32 {
    return dot(c, vec3<f32>(0.2126, 0.7152, 0.0722));
}

// Procedural material at world point p with unit normal n; tint.a = 1 replaces the
// material's colour by tint.rgb, keeping its pattern as a brightness modulation.
fn material_surface(p: vec3<f32>, n: vec3<f32>, tint: vec4<f32>) -> Surface {
    let q = (p - g.centre.xyz) / g.material.w;
    let m = i32(g.material.x + 0.5);
    var s: Surface;
    s.normal = n;
    s.metal = 0.0;
    var ref_luma = 0.5;
    switch m {
        case 0: {
            // leather: cells with dark creases, mottled brown, a faint grain bump
            let v = voronoi(q * 45.0);
            let crease = smoothstep(0.0, 0.14, v.y - v.x);
            let mottle = fbm(q * 7.0, 4);
            s.albedo = vec3<f32>(0.23, 0.10, 0.045) * (0.7 + 0.6 * mottle) * (0.5 + 0.5 * crease);
            let e = 0.004;
            let h0 = fbm(q * 90.0, 2);
            let gx = fbm((q + vec3<f32>(e, 0.0, 0.0)) * 90.0, 2) - h0;
            let gy = fbm((q + vec3<f32>(0.0, e, 0.0)) * 90.0, 2) - h0;
            let gz = fbm((q + vec3<f32>(0.0, 0.0, e)) * 90.0, 2) - h0;
            let grad = vec3<f32>(gx, gy, gz) / e;
            s.normal = normalize(n - 0.004 * (grad - n * dot(grad, n)));
            s.ks = 0.22 * crease;
            s.shininess = 18.0;
            ref_luma = 0.09;
        }
        case 1: {
            // marble: white with turbulent grey veins
            let t = fbm(q * 2.5, 5);
            let v = sin((q.x * 0.8 + q.y * 0.55 + q.z * 1.2) * 7.0 + t * 10.0);
            let vein = pow(1.0 - abs(v), 7.0);
            let fine = fbm(q * 25.0, 3);
            let base = vec3<f32>(0.86, 0.85, 0.82) * (0.92 + 0.08 * fine);
            s.albedo = mix(base, vec3<f32>(0.28, 0.30, 0.34), vein * 0.85);
            s.ks = 0.5;
            s.shininess = 90.0;
            ref_luma = 0.8;
        }
        case 2: {
            // metal: brushed steel (streaks along Z), metallic
            let brushed = fbm(q * vec3<f32>(4.0, 4.0, 90.0) + q.yxz * 12.0, 3);
            s.albedo = vec3<f32>(0.50, 0.54, 0.60) * (0.7 + 0.6 * brushed);
            s.ks = 1.0;
            s.shininess = 140.0;
            s.metal = 1.0;
            ref_luma = 0.53;
        }
        case 3: {
            // tarp: blue woven plastic sheet with wrinkles
            let uv = planar(q, n).xy * 140.0;
            let checker = step(0.0, sin(uv.x) * sin(uv.y));
            let thread = mix(abs(sin(uv.x)), abs(sin(uv.y)), checker);
            let wrinkle = fbm(q * 3.0, 4);
            s.albedo = vec3<f32>(0.03, 0.13, 0.45) * (0.7 + 0.3 * thread) * (0.75 + 0.5 * wrinkle);
            s.ks = 0.35;
            s.shininess = 40.0;
            ref_luma = 0.11;
        }
        case 4: {
            // tiles: 10 cm glazed tiles with grout on the plane most facing the normal
            let pl = planar(q, n);
            let uv = pl.xy / 0.10;
            let cell = floor(uv);
            let f = fract(uv);
            let edge = min(min(f.x, 1.0 - f.x), min(f.y, 1.0 - f.y));
            let grout = 1.0 - smoothstep(0.035, 0.06, edge);
            let h = hash3(vec3<i32>(i32(cell.x), i32(cell.y), i32(pl.z)));
            let tile = mix(vec3<f32>(0.55, 0.68, 0.76), vec3<f32>(0.80, 0.86, 0.88), h.x);
            s.albedo = mix(tile, vec3<f32>(0.30, 0.29, 0.27), grout);
            s.ks = mix(0.7, 0.03, grout);
            s.shininess = 120.0;
            ref_luma = 0.65;
        }
        default: {
            // wood: growth rings about an axis along X, with fibre streaks
            let w = q + vec3<f32>(0.0, 0.37, -0.21);
            let r = length(w.yz) * 45.0 + fbm(w * vec3<f32>(1.5, 5.0, 5.0), 4) * 4.0;
            let ring = fract(r);
            let late = smoothstep(0.55, 0.9, ring) * (1.0 - smoothstep(0.92, 1.0, ring));
            let fibre = fbm(w * vec3<f32>(4.0, 120.0, 120.0), 3);
            let early = vec3<f32>(0.62, 0.40, 0.21);
            let dark = vec3<f32>(0.33, 0.17, 0.07);
            s.albedo = mix(early, dark, late) * (0.85 + 0.3 * fibre);
            s.ks = 0.18;
            s.shininess = 30.0;
            ref_luma = 0.42;
        }
    }
    let l = clamp(luma(s.albedo) / ref_luma, 0.0, 1.6);
    s.albedo = mix(s.albedo, tint.rgb * (0.25 + 0.75 * l), tint.a);
    return s;
}

// ---------------------------------------------------------------- lighting

fn shadow(i: i32, p: vec3<f32>, n: vec3<f32>) -> f32 {
    if g.flags.y < 0.5 {
        return 1.0;
    }
    let c = g.light_vp[i] * vec4<f32>(p + n * (0.004 * g.centre.w), 1.0);
    if c.w <= 0.0 {
        return 1.0;
    }
    let ndc = c.xyz / c.w;
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    if any(uv < vec2<f32>(0.0)) || any(uv > vec2<f32>(1.0)) {
        return 1.0;
    }
    let depth = min(ndc.z, 0.99999);
    // 2x2 taps of the hardware's bilinear 2x2 comparison (a 4x4 texel footprint for the
    // point light); wider for the area lights. Four taps, not nine: on a software
    // rasteriser every tap is paid per pixel, per light.
    let spread = select(1.5 * g.flags.w, 0.003, g.light_u[i].w > 0.5);
    var sum = 0.0;
    for (var y = 0; y < 2; y++) {
        for (var x = 0; x < 2; x++) {
            let o = (vec2<f32>(f32(x), f32(y)) * 2.0 - 1.0) * (0.75 * spread);
            sum += textureSampleCompareLevel(shadow_tex, shadow_smp, uv + o, i, depth);
        }
    }
    let lit = sum / 4.0;
    // See-through surfaces cast lighter shadows.
    return mix(1.0, lit, g.material.z);
}

// The studio seen in metal: a dark floor, a bright band at the horizon, a dimmer sky.
fn environment(r: vec3<f32>) -> vec3<f32> {
    let floor_c = vec3<f32>(0.06, 0.06, 0.065);
    let horizon = vec3<f32>(1.25, 1.25, 1.3);
    let sky = vec3<f32>(0.45, 0.47, 0.52);
    if r.z < 0.0 {
        return mix(horizon, floor_c, smoothstep(0.0, 0.12, -r.z));
    }
    return mix(horizon, sky, smoothstep(0.0, 0.5, r.z));
}

// Radiance leaving point p towards v, before tone mapping; spec_mul scales the highlights.
fn shade(s: Surface, p: vec3<f32>, v: vec3<f32>, spec_mul: f32) -> vec3<f32> {
    let n = s.normal;
    let hemi = mix(0.55, 1.0, 0.5 + 0.5 * n.z);
    var col = s.albedo * (AMBIENT * hemi * (1.0 - 0.6 * s.metal));
    // Light bounced off a floor onto surfaces facing down.
    if g.flags.x > 0.5 {
        let lighting = g.light_pos[0].w + g.light_pos[1].w + g.light_pos[2].w;
        col += s.albedo * (BOUNCE * lighting * max(-n.z, 0.0) * (1.0 - 0.5 * s.metal));
    }
    let spec_col = mix(vec3<f32>(1.0), s.albedo * 1.6, s.metal);
    let spec_norm = (s.shininess + 8.0) / (8.0 * PI);
    for (var i = 0; i < 3; i++) {
        let intensity = g.light_pos[i].w;
        if intensity <= 0.0 {
            continue;
        }
        let area = g.light_u[i].w > 0.5;
        let ns = select(1, AREA_SAMPLES, area);
        let facing = normalize(g.centre.xyz - g.light_pos[i].xyz);
        var diff = 0.0;
        var spec = 0.0;
        for (var a = 0; a < ns; a++) {
            for (var b = 0; b < ns; b++) {
                var lp = g.light_pos[i].xyz;
                if area {
                    let sa = (f32(a) + 0.5) / f32(AREA_SAMPLES) * 2.0 - 1.0;
                    let sb = (f32(b) + 0.5) / f32(AREA_SAMPLES) * 2.0 - 1.0;
                    lp += g.light_u[i].xyz * sa + g.light_v[i].xyz * sb;
                }
                let d = lp - p;
                let d2 = max(dot(d, d), 1e-8);
                let l = d * inverseSqrt(d2);
                var emit = 1.0;
                if area {
                    emit = 0.3 + 0.7 * max(dot(-l, facing), 0.0);
                }
                let atten = g.light_v[i].w / d2 * emit;
                let ndl = max(dot(n, l), 0.0);
                diff += ndl * atten;
                let h = normalize(l + v);
                spec += pow(max(dot(n, h), 0.0), s.shininess) * ndl * atten;
            }
        }
        let inv = 1.0 / f32(ns * ns);
        let sh = shadow(i, p, n);
        let lit = s.albedo * (diff * inv * (1.0 - 0.85 * s.metal))
            + spec_col * (s.ks * spec_mul * spec_norm * 0.5 * spec * inv);
        col += intensity * sh * lit;
    }
    if s.metal > 0.0 {
        let r = reflect(-v, n);
        col += s.albedo * environment(r) * (0.9 * s.metal);
    }
    return col;
}

fn tonemap(x_in: vec3<f32>) -> vec3<f32> {
    let x = x_in * EXPOSURE;
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), vec3<f32>(0.0), vec3<f32>(1.0));
}

fn view_vector(p: vec3<f32>) -> vec3<f32> {
    if pass_u.view_dir.w > 0.5 {
        return pass_u.view_dir.xyz;
    }
    return normalize(pass_u.eye.xyz - p);
}

// ---------------------------------------------------------------- objects

struct VOut {
    // Invariant: the depth pre-pass and the shading pass must compute the same depth.
    @builtin(position) @invariant clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tint: vec4<f32>,
};

@vertex
fn vs_object(
    @location(0) pos: vec3<f32>,
    @location(1) nrm: vec3<f32>,
    @location(2) tint: vec4<f32>,
) -> VOut {
    var o: VOut;
    o.world = pos;
    o.normal = nrm;
    o.tint = tint;
    o.clip = pass_u.view_proj * (pass_u.model * vec4<f32>(pos, 1.0));
    return o;
}

@fragment
fn fs_object(in: VOut) -> @location(0) vec4<f32> {
    // No discard here (the floor lies at the scene's lowest point, so nothing is mirrored
    // from below it): a shader that may discard loses early depth testing on software
    // rasterisers, and with it the depth pre-pass's saving.
    let reflection = pass_u.eye.w > 0.5;
    let v = view_vector(in.world);
    var n = normalize(in.normal);
    if dot(n, v) < 0.0 {
        n = -n;
    }
    let s = material_surface(in.world, n, in.tint);
    let col = shade(s, in.world, v, g.material.y);
    let alpha = g.material.z;
    if reflection {
        let h = max(in.world.z - g.footprint.w, 0.0) / g.centre.w;
        let fade = 1.0 - 0.8 * smoothstep(0.0, 1.2, h);
        return vec4<f32>(col * fade, alpha);
    }
    return vec4<f32>(tonemap(col), alpha);
}

@vertex
fn vs_shadow(@location(0) pos: vec3<f32>) -> @builtin(position) vec4<f32> {
    return pass_u.view_proj * vec4<f32>(pos, 1.0);
}

// ---------------------------------------------------------------- floor

struct FOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
};

@vertex
fn vs_floor(@builtin(vertex_index) vi: u32) -> FOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let ext = g.footprint.xy + vec2<f32>(g.footprint.z);
    let xy = g.centre.xy + corners[vi] * ext;
    var o: FOut;
    o.world = vec3<f32>(xy, g.footprint.w);
    o.clip = pass_u.view_proj * vec4<f32>(o.world, 1.0);
    return o;
}

fn reflection_at(uv: vec2<f32>, spread: f32) -> vec3<f32> {
    let px = g.viewport.zw * spread;
    var s = textureSampleLevel(refl_tex, refl_smp, uv, 0.0).rgb * 0.4;
    s += textureSampleLevel(refl_tex, refl_smp, uv + vec2<f32>(px.x, 0.0), 0.0).rgb * 0.15;
    s += textureSampleLevel(refl_tex, refl_smp, uv - vec2<f32>(px.x, 0.0), 0.0).rgb * 0.15;
    s += textureSampleLevel(refl_tex, refl_smp, uv + vec2<f32>(0.0, px.y), 0.0).rgb * 0.15;
    s += textureSampleLevel(refl_tex, refl_smp, uv - vec2<f32>(0.0, px.y), 0.0).rgb * 0.15;
    return s;
}

@fragment
fn fs_floor(in: FOut) -> @location(0) vec4<f32> {
    let p = in.world;
    let r = g.centre.w;
    let v = view_vector(p);
    let outside = length(max(abs(p.xy - g.centre.xy) - g.footprint.xy, vec2<f32>(0.0)));
    let fade = 1.0 - smoothstep(0.25, 1.0, outside / g.footprint.z);
    if fade <= 0.0 {
        discard;
    }
    let glossy = g.flags.x > 1.5;
    var s: Surface;
    s.normal = vec3<f32>(0.0, 0.0, 1.0);
    s.metal = 0.0;
    s.albedo = vec3<f32>(0.24, 0.24, 0.25) * (0.96 + 0.08 * fbm(vec3<f32>(p.xy / r * 6.0, 0.5), 3));
    s.ks = select(0.04, 0.35, glossy);
    s.shininess = select(8.0, 160.0, glossy);
    var col = shade(s, p, v, 1.0);
    if glossy {
        let uv = in.clip.xy * g.viewport.zw;
        let cosv = clamp(v.z, 0.0, 1.0);
        let k = 0.5 + 0.4 * pow(1.0 - cosv, 3.0);
        col += reflection_at(uv, 1.5) * k;
    }
    let floor_col = tonemap(col);
    if g.flags.z < 0.5 {
        // Studio: fade into the backdrop here, so the backdrop is only drawn off the floor.
        return vec4<f32>(mix(backdrop(in.clip.xy), floor_col, fade), 1.0);
    }
    return vec4<f32>(floor_col, fade);
}

// ---------------------------------------------------------------- background

@vertex
fn vs_background(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 1.0, 1.0);
}

@fragment
fn fs_background(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(backdrop(pos.xy), 1.0);
}

// The studio backdrop at a pixel: a vertical gradient, a faint grain and soft clouds.
fn backdrop(px: vec2<f32>) -> vec3<f32> {
    let uv = px * g.viewport.zw;
    let t = smoothstep(0.0, 1.0, 1.0 - uv.y);
    var c = mix(vec3<f32>(0.40, 0.41, 0.43), vec3<f32>(0.80, 0.80, 0.81), t);
    let s = px / g.viewport.y;
    let grain = vnoise(vec3<f32>(s * 220.0, 0.5)) - 0.5;
    let cloud = fbm(vec3<f32>(s * 3.5, 2.5), 3) - 0.5;
    c *= 1.0 + 0.05 * grain + 0.10 * cloud;
    let q = uv - vec2<f32>(0.5);
    c *= 1.0 - 0.3 * dot(q, q);
    return c;
}
