#pragma once
/// A dynamic CommonRoad obstacle of one rectangle for tests: id, type, size and its first
/// state (its trajectory the test's to add).
#include "commonroad/scenario.hpp"

namespace rtplan::test {

inline commonroad::Obstacle box_obstacle(int id, const char* type, double length, double width, commonroad::State initial) {
  commonroad::Obstacle o;
  o.id = id;
  o.dynamic = true;
  o.type = type;
  o.shapes = {commonroad::Shape{}};
  o.shapes[0].length = length;
  o.shapes[0].width = width;
  o.initial = initial;
  return o;
}

}  // namespace rtplan::test
