// `tiled`: the paper's method (per-tile culling of a class's VPLs against the tile's depth range, then
// shading of each pixel's list in ascending order), as passes without work-group barriers, with a coarse
// level above the tiles and sub-tiles below them:
//
//   tile depths ─► [halves] ─► per kind, per window of VPL words:
//                                  bounds ─► [coarse] ─► cull ─► refine ─► shade (E += ...)
//
//   depth   slc_tiled_extents.comp, per sub-tile: the extent of its receivers' own positions (view depths
//           and slopes, world box) into its slot (a tile's is the union of its 16); with halfZLists a
//           second pass, per tile, fills Modified HalfZ's halves (slots 16, 17).
//   bounds  slc_tiled_bounds.comp, one invocation per live VPL of the kind: its tested bound in view
//           space with its slope and depth boxes, its world position, normal and lobe (SlcCullBound),
//           decoded and transformed once, so that no tile test does either.
//   coarse  slc_cull_coarse.comp (unless flatCulling): one bit per (owner VPL, coarse tile of
//           CoarseTiles::side² tiles) for bounds that reach the side planes around its tiles' receivers.
//   cull    slc_tiled_cull.comp, one invocation per (tile, list owner): the coarse tile's VPLs (every
//           owner VPL when flat) against the tile, each survivor into the lists whose boxes its own meet:
//           tileLists, 16 lists (sub-tiles) or 2 (halves) per tile, windowWords words each, with their
//           summaries.
//   refine  slc_tiled_refine.comp, one invocation per (list, tile, list owner): the list's VPLs against
//           its sub-tile's (or half's) box of receivers and region, rewriting the list in place.
//   shade   slc_tiled_shade.comp, per pixel: its owner's list, added to E in ascending VPL order, so the
//           sum is `nocull`'s, bit for bit. E is cleared first; windows and kinds accumulate in it.
// A kind's list owners (slc_tiled_layout.glsl, slcListOwners): its K² classes for diffuse VPLs, its K_g²
// glossy groups for glossy ones, whose lists serve the pixels of all (K / K_g)² member classes.
//
// Buffers of its own, each the larger of the two kinds' (they run one after the other): the view-space
// bounds of one window, owners × windowWords × 32 × 96 B (at most kMaxBoundBytes, a storage block and the
// largest buffer texture: the tests read them as texels); tile extents, K² × tiles × SLC_TILE_SLOTS ×
// SLC_TILE_SLOT_WORDS × 4 B (65,536 sites, K = 8, T = 16, 1920×1080: 8,640 tiles, 7.1 MiB); tile lists,
// owners × tiles × lists × windowWords × 4 B and their summaries, at most kMaxTileListBytes and a storage
// block (18 MiB there with K_g = 4: a diffuse class's 1,024 slots in 32 words, a glossy group's 4,096 in
// 128); coarse masks (CoarseTiles::bytes, 192 KiB there); the capture (testing aid, slc/debug.h), every
// window's lists of both kinds, allocated only when capture is on.
#include "technique.h"

#include "vpl_buffers.h"

#include <algorithm>
#include <stdexcept>

