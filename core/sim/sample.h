// Moved to estimate/sample.h (the area that reads it). This forward stays only so
// that branches written against the old place still build; include
// "estimate/sample.h" instead. Remove once no file includes this one.
#pragma once

#include "estimate/sample.h"
