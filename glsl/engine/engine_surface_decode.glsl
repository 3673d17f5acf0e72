// The engine's adapter for the SLC module (slc::ContextDesc::surfaceDecodeGlsl): decodes one pixel of the
// engine's G-buffer (slcGbuffer0 = normal + roughness, slcGbuffer1 = base colour + metallic, slcGbuffer2 =
// emissive + specular factor, slcDepth = reversed zero-to-one window depth) into an SlcSurface, with the receiver's GGX lobe.
SlcSurface slcDecodeSurface(ivec2 pixel) {
    SlcSurface s = slcDefaultSurface();
    float depth = texelFetch(slcDepth, pixel, 0).r;
    s.valid = depth != ENGINE_DEPTH_BACKGROUND;
    s.position = slcReconstructPositionZeroToOne(pixel, depth);  // engine_shared.glsl: reversed Z, zero to one
    vec4 normalRoughness = texelFetch(slcGbuffer0, pixel, 0);
    s.normal = normalize(normalRoughness.xyz);
    s.roughness = normalRoughness.w;
    vec4 baseMetallic = texelFetch(slcGbuffer1, pixel, 0);
    s.f0 = slcF0(baseMetallic.rgb, baseMetallic.w, texelFetch(slcGbuffer2, pixel, 0).w);
    return s;
}
