#include "outputs.h"

#include <slc/shared.h>

namespace slc::detail {

namespace {
bool always(const Settings&) { return true; }
bool withGlossyReceivers(const Settings& s) { return s.glossyReceivers; }
}  // namespace

const std::array<OutputChannel, kOutputCount>& outputChannels() {
    static const std::array<OutputChannel, kOutputCount> rows = {{
        {Output::Irradiance, "outIrradiance", "E", shared::SLC_IMAGE_OUTPUT, shared::SLC_IMAGE_GLOSSY_OUTPUT,
         GL_RGBA32F, true, false, &always, nullptr},
        {Output::Specular, "outSpecular", "L_s", shared::SLC_IMAGE_SPECULAR, shared::SLC_IMAGE_GLOSSY_SPECULAR,
         GL_RGBA32F, true, true, &withGlossyReceivers, "Settings::glossyReceivers is on"},
    }};
    return rows;
}
static_assert(kOutputCount == shared::SLC_IMAGE_OUTPUT_COUNT, "one image unit per output");

FrameOutputs FrameOutputs::forKind(std::uint32_t kind) const {
    FrameOutputs out;
    out.textures = split() && kind == shared::SLC_KIND_GLOSSY ? glossyParts : textures;
    return out;
}

void FrameOutputs::bindImages() const {
    for (const OutputChannel& c : outputChannels()) {
        if (!has(c.output)) continue;
        glBindImageTexture(GLuint(c.imageUnit), textures[c.output], 0, GL_FALSE, 0, GL_READ_WRITE, c.format);
        if (split())
            glBindImageTexture(GLuint(c.glossyImageUnit), glossyParts[c.output], 0, GL_FALSE, 0, GL_READ_WRITE,
                               c.format);
    }
}

void FrameOutputs::clear(const float rgba[4]) const {
    for (const OutputChannel& c : outputChannels()) {
        if (!has(c.output)) continue;
        glClearTexImage(textures[c.output], 0, GL_RGBA, GL_FLOAT, rgba);
        if (split()) glClearTexImage(glossyParts[c.output], 0, GL_RGBA, GL_FLOAT, rgba);
    }
}

}  // namespace slc::detail
