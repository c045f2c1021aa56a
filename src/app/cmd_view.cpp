// glskin view: not written yet.
#include "app/commands.hpp"

namespace glskin::app {

int run_view(const Args&) { return fail_usage("view", "not available in this build yet"); }

}  // namespace glskin::app
