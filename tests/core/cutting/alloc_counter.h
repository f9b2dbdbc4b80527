// Number of global operator new calls so far in this test binary.
#pragma once

namespace cl::cutting::testing {
long allocationCount();
}
