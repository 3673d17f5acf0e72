// slc_viewer: the interactive view of SLC (GLFW + Dear ImGui).
//
//   slc_viewer [--scene NAME|FILE] [--size WxH] [--script "CMD; CMD; ..."] [--screenshot-dir DIR]
//
// Mouse: left drag orbits around the target, right drag looks around (fly), wheel zooms; W A S D Q E fly.
// Keys: F12 screenshot (PNG), F freeze culling, 1–9 views, M next method, B next bound, Esc quit.
// Drop a .gltf/.glb file on the window, or type a path in the panel, to open it.
// Frames accumulate (slc::Temporal::Accumulate) unless the panel turns it off; the module starts a new
// history when a setting changes the estimator, and "reset history" starts one by hand. The camera flown
// can be recorded into a path file (slc_render --path's format) and played back.
// --script drives the same handlers as real input, for tests and demos; commands (';'-separated):
//   frames N | method M | bound B | view V | key NAME | drag DX DY | scroll DY | set FIELD VALUE
//   | open FILE | screenshot FILE | record | stop FILE | play FILE | quit
#include "io/output_files.h"
#include "flags.h"
#include "path.h"
#include "gl/context.h"
#include "io/image_io.h"
#include "render/heatmap.h"
#include "render/renderer.h"
#include "scene/scene.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <optional>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace {

enum class View {
    Final,
    Direct,
    Indirect,
    Normal,
    BaseColor,
    Roughness,
    Metallic,
    Depth,
    Heatmap,
    Emissive,
    Specular,
    SpecularIndirect,
    RaysHeatmap,  // shadow rays a pixel (engine::HeatmapCount::Rays)
    Count
};
const char* const kViewNames[] = {"final",       "direct", "indirect", "normal",   "base-colour", "roughness",
                                  "metallic",    "depth",  "heatmap",  "emissive", "specular",    "specular-indirect",
                                  "rays-heatmap"};
static_assert(sizeof(kViewNames) / sizeof(kViewNames[0]) == std::size_t(View::Count), "a name per view");

// The value after `value` in slc::allValues order, wrapping around (the M key's method cycle).
template <class Enum> Enum nextValue(Enum value) {
    const std::vector<Enum>& values = slc::allValues<Enum>();
    const auto found = std::find(values.begin(), values.end(), value);
    return found == values.end() || found + 1 == values.end() ? values.front() : *(found + 1);
}

// An ImGui combo over every value of a public enum, by slc::toString name.
template <class Enum> void enumCombo(const char* label, Enum& value) {
    const std::vector<Enum>& values = slc::allValues<Enum>();
    if (!ImGui::BeginCombo(label, slc::toString(value))) return;
    for (Enum candidate : values)
        if (ImGui::Selectable(slc::toString(candidate), candidate == value)) value = candidate;
    ImGui::EndCombo();
}

struct OrbitCamera {
    glm::vec3 target{0.0f};
    float distance = 3.0f, yaw = 0.0f, pitch = 0.0f;
    static OrbitCamera from(const engine::Camera& c) {
        OrbitCamera o;
        o.target = c.target;
        const glm::vec3 d = c.position - c.target;
        o.distance = std::max(glm::length(d), 1e-3f);
        o.yaw = std::atan2(d.x, d.z);
        o.pitch = std::asin(glm::clamp(d.y / o.distance, -1.0f, 1.0f));
        return o;
    }
    glm::vec3 position() const {
        return target +
               distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    }
};