namespace slc::detail {

namespace {

// The tile lists' size cap (debug::setTileListBudget changes it), and the driver's largest storage block
// less room for the summaries: windows of VPL words are culled and shaded one after another within it.
// Every window repeats the passes' per-tile and per-pixel work (at 2^20 sites and 960×540, four windows
// of 32 MiB took 13 % longer than one), so the cap is a storage block, not less.
constexpr std::size_t kMaxTileListBytes = std::size_t(128) << 20;
// The view-space bounds' size cap, and the driver's block: a window holds at most this many bytes of them
// (128 MiB: 43,690 words of 32 VPLs at K = 1, 682 at K = 8), so that they do not limit the VPL count.
constexpr std::size_t kMaxBoundBytes = std::size_t(128) << 20;

ProgramDesc depthProgram(bool halves) {
    return ProgramDesc::computeStage("slc/tiled/slc_tiled_extents.comp", halves ? "tiled halves" : "tiled depths")
        .define("SLC_TILED_HALVES", halves);
}
ProgramDesc boundsProgram(Bound bound) {
    return ProgramDesc::computeStage("slc/tiled/slc_tiled_bounds.comp", std::string("tiled bounds ") + toString(bound))
        .define("SLC_BOUND", boundMode(bound));
}
ProgramDesc coarseProgram() { return ProgramDesc::computeStage("slc/tiled/slc_cull_coarse.comp", "tiled coarse"); }
// The list passes, with or without the summaries' summaries (supers: shared::slcTileSupersUsed).
ProgramDesc cullProgram(Bound bound, bool halfZ, bool supers) {
    return ProgramDesc::computeStage("slc/tiled/slc_tiled_cull.comp", std::string("tiled cull ") + toString(bound))
        .define("SLC_BOUND", boundMode(bound))
        .define("SLC_HALFZ_LISTS", halfZ)
        .define("SLC_TILE_SUPERS", supers);
}
ProgramDesc refineProgram(bool halfZ, bool supers) {
    return ProgramDesc::computeStage("slc/tiled/slc_tiled_refine.comp", halfZ ? "tiled refine halves" : "tiled refine")
        .define("SLC_HALFZ_LISTS", halfZ)
        .define("SLC_TILE_SUPERS", supers);
}
ProgramDesc shadeProgram(bool halfZ, bool counters, bool pixelTests, std::uint32_t kind, bool supers,
                         bool glossyReceivers) {
    return ProgramDesc::computeStage("slc/tiled/slc_tiled_shade.comp",
                                     kind == shared::SLC_KIND_GLOSSY ? "tiled shade glossy" : "tiled shade diffuse")
        .define("SLC_SHADE_KIND", int(kind))
        .define("SLC_HALFZ_LISTS", halfZ)
        .define("SLC_COUNTERS", counters)
        .define("SLC_PIXEL_TESTS", pixelTests)
        .define("SLC_TILE_SUPERS", supers)
        .define("SLC_GLOSSY_RECEIVERS", glossyReceivers);
}

// The bounds, coarse, cull and refine passes' per-dispatch uniforms.
struct WindowShader {
    explicit WindowShader(const gl::Program& p)
        : id(p.id()), kind(p, "kind"), windowFirst(p, "windowFirst"), windowWords(p, "windowWords") {}
    GLuint id;
    gl::Uniform<GLuint> kind, windowFirst, windowWords;

    void use(std::uint32_t k, std::uint32_t first, std::uint32_t words) const {
        glUseProgram(id);
        kind.set(k);
        windowFirst.set(first);
        windowWords.set(words);
    }
};

// The shading pass's per-dispatch uniforms (its kind is compiled in).
struct ListShader {
    explicit ListShader(const gl::Program& p)
        : id(p.id()), windowFirst(p, "windowFirst"), windowWords(p, "windowWords") {}
    GLuint id;
    gl::Uniform<GLuint> windowFirst, windowWords;

