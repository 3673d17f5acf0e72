// `tiled`: the paper's method (slc_cull_tiled.comp). One work group per T × T tile of one class's
// de-interleaved sub-image: Modified HalfZ depth ranges, the class's VPLs culled per chunk of
// SLC_TILE_CHUNK against both halves with the chosen bound into shared-memory bitmasks, then each pixel
// shades its half's list in ascending order (so the sum is `nocull`'s, bit for bit).
//
//   dispatch (tileGrid.x, tileGrid.y, K²) ─► per group: decode T² pixels ─► depth ranges ─► per chunk:
//   cull into lists[2][SLC_TILE_CHUNK_WORDS] (shared) ─► shade ─► E
//
// Buffers of its own: only the capture (testing aid, slc/debug.h), classes × tiles × 2 halves × 2 kinds ×
// SLC_TILE_CHUNK_WORDS words at SLC_BINDING_TILE_LISTS, allocated when capture is on.
#include "technique.h"

#include "vpl_buffers.h"

namespace slc::detail {

namespace {

ProgramDesc tiledProgram(int tile, Bound bound, bool counters, bool capture, bool pixelTests) {
    return ProgramDesc::computeStage("slc/slc_cull_tiled.comp", std::string("tiled ") + toString(bound))
        .define("SLC_TILE", tile)
        .define("SLC_BOUND", boundMode(bound))
        .define("SLC_COUNTERS", counters)
        .define("SLC_CAPTURE_LISTS", capture)
        .define("SLC_PIXEL_TESTS", pixelTests);
}

class TiledTechnique final : public Technique {
public:
    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> out;
        for (Bound bound : allValues<Bound>())
            for (bool counters : {false, true}) out.push_back(tiledProgram(kDefaultTile, bound, counters, false, false));
        out.push_back(tiledProgram(kMaxTile, Bound::Ellipsoid, true, true, true));  // the largest group, every option
        return out;
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        const Settings& s = frame.settings;
        frame.vpls.bind();
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, out.irradiance, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glUseProgram(frame.programs.get(tiledProgram(s.tile, s.bound, s.counters, mCapture, s.pixelTests)).id());
        frame.bindSurface();
        const glm::ivec2 tiles = frame.uniforms.tileGrid;
        const GLuint classes = frame.uniforms.classCount;
        if (mCapture) {
            const std::size_t bytes = std::size_t(tiles.x) * std::size_t(tiles.y) * classes * 2 * 2 *
                                      shared::SLC_TILE_CHUNK_WORDS * sizeof(std::uint32_t);
            gl::checkStorageBlock(bytes, "the captured tile lists (classes × tiles × 2 halves × 2 kinds × " +
                                             std::to_string(shared::SLC_TILE_CHUNK_WORDS) + " words)",
                                  "capture a smaller frame");
            if (mTileLists.size() != bytes) mTileLists = gl::Buffer(frame.name("captured tile lists"), bytes);
            mTileLists.clearToZero();
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_LISTS, mTileLists.id());
        }
        glDispatchCompute(GLuint(tiles.x), GLuint(tiles.y), classes);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        mCaptured = mCapture;
        mTiles = tiles;
        mClasses = int(classes);
    }

    void setCaptureLists(bool capture) override { mCapture = capture; }

    std::vector<debug::TileList> tileLists() const override {
        std::vector<debug::TileList> out;
        if (!mCaptured) return out;
        const auto words = mTileLists.downloadAs<std::uint32_t>();
        const std::size_t chunkWords = shared::SLC_TILE_CHUNK_WORDS;
        for (int k = 0; k < mClasses; ++k)
            for (int ty = 0; ty < mTiles.y; ++ty)
                for (int tx = 0; tx < mTiles.x; ++tx)
                    for (int half = 0; half < 2; ++half)
                        for (int kind = 0; kind < 2; ++kind) {
                            debug::TileList list{k, tx, ty, half, kind == 1, {}};
                            const std::size_t tile =
                                (std::size_t(k) * std::size_t(mTiles.y) + std::size_t(ty)) * std::size_t(mTiles.x) + std::size_t(tx);
                            const std::size_t first = ((tile * 2 + std::size_t(half)) * 2 + std::size_t(kind)) * chunkWords;
                            for (std::size_t w = 0; w < chunkWords; ++w)
                                for (std::uint32_t bit = 0; bit < 32; ++bit)
                                    if (words[first + w] & (1u << bit)) list.vplIndices.push_back(std::uint32_t(w * 32 + bit));
                            out.push_back(std::move(list));
                        }
        return out;
    }

private:
    bool mCapture = false, mCaptured = false;
    glm::ivec2 mTiles{0, 0};
    int mClasses = 0;
    gl::Buffer mTileLists;
};

}  // namespace

std::unique_ptr<Technique> makeTiledTechnique(const TechniqueEnv&) { return std::make_unique<TiledTechnique>(); }

}  // namespace slc::detail
