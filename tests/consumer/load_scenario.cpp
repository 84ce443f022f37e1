// Uses the installed rtplan::host: loads a CommonRoad scenario and prints what it holds.
#include <cstdio>
#include <exception>

#include "commonroad/loader.hpp"
#include "rtplan/version.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: load_scenario FILE.xml\n");
    return 2;
  }
  try {
    const rtplan::commonroad::Scenario sc = rtplan::commonroad::load_scenario(argv[1]);
    std::printf("rtplan %s: %s: %zu lanelets, %zu planning problems\n", RTPLAN_VERSION, sc.name.c_str(), sc.lanelets.size(),
                sc.problems.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "load_scenario: %s\n", e.what());
    return 1;
  }
  return 0;
}