class Viewer {
public:
    Viewer(const std::string& scene, glm::ivec2 size, std::string screenshotDir)
        : mScreenshotDir(std::move(screenshotDir)) {
        mContext = engine::createContext({engine::Backend::Glfw, size.x, size.y, true, "SLC viewer"});
        mWindow = mContext->window();
        glfwSetWindowUserPointer(mWindow, this);
        glfwSetDropCallback(mWindow, [](GLFWwindow* w, int count, const char** paths) {
            if (count > 0) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->open(paths[0]);
        });
        glfwSetKeyCallback(mWindow, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
            ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
            if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard)
                static_cast<Viewer*>(glfwGetWindowUserPointer(w))->onKey(key);
        });
        glfwSetScrollCallback(mWindow, [](GLFWwindow* w, double dx, double dy) {
            ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
            if (!ImGui::GetIO().WantCaptureMouse)
                static_cast<Viewer*>(glfwGetWindowUserPointer(w))->onScroll(float(dy));
        });
        mDebug = std::make_unique<engine::gl::DebugOutput>([](GLenum type, GLenum, const std::string& message) {
            if (type == GL_DEBUG_TYPE_ERROR) std::cerr << "slc_viewer: GL error: " << message << "\n";
        });
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the binary
        ImGui_ImplGlfw_InitForOpenGL(mWindow, false);
        ImGui_ImplOpenGL3_Init("#version 450 core");
        mRenderer = std::make_unique<engine::Renderer>(mContext->procAddress(), slc::TimingClock::Auto);
        mSettings.size = size;
        mSettings.slc.vplSites = 16384;
        mSettings.slc.delta = slc::kDefaultDelta;
        mSettings.slc.temporal = slc::Temporal::Accumulate;
        mSettings.slc.visibility = engine::kSampleVisibility;
        open(scene);
        mViewFbo = engine::gl::Framebuffer("viewer view");
    }

    ~Viewer() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    void queueScript(const std::string& script) {
        std::stringstream stream(script);
        for (std::string command; std::getline(stream, command, ';');) {
            const std::size_t first = command.find_first_not_of(' ');
            if (first != std::string::npos) mScript.push_back(command.substr(first));
        }
        mScripted = true;
    }

    int run() {
        while (!glfwWindowShouldClose(mWindow) && !mQuit) {
            glfwPollEvents();
            if (mScripted && mWaitFrames == 0) runScriptStep();
            if (mQuit) break;
            frame();
            if (mWaitFrames > 0) --mWaitFrames;
        }
        return mError ? 1 : 0;
    }

