// slc/debug.h (what the culling methods built) and slc/testing.h (the path-forcing hooks of the tests),
// both through ContextInternals.
#include "technique.h"

#include <slc/testing.h>

#include <stdexcept>
#include <string>

namespace slc {

namespace debug {
void setCaptureTileLists(Context& context, bool capture) { detail::internalsOf(context).setCaptureLists(capture); }
std::vector<TileList> tileLists(Context& context) {
    const detail::Technique* last = detail::internalsOf(context).lastTechnique();
    return last ? last->tileLists() : std::vector<TileList>{};
}
ClusterLists clusterLists(Context& context) {
    const detail::Technique* last = detail::internalsOf(context).lastTechnique();
    return last ? last->clusterLists() : ClusterLists{};
}
std::vector<glm::vec4> temporalHistory(Context& context, Output output) {
    return detail::internalsOf(context).temporalHistory(output);
}
}  // namespace debug

namespace testing {
void setTileListBudget(Context& context, std::size_t bytes) { detail::internalsOf(context).setTileListBudget(bytes); }
void setVplWindowSites(Context& context, std::uint32_t sites) {
    if (sites != 0 && (sites < 4 || (sites & (sites - 1)) != 0))
        throw std::invalid_argument(
            "slc::testing::setVplWindowSites: " + std::to_string(sites) +
            " records per window; use a power of two of at least 4, or 0 for the driver's block");
    detail::internalsOf(context).setVplWindowSites(sites);
}
void setVplTexelReads(Context& context, bool allowed) { detail::internalsOf(context).setVplTexelReads(allowed); }
}  // namespace testing

}  // namespace slc
