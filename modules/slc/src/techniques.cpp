// The registry of techniques: one line per method. The dispatch, the program catalogue and the debug
// hooks all read it, so a new method is its own unit plus one line here (and its slc::Method value).
#include "technique.h"

#include "filter.h"
#include "temporal.h"
#include "vpl_generator.h"

namespace slc::detail {

//  X(method,            factory)
#define SLC_TECHNIQUES(X)                        \
    X(Method::Tiled, makeTiledTechnique)         \
    X(Method::NoCull, makeNoCullTechnique)       \
    X(Method::Reference, makeReferenceTechnique) \
    X(Method::Splat, makeSplatTechnique)         \
    X(Method::Clustered, makeClusteredTechnique)

#define SLC_DECLARE_FACTORY(method, factory) std::unique_ptr<Technique> factory(const TechniqueEnv&);
SLC_TECHNIQUES(SLC_DECLARE_FACTORY)
#undef SLC_DECLARE_FACTORY

const std::vector<TechniqueRegistration>& techniqueRegistry() {
#define SLC_REGISTER(method, factory) TechniqueRegistration{method, &factory},
    static const std::vector<TechniqueRegistration> registry = {SLC_TECHNIQUES(SLC_REGISTER)};
#undef SLC_REGISTER
    return registry;
}

std::vector<ProgramDesc> programCatalog(const std::vector<TechniqueRegistration>& registry) {
    std::vector<ProgramDesc> out = VplGenerator::programs();
    for (const ProgramDesc& desc : Filter::programs()) out.push_back(desc);
    for (const ProgramDesc& desc : TemporalAccumulation::programs()) out.push_back(desc);
    const TechniqueEnv env;  // programs() does not depend on the driver
    for (const TechniqueRegistration& entry : registry)
        for (const ProgramDesc& desc : entry.make(env)->programs()) out.push_back(desc);
    return out;
}

}  // namespace slc::detail

namespace slc {
std::vector<ProgramDesc> moduleProgramCatalog() { return detail::programCatalog(detail::techniqueRegistry()); }
}  // namespace slc
