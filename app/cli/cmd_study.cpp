// Placeholder until the 'study' command lands (see the issue that owns it).
#include "commands.h"

namespace cl::cli {

int cmdStudy(const Args&) { return fail("the 'study' command is not part of this build yet"); }

}  // namespace cl::cli
