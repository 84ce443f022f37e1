// A consumer of rtplan::core for house.mixed_profile_fails_to_link: built with the capacities
// given on the command line, linked against a core of the same or of other capacities.
#include <memory>

#include "rtplan/planner.hpp"

int main() {
  auto planner = std::make_unique<rtplan::Planner>();
  return planner->initialized() ? 1 : 0;
}