    void use(std::uint32_t first, std::uint32_t words) const {
        glUseProgram(id);
        windowFirst.set(first);
        windowWords.set(words);
    }
};

// `tiled`'s coarse tiles (hierarchical culling, slc_cull_coarse.comp) for a frame: side in tiles (0 = flat
// culling, no coarse pass), grid per class sub-image, words per (class, coarse tile, kind) mask, and the
// mask buffer's size. The side starts at SLC_COARSE_TILE and doubles while the masks would exceed
// kMaxCoarseMaskBytes (many classes × many VPLs × a large frame); one coarse tile per class always fits.
// One kind's list owners and windows (TiledTechnique::shade).
struct KindWindow {
    GLuint owners = 0;            // slcListOwners
    std::uint32_t kindWords = 0;  // words of one bit per slot of an owner
    std::uint32_t words = 0;      // words per list in one window
    std::size_t listBytes = 0;    // the lists of one window, with their summaries
    std::size_t boundBytes = 0;   // the view-space bounds of one window
};

struct CoarseTiles {
    int side = 0;
    glm::ivec2 grid{0, 0};
    std::uint32_t maskWords = 0;
    std::size_t bytes = 0;
};
constexpr std::size_t kMaxCoarseMaskBytes = std::size_t(32) << 20;
CoarseTiles coarseTiles(const Settings& resolved, glm::ivec2 tileGrid, std::uint32_t classWords) {
    CoarseTiles c;
    if (resolved.flatCulling) return c;
    const std::size_t classes = std::size_t(resolved.interleave) * std::size_t(resolved.interleave);
    c.maskWords = classWords;
    for (c.side = shared::SLC_COARSE_TILE;; c.side *= 2) {
        c.grid = (tileGrid + c.side - 1) / c.side;
        // The masks and their summaries (slcCoarseSummaryOffset).
        c.bytes = classes * std::size_t(c.grid.x) * std::size_t(c.grid.y) * shared::SLC_KIND_COUNT *
                  (c.maskWords + (c.maskWords + 31u) / 32u) * sizeof(std::uint32_t);
        if (c.bytes <= kMaxCoarseMaskBytes || (c.grid.x == 1 && c.grid.y == 1)) return c;
    }
}

class TiledTechnique final : public Technique {
public:
    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> out{depthProgram(false), depthProgram(true), coarseProgram()};
        for (bool supers : {false, true}) {
            for (bool halfZ : {false, true}) out.push_back(refineProgram(halfZ, supers));
            for (Bound bound : allValues<Bound>())
                for (bool halfZ : {false, true}) out.push_back(cullProgram(bound, halfZ, supers));
            for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind)
                for (bool glossyReceivers : {false, true}) {
                    for (bool halfZ : {false, true})
                        for (bool counters : {false, true})
                            out.push_back(shadeProgram(halfZ, counters, false, kind, supers, glossyReceivers));
                    out.push_back(shadeProgram(false, true, true, kind, supers, glossyReceivers));
                    out.push_back(withVisibility(shadeProgram(false, false, false, kind, supers, glossyReceivers),
                                                 glossyReceivers ? Visibility::Rays : Visibility::Exact));
                }
        }
        for (Bound bound : allValues<Bound>()) out.push_back(boundsProgram(bound));
        return out;
    }

    // Hierarchical culling's coarse-tile side (0 = flat culling).
    void fillUniforms(shared::SlcFrameUniforms& u, const Settings& s, const FrameInputs&) const override {
        u.coarseTile = coarseTiles(s, u.tileGrid, u.classWords).side;
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        const Settings& s = frame.settings;
        const shared::SlcFrameUniforms& u = frame.uniforms;
        const std::size_t tiles = std::size_t(u.tileGrid.x) * std::size_t(u.tileGrid.y);
        const GLuint classes = u.classCount;
        const std::size_t lists = s.halfZLists ? shared::SLC_TILE_LISTS_HALFZ : shared::SLC_TILE_LISTS_SUB;
        const CoarseTiles coarse = coarseTiles(s, u.tileGrid, u.classWords);
        const std::uint32_t maskWords = u.classWords;
        // Each kind's window (windowOf), within the caps of a storage block and a buffer texture.
        const std::size_t block = gl::maxStorageBlockBytes();
        const std::size_t listBudget = std::min(mListBudget, block - block / 16);
        // The tests read the bounds as buffer texels: a window's fit the driver's largest buffer texture too.
        const std::size_t boundBudget =
            std::min({kMaxBoundBytes, block, gl::maxTextureBufferTexels() * sizeof(glm::uvec4)});
        KindWindow windows[shared::SLC_KIND_COUNT];
        std::size_t listBytes = 0, boundBytes = 0;
        for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind) {
            if (!frame.shadesKind(kind)) continue;
            windows[kind] = windowOf(frame, kind, tiles, lists, listBudget, boundBudget);
            listBytes = std::max(listBytes, windows[kind].listBytes);
            boundBytes = std::max(boundBytes, windows[kind].boundBytes);
        }
        // The kinds run one after the other: the buffers fit the larger of them.
        listBytes = std::max(listBytes, sizeof(std::uint32_t));
        boundBytes = std::max(boundBytes, sizeof(shared::SlcCullBound));
        ensure(mTileExtents, frame, "tile extents",
               classes * tiles * shared::SLC_TILE_SLOTS * shared::SLC_TILE_SLOT_WORDS * sizeof(std::uint32_t));
        ensure(mTileLists, frame, "tile lists", listBytes);
        if (mCullBounds.size() != boundBytes) {
            ensure(mCullBounds, frame, "view-space bounds", boundBytes);
            mCullBoundTexels = gl::BufferTexture(frame.name("view-space bound texels"), GL_RGBA32UI, mCullBounds);
        }
        // Bound even when flat: the cull program declares the block (a placeholder word then).
        ensure(mCoarseMasks, frame, "coarse tile masks", std::max(coarse.bytes, sizeof(std::uint32_t)));
        if (mCapture) ensure(mCaptured, frame, "captured tile lists", listBytes * 2);

