// glskin demo: not written yet.
#include "app/commands.hpp"

namespace glskin::app {

int run_demo(const Args&) { return fail_usage("demo", "not available in this build yet"); }

}  // namespace glskin::app
