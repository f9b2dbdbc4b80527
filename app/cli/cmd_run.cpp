#include "commands.h"

namespace cl::cli {

int cmdRun(const Args&) { return fail("the 'run' command is not part of this build yet"); }

}  // namespace cl::cli