private:
    void open(const std::string& path) {
        try {
            engine::Scene scene = engine::loadScene(path);
            for (const std::string& line : scene.log) std::cerr << "slc_viewer: " << line << "\n";
            mRenderer->setScene(scene);
            mOrbit = OrbitCamera::from(scene.camera);
            mBaseCamera = scene.camera;
            mLight = scene.light;
            mScenePath = path;
            mStatus = "opened " + path;
        } catch (const std::exception& e) {
            mStatus = std::string("cannot open: ") + e.what();
            std::cerr << "slc_viewer: " << mStatus << "\n";
            if (mScripted) mError = true;
        }
    }

    void onKey(int key) {
        switch (key) {
            case GLFW_KEY_F12:
                screenshot("");
                break;
            case GLFW_KEY_F:
                mSettings.slc.freezeVpls = !mSettings.slc.freezeVpls;
                break;
            case GLFW_KEY_M:
                mSettings.slc.method = nextValue(mSettings.slc.method);
                break;
            case GLFW_KEY_B:
                mSettings.slc.bound = slc::Bound((int(mSettings.slc.bound) + 1) % 3);
                break;
            case GLFW_KEY_V:
                mSettings.slc.visibility = nextValue(mSettings.slc.visibility);
                break;
            case GLFW_KEY_ESCAPE:
                mQuit = true;
                break;
            default:
                if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) mView = View(key - GLFW_KEY_1);
        }
    }
    void onDrag(float dx, float dy, bool fly) {
        if (fly) {  // look around: move the target around the eye
            const glm::vec3 eye = mOrbit.position();
            mOrbit.yaw -= dx * 0.005f;
            mOrbit.pitch = glm::clamp(mOrbit.pitch + dy * 0.005f, -1.5f, 1.5f);
            mOrbit.target = eye - (mOrbit.position() - mOrbit.target);
        } else {
            mOrbit.yaw -= dx * 0.01f;
            mOrbit.pitch = glm::clamp(mOrbit.pitch + dy * 0.01f, -1.5f, 1.5f);
        }
    }
    void onScroll(float dy) { mOrbit.distance *= std::pow(0.9f, dy); }

    void fly(float seconds) {
        if (ImGui::GetIO().WantCaptureKeyboard) return;
        const glm::vec3 forward = glm::normalize(mOrbit.target - mOrbit.position());
        const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
        glm::vec3 move(0.0f);
        if (glfwGetKey(mWindow, GLFW_KEY_W) == GLFW_PRESS) move += forward;
        if (glfwGetKey(mWindow, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
        if (glfwGetKey(mWindow, GLFW_KEY_D) == GLFW_PRESS) move += right;
        if (glfwGetKey(mWindow, GLFW_KEY_A) == GLFW_PRESS) move -= right;
        if (glfwGetKey(mWindow, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
        if (glfwGetKey(mWindow, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
        mOrbit.target += move * (seconds * mOrbit.distance);
    }

    void runScriptStep() {
        while (!mScript.empty() && mWaitFrames == 0 && !mQuit) {
            std::istringstream command(mScript.front());
            mScript.pop_front();
            std::string verb;
            command >> verb;
            std::cerr << "slc_viewer: script: " << verb << "\n";
            if (verb == "frames") {
                command >> mWaitFrames;
            } else if (verb == "method") {
                std::string name;
                command >> name;
                if (!slc::parse(name, mSettings.slc.method)) fail("unknown method " + name);
                mWaitFrames = 1;
            } else if (verb == "bound") {
                std::string name;
                command >> name;
                if (!slc::parse(name, mSettings.slc.bound)) fail("unknown bound " + name);
            } else if (verb == "view") {
                std::string name;
                command >> name;
                bool found = false;
                for (int v = 0; v < int(View::Count); ++v)
                    if (name == kViewNames[v]) mView = View(v), found = true;
                if (!found) fail("unknown view " + name);
                mWaitFrames = 1;
            } else if (verb == "key") {
                std::string name;
                command >> name;
                if (name == "F12") onKey(GLFW_KEY_F12);
                else if (name == "F")
                    onKey(GLFW_KEY_F);
                else if (name == "M")
                    onKey(GLFW_KEY_M);
                else if (name == "B")
                    onKey(GLFW_KEY_B);
                else if (name == "Escape")
                    onKey(GLFW_KEY_ESCAPE);
                else if (name.size() == 1 && name[0] >= '1' && name[0] <= '9')
                    onKey(GLFW_KEY_1 + (name[0] - '1'));
                else
                    fail("unknown key " + name);
                mWaitFrames = 1;
            } else if (verb == "drag") {
                float dx = 0, dy = 0;
                command >> dx >> dy;
                onDrag(dx, dy, false);
                mWaitFrames = 1;
            } else if (verb == "scroll") {
                float dy = 0;
                command >> dy;
                onScroll(dy);
            } else if (verb == "set") {
                std::string field;
                double value = 0;
                command >> field >> value;
                if (field == "delta") mSettings.slc.delta = float(value);
                else if (field == "vpls")
                    mSettings.slc.vplSites = int(value);
                else if (field == "interleave")
                    mSettings.slc.interleave = int(value);
                else if (field == "filter")
                    mSettings.slc.filter = value != 0;
                else if (field == "glossy-receivers")
                    mSettings.slc.glossyReceivers = value != 0;
                else if (field == "receiver-roulette")
                    mSettings.slc.receiverRoulette = value != 0;
                else if (field == "min-distance")
                    mSettings.slc.minDistance = float(value);
                else if (field == "roughness-scale")
                    mSettings.roughnessScale = float(value);
                else if (field == "accumulate")
                    mSettings.slc.temporal = value != 0 ? slc::Temporal::Accumulate : slc::Temporal::Off;
                else
                    fail("unknown field " + field);
            } else if (verb == "open") {
                std::string path;
                std::getline(command >> std::ws, path);
                open(path);
                mWaitFrames = 1;
            } else if (verb == "screenshot") {
                std::string path;
                command >> path;
                mPendingScreenshot = path.empty() ? "-" : path;
                mWaitFrames = 1;
            } else if (verb == "record") {
                startRecording();
            } else if (verb == "stop") {
                std::string path;
                command >> path;
                if (!stopRecording(path)) fail("could not write the path " + path + ": " + mStatus);
            } else if (verb == "play") {
                std::string path;
                command >> path;
                if (!play(path)) fail(mStatus);
                // The next command runs with the path's last frame (a screenshot there shows it).
                mWaitFrames = mPlayback ? mPlayback->frames - 1 : 0;
            } else if (verb == "quit") {
                mQuit = true;
            } else {
                fail("unknown script command '" + verb + "'");
            }
        }
        if (mScript.empty() && mWaitFrames == 0 && mScripted) mQuit = true;
    }

    void fail(const std::string& why) {
        std::cerr << "slc_viewer: script error: " << why << "\n";
        mError = true;
        mQuit = true;
    }

    void screenshot(const std::string& path) { mPendingScreenshot = path.empty() ? "-" : path; }

    // Recording: every frame from now on adds a key with the camera it rendered.
    void startRecording() {
        mRecording = slcrender::FramePath{};
        mStatus = "recording the camera";
    }
    bool stopRecording(const std::string& path) {
        if (!mRecording) {
            mStatus = "not recording";
            return false;
        }
        mRecording->frames = std::max(1, int(mRecording->keys.size()));
        try {
            engine::writeOutputFile(path, slcrender::pathJson(*mRecording));
            mStatus = "wrote the path " + path + " (" + std::to_string(mRecording->keys.size()) + " frames)";
        } catch (const std::exception& e) {
            mStatus = e.what();
            mRecording.reset();
            return false;
        }
        mRecording.reset();
        return true;
    }
    // Playback: frame i renders the path's camera and light at i (the orbit takes over afterwards).
    bool play(const std::string& path) {
        try {
            mPlayback = slcrender::readPathFile("play", path);
            mPlaybackFrame = 0;
            mStatus = "playing " + path;
            return true;
        } catch (const std::exception& e) {
            mStatus = e.what();
            return false;
        }
    }

    void frame() {
        const double now = glfwGetTime();
        const float dt = float(std::min(now - mLastTime, 0.25));
        mLastTime = now;
        fly(dt);
        ImGuiIO& io = ImGui::GetIO();
        if (!io.WantCaptureMouse) {
            const bool left = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
            const bool right = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
            if (left || right) onDrag(io.MouseDelta.x, io.MouseDelta.y, right);
        }
        int width = 0, height = 0;
        glfwGetFramebufferSize(mWindow, &width, &height);
        if (width <= 0 || height <= 0) return;
        mSettings.size = {width, height};

        engine::Camera camera = mBaseCamera;
        camera.position = mOrbit.position();
        camera.target = mOrbit.target;
        camera.up = glm::vec3(0, 1, 0);
        // Recorded and played frames both render the camera as the path file gives it back (the text keeps
        // the float bits; parsing renormalizes the direction), so a playback renders the recorded frames.
        const slcrender::CameraSpec flown = slcrender::cameraSpec(camera);
        slcrender::CameraSpec spec = slcrender::parseCamera("camera", slcrender::formatCamera(flown));
        engine::Light light = mLight;
        if (mPlayback) {
            if (auto c = mPlayback->cameraAt(mPlaybackFrame)) spec = *c;
            if (auto l = mPlayback->lightAt(mPlaybackFrame)) slcrender::applyLight(*l, light);
            if (++mPlaybackFrame >= mPlayback->frames) mPlayback.reset();
        }
        slcrender::applyCamera(spec, camera);
        if (mRecording) mRecording->keys.push_back({int(mRecording->keys.size()), flown, std::nullopt});
        mRenderer->setCamera(camera);
        mRenderer->setLight(light);  // a changed light renders the shadow map and RSM anew
        mSettings.frameIndex = mFrameIndex++;
        mSettings.slc.counters = mView == View::Heatmap || mView == View::RaysHeatmap;
        try {
            mTimes = mRenderer->render(mSettings);
            mStats = mRenderer->slc().stats();
            mStatusError.clear();
        } catch (const std::exception& e) {
            mStatusError = e.what();
        }
        if (mViewTexture.width() != width || mViewTexture.height() != height)
            mViewTexture = engine::gl::Texture("viewer view", GL_RGBA8, width, height);
        drawView();
        glNamedFramebufferTexture(mViewFbo.id(), GL_COLOR_ATTACHMENT0, mViewTexture.id(), 0);
        glBlitNamedFramebuffer(mViewFbo.id(), 0, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                               GL_NEAREST);
        if (!mPendingScreenshot.empty()) writeScreenshot(width, height);

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        panel();
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        mContext->swapBuffers();
    }

    void drawView() {
        engine::Renderer& r = *mRenderer;
        switch (mView) {
            case View::Final:
                r.renderView(r.displayTexture(), 0, 0, 1.0f, mViewTexture.id());
                break;
            case View::Direct:
                r.renderView(r.directTexture(), 1, 0, mSettings.exposure, mViewTexture.id());
                break;
            case View::Indirect:
                r.renderView(r.indirectTexture(), 1, 0, mSettings.exposure, mViewTexture.id());
                break;
            case View::Normal:
                r.renderView(r.gbufferNormalTexture(), 2, 0, 1.0f, mViewTexture.id());
                break;
            case View::BaseColor:
                r.renderView(r.gbufferBaseTexture(), 3, 0, 1.0f, mViewTexture.id());
                break;
            case View::Roughness:
                r.renderView(r.gbufferNormalTexture(), 4, 3, 1.0f, mViewTexture.id());
                break;
            case View::Metallic:
                r.renderView(r.gbufferBaseTexture(), 4, 3, 1.0f, mViewTexture.id());
                break;
            case View::Depth:
                r.renderView(r.depthTexture(), 5, 0, 1.0f, mViewTexture.id());
                break;
            case View::Emissive:
                r.renderView(r.gbufferEmissiveTexture(), 1, 0, mSettings.exposure, mViewTexture.id());
                break;
            case View::Specular:
                r.renderView(r.gbufferEmissiveTexture(), 4, 3, 1.0f, mViewTexture.id());
                break;
            case View::SpecularIndirect:  // L_s: black unless glossy receivers are on
                r.renderView(r.specularTexture(), 1, 0, mSettings.exposure, mViewTexture.id());
                break;
            case View::Heatmap:
            case View::RaysHeatmap: {
                const glm::ivec2 size = r.size();
                const engine::HeatmapImage heatmap = engine::makeHeatmap(
                    r.slc().pixelCounters(), size.x, size.y,
                    mView == View::RaysHeatmap ? engine::HeatmapCount::Rays : engine::HeatmapCount::Positives);
                mHeatmapMax = heatmap.maxPositives;
                // Upload without the legend (the panel explains the colours), bottom row first for GL.
                std::vector<unsigned char> rows(std::size_t(size.x) * std::size_t(size.y) * 4);
                const std::size_t row = std::size_t(size.x) * 4;
                for (int y = 0; y < size.y; ++y)
                    std::copy_n(&heatmap.rgba[std::size_t(size.y - 1 - y) * row], row, &rows[std::size_t(y) * row]);
                glTextureSubImage2D(mViewTexture.id(), 0, 0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
                break;
            }
            case View::Count:
                break;
        }
    }

    void writeScreenshot(int width, int height) {
        std::vector<unsigned char> pixels(std::size_t(width) * std::size_t(height) * 4), flipped(pixels.size());
        glGetTextureImage(mViewTexture.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(pixels.size()), pixels.data());
        const std::size_t row = std::size_t(width) * 4;
        for (int y = 0; y < height; ++y)
            std::copy_n(&pixels[std::size_t(height - 1 - y) * row], row, &flipped[std::size_t(y) * row]);
        std::string path = mPendingScreenshot;
        if (path == "-") path = mScreenshotDir + "/slc_screenshot_" + std::to_string(mScreenshots++) + ".png";
        mPendingScreenshot.clear();
        try {
            engine::writePng(path, width, height, flipped);
            mStatus = "wrote " + path;
            std::cout << "slc_viewer: wrote screenshot " << path << "\n";
        } catch (const std::exception& e) {
            mStatus = e.what();
            if (mScripted) mError = true;
        }
    }

    void panel() {
        ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowBgAlpha(0.8f);
        ImGui::Begin("SLC");
        static char path[512] = "";
        ImGui::InputText("##path", path, sizeof path);
        ImGui::SameLine();
        if (ImGui::Button("Open glTF")) open(path);
        ImGui::TextUnformatted(mStatus.c_str());
        int view = int(mView);
        ImGui::Combo("view", &view, kViewNames, int(View::Count));
        mView = View(view);
        enumCombo("method", mSettings.slc.method);
        enumCombo("bound", mSettings.slc.bound);
        enumCombo("visibility (V)", mSettings.slc.visibility);
        ImGui::SliderFloat("delta", &mSettings.slc.delta, 1e-4f, 1.0f, "%.4f", ImGuiSliderFlags_Logarithmic);
        ImGui::SliderInt("VPL sites", &mSettings.slc.vplSites, 64, 65536, "%d", ImGuiSliderFlags_Logarithmic);
        int k = slc::resolveDefaults(mSettings.slc).interleave;
        ImGui::SliderInt("interleave K", &k, 1, 16);
        mSettings.slc.interleave = k;
        mSettings.slc.vplSites = std::max(mSettings.slc.vplSites, k * k);
        bool accumulate = mSettings.slc.temporal == slc::Temporal::Accumulate;
        if (ImGui::Checkbox("accumulate", &accumulate))
            mSettings.slc.temporal = accumulate ? slc::Temporal::Accumulate : slc::Temporal::Off;
        ImGui::SameLine();
        if (ImGui::Button("reset history")) mFrameIndex = 0;  // a frame index that does not follow
        if (accumulate)
            ImGui::Text("history %.1f frames, %.1f %% rejected%s", mStats.temporal.meanHistory,
                        100.0 * mStats.temporal.rejectedShare, mStats.temporal.kept ? "" : " (new)");
        ImGui::InputText("##pathfile", mPathFile, sizeof mPathFile);
        ImGui::SameLine();
        if (!mRecording && ImGui::Button("record")) startRecording();
        else if (mRecording && ImGui::Button("stop"))
            stopRecording(mPathFile);
        ImGui::SameLine();
        if (ImGui::Button("play")) play(mPathFile);
        ImGui::Checkbox("filter", &mSettings.slc.filter);
        ImGui::SameLine();
        ImGui::Checkbox("freeze culling (F)", &mSettings.slc.freezeVpls);
        ImGui::Checkbox("pixel tests", &mSettings.slc.pixelTests);
        ImGui::SameLine();
        ImGui::Checkbox("flat culling", &mSettings.slc.flatCulling);
        ImGui::SameLine();
        ImGui::Checkbox("HalfZ lists", &mSettings.slc.halfZLists);
        ImGui::Checkbox("glossy receivers (indirect specular)", &mSettings.slc.glossyReceivers);
        if (mSettings.slc.glossyReceivers) {
            ImGui::SameLine();
            ImGui::Checkbox("receiver-aware roulette", &mSettings.slc.receiverRoulette);
        }
        // 0 = off; biased (Settings::minDistance): the slider's left end turns the clamp off.
        ImGui::SliderFloat("min distance (biased clamp)", &mSettings.slc.minDistance, 0.0f, 1.0f, "%.3f");
        ImGui::SliderFloat("roughness scale", &mSettings.roughnessScale, 0.05f, 4.0f, "%.2f",
                           ImGuiSliderFlags_Logarithmic);
        ImGui::SliderFloat("exposure", &mSettings.exposure, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        if (ImGui::CollapsingHeader("light")) {
            ImGui::DragFloat3("position", &mLight.position.x, 0.01f * mOrbit.distance);
            if (ImGui::DragFloat3("direction", &mLight.direction.x, 0.01f) && glm::length(mLight.direction) > 0.0f)
                mLight.direction = glm::normalize(mLight.direction);
            ImGui::ColorEdit3("colour", &mLight.color.x);
            ImGui::DragFloat("intensity", &mLight.intensity, 0.1f, 0.0f, 1e6f, "%.2f", ImGuiSliderFlags_Logarithmic);
        }
        ImGui::Separator();
        ImGui::Text("%s | %d diffuse + %d glossy VPLs | %s clock", mRenderer->scene().name.c_str(), mStats.diffuseVpls,
                    mStats.glossyVpls, slc::toString(mRenderer->timingClock()));
        for (const slc::PassTime& p : mTimes.passes) ImGui::Text("%-22s %8.2f ms", p.name.c_str(), p.ms);
        ImGui::Text("%-22s %8.2f ms", "total", mTimes.totalMs);
        if (mView == View::Heatmap)
            ImGui::Text(
                "heatmap: brightness = positive glossy VPLs (log, max %u), hue = false discovery rate "
                "(blue 0 to red 1)",
                mHeatmapMax);
        if (mView == View::RaysHeatmap)
            ImGui::Text(
                "rays heatmap: brightness = shadow rays (log, max %u), hue = share of the contributing VPLs "
                "traced (blue 0 to red 1; black with visibility off)",
                mHeatmapMax);
        if (!mStatusError.empty()) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%s", mStatusError.c_str());
        ImGui::End();
    }

    std::unique_ptr<engine::GlContext> mContext;
    GLFWwindow* mWindow = nullptr;
    std::unique_ptr<engine::gl::DebugOutput> mDebug;
    std::unique_ptr<engine::Renderer> mRenderer;
    engine::RenderSettings mSettings;
    engine::FrameTimes mTimes;
    slc::FrameStats mStats;
    engine::Camera mBaseCamera;
    engine::Light mLight;
    OrbitCamera mOrbit;
    View mView = View::Final;
    engine::gl::Texture mViewTexture;
    engine::gl::Framebuffer mViewFbo;
    std::string mScenePath, mStatus, mStatusError, mPendingScreenshot, mScreenshotDir;
    std::deque<std::string> mScript;
    bool mScripted = false, mQuit = false, mError = false;
    int mWaitFrames = 0, mScreenshots = 0;
    std::uint32_t mFrameIndex = 0;  // FrameInputs::frameIndex: counts up while the history carries on
    std::optional<slcrender::FramePath> mRecording, mPlayback;
    int mPlaybackFrame = 0;
    char mPathFile[512] = "slc_path.json";  // the panel's path file
    unsigned mHeatmapMax = 0;
    double mLastTime = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
    engine::reportFileSizeLimitAsAnError();
    std::string scene = "room", script, screenshotDir = ".";
    glm::ivec2 size(960, 540);
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "slc_viewer: " << flag << ": missing value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (flag == "--scene") scene = value();
        else if (flag == "--script")
            script = value();
        else if (flag == "--screenshot-dir")
            screenshotDir = value();
        else if (flag == "--size") {
            try {
                size = slcrender::parseSize(flag, value());  // strict, as slc_render's flags
            } catch (const slcrender::UsageError& e) {
                std::cerr << "slc_viewer: " << e.what() << "\n";
                return 2;
            }
        } else if (flag == "--help") {
            std::cout
                << "usage: slc_viewer [--scene NAME|FILE] [--size WxH] [--script \"CMD; ...\"] [--screenshot-dir DIR]\n";
            return 0;
        } else {
            std::cerr << "slc_viewer: unknown option '" << flag << "'\n";
            return 2;
        }
    }
    try {
        Viewer viewer(scene, size, screenshotDir);
        if (!script.empty()) viewer.queueScript(script);
        return viewer.run();
    } catch (const std::exception& e) {
        std::cerr << "slc_viewer: error: " << e.what() << "\n";
        return 1;
    }
}