        frame.vpls.bind();
        frame.bindSurface();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_EXTENTS, mTileExtents.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_TILE_LISTS, mTileLists.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_COARSE_MASKS, mCoarseMasks.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shared::SLC_BINDING_CULL_BOUNDS, mCullBounds.id());
        glBindTextureUnit(GLuint(shared::SLC_UNIT_CULL_BOUNDS), mCullBoundTexels.id());
        const float clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        out.clear(clear);
        {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.depth");
            // Every slot the passes read is stored whole by its own invocation: no clear.
            glUseProgram(frame.programs.get(depthProgram(false)).id());
            glDispatchCompute(groupsFor(tiles * shared::SLC_SUB_TILES, shared::SLC_TILED_GROUP), 1, classes);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
            if (s.halfZLists) {
                glUseProgram(frame.programs.get(depthProgram(true)).id());
                glDispatchCompute(groupsFor(tiles, shared::SLC_TILED_GROUP), 1, classes);
                glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
            }
        }
        const WindowShader& bounds = mBounds.get(frame.programs, boundsProgram(s.bound));
        const WindowShader& coarseCull = mCoarse.get(frame.programs, coarseProgram());

        for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind) {
            if (!frame.shadesKind(kind)) continue;
            const KindWindow& window = windows[kind];
            const GLuint owners = window.owners;
            const std::uint32_t windowWords = window.words;
            const bool supers = shared::slcTileSupersUsed(windowWords);
            const WindowShader& cull = mCull.get(frame.programs, cullProgram(s.bound, s.halfZLists, supers));
            const WindowShader& refine = mRefine.get(frame.programs, refineProgram(s.halfZLists, supers));
            const ListShader& shade =
                mShade.get(frame.programs, withVisibility(shadeProgram(s.halfZLists, s.counters, s.pixelTests, kind,
                                                                       supers, out.has(Output::Specular)),
                                                          s.visibility));
            // The shading adds to what its target holds: the outputs, or with split kinds the glossy parts.
            out.forKind(kind).bindImages();
            for (std::uint32_t first = 0; first < window.kindWords; first += windowWords) {
                const std::uint32_t words = std::min(windowWords, window.kindWords - first);
                const WindowPasses passes{bounds, coarseCull, cull, refine, coarse, tiles, lists, owners};
                cullWindow(frame, passes, kind, first, words);
                if (mCapture) {
                    glCopyNamedBufferSubData(mTileLists.id(), mCaptured.id(), 0, GLintptr(listBytes * kind),
                                             GLsizeiptr(window.listBytes));
                }
                gl::PassTimer::Scope pass(frame.timer, "cull_shade.shade");
                shade.use(first, words);
                dispatchOverSubImages(u);
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
            }
        }
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        mCapturedShape = mCapture ? CapturedShape{int(classes), u.tileGrid,   int(lists),        maskWords,
                                                  s.halfZLists, s.interleave, s.glossyInterleave}
                                  : CapturedShape{};
    }

