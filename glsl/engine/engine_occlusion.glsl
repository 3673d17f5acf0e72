// The engine's occlusion hook (slc::ContextDesc::occlusionGlsl): a triangle of a glTF MASK material blocks a
// shadow ray only where its alpha (factor × base colour texture × vertex colour) reaches the cutoff, as the
// G-buffer, shadow map and RSM passes keep its fragments (engine_surface.frag). The data's layout is in
// engine/render/alpha_occlusion.h; the module's samplers slcOcclusionData and slcOcclusionTextures hold it.

// A coordinate wrapped as the sampler's wrap code says: 0 repeat, 1 mirrored repeat, 2 clamp to edge.
float engineWrap(float u, int code) {
    if (code == 1) return 1.0 - abs(mod(u, 2.0) - 1.0);
    if (code == 2) return clamp(u, 0.0, 1.0);
    return fract(u);
}

bool slcOccludes(uint primitive, vec2 barycentrics) {
    int meshes = int(texelFetch(slcOcclusionData, 0).x);
    if (meshes == 0) return true;  // no masked material
    // The mesh holding the primitive: the last whose first primitive is at most it.
    float p = float(primitive);
    int lo = 0, hi = meshes - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (texelFetch(slcOcclusionData, 1 + mid).x <= p) lo = mid;
        else hi = mid - 1;
    }
    vec4 mesh = texelFetch(slcOcclusionData, 1 + lo);
    if (mesh.y < 0.0) return true;  // an opaque material
    int materialTexel = int(mesh.z);
    vec4 material = texelFetch(slcOcclusionData, materialTexel);
    vec4 linear = texelFetch(slcOcclusionData, materialTexel + 1);
    vec2 offset = texelFetch(slcOcclusionData, materialTexel + 2).xy;
    // The records follow the materials, which follow the mesh table.
    int records = 1 + meshes + 3 * int(texelFetch(slcOcclusionData, 0).y);
    int r = records + 3 * (int(mesh.y) + int(p - mesh.x));
    vec4 r0 = texelFetch(slcOcclusionData, r), r1 = texelFetch(slcOcclusionData, r + 1);
    float a2 = texelFetch(slcOcclusionData, r + 2).x;
    float w0 = 1.0 - barycentrics.x - barycentrics.y;
    vec2 uv = w0 * r0.xy + barycentrics.x * r0.zw + barycentrics.y * r1.xy;
    float alpha = material.z * (w0 * r1.z + barycentrics.x * r1.w + barycentrics.y * a2);
    if (material.x >= 0.0) {
        vec2 t = mat2(linear.xy, linear.zw) * uv + offset;
        int wrap = int(material.w);
        t = vec2(engineWrap(t.x, wrap % 4), engineWrap(t.y, wrap / 4));
        alpha *= textureLod(slcOcclusionTextures, vec3(t, material.x), 0.0).r;  // a ray has no footprint
    }
    return alpha >= material.y;
}
