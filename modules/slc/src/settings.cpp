// What a valid frame is: Settings with their defaults resolved once (zero means the default), and the
// checks of Settings and FrameInputs that Context::render makes before any pass (each names the field
// and its limit).
#include <slc/shared.h>
#include <slc/slc.h>

#include <cmath>
#include <sstream>

namespace slc {

namespace {
// Whether an enum holds one of its listed values (a cast from a number may hold any other).
template <class Enum> bool listed(Enum value) {
    for (Enum v : allValues<Enum>())
        if (v == value) return true;
    return false;
}
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
// Empty when every element of m is finite and its determinant (in double) is a non-zero finite number, else
// what is wrong with it: a matrix the module inverts or projects through must be one.
std::string singular(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return "has a non-finite element";
    const double d = glm::determinant(glm::dmat4(m));
    return std::isfinite(d) && d != 0.0 ? std::string() : "is singular (determinant " + std::to_string(d) + ")";
}
template <class Enum> void checkListed(std::ostringstream& why, const char* field, Enum value) {
    if (!listed(value))
        why << field << " must be one of " << joinedNames<Enum>(", ") << " (got " << long(value) << "); ";
}
}  // namespace

Settings resolveDefaults(const Settings& requested) {
    Settings s = requested;
    if (s.delta == 0.0f) s.delta = kDefaultDelta;
    if (s.vplSites == 0) s.vplSites = kDefaultVplSites;
    if (s.interleave == 0) s.interleave = kDefaultInterleave;
    if (s.glossyInterleave == 0) s.glossyInterleave = defaultGlossyInterleave(s.interleave);
    if (s.tile == 0) s.tile = kDefaultTile;
    if (s.historyCap == 0) s.historyCap = kDefaultHistoryCap;
    if (s.visibilityEpsilon == 0.0f) s.visibilityEpsilon = shared::SLC_VISIBILITY_DEFAULT_EPSILON;
    if (s.visibilityRayThreshold == 0.0f) s.visibilityRayThreshold = kDefaultVisibilityRayThreshold;
    return s;
}

std::string validate(const Settings& requested) {
    const Settings s = resolveDefaults(requested);
    std::ostringstream why;
    if (!(std::isfinite(requested.delta) && requested.delta >= 0.0f))
        why << "delta must be a finite number > 0 (got " << requested.delta << "); ";
    else if (s.delta < kMinDelta)
        why << "delta must be at least " << kMinDelta << " (got " << s.delta << "); ";
    if (s.vplSites < 1 || s.vplSites > kMaxVplSites)
        why << "VPL sites must be in [1, " << kMaxVplSites << "] (got " << s.vplSites << "); ";
    if (s.interleave < 1 || s.interleave > kMaxInterleave)
        why << "interleave must be in [1, " << kMaxInterleave << "] (got " << s.interleave << "); ";
    else if (s.vplSites >= 1 && s.vplSites < s.interleave * s.interleave)
        why << "VPL sites (" << s.vplSites << ") must be at least interleave² (" << s.interleave * s.interleave
            << ") so every class gets one; ";
    else if (s.glossyInterleave < 1 || s.glossyInterleave > s.interleave || s.interleave % s.glossyInterleave != 0)
        why << "glossy interleave must be a divisor of interleave " << s.interleave << " (got " << s.glossyInterleave
            << "); ";
    if (s.tile < 1 || s.tile > kMaxTile) why << "tile must be in [1, " << kMaxTile << "] (got " << s.tile << "); ";
    if (!(std::isfinite(s.minDistance) && s.minDistance >= 0.0f && s.minDistance <= shared::SLC_MAX_RANGE))
        why << "minDistance must be a finite number in [0, " << shared::SLC_MAX_RANGE << "] (got " << s.minDistance
            << "); ";
    if (s.historyCap < 1 || s.historyCap > kMaxHistoryCap)
        why << "historyCap must be in [1, " << kMaxHistoryCap << "] (got " << s.historyCap << "); ";
    // Every enum within its list (a number cast to one is refused by name, never rendered black). The method
    // is the registry's to check (Context::render: "no technique is registered for method N"), since a
    // context made over a registry of its own may hold techniques slc.h does not name.
    checkListed(why, "bound", s.bound);
    checkListed(why, "kinds", s.kinds);
    checkListed(why, "filterEdge", s.filterEdge);
    checkListed(why, "glossyVpls", s.glossyVpls);
    checkListed(why, "siteSampling", s.siteSampling);
    checkListed(why, "conservative", s.conservative);
    checkListed(why, "temporal", s.temporal);
    checkListed(why, "temporalChange", s.temporalChange);
    checkListed(why, "visibility", s.visibility);
    if (!(std::isfinite(s.visibilityEpsilon) && s.visibilityEpsilon > 0.0f &&
          s.visibilityEpsilon <= kMaxVisibilityEpsilon))
        why << "visibilityEpsilon must be a finite number in (0, " << kMaxVisibilityEpsilon << "] (got "
            << requested.visibilityEpsilon << "); ";
    if (!(std::isfinite(s.visibilityRayThreshold) && s.visibilityRayThreshold > 0.0f &&
          s.visibilityRayThreshold <= kMaxVisibilityRayThreshold))
        why << "visibilityRayThreshold must be a finite number in (0, " << kMaxVisibilityRayThreshold << "] (got "
            << requested.visibilityRayThreshold << "); ";
    std::string text = why.str();
    if (text.size() >= 2) text.resize(text.size() - 2);
    return text;
}

std::string validate(const FrameInputs& in) {
    if (in.size.x <= 0 || in.size.y <= 0) return "frame size must be positive";
    if (in.depth == 0 && in.gbuffer[0] == 0) return "no G-buffer texture given";
    if (in.rsmSize.x <= 0 || in.rsmSize.y <= 0) return "RSM size must be positive";
    if (!listed(in.sceneVplKinds))
        return "sceneVplKinds must be one of " + joinedNames<VplKinds>(", ") + " (got " +
               std::to_string(std::uint32_t(in.sceneVplKinds)) + ")";
    if (!listed(in.light.type))
        return "light.type must be one of " + joinedNames<LightType>(", ") + " (got " +
               std::to_string(int(in.light.type)) + ")";
    // Inputs that gave E = 0 without a word, or history from anywhere on one plane (a rank-1 matrix).
    if (std::string why = singular(in.view); !why.empty()) return "FrameInputs::view " + why;
    if (std::string why = singular(in.proj); !why.empty()) return "FrameInputs::proj " + why;
    if (in.previousViewProj != glm::mat4(0.0f))
        if (std::string why = singular(in.previousViewProj); !why.empty())
            return "FrameInputs::previousViewProj " + why +
                   ": pass the previous frame's proj · view, or all zero for a still camera";
    if (in.light.type != LightType::Directional && !finite(in.light.position))
        return "FrameInputs::light.position must be finite";
    if (in.light.type != LightType::Point &&
        (!finite(in.light.direction) || !(glm::dot(in.light.direction, in.light.direction) > 0.0f)))
        return "FrameInputs::light.direction must be a finite non-zero direction";
    return {};
}

}  // namespace slc