private:
    // Kind `kind`'s list owners (its classes, or its glossy groups: slcListOwners) and words per list in one
    // window, all of an owner's slots when they fit the caps: per word, each owner's lists' word and 32
    // view-space bounds. Captured lists keep one stride, every word, for both kinds (tileLists()).
    KindWindow windowOf(const FrameContext& frame, std::uint32_t kind, std::size_t tiles, std::size_t lists,
                        std::size_t listBudget, std::size_t boundBudget) const {
        const Settings& s = frame.settings;
        const std::uint32_t maskWords = frame.uniforms.classWords;
        KindWindow w;
        w.owners = GLuint(shared::slcListOwners(kind, s.interleave, s.glossyInterleave));
        // A diffuse class has (K / K_g)² times fewer slots than a glossy group.
        w.kindWords = mCapture ? maskWords : std::min(maskWords, (frame.vpls.maxSlots(kind) + 31u) / 32u);
        const std::size_t bytesPerWord = w.owners * tiles * lists * sizeof(std::uint32_t);
        const std::size_t boundBytesPerWord = w.owners * 32 * sizeof(shared::SlcCullBound);
        w.words = mCapture ? maskWords
                           : std::uint32_t(std::clamp<std::size_t>(
                                 std::min(listBudget / bytesPerWord, boundBudget / boundBytesPerWord), 1, w.kindWords));
        // The lists, their summaries (slcTileSummaryWord), then the summaries' (slcTileSuperWord).
        w.listBytes = w.owners * tiles * lists *
                      (w.words + shared::slcTileSummaryWords(w.words) + shared::slcTileSuperWords(w.words)) *
                      sizeof(std::uint32_t);
        gl::checkStorageBlock(w.listBytes,
                              "the tile lists (list owners × tiles × " + std::to_string(lists) + " lists × " +
                                  std::to_string(w.words) + " words)",
                              mCapture ? "capture a smaller frame" : "use fewer interleave classes or a larger tile");
        w.boundBytes = boundBytesPerWord * w.words;
        const std::size_t bounds = w.boundBytes;
        gl::checkStorageBlock(bounds,
                              "tiled: the view-space bounds of one window (list owners × " + std::to_string(w.words) +
                                  " words × 32 × " + std::to_string(sizeof(shared::SlcCullBound)) + " B)",
                              "capture a smaller frame");
        if (bounds / sizeof(glm::uvec4) > gl::maxTextureBufferTexels())
            throw std::runtime_error("tiled: the view-space bounds of one window (" + gl::mebibytesText(bounds) +
                                     ") exceed the driver's largest buffer texture (" +
                                     std::to_string(gl::maxTextureBufferTexels()) +
                                     " texels); capture a smaller frame");
        return w;
    }
    // A window's programs and shape, for cullWindow.
    struct WindowPasses {
        const WindowShader &bounds, &coarseCull, &cull, &refine;
        const CoarseTiles& coarse;
        std::size_t tiles, lists;
        GLuint owners;
    };
    // The lists of kind `kind`'s window of `words` words from word `first`: its bounds, the coarse culling
    // (hierarchical), the tiles' culling and the lists' refinement.
    void cullWindow(FrameContext& frame, const WindowPasses& p, std::uint32_t kind, std::uint32_t first,
                    std::uint32_t words) {
        {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.bounds");
            p.bounds.use(kind, first, words);
            glDispatchCompute(groupsFor(std::size_t(words) * 32, shared::SLC_TILED_GROUP), 1, p.owners);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);  // read as texels
        }
        if (p.coarse.side > 0) {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.coarse");
            p.coarseCull.use(kind, first, words);
            const std::size_t coarseCount = std::size_t(p.coarse.grid.x) * std::size_t(p.coarse.grid.y);
            glDispatchCompute(groupsFor(coarseCount, shared::SLC_TILED_GROUP), 1, p.owners);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
        {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.cull");
            p.cull.use(kind, first, words);
            // Invocations cover whole coarse tiles (slc_tiled_cull.comp); flat: one coarse tile per tile.
            const std::size_t cullInvocations = p.coarse.side > 0
                                                    ? std::size_t(p.coarse.grid.x) * std::size_t(p.coarse.grid.y) *
                                                          std::size_t(p.coarse.side * p.coarse.side)
                                                    : p.tiles;
            glDispatchCompute(groupsFor(cullInvocations, shared::SLC_TILED_GROUP), 1, p.owners);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
        {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.refine");
            p.refine.use(kind, first, words);
            glDispatchCompute(groupsFor(p.tiles * p.lists, shared::SLC_TILED_GROUP), 1, p.owners);
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
    }

    void setCaptureLists(bool capture) override { mCapture = capture; }
    void setTileListBudget(std::size_t bytes) override { mListBudget = bytes > 0 ? bytes : kMaxTileListBytes; }

    std::vector<debug::TileList> tileLists() const override {
        std::vector<debug::TileList> out;
        const CapturedShape& c = mCapturedShape;
        if (c.classes == 0) return out;
        const auto words = mCaptured.downloadAs<std::uint32_t>();
        const int tiles = c.grid.x * c.grid.y;
        for (std::uint32_t kind = 0; kind < shared::SLC_KIND_COUNT; ++kind)
            for (int k = 0; k < c.classes; ++k)
                for (int tile = 0; tile < tiles; ++tile)
                    for (int l = 0; l < c.lists; ++l) {
                        debug::TileList list{k,
                                             tile % c.grid.x,
                                             tile / c.grid.x,
                                             c.halfZ ? l : -1,
                                             c.halfZ ? -1 : l,
                                             kind == shared::SLC_KIND_GLOSSY,
                                             {}};
                        // The list the class's pixels walk: its list owner's.
                        const int owner = shared::slcListOwner(kind, k, c.interleave, c.glossyInterleave);
                        const std::uint32_t owners =
                            std::uint32_t(shared::slcListOwners(kind, c.interleave, c.glossyInterleave));
                        const std::size_t first = std::size_t(kind) * words.size() / 2 +
                                                  shared::slcTileListWord(owner, tile, tiles, l, c.lists, 0u, c.words);
                        // A list word counts where its summary bit is set (only those are written).
                        const std::size_t summaries =
                            std::size_t(kind) * words.size() / 2 +
                            shared::slcTileSummaryWord(owner, tile, tiles, l, c.lists, 0u, c.words, owners);
                        for (std::uint32_t w = 0; w < c.words; ++w) {
                            if (!(words[summaries + w / 32] & (1u << (w % 32)))) continue;
                            for (std::uint32_t bit = 0; bit < 32; ++bit)
                                if (words[first + w] & (1u << bit)) list.vplIndices.push_back(w * 32 + bit);
                        }
                        out.push_back(std::move(list));
                    }
        return out;
    }

    // Per-pixel passes run over the classes' sub-images (tile grid × T pixels each, z = class), so that a
    // group's pixels are neighbours of one class: one tile, the same lists, coherent loads.
    static void dispatchOverSubImages(const shared::SlcFrameUniforms& u) {
        const int group = shared::SLC_PIXEL_GROUP;
        glDispatchCompute(groupsFor(std::size_t(u.tileGrid.x * u.tile), group),
                          groupsFor(std::size_t(u.tileGrid.y * u.tile), group), u.classCount);
    }

    static void ensure(gl::Buffer& buffer, const FrameContext& frame, const char* what, std::size_t bytes) {
        if (buffer.size() != bytes) buffer = gl::Buffer(frame.name(what), bytes);
    }

    // What the capture holds: the lists of both kinds for one window of all of a class's words.
    struct CapturedShape {
        int classes = 0;
        glm::ivec2 grid{0, 0};
        int lists = 0;
        std::uint32_t words = 0;
        bool halfZ = false;
        int interleave = 1, glossyInterleave = 1;
    };

    bool mCapture = false;
    std::size_t mListBudget = kMaxTileListBytes;
    CapturedShape mCapturedShape;
    gl::Buffer mTileExtents, mTileLists, mCoarseMasks, mCullBounds, mCaptured;
    gl::BufferTexture mCullBoundTexels;  // a view of mCullBounds, made with it
    ShaderCache<WindowShader> mBounds, mCoarse, mCull, mRefine;
    ShaderCache<ListShader> mShade;
};

}  // namespace

std::unique_ptr<Technique> makeTiledTechnique(const TechniqueEnv&) { return std::make_unique<TiledTechnique>(); }

}  // namespace slc::detail
