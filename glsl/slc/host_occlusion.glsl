// The occlusion hook's default (ContextDesc::occlusionGlsl replaces this file's text): every triangle the
// host passes in FrameInputs::geometry is opaque, from both sides.
bool slcOccludes(uint primitive, vec2 barycentrics) { return true; }
