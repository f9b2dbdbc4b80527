// Placeholder until the 'gcode' command lands (see the issue that owns it).
#include "commands.h"

namespace cl::cli {

int cmdGcode(const Args&) { return fail("the 'gcode' command is not part of this build yet"); }

}  // namespace cl::cli
