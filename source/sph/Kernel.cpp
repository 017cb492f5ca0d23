#include "sph/Kernel.h"

namespace blocksph::sph {

const char* toString(KernelKind k) {
    return k == KernelKind::Wendland ? "wendland" : "cubic-spline";
}

}  // namespace blocksph::sph
