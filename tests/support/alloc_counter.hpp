#pragma once
/// Heap allocations of this process so far: linking support/alloc_counter.cpp replaces
/// malloc, calloc, realloc and operator new with counting versions.
namespace rtplan::test {
long allocation_count();
}
