// The engine's adapter for the SLC module (slc::ContextDesc::surfaceDecodeGlsl): decodes one pixel of the
// engine's G-buffer (slcGbuffer0 = normal + roughness, slcDepth = window depth) into an SlcSurface.
SlcSurface slcDecodeSurface(ivec2 pixel) {
    SlcSurface s = slcDefaultSurface();
    float depth = texelFetch(slcDepth, pixel, 0).r;
    s.valid = depth < 1.0;
    s.position = slcReconstructPosition(pixel, depth);
    s.normal = normalize(texelFetch(slcGbuffer0, pixel, 0).xyz);
    return s;
}
