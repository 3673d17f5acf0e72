// The consumer links slc::slc and uses its GPU-free API: validation, default resolution, the catalogue.
#include <slc/slc.h>
#include <slc/shader.h>

#include <cstdio>

int main() {
    const slc::Settings resolved = slc::resolveDefaults(slc::Settings{});
    const bool ok = slc::validate(resolved).empty() && resolved.vplSites == slc::kDefaultVplSites &&
                    !slc::moduleProgramCatalog().empty();
    std::printf("slc consumer: %s\n", ok ? "ok" : "failed");
    return ok ? 0 : 1;
}
