// The recorded scenes the runner plans (embedded/data, written by `rtplan sim
// --record-inputs` and bench/record_worst.sh): data only, apart from the converters of
// recorded_scene.cpp, which the cycle replay uses without them.
#include "recorded_scene.hpp"

#include "data/tjunction_cycles.inc"
#include "data/redlight_cycles.inc"
#include "data/worst_cycles.inc"
