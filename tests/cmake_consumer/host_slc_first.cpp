// The other order: SLC's header first, then the host's loader, in the host's main.
#include <slc/slc.h>
#include HOST_LOADER_HEADER

int hostFrame(int argc, slc::ProcLoader getProcAddress);

int main(int argc, char**) {
    if (argc >= 1000) HOST_LOAD_CALL;  // the host's own loading entry point, linked beside the module's
    return hostFrame(argc, nullptr);
}
