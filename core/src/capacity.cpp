// The symbol of this core's capacity profile (see rtplan/capacity.hpp): a translation unit
// built with other capacities refers to another name and fails to link against this core.
#include "rtplan/capacity.hpp"

extern "C" const int RTPLAN_PROFILE_SYMBOL = 1;
