// The consumer links slc::slc and uses its GPU-free API: validation, default resolution, the names.
#include <slc/slc.h>

#include <cstdio>

int main() {
    const slc::Settings resolved = slc::resolveDefaults(slc::Settings{});
    const bool ok = slc::validate(resolved).empty() && resolved.vplSites == slc::kDefaultVplSites &&
                    slc::joinedNames<slc::Method>() == "tiled|nocull|reference|splat|clustered";
    std::printf("slc consumer: %s\n", ok ? "ok" : "failed");
    return ok ? 0 : 1;
}
