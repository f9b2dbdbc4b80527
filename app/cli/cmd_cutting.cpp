// Placeholder until the 'cutting' command lands (see the issue that owns it).
#include "commands.h"

namespace cl::cli {

int cmdCutting(const Args&) { return fail("the 'cutting' command is not part of this build yet"); }

}  // namespace cl::cli
